cmake_minimum_required(VERSION 3.10)
project(retrieval_core)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(orocos_kdl REQUIRED)

# cmake/retrieval_ros_free.cmake: every package's core target calls retrieval_ros_free() (DESIGN.md §3).
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES retrieval_core_core
  DEPENDS EIGEN3
  CFG_EXTRAS retrieval_ros_free.cmake
)
include(cmake/retrieval_ros_free.cmake)

include_directories(include ${EIGEN3_INCLUDE_DIR})

# Every src/*.cpp is part of the ROS-free core (no ros/ include allowed here).
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(retrieval_core_core ${CORE_SOURCES})
target_link_libraries(retrieval_core_core yaml-cpp)
retrieval_ros_free(retrieval_core_core)

# Tools (no ROS): the URDF writer. (The cabinet placement survey is retrieval_planner's
# retrieval_reach_survey: it needs the planner's f_orp and the simulator.)
add_executable(retrieval_core_write_urdf tools/write_urdf.cpp)
target_link_libraries(retrieval_core_write_urdf retrieval_core_core)

install(TARGETS retrieval_core_core retrieval_core_write_urdf
        RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION} ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(kdl_parser REQUIRED)
  # One gtest binary per test/test_*.cpp; tests find data through RETRIEVAL_TEST_DATA.
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS test/test_*.cpp)
  foreach(test_source ${TEST_SOURCES})
    get_filename_component(test_name ${test_source} NAME_WE)
    catkin_add_gtest(${test_name} ${test_source})
    target_compile_definitions(${test_name} PRIVATE
      RETRIEVAL_URDF_PATH="${CMAKE_CURRENT_SOURCE_DIR}/../../urdf/ur5e_gripper_camera.urdf"
      RETRIEVAL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
    target_include_directories(${test_name} PRIVATE ${kdl_parser_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})
    target_link_libraries(${test_name} gtest_main retrieval_core_core ${kdl_parser_LIBRARIES} ${orocos_kdl_LIBRARIES} ${urdfdom_LIBRARIES})
  endforeach()
endif()
