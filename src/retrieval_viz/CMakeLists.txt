cmake_minimum_required(VERSION 3.10)
project(retrieval_viz)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS retrieval_core retrieval_ros retrieval_msgs roscpp tf2 tf2_ros tf2_eigen
  visualization_msgs)
find_package(Eigen3 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED osmesa)
pkg_check_modules(FREETYPE REQUIRED freetype2)
find_package(PNG REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES retrieval_viz_core
  CATKIN_DEPENDS retrieval_core retrieval_ros
)

# ROS-free core (src/core/): camera, scene, OSMesa renderer, PNG, labels, strip, output paths.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
add_library(retrieval_viz_core ${CORE_SOURCES})
target_include_directories(retrieval_viz_core PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_include_directories(retrieval_viz_core SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS} ${FREETYPE_INCLUDE_DIRS}
                           ${PNG_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(retrieval_viz_core retrieval_ros_core ${OSMESA_LIBRARIES} ${FREETYPE_LIBRARIES} ${PNG_LIBRARIES}
                      ${urdfdom_LIBRARIES})
retrieval_ros_free(retrieval_viz_core)

# The node (src/ros/).
add_executable(retrieval_viz src/ros/retrieval_viz_node.cpp src/ros/viz_server.cpp)
target_include_directories(retrieval_viz PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(retrieval_viz retrieval_viz_core ${catkin_LIBRARIES})
add_dependencies(retrieval_viz ${catkin_EXPORTED_TARGETS})

# Benchmark (DESIGN.md §8): rosrun retrieval_viz retrieval_viz_bench
add_executable(retrieval_viz_bench bench/retrieval_viz_bench.cpp)
target_compile_definitions(retrieval_viz_bench PRIVATE
  RETRIEVAL_URDF_PATH="${CMAKE_CURRENT_SOURCE_DIR}/../../urdf/ur5e_gripper_camera.urdf")
target_link_libraries(retrieval_viz_bench retrieval_viz_core)

install(TARGETS retrieval_viz_core ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS retrieval_viz retrieval_viz_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # One gtest binary per test/test_*.cpp (the core, no roscore).
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS test/test_*.cpp)
  foreach(test_source ${TEST_SOURCES})
    get_filename_component(test_name ${test_source} NAME_WE)
    catkin_add_gtest(retrieval_viz_${test_name} ${test_source})
    target_compile_definitions(retrieval_viz_${test_name} PRIVATE
      RETRIEVAL_URDF_PATH="${CMAKE_CURRENT_SOURCE_DIR}/../../urdf/ur5e_gripper_camera.urdf")
    target_link_libraries(retrieval_viz_${test_name} gtest_main retrieval_viz_core)
  endforeach()
  # rostests: ~snapshot with the simulator running; real RViz with rviz/retrieval.rviz under Xvfb.
  find_package(rostest REQUIRED)
  add_rostest(test/rostest/snapshot.test DEPENDENCIES retrieval_viz)
  add_rostest(test/rostest/rviz.test)
endif()
