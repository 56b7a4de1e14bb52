"""Perception: the range classifier's pure core (core) and its rclpy node (node)."""
