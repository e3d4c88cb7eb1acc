# label -> name and class for every object the camera can report (label 0 = no object).
Header header
retrieval_msgs/ObjectLabel[] labels
