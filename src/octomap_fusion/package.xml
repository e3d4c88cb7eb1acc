<?xml version="1.0"?>
<package format="2">
  <name>octomap_fusion</name>
  <version>0.1.0</version>
  <description>Labelled depth clouds into the three-state world model of the cabinet: PCL filtering, fast
    ray-cast insertion, object segmentation and primitive fitting, updates that follow rearrangement;
    a ROS node and nodelet around one server class.</description>
  <maintainer email="maintainers@retrieval.example.org">Retrieval maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>retrieval_core</depend>
  <depend>retrieval_msgs</depend>
  <depend>retrieval_ros</depend>
  <depend>eigen</depend>
  <depend>liboctomap-dev</depend>
  <depend>libpcl-all-dev</depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>message_filters</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>visualization_msgs</depend>
  <test_depend>rostest</test_depend>
  <test_depend>actionlib</test_depend>
  <!-- the benchmark and tests use the simulator's camera; the core never includes it -->
  <test_depend>ur5e_bullet_sim</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
