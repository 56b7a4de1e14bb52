"""The UR adapter: the safety controller's channels onto the Universal Robots ROS 2 driver.

wiring (config/ur.yaml), actions (the pure mapping, no ROS), node (the rclpy node with its
service calls); ``python -m cobot_safety.ur_adapter`` runs it.
"""
