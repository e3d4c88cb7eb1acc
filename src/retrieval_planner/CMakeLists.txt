cmake_minimum_required(VERSION 3.10)
project(retrieval_planner)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

# viewpoint_selection: the pipeline (Algorithm 1) runs its sensing loops (IAS, DIAS, pi_rs).
find_package(catkin REQUIRED COMPONENTS retrieval_core viewpoint_selection)
find_package(Eigen3 REQUIRED)
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)
find_package(octomap REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES retrieval_planner_core
  CATKIN_DEPENDS retrieval_core viewpoint_selection
  DEPENDS EIGEN3
)

# Every src/*.cpp is part of the ROS-free core: it sees and links the other cores only.
set(CORE_INCLUDE_DIRS include ${retrieval_core_INCLUDE_DIRS} ${viewpoint_selection_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR}
    ${OMPL_INCLUDE_DIRS} ${FCL_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(retrieval_planner_core ${CORE_SOURCES})
target_include_directories(retrieval_planner_core PUBLIC ${CORE_INCLUDE_DIRS})
target_link_libraries(retrieval_planner_core ${viewpoint_selection_LIBRARIES} ${retrieval_core_LIBRARIES} ${OMPL_LIBRARIES}
                      fcl ${OCTOMAP_LIBRARIES})
retrieval_ros_free(retrieval_planner_core)

add_executable(retrieval_planner_bench tools/retrieval_planner_bench.cpp)
target_link_libraries(retrieval_planner_bench retrieval_planner_core)
# `--observation front|sensed` runs the simulator camera and the fusion core through the in-process
# adapters (bench only, never the core).
find_package(retrieval_sim_adapters REQUIRED)
target_include_directories(retrieval_planner_bench PRIVATE ${retrieval_sim_adapters_INCLUDE_DIRS})
target_link_libraries(retrieval_planner_bench ${retrieval_sim_adapters_LIBRARIES})
# Where an object alone is retrievable (f_orp + the simulator's replay), per cabinet mount.

# The ROS shell (src/ros/, not globbed into the core): the /retrieve_object action server. Only
# this target links ROS.
set(ROS_SHELL_DEPENDS roscpp actionlib retrieval_msgs retrieval_ros std_srvs sensor_msgs trajectory_msgs visualization_msgs)
foreach(dep ${ROS_SHELL_DEPENDS})
  find_package(${dep} REQUIRED)
  list(APPEND ROS_SHELL_INCLUDE_DIRS ${${dep}_INCLUDE_DIRS})
  list(APPEND ROS_SHELL_LIBRARIES ${${dep}_LIBRARIES})
endforeach()
file(GLOB ROS_SHELL_SOURCES CONFIGURE_DEPENDS src/ros/*.cpp)
add_executable(retrieval_server ${ROS_SHELL_SOURCES})
target_include_directories(retrieval_server PRIVATE ${ROS_SHELL_INCLUDE_DIRS})
target_link_libraries(retrieval_server retrieval_planner_core ${ROS_SHELL_LIBRARIES})
add_dependencies(retrieval_server ${retrieval_msgs_EXPORTED_TARGETS})
install(TARGETS retrieval_server RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# The per-view cost of asking the viewpoint nodelet (the server's adapter) against the in-process
# selector; plays fusion and the driver with the in-process adapters (bench only, DESIGN.md §3).
add_executable(viewpoint_service_bench tools/viewpoint_service_bench.cpp src/ros/ros_viewpoint_source.cpp)
target_include_directories(viewpoint_service_bench PRIVATE ${ROS_SHELL_INCLUDE_DIRS} ${retrieval_sim_adapters_INCLUDE_DIRS})
target_link_libraries(viewpoint_service_bench retrieval_planner_core ${ROS_SHELL_LIBRARIES}
                      ${retrieval_sim_adapters_LIBRARIES})
add_dependencies(viewpoint_service_bench ${retrieval_msgs_EXPORTED_TARGETS})
install(TARGETS viewpoint_service_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

install(TARGETS retrieval_planner_core retrieval_planner_bench
        RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION} ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Tests replay plans and run sessions on the simulator and fusion cores through the in-process
  # adapters (never the planner library itself: DESIGN.md §3).
  # One gtest binary per test/test_*.cpp.
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS test/test_*.cpp)
  foreach(test_source ${TEST_SOURCES})
    get_filename_component(test_name ${test_source} NAME_WE)
    catkin_add_gtest(${test_name} ${test_source} test/hand_scenes.cpp)
    target_include_directories(${test_name} PRIVATE ${retrieval_sim_adapters_INCLUDE_DIRS})
    target_compile_definitions(${test_name} PRIVATE RETRIEVAL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
    target_link_libraries(${test_name} gtest_main retrieval_planner_core ${retrieval_sim_adapters_LIBRARIES})
  endforeach()
  # The action server on the running system (retrieve.launch): goals, bad goals, execution.
  find_package(rostest REQUIRED)
  add_rostest(test/rostest/retrieval_server.test DEPENDENCIES retrieval_server)
endif()
