# Use case U as the paper's campaign runs it (Sec. 6.3): the operator's part
# is timed by the four waits alone, not by what the machines do, so that the
# waits give different interleavings of the operator with the robot and the
# welder.  The steps are U's; only the waits on the robot's arrival at the
# table and on the welder's sparks are gone.  Taking the welded part at the
# end still waits for it: that ends the cycle.
format: cobot-scenario
version: 1
name: U_timed
description: use case U timed by its waits alone (the campaign's test vector)
sim_limit: 150
waits:
  enter_workbench: 1.0   # before reaching across the workbench
  at_workbench: 3.0      # the arm across the workbench
  enter_cell: 1.5        # at the cell's gate
  at_welder: 4.0         # at the spot welder
operators:
  - id: operator
    start: bench_left
    steps:
      - wait: enter_workbench
      - {reach: place_left, place: left}
      - {reach: rest_on_bench}
      - {wait: at_workbench, obey: {channel: workbench, ignore_probability: pf_opWithDrawArm}}
      - withdraw: true
      - walk: [aisle_left, gate_outside, gate]
      - wait: enter_cell
      - walk: [cell_inside, weld_spot]
      - {wait: at_welder, obey: {channel: cell, ignore_probability: pf_opExitPlant}}
      - walk: [cell_inside, gate, gate_outside, aisle_right, bench_right]
      - {until: [part_at_right, robot_away_from_table], wait: 0.5}
      - {reach: take_right, take: right}
      - withdraw: true
