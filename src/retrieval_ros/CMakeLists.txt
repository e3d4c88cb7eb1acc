cmake_minimum_required(VERSION 3.10)
project(retrieval_ros)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS retrieval_core retrieval_msgs roscpp std_msgs geometry_msgs visualization_msgs)
find_package(Eigen3 REQUIRED)
find_package(octomap REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES retrieval_ros retrieval_ros_core
  CATKIN_DEPENDS retrieval_core retrieval_msgs roscpp std_msgs geometry_msgs visualization_msgs
  DEPENDS EIGEN3 OCTOMAP
)

# ROS-free part (src/core/): marker data and builders, OcTree <-> world model. It sees no ROS
# include folder and links no ROS library (retrieval_ros_free), so that ROS-free code
# (retrieval_viz's renderer) can link it.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
add_library(retrieval_ros_core ${CORE_SOURCES})
target_include_directories(retrieval_ros_core PUBLIC include ${retrieval_core_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR}
                           ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(retrieval_ros_core ${retrieval_core_LIBRARIES} ${OCTOMAP_LIBRARIES})
retrieval_ros_free(retrieval_ros_core)

# The ROS conversions (src/*.cpp).
file(GLOB ROS_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(retrieval_ros ${ROS_SOURCES})
target_include_directories(retrieval_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(retrieval_ros retrieval_ros_core ${catkin_LIBRARIES})
add_dependencies(retrieval_ros ${catkin_EXPORTED_TARGETS})

install(TARGETS retrieval_ros retrieval_ros_core
        ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION} LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # One gtest binary per test/test_*.cpp (builders and conversions; no roscore).
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS test/test_*.cpp)
  foreach(test_source ${TEST_SOURCES})
    get_filename_component(test_name ${test_source} NAME_WE)
    catkin_add_gtest(retrieval_ros_${test_name} ${test_source})
    target_link_libraries(retrieval_ros_${test_name} gtest_main retrieval_ros)
  endforeach()
  # The parameter readers against a parameter server (own main: needs ros::init).
  find_package(rostest REQUIRED)
  add_rostest_gtest(retrieval_ros_params_rostest test/rostest/params.test test/rostest/params_rostest.cpp)
  target_link_libraries(retrieval_ros_params_rostest retrieval_ros ${GTEST_LIBRARIES})
endif()
