<!-- The simulated UR5e + wrist camera + cabinet: robot_description and the driver `sim`, which
     publishes the arm's tf itself (~publish_tf auto: at every joint state, the one stamped with each
     cloud among them, so tf at a capture's stamp is exactly the pose it was taken from; the URDF's
     root publishes world -> base_link) and the static world -> cabinet. No robot_state_publisher: a
     second publisher of the arm's tf would double it (one started by hand makes the driver yield).
     The URDF lives at the repository's top-level urdf/.
     Parameters not given as args take the node's defaults, or those of `config` (a YAML of ~params,
     e.g. retrieval_bringup/config/sim.yaml). -->
<launch>
  <arg name="urdf" default="$(dirname)/../../../urdf/ur5e_gripper_camera.urdf"/>
  <arg name="config" default=""/>
  <arg name="scene_file" default="$(find ur5e_bullet_sim)/scenes/default.yaml"/>
  <arg name="size" default=""/>            <!-- "small" / "large": generate a scene from `seed` instead -->
  <arg name="seed" default="0"/>
  <arg name="style" default="paper"/>      <!-- generator style: paper / easy -->
  <arg name="time_scale" default="1.0"/>
  <!-- folders ~load_scene may read (a YAML list); default: scenes/ and the folder of scene_file -->
  <arg name="scene_roots" default=""/>
  <!-- respawn:=true restarts the driver when it dies (fault tests) instead of ending the launch -->
  <arg name="respawn" default="false"/>

  <param name="robot_description" textfile="$(arg urdf)"/>
  <node pkg="ur5e_bullet_sim" type="ur5e_bullet_sim_node" name="sim" output="screen"
        required="$(eval str(respawn).lower() != 'true')" respawn="$(arg respawn)">
    <rosparam if="$(eval config != '')" command="load" file="$(arg config)"/>
    <param name="scene_file" value="$(arg scene_file)"/>
    <param name="size" value="$(arg size)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="style" value="$(arg style)"/>
    <param name="time_scale" value="$(arg time_scale)"/>
    <rosparam if="$(eval scene_roots != '')" param="scene_roots" subst_value="true">$(arg scene_roots)</rosparam>
  </node>
</launch>
