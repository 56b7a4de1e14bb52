# The test campaign of the misuse case MU (paper Sec. 7.1, Fig. 21): two
# operators, the second entering the cell while the first has the arm across
# the workbench.  The case study's model assumes one operator, so under the
# shipped controller the campaign finds failures and reports them; the
# two-operator controller (config/controllers/two-operators.json) handles it.
format: cobot-campaign
version: 1
name: MU
description: one operator reaches across the workbench while another walks to the spot welder, with random waits
scenario: ../scenarios/MU.yaml
vector:
  total: 19.5                 # seconds, the sum of the four waits
  lower: {at_workbench: 10.0, at_welder: 2.0}   # the first operator stays while the second walks in
situations: shared/situations-two-people.yaml   # what the coverage counts
