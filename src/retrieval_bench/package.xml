<?xml version="1.0"?>
<package format="2">
  <name>retrieval_bench</name>
  <version>0.1.0</version>
  <description>The paper's Tables I and II in one command (bench.sh, `rosrun retrieval_bench bench`): seeded or
    user scene folders run in-process through the same RetrievalSession as /retrieve_object (or as
    actionlib goals to a running system), runs.csv / summary.json / tables.md / plots, progress, resume,
    worker processes, shards + merge for batch schedulers.</description>
  <maintainer email="maintainers@retrieval.example.org">Retrieval maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>retrieval_core</depend>
  <depend>retrieval_planner</depend>
  <depend>retrieval_sim_adapters</depend>
  <depend>ompl</depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <test_depend>rosunit</test_depend>
</package>
