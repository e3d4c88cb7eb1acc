<?xml version="1.0"?>
<package format="2">
  <name>ur5e_bullet_sim</name>
  <version>0.1.0</version>
  <description>Bullet-simulated UR5e with a wrist depth camera in front of a cluttered cabinet: a ROS-free
    core (collision world, fast ray-cast depth+label camera, grasp/release, path collision checks) and a
    thin driver node (joint states, clouds, trajectory action, scene services).</description>
  <maintainer email="maintainers@retrieval.example.org">Retrieval maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>retrieval_core</depend>
  <depend>retrieval_msgs</depend>
  <depend>retrieval_ros</depend>
  <depend>roscpp</depend>
  <depend>actionlib</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>
  <depend>urdfdom</depend>
  <depend>roslib</depend>
  <depend>bullet</depend>
  <depend>eigen</depend>
  <test_depend>rostest</test_depend>
  <test_depend>tf2_sensor_msgs</test_depend>
  <test_depend>robot_state_publisher</test_depend>
  <test_depend>tf2_eigen</test_depend>
</package>
