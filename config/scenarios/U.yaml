# Use case U (paper Sec. 7.1, Fig. 19): during operation, the operator reaches
# across the workbench while the robot fetches a workpiece (HRW), walks up to
# the welder while it welds (HS, then HC), and leaves.  At the end the operator
# takes the welded part from the right receptacle, which completes the cycle.
#
# The four named waits are the test vector of the paper's campaign; their sum
# stays below 20 s there.  run_graph --waits w1,w2,w3,w4 sets them.
format: cobot-scenario
version: 1
name: U
description: the operator reaches across the workbench and walks to the spot welder
sim_limit: 150
waits:
  enter_workbench: 1.0   # before reaching across the workbench
  at_workbench: 3.0      # the arm across the workbench, after the robot came to fetch the part
  enter_cell: 1.5        # at the cell's gate
  at_welder: 4.0         # at the spot welder
operators:
  - id: operator
    start: bench_left
    steps:
      - wait: enter_workbench
      - {reach: place_left, place: left}
      - {reach: rest_on_bench}
      - {until: robot_at_table, timeout: 10, wait: at_workbench, obey: {channel: workbench, ignore_probability: pf_opWithDrawArm}}
      - withdraw: true
      - walk: [aisle_left, gate_outside, gate]
      - wait: enter_cell
      - walk: [cell_inside]
      - {until: welder_sparks, timeout: 30, wait: 0.0}
      - walk: [weld_spot]
      - {wait: at_welder, obey: {channel: cell, ignore_probability: pf_opExitPlant}}
      - walk: [cell_inside, gate, gate_outside, aisle_right, bench_right]
      - {until: [part_at_right, robot_away_from_table], wait: 0.5}
      - {reach: take_right, take: right}
      - withdraw: true
