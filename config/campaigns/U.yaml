# The test campaign of use case U (paper Sec. 6.3 and 7.2.2, RQ1b).
#
# The test vector is the scenario's four named waits (entering the workbench,
# at the workbench, entering the cell, at the welder), drawn uniformly with
# their sum fixed, so that the operator's part takes well under 20 s plus the
# walking.  The situations are the value combinations whose coverage the
# campaign measures, counted only where the model can reach them.
#
# U comes in three variants, each a choice the process model leaves to the
# operator.  In most tests the operator walks up to the welder while it welds
# (HS, then HC).  In U_late the operator waits in the cell until the robot is
# back at the table and visits the weld spot then: the only way to see the
# robot at the table with the operator at the weld spot.  In U_early the
# operator is at the welder before the weld, so the weld starts with the
# operator there: the only way the twin shows the welder welding with the
# operator at the weld spot (on an approach, the range finder reports close
# before the operator reaches the weld spot, and the welder stops first).
format: cobot-campaign
version: 1
name: U
description: the operator reaches across the workbench and walks to the spot welder, with random waits
scenario:
  - {file: ../scenarios/U.yaml, weight: 3}
  - {file: ../scenarios/U_late.yaml, weight: 1}
  - {file: ../scenarios/U_early.yaml, weight: 1}
vector:
  total: 19.0                 # seconds, the sum of the four waits (below 20 s, as in the paper)
  lower: {at_welder: 0.5}     # long enough to be seen at the welder
situations: shared/situations.yaml   # what the coverage counts
