<?xml version="1.0"?>
<package format="2">
  <name>retrieval_bringup</name>
  <version>0.1.0</version>
  <description>Launch files and default parameters (config/*.yaml) of the retrieval system.</description>
  <maintainer email="maintainers@retrieval.example.org">Retrieval maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>ur5e_bullet_sim</exec_depend>
  <exec_depend>retrieval_planner</exec_depend>
</package>
