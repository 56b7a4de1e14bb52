# Use case U timed by its waits alone (config/scenarios/U_timed.yaml), as the
# paper's campaign describes its test vectors: the operator does not wait for
# the robot at the table nor for the welder's sparks, so the waits decide how
# the operator interleaves with the machines.  This reaches situations that U
# never shows (the operator at the weld spot while the robot still works at
# the table), and with them one the three-factor model has no factor for: the
# robot, in pflim, driving into the operator who stands at the weld spot (RT,
# the touch of the paper's increment 06).  Expect failed tests.
format: cobot-campaign
version: 1
name: U_timed
description: use case U timed by its waits alone, with random waits
scenario: ../scenarios/U_timed.yaml
vector:
  total: 19.0                 # seconds, the sum of the four waits (below 20 s, as in the paper)
  lower: {at_welder: 0.5}
situations: shared/situations.yaml   # what the coverage counts
