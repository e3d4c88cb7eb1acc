Header header
retrieval_msgs/DetectedObject[] objects
# Objects glimpsed but seen too little to be listed above (the target before fusion's
# objects/target_seen_fraction or objects/min_points): where a view should look next. Nothing
# plans with them.
retrieval_msgs/DetectedObject[] glimpses
