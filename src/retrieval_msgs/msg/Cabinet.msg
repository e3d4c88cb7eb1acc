# The workspace box, known beforehand as a shelf model is; its contents never.
# header.frame_id is the cabinet frame ("cabinet"); pose is that frame in `world`:
# origin at the centre of the front edge of the inner floor, x into the cabinet, z up.
Header header
geometry_msgs/Pose pose
float64 depth
float64 width
float64 height
float64 wall_thickness
