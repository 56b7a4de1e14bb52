"""cobot_safety: verified optimal safety controllers for a human-robot
collaboration work cell, synthesised from a risk model and deployed on ROS 2.

Subpackages with a pure core import no ROS; the ROS adapters import rclpy and
cobot_msgs, which `make setup` installs into .venv.
"""

__version__ = "0.1.0"
