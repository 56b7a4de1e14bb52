# The test campaign of use case U (paper Sec. 6.3 and 7.2.2, RQ1b).
#
# The test vector is the scenario's four named waits (entering the workbench,
# at the workbench, entering the cell, at the welder), drawn uniformly with
# their sum fixed, so that the operator's part takes well under 20 s plus the
# walking.  The situations are the value combinations whose coverage the
# campaign measures, counted only where the model can reach them.
format: cobot-campaign
version: 1
name: U
description: the operator reaches across the workbench and walks to the spot welder, with random waits
scenario: ../scenarios/U.yaml
vector:
  total: 19.0                 # seconds, the sum of the four waits (below 20 s, as in the paper)
  lower: {at_welder: 0.5}     # long enough to be seen at the welder
situations: shared/situations.yaml   # what the coverage counts
