# An object as perception knows it: a primitive fitted to its observed points.
uint32 label
string name
string object_class
string shape            # "box" or "cylinder"
geometry_msgs/Pose pose # bottom-face centre, in header.frame_id of the array
geometry_msgs/Vector3 size  # box: full extents; cylinder: (2r, 2r, h)
float64 seen_fraction   # 0..1
uint32 num_points
bool is_target
