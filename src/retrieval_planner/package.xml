<?xml version="1.0"?>
<package format="2">
  <name>retrieval_planner</name>
  <version>0.1.0</version>
  <description>ROS-free retrieval planning core (paper §III-B): reachability planning f_orp with OMPL
    RRTConnect and FCL, voxel swept volumes, OR-MCTS, feedback-based active sensing (FAS), the
    baselines SS-MCTS, TSAD and WTL, an exhaustive oracle, and retrieval_planner_bench.</description>
  <maintainer email="maintainers@retrieval.example.org">Retrieval maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>retrieval_core</depend>
  <depend>eigen</depend>
  <depend>libfcl-dev</depend>
  <depend>ompl</depend>
  <depend>octomap</depend>
  <depend>viewpoint_selection</depend>
  <!-- the ROS shell (retrieval_server) only; the core stays ROS-free -->
  <depend>roscpp</depend>
  <depend>actionlib</depend>
  <depend>retrieval_msgs</depend>
  <depend>retrieval_ros</depend>
  <depend>std_srvs</depend>
  <depend>sensor_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>visualization_msgs</depend>
  <test_depend>rostest</test_depend>
  <!-- retrieval_planner_bench and the tests only: the simulator and fusion cores behind the robot ports -->
  <build_depend>retrieval_sim_adapters</build_depend>
  <test_depend>retrieval_sim_adapters</test_depend>
</package>
