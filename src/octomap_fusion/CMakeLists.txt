cmake_minimum_required(VERSION 3.10)
project(octomap_fusion)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  retrieval_core retrieval_msgs roscpp nodelet pluginlib message_filters tf2 tf2_ros tf2_eigen
  sensor_msgs geometry_msgs std_msgs std_srvs visualization_msgs)
find_package(Eigen3 REQUIRED)
find_package(octomap REQUIRED)
find_package(PCL REQUIRED COMPONENTS common filters search kdtree segmentation)
find_package(Threads REQUIRED)
# The shell's message conversions and markers (the core never links it).
find_package(retrieval_ros REQUIRED)

# Exported: the ROS-free core only (the shell's headers are private, in src/).
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES octomap_fusion_core
  CATKIN_DEPENDS retrieval_core
  DEPENDS EIGEN3 OCTOMAP
)

# ROS-free core: every src/core/*.cpp; sees and links the retrieval_core core only (retrieval_ros_free).
# PCL stays in cloud_filter.cpp and segmentation.cpp only: its headers dominate compile time.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
add_library(octomap_fusion_core ${CORE_SOURCES})
target_include_directories(octomap_fusion_core PUBLIC include ${retrieval_core_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR}
                           ${OCTOMAP_INCLUDE_DIRS})
target_include_directories(octomap_fusion_core SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(octomap_fusion_core PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(octomap_fusion_core ${retrieval_core_LIBRARIES} ${OCTOMAP_LIBRARIES} ${PCL_LIBRARIES} Threads::Threads)
retrieval_ros_free(octomap_fusion_core)

# ROS shell: one server class, used by the node and by the nodelet.
add_library(octomap_fusion_server src/octomap_fusion_server.cpp src/cloud_conversion.cpp src/marker_builder.cpp)
add_dependencies(octomap_fusion_server ${catkin_EXPORTED_TARGETS})
target_include_directories(octomap_fusion_server PUBLIC src ${catkin_INCLUDE_DIRS} ${retrieval_ros_INCLUDE_DIRS})
target_link_libraries(octomap_fusion_server octomap_fusion_core ${retrieval_ros_LIBRARIES} ${catkin_LIBRARIES})

add_executable(octomap_fusion_node src/octomap_fusion_node.cpp)
target_link_libraries(octomap_fusion_node octomap_fusion_server ${catkin_LIBRARIES})

add_library(octomap_fusion_nodelet src/octomap_fusion_nodelet.cpp)
target_link_libraries(octomap_fusion_nodelet octomap_fusion_server ${catkin_LIBRARIES})

# The simulator's camera is used by the benchmark (and tests) when it is in the workspace: its core
# target exists then, since ur5e_bullet_sim is a test dependency and so configured first.

add_executable(octomap_fusion_bench bench/octomap_fusion_bench.cpp test/synthetic_camera.cpp)
target_include_directories(octomap_fusion_bench PRIVATE test)
target_link_libraries(octomap_fusion_bench octomap_fusion_core ${OCTOMAP_LIBRARIES})
if(TARGET ur5e_bullet_sim_core)
  target_compile_definitions(octomap_fusion_bench PRIVATE OCTOMAP_FUSION_HAVE_SIM=1)
  target_include_directories(octomap_fusion_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../ur5e_bullet_sim/include)
  target_link_libraries(octomap_fusion_bench ur5e_bullet_sim_core)
endif()

install(TARGETS octomap_fusion_core octomap_fusion_server octomap_fusion_nodelet
        ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION} LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS octomap_fusion_node octomap_fusion_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # One gtest binary per test/test_*.cpp (core tests; test_cloud_conversion tests the shell's checks).
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS test/test_*.cpp)
  foreach(test_source ${TEST_SOURCES})
    get_filename_component(test_name ${test_source} NAME_WE)
    catkin_add_gtest(${test_name} ${test_source} test/synthetic_camera.cpp)
    target_include_directories(${test_name} PRIVATE test)
    target_link_libraries(${test_name} gtest_main octomap_fusion_server octomap_fusion_core ${catkin_LIBRARIES})
  endforeach()

  # rostests: the node and the nodelet against good and bad clouds (own main: needs ros::init).
  find_package(rostest REQUIRED)
  add_rostest_gtest(rostest_fusion_node test/fusion_node.test test/rostest_fusion_node.cpp test/synthetic_camera.cpp)
  target_include_directories(rostest_fusion_node PRIVATE test ${catkin_INCLUDE_DIRS})
  target_link_libraries(rostest_fusion_node octomap_fusion_core ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  add_dependencies(rostest_fusion_node octomap_fusion_node octomap_fusion_nodelet)
  add_rostest(test/fusion_nodelet.test DEPENDENCIES rostest_fusion_node)
  # With the simulator's driver, when it is in the workspace.
  if(TARGET ur5e_bullet_sim_core)
    find_package(actionlib REQUIRED)
    add_rostest_gtest(rostest_fusion_sim test/fusion_sim.test test/rostest_fusion_sim.cpp)
    target_include_directories(rostest_fusion_sim PRIVATE ${catkin_INCLUDE_DIRS} ${actionlib_INCLUDE_DIRS})
    target_link_libraries(rostest_fusion_sim retrieval_core_core ${catkin_LIBRARIES} ${actionlib_LIBRARIES} ${GTEST_LIBRARIES})
    add_dependencies(rostest_fusion_sim octomap_fusion_node)
  endif()
endif()
