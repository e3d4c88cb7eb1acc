cmake_minimum_required(VERSION 3.10)
project(viewpoint_selection)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS retrieval_core retrieval_msgs roscpp nodelet pluginlib sensor_msgs
  geometry_msgs visualization_msgs)
find_package(Eigen3 REQUIRED)
find_package(octomap REQUIRED)
find_package(Threads REQUIRED)
# The shell's message conversions and markers, and the OcTree <-> grid sampling the benchmark and
# the rostests use (the core never links it).
find_package(retrieval_ros REQUIRED)

# Exported: the ROS-free core only (the shell's headers are private, in src/ros/).
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES viewpoint_selection_core
  CATKIN_DEPENDS retrieval_core
  DEPENDS EIGEN3 OCTOMAP
)

# The ROS-free core: every src/*.cpp except the ROS shell (src/ros/); sees and links the
# retrieval_core core only (retrieval_ros_free).
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(viewpoint_selection_core ${CORE_SOURCES})
target_include_directories(viewpoint_selection_core PUBLIC include ${retrieval_core_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR}
                           ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(viewpoint_selection_core ${retrieval_core_LIBRARIES} ${OCTOMAP_LIBRARIES} Threads::Threads)
retrieval_ros_free(viewpoint_selection_core)

# Benchmark (DESIGN.md §8): rosrun viewpoint_selection viewpoint_selection_bench
# It (and test/test_sim_*.cpp) binds the sensing loops to the simulator and fusion cores; the core
# library itself links neither.
find_package(retrieval_sim_adapters REQUIRED)
set(SIM_FUSION_INCLUDE_DIRS ${retrieval_sim_adapters_INCLUDE_DIRS})
set(SIM_FUSION_LIBRARIES ${retrieval_sim_adapters_LIBRARIES})
add_executable(viewpoint_selection_bench bench/viewpoint_selection_bench.cpp)
target_include_directories(viewpoint_selection_bench PRIVATE ${SIM_FUSION_INCLUDE_DIRS} ${retrieval_ros_INCLUDE_DIRS})
target_link_libraries(viewpoint_selection_bench viewpoint_selection_core ${SIM_FUSION_LIBRARIES} ${retrieval_ros_LIBRARIES})

# The ROS shell: one server class, a nodelet and a node around it.
add_library(viewpoint_selection_nodelet src/ros/viewpoint_selection_server.cpp src/ros/viewpoint_selection_nodelet.cpp)
target_include_directories(viewpoint_selection_nodelet PRIVATE ${catkin_INCLUDE_DIRS} ${retrieval_ros_INCLUDE_DIRS})
target_link_libraries(viewpoint_selection_nodelet viewpoint_selection_core ${retrieval_ros_LIBRARIES} ${catkin_LIBRARIES})
add_dependencies(viewpoint_selection_nodelet ${catkin_EXPORTED_TARGETS})
add_executable(viewpoint_selection_node src/ros/viewpoint_selection_node.cpp src/ros/viewpoint_selection_server.cpp)
target_include_directories(viewpoint_selection_node PRIVATE ${catkin_INCLUDE_DIRS} ${retrieval_ros_INCLUDE_DIRS})
target_link_libraries(viewpoint_selection_node viewpoint_selection_core ${retrieval_ros_LIBRARIES} ${catkin_LIBRARIES})
add_dependencies(viewpoint_selection_node ${catkin_EXPORTED_TARGETS})

install(TARGETS viewpoint_selection_core viewpoint_selection_nodelet viewpoint_selection_node viewpoint_selection_bench
        ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION} LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # One gtest binary per test/test_*.cpp (fake camera and scenes in test/*.h).
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS test/test_*.cpp)
  foreach(test_source ${TEST_SOURCES})
    get_filename_component(test_name ${test_source} NAME_WE)
    catkin_add_gtest(vs_${test_name} ${test_source})
    target_include_directories(vs_${test_name} PRIVATE ${SIM_FUSION_INCLUDE_DIRS})
    target_link_libraries(vs_${test_name} gtest_main viewpoint_selection_core ${SIM_FUSION_LIBRARIES})
  endforeach()

  # rostests: the nodelet's service contract on its own.
  find_package(rostest REQUIRED)
  add_rostest_gtest(vs_nodelet_rostest test/rostest/nodelet.test test/rostest/test_nodelet.cpp)
  target_include_directories(vs_nodelet_rostest PRIVATE ${catkin_INCLUDE_DIRS} ${retrieval_ros_INCLUDE_DIRS})
  target_link_libraries(vs_nodelet_rostest viewpoint_selection_core ${retrieval_ros_LIBRARIES} ${catkin_LIBRARIES} gtest)
  add_dependencies(vs_nodelet_rostest viewpoint_selection_nodelet)
  # With the simulator and fusion in one manager: select, move, capture, coverage grows.
  find_package(actionlib REQUIRED)
  add_rostest_gtest(vs_pipeline_rostest test/rostest/pipeline.test test/rostest/test_pipeline.cpp)
  target_include_directories(vs_pipeline_rostest PRIVATE ${catkin_INCLUDE_DIRS} ${actionlib_INCLUDE_DIRS})
  target_link_libraries(vs_pipeline_rostest ${catkin_LIBRARIES} ${actionlib_LIBRARIES} gtest)
  add_dependencies(vs_pipeline_rostest viewpoint_selection_nodelet ${catkin_EXPORTED_TARGETS})
endif()
