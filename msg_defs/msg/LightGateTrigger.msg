# State of a light barrier (light gate) across the workbench.
# Published on every change and periodically as a heartbeat.

std_msgs/Header header

# Which light gate this is.
string gate_id

# True while at least one beam is interrupted.
bool broken

# How many of the gate's beams are interrupted, and how many it has.
uint16 beams_broken
uint16 beam_count
