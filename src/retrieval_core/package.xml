<?xml version="1.0"?>
<package format="2">
  <name>retrieval_core</name>
  <version>0.1.0</version>
  <description>ROS-free core: scene model and scene files, UR5e model (FK, analytic IK, limits, collision
    shapes), the three-state voxel world model of the cabinet, voxel sets and the coverage metric.</description>
  <maintainer email="maintainers@retrieval.example.org">Retrieval maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <test_depend>kdl_parser</test_depend>
  <test_depend>urdf</test_depend>
</package>
