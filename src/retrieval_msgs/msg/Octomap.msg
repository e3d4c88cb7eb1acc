# Same fields as octomap_msgs/Octomap (octomap_msgs is not packaged in Debian).
# A binary (free/occupied) or full OcTree, serialised by octomap's writeBinary/write.
Header header
bool binary
string id
float64 resolution
int8[] data
