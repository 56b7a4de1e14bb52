# Use case U with the operator at the welder before the weld (a variant of U
# for its campaign): the operator reaches across the workbench as in U, then
# walks up to the welder and waits beside the weld spot for the robot to bring
# the part, so that the weld starts with the operator there (HC arises from
# the machine's side, not from the operator's approach).  The four named
# waits are U's; the wait at the welder starts with the sparks.
format: cobot-scenario
version: 1
name: U_early
description: as U, but the operator waits beside the weld spot until the weld starts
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
      - walk: [cell_inside, beside_welder]
      - {until: welder_sparks, timeout: 40, wait: at_welder, obey: {channel: cell, ignore_probability: pf_opExitPlant}}
      - walk: [cell_inside, gate, gate_outside, aisle_right, bench_right]
      - {until: [part_at_right, robot_away_from_table], wait: 0.5}
      - {reach: take_right, take: right}
      - withdraw: true
