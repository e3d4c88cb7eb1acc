Header header
retrieval_msgs/DetectedObject[] objects
