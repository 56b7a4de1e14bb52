# The process controller's progress through the production cycle.

std_msgs/Header header

# The process action being carried out (an action of the process model), or
# empty while none is enabled.
string action

# Why nothing is happening, when nothing is: e.g. "waiting for a workpiece".
string waiting_for

# Completed production cycles so far, and whether the last one just ended.
uint32 cycles_completed
bool cycle_completed
