<?xml version="1.0"?>
<package format="2">
  <name>retrieval_viz</name>
  <version>0.1.0</version>
  <description>Pictures of a retrieval without a display: an OSMesa off-screen renderer (robot from the
    URDF at its tf, the cabinet, fusion's map, every subscribed MarkerArray) writing PNGs, the node
    `retrieval_viz` with ~snapshot and the stage strip of each /retrieve_object goal, and its benchmark.</description>
  <maintainer email="maintainers@retrieval.example.org">Retrieval maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>retrieval_core</depend>
  <depend>retrieval_ros</depend>
  <depend>retrieval_msgs</depend>
  <depend>roscpp</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>visualization_msgs</depend>
  <depend>urdfdom</depend>
  <depend>libosmesa6-dev</depend>
  <depend>libpng-dev</depend>
  <depend>libfreetype-dev</depend>
  <exec_depend>fonts-dejavu-core</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>ur5e_bullet_sim</test_depend>
  <test_depend>retrieval_bringup</test_depend>
  <test_depend>rviz</test_depend>
  <test_depend>python3-numpy</test_depend>
  <test_depend>python3-pil</test_depend>
</package>
