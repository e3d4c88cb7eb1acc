<launch>
  <!-- The viewpoint selector as a nodelet; pass manager:=<name> to load it into an existing manager. -->
  <arg name="manager" default="viewpoint_selection_manager"/>
  <arg name="standalone_manager" default="true"/>
  <!-- respawn:=true restarts the manager and the loader when they die (the loader, its bond broken
       by a dead manager, exits and loads the nodelet again into the new one) -->
  <arg name="respawn" default="false"/>
  <node if="$(arg standalone_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"
        respawn="$(arg respawn)"/>
  <node pkg="nodelet" type="nodelet" name="viewpoint_selection" args="load viewpoint_selection/ViewpointSelectionNodelet $(arg manager)"
        output="screen" respawn="$(arg respawn)">
    <rosparam command="load" file="$(find viewpoint_selection)/config/viewpoint_selection.yaml"/>
  </node>
</launch>
