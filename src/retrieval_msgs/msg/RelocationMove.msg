# One relocation of a retrieval plan: a blocking object taken from where perception saw it and put
# down elsewhere on the cabinet floor (poses in the cabinet frame, bottom-face centre and yaw).
uint32 label                # camera label of the object
string name
string object_class
geometry_msgs/Pose2D pick
geometry_msgs/Pose2D place
float64 distance            # m, pick-to-place
