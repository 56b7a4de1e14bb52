# Request to the robot to switch to an activity.
# The constants are the same as in ActivityStatus.

uint8 OFF=0
uint8 IDLE=1
uint8 EXCH_WRKP=2
uint8 WELDING=3

std_msgs/Header header

# One of OFF, IDLE, EXCH_WRKP, WELDING.
uint8 requested_activity

# Who asks, e.g. "process_controller" or "safety_controller".
string requester

# Why, in a few words, for logs and traces; may be empty.
string reason
