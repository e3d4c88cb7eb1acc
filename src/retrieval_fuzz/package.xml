<?xml version="1.0"?>
<package format="2">
  <name>retrieval_fuzz</name>
  <version>0.1.0</version>
  <description>libFuzzer targets for the inputs the robot side takes from outside: scene files, PointCloud2
    messages, Octomap messages; their seed corpora, the crashes found, and gtests replaying both.</description>
  <maintainer email="maintainers@retrieval.example.org">Retrieval maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>retrieval_core</depend>
  <depend>octomap_fusion</depend>
  <depend>retrieval_ros</depend>
  <depend>viewpoint_selection</depend>
  <depend>sensor_msgs</depend>
  <!-- the seed writer renders its clouds with the simulator's camera -->
  <build_depend>ur5e_bullet_sim</build_depend>
</package>
