cmake_minimum_required(VERSION 3.10)
project(ur5e_bullet_sim)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS retrieval_core retrieval_msgs roscpp actionlib sensor_msgs geometry_msgs
  trajectory_msgs tf2_ros tf2_msgs roslib)
find_package(Eigen3 REQUIRED)
find_package(Bullet REQUIRED)
find_package(Threads REQUIRED)
find_package(urdfdom REQUIRED)
# Debian's BulletConfig gives its include dir relative to the root.
set(BULLET_INCLUDE "${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR}")
find_package(retrieval_ros REQUIRED)  # the driver's /cabinet message (the core never links it)

# Exported: the ROS-free core only (the driver's headers are private, in src/).
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ur5e_bullet_sim_core
  CATKIN_DEPENDS retrieval_core
  DEPENDS EIGEN3
)

# ROS-free core: sees and links the retrieval_core core only (retrieval_ros_free).
add_library(ur5e_bullet_sim_core
  src/sim_world.cpp src/camera_noise.cpp src/path_check.cpp src/grasp.cpp src/ray_caster.cpp src/depth_image.cpp src/floating_arm.cpp src/example_scenes.cpp src/trajectory_check.cpp
  src/image_comparison.cpp src/mesh_ray_reference.cpp src/robot_tf_tree.cpp)
target_include_directories(ur5e_bullet_sim_core PUBLIC include ${retrieval_core_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR}
                           PRIVATE ${BULLET_INCLUDE} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(ur5e_bullet_sim_core ${retrieval_core_LIBRARIES} BulletCollision LinearMath Threads::Threads
                      ${urdfdom_LIBRARIES})
retrieval_ros_free(ur5e_bullet_sim_core)

# The driver node: a thin ROS shell.
add_executable(ur5e_bullet_sim_node src/sim_node.cpp src/sim_driver.cpp src/arm_tf_publisher.cpp src/ros_conversions.cpp)
add_dependencies(ur5e_bullet_sim_node ${catkin_EXPORTED_TARGETS})
target_include_directories(ur5e_bullet_sim_node PRIVATE ${catkin_INCLUDE_DIRS} ${retrieval_ros_INCLUDE_DIRS})
target_link_libraries(ur5e_bullet_sim_node ur5e_bullet_sim_core ${retrieval_ros_LIBRARIES} ${catkin_LIBRARIES})

add_executable(ur5e_bullet_sim_bench src/bench.cpp)
target_link_libraries(ur5e_bullet_sim_bench ur5e_bullet_sim_core)

install(TARGETS ur5e_bullet_sim_core ur5e_bullet_sim_node ur5e_bullet_sim_bench
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch scenes DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # One gtest binary per test/test_*.cpp (core tests, no roscore).
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS test/test_*.cpp)
  foreach(test_source ${TEST_SOURCES})
    get_filename_component(test_name ${test_source} NAME_WE)
    catkin_add_gtest(${test_name} ${test_source})
    target_compile_definitions(${test_name} PRIVATE SIM_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes"
      SIM_URDF_PATH="${CMAKE_CURRENT_SOURCE_DIR}/../../urdf/ur5e_gripper_camera.urdf")
    target_link_libraries(${test_name} gtest_main ur5e_bullet_sim_core)
  endforeach()

  # rostests: the driver through its ROS interfaces.
  find_package(rostest REQUIRED)
  find_package(tf2_sensor_msgs REQUIRED)
  add_rostest_gtest(sim_driver_rostest test/sim_driver.test test/driver_rostest.cpp)
  target_include_directories(sim_driver_rostest PRIVATE ${catkin_INCLUDE_DIRS} ${tf2_sensor_msgs_INCLUDE_DIRS})
  target_link_libraries(sim_driver_rostest ur5e_bullet_sim_core ${catkin_LIBRARIES} ${tf2_sensor_msgs_LIBRARIES})
  add_dependencies(sim_driver_rostest ur5e_bullet_sim_node)
  add_rostest(test/sim_hz.test DEPENDENCIES ur5e_bullet_sim_node)
  # The driver's own arm tf: alone (as rosrun starts it), and beside a robot_state_publisher.
  find_package(tf2_eigen REQUIRED)
  add_rostest_gtest(arm_tf_rostest test/arm_tf.test test/arm_tf_rostest.cpp)
  add_rostest(test/arm_tf_yield.test DEPENDENCIES arm_tf_rostest)
  target_include_directories(arm_tf_rostest PRIVATE ${catkin_INCLUDE_DIRS} ${tf2_eigen_INCLUDE_DIRS})
  target_link_libraries(arm_tf_rostest ur5e_bullet_sim_core ${catkin_LIBRARIES})
  add_dependencies(arm_tf_rostest ur5e_bullet_sim_node)
  add_rostest_gtest(sim_noise_rostest test/sim_noise.test test/noise_rostest.cpp)
  target_include_directories(sim_noise_rostest PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(sim_noise_rostest ur5e_bullet_sim_core ${catkin_LIBRARIES})
  add_dependencies(sim_noise_rostest ur5e_bullet_sim_node)
endif()
