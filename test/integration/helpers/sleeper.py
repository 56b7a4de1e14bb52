"""Not a ROS node: runs but never joins the graph, so discovery must time out."""

import time

print("sleeper: up, but no ROS node", flush=True)
time.sleep(120)
