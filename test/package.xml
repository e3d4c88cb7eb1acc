<?xml version="1.0"?>
<package format="2">
  <name>retrieval_system_tests</name>
  <version>0.1.0</version>
  <description>System-level rostests of the whole robot side (simulator, map fusion, viewpoint
    selection brought up together by retrieval_bringup): initial active sensing over ROS, and bad
    input and faults at every node with the system staying up and its state intact. Not a catkin
    build package: launch_scripts/test.sh puts this folder on ROS_PACKAGE_PATH and runs rostest.</description>
  <maintainer email="maintainers@retrieval.example.org">Retrieval maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>retrieval_bringup</exec_depend>
  <exec_depend>retrieval_msgs</exec_depend>
  <exec_depend>rostest</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>actionlib</exec_depend>
</package>
