<!-- The fusion node, or with nodelet:=true the OctomapFusionNodelet in `manager` (started here
     unless start_manager:=false, e.g. to share the simulator's or the camera's manager). -->
<launch>
  <arg name="nodelet" default="false"/>
  <arg name="manager" default="octomap_fusion_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="config" default="$(find octomap_fusion)/config/octomap_fusion.yaml"/>
  <arg name="target" default=""/>
  <arg name="respawn" default="false"/>  <!-- restart the node (or the nodelet's loader) when it dies -->

  <node unless="$(arg nodelet)" pkg="octomap_fusion" type="octomap_fusion_node" name="octomap_fusion" output="screen"
        respawn="$(arg respawn)">
    <rosparam command="load" file="$(arg config)"/>
    <param name="objects/target" value="$(arg target)"/>
  </node>

  <group if="$(arg nodelet)">
    <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
    <node pkg="nodelet" type="nodelet" name="octomap_fusion" args="load octomap_fusion/OctomapFusionNodelet $(arg manager)"
          output="screen" respawn="$(arg respawn)">
      <rosparam command="load" file="$(arg config)"/>
      <param name="objects/target" value="$(arg target)"/>
    </node>
  </group>
</launch>
