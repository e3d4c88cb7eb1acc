<library path="lib/liboctomap_fusion_nodelet">
  <class name="octomap_fusion/OctomapFusionNodelet" type="octomap_fusion::OctomapFusionNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Fuses /camera/depth/points into the cabinet world model; same server as octomap_fusion_node.</description>
  </class>
</library>
