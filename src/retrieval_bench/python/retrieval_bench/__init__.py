"""The benchmark front: runs (runner), the tables (tables), the plots (plots), over ROS (ros_runner)."""
