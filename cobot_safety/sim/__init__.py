"""How a node runs: its core (core), and the hosts that run it, the lockstep member (member, with the
protocol and the clock) and the live host on the ROS clock (live); hosting puts a core into one."""
