# Same fields as control_msgs/JointTolerance (control_msgs is not packaged in Debian).
string name
float64 position
float64 velocity
float64 acceleration
