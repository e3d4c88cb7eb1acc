<?xml version="1.0"?>
<package format="2">
  <name>viewpoint_selection</name>
  <version>0.1.0</version>
  <description>Next-best-view selection for the wrist camera: frontier-driven coverage sensing (IAS), dense
    sensing (DIAS) and region-specific sensing pi_rs (paper III-A), as a ROS-free core library
    (candidate sampling via UR5e IK, pin-hole ray scoring through the three-state map) and a nodelet.</description>
  <maintainer email="maintainers@retrieval.example.org">Retrieval maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>retrieval_core</depend>
  <depend>retrieval_msgs</depend>
  <depend>retrieval_ros</depend>
  <depend>octomap</depend>
  <depend>eigen</depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <!-- The benchmark and tests bind the sensing loops to the simulator and fusion cores. -->
  <!-- viewpoint_selection_bench and the tests only: the simulator and fusion cores behind the robot ports -->
  <build_depend>retrieval_sim_adapters</build_depend>
  <test_depend>rostest</test_depend>
  <test_depend>actionlib</test_depend>
  <test_depend>retrieval_sim_adapters</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
