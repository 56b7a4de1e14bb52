"""A two-node demo of the ROS plumbing: a distance sensor and a listener that
answers with safety mode requests. It shows processes, discovery and
cobot_msgs working; it is not the verified safety controller."""
