# A member's answer to the lockstep clock (cobot_safety.sim); KILLED and RESUME come from the runner.

uint8 DECLARE=0  # here I am: my phase and my endpoints
uint8 MATCHED=1  # my endpoints are matched
uint8 DONE=2     # I ran this phase of this step
uint8 STOPPED=3  # I have finished
uint8 KILLED=4   # the runner, while the clock holds: this member's process was killed
uint8 RESUME=5   # the runner: the held step may begin

std_msgs/Header header

uint8 kind
string member
uint64 step
uint8 phase

# DECLARE: the topics I publish, with their types, and the topics I subscribe to.
# DONE and STOPPED: the topics I publish, with how many messages I published on
# each so far (cumulative).
string[] topics
string[] types
uint64[] counts
string[] subscriptions
