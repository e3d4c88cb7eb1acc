<?xml version="1.0"?>
<package format="2">
  <name>retrieval_sim_adapters</name>
  <version>0.1.0</version>
  <description>The robot ports of retrieval_core (arm, perception) bound in-process to the simulator core
    (ur5e_bullet_sim) and the fusion core (octomap_fusion): what the benchmark and the tests run the
    retrieval on, without ROS. Not part of any planner: only tests and benchmarks link it.</description>
  <maintainer email="maintainers@retrieval.example.org">Retrieval maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>retrieval_core</depend>
  <depend>ur5e_bullet_sim</depend>
  <depend>octomap_fusion</depend>
  <depend>eigen</depend>
</package>
