<!-- The off-screen renderer with its defaults (config/retrieval_viz.yaml).
     roslaunch retrieval_viz retrieval_viz.launch [output_dir:=DIR] [auto_snapshot:=true] -->
<launch>
  <arg name="output_dir" default="/tmp/retrieval_viz"/>
  <arg name="auto_snapshot" default="false"/>
  <node pkg="retrieval_viz" type="retrieval_viz" name="retrieval_viz" output="screen">
    <rosparam command="load" file="$(find retrieval_viz)/config/retrieval_viz.yaml"/>
    <param name="output_dir" value="$(arg output_dir)"/>
    <param name="auto_snapshot" value="$(arg auto_snapshot)"/>
  </node>
</launch>
