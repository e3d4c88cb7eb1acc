<launch>
  <!-- The viewpoint selector as a nodelet; pass manager:=<name> to load it into an existing manager. -->
  <arg name="manager" default="viewpoint_selection_manager"/>
  <arg name="standalone_manager" default="true"/>
  <node if="$(arg standalone_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="viewpoint_selection" args="load viewpoint_selection/ViewpointSelectionNodelet $(arg manager)"
        output="screen">
    <rosparam command="load" file="$(find viewpoint_selection)/config/viewpoint_selection.yaml"/>
  </node>
</launch>
