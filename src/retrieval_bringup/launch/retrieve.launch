<!-- The whole robot side of a retrieval: simulator (the driver, which publishes the arm's tf), map
     fusion and viewpoint selection (a nodelet in its own manager: the server asks it for every view),
     and (planner:=true) the /retrieve_object action server. Used by launch_scripts/retrieve.sh.
     roslaunch retrieval_bringup retrieve.launch [scene_file:=...] [size:=small|large seed:=N] [rviz:=true] [planner:=false]
       [viz:=true viz_output_dir:=DIR] (the off-screen renderer writing each goal's stage strip into DIR)
     then: rosrun retrieval_bringup retrieve_client.py TARGET (see the script for options) -->
<launch>
  <!-- Every node: glibc's malloc raises its mmap threshold to the largest block freed so far, so the
       large per-call buffers (grids sized by the cabinet) came from the heap once a large cabinet had
       been seen, and stayed resident: each node's memory climbed with the largest cabinet so far (the
       soak's warm-up). With a fixed threshold they go back to the system when freed. -->
  <env name="MALLOC_MMAP_THRESHOLD_" value="131072"/>
  <arg name="scene_file" default="$(find ur5e_bullet_sim)/scenes/default.yaml"/>
  <arg name="size" default=""/>
  <arg name="seed" default="0"/>
  <arg name="style" default="paper"/>
  <arg name="time_scale" default="1.0"/>
  <arg name="rviz" default="false"/>
  <arg name="target" default=""/>
  <arg name="planner" default="true"/>
  <arg name="viz" default="false"/>
  <arg name="viz_output_dir" default="/tmp/retrieval_viz"/>
  <arg name="scene_roots" default=""/>  <!-- folders ~load_scene may read (YAML list); default: see ur5e_bullet_sim -->
  <arg name="respawn" default="false"/>  <!-- restart the driver, fusion and viewpoint nodes when they die -->

  <include file="$(dirname)/sim.launch">
    <arg name="scene_file" value="$(arg scene_file)"/>
    <arg name="size" value="$(arg size)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="style" value="$(arg style)"/>
    <arg name="time_scale" value="$(arg time_scale)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="scene_roots" value="$(arg scene_roots)"/>
    <arg name="respawn" value="$(arg respawn)"/>
  </include>
  <include file="$(find octomap_fusion)/launch/octomap_fusion.launch">
    <arg name="target" value="$(arg target)"/>
    <arg name="respawn" value="$(arg respawn)"/>
  </include>
  <include file="$(find viewpoint_selection)/launch/viewpoint_selection.launch">
    <arg name="respawn" value="$(arg respawn)"/>
  </include>
  <node if="$(arg planner)" pkg="retrieval_planner" type="retrieval_server" name="retrieval_server" output="screen">
    <rosparam command="load" file="$(find retrieval_planner)/config/retrieval_server.yaml"/>
  </node>
  <include if="$(arg viz)" file="$(find retrieval_viz)/launch/retrieval_viz.launch">
    <arg name="output_dir" value="$(arg viz_output_dir)"/>
    <arg name="auto_snapshot" value="true"/>
  </include>
</launch>
