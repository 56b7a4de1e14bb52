# Use case U with the weld-spot visit late (a variant of U for its campaign):
# the operator reaches across the workbench as in U and walks into the cell
# while the welder welds, but waits inside until the robot has brought the
# welded part back to the table, and only then walks up to the weld spot.
# The process model allows this order (h_approachWeldSpot needs only the
# operator in the cell), and it is the only way to see the robot at the table
# with the operator at the weld spot.  The four named waits are U's.
format: cobot-scenario
version: 1
name: U_late
description: as U, but the operator visits the weld spot after the robot took the welded part to the table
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
      - {until: robot_at_table, timeout: 40, wait: 0.0}   # the robot is back with the welded part
      - walk: [weld_spot]
      - {wait: at_welder, obey: {channel: cell, ignore_probability: pf_opExitPlant}}
      - walk: [cell_inside, gate, gate_outside, aisle_right, bench_right]
      - {until: [part_at_right, robot_away_from_table], wait: 0.5}
      - {reach: take_right, take: right}
      - withdraw: true
