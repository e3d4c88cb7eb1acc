<?xml version="1.0"?>
<package format="2">
  <name>retrieval_msgs</name>
  <version>0.1.0</version>
  <description>Messages, services and actions of the retrieval system, including field-for-field copies of
    control_msgs/FollowJointTrajectory and octomap_msgs/Octomap (neither is packaged in Debian).</description>
  <maintainer email="maintainers@retrieval.example.org">Retrieval maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>actionlib_msgs</depend>
</package>
