<library path="lib/libviewpoint_selection_nodelet">
  <class name="viewpoint_selection/ViewpointSelectionNodelet" type="viewpoint_selection::ViewpointSelectionNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Next-best-view selection (coverage / region mode) as the ~select_viewpoint service.</description>
  </class>
</library>
