<?xml version="1.0"?>
<package format="2">
  <name>retrieval_ros</name>
  <version>0.1.0</version>
  <description>The one ROS-side helper library of the project's shells: message &lt;-&gt; core conversions
    (fusion's octomap and detected objects, the cabinet, poses), parameter reading with checks, and
    the RViz markers (plain data built from the cores' types, and their conversion to and from
    visualization_msgs).</description>
  <maintainer email="maintainers@retrieval.example.org">Retrieval maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>retrieval_core</depend>
  <depend>retrieval_msgs</depend>
  <depend>eigen</depend>
  <depend>liboctomap-dev</depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <test_depend>rostest</test_depend>
</package>
