<!-- The simulated robot, camera and cabinet with the project's default parameters (config/sim.yaml).
     roslaunch retrieval_bringup sim.launch [scene_file:=...] [size:=small|large seed:=N] [rviz:=true] -->
<launch>
  <arg name="scene_file" default="$(find ur5e_bullet_sim)/scenes/default.yaml"/>
  <arg name="size" default=""/>
  <arg name="seed" default="0"/>
  <arg name="style" default="paper"/>
  <arg name="time_scale" default="1.0"/>
  <arg name="rviz" default="false"/>
  <arg name="scene_roots" default=""/>  <!-- folders ~load_scene may read (YAML list; see ur5e_bullet_sim) -->
  <arg name="respawn" default="false"/>  <!-- restart the driver when it dies (fault tests) -->

  <include file="$(find ur5e_bullet_sim)/launch/sim.launch">
    <arg name="config" value="$(dirname)/../config/sim.yaml"/>
    <arg name="scene_file" value="$(arg scene_file)"/>
    <arg name="size" value="$(arg size)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="style" value="$(arg style)"/>
    <arg name="time_scale" value="$(arg time_scale)"/>
    <arg name="scene_roots" value="$(arg scene_roots)"/>
    <arg name="respawn" value="$(arg respawn)"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/../../../rviz/retrieval.rviz"/>
</launch>
