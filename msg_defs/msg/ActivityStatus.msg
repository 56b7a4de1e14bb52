# Current activity of an actor (robot arm or welder), reported by the actor.

uint8 OFF=0
uint8 IDLE=1
uint8 EXCH_WRKP=2
uint8 WELDING=3

std_msgs/Header header

# Which actor reports, e.g. "robot" or "welder".
string actor_id

# One of OFF, IDLE, EXCH_WRKP, WELDING.
uint8 activity
