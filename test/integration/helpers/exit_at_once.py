"""Not a ROS node at all: exits with code 7 before anything is discovered."""

import sys

print("exit_at_once: giving up with code 7", flush=True)
sys.exit(7)
