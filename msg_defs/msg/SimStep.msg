# The lockstep simulation clock (cobot_safety.sim): one phase of one step, or
# a message of its start-up handshake or its end.  Members run a phase only
# once they have received every message that members published before it.

uint8 MATCH=0  # wait until every endpoint is matched as listed, then acknowledge MATCHED
uint8 STEP=1   # run this phase of this step, then acknowledge DONE
uint8 STOP=2   # the run is over: finish, then acknowledge STOPPED
uint8 START=3  # live run: every endpoint is matched, begin (no steps follow)
uint8 HALT=4   # live run: stop publishing and acknowledge STOPPED with the final counts
uint8 HOLD=5   # separate processes: a kill fault is due at this step; wait for the runner's RESUME

std_msgs/Header header

uint8 kind
uint64 step
uint8 phase

# STEP and STOP (live: STOP goes to the recorder after HALT): messages published by members so far on each topic (cumulative).
# MATCH: for each topic, the member subscriptions a publisher must see matched.
string[] topics
uint64[] counts

# MATCH only: the member publishers a subscription must see matched, and the
# type of each topic (for a member that records everything).
uint64[] publishers
string[] types
