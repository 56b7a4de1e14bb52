# Misuse case MU (paper Sec. 7.1, Fig. 21): two operators.  While the first
# has the arm across the workbench, the second enters the cell and walks up to
# the welder.  The models assume a single operator, so the controller cannot
# be expected to handle this: the campaign must report what went wrong.
format: cobot-scenario
version: 1
name: MU
description: one operator reaches across the workbench while another walks to the spot welder
sim_limit: 120
waits:
  enter_workbench: 1.0
  at_workbench: 16.0
  enter_cell: 0.5
  at_welder: 6.0
operators:
  - id: operator
    start: bench_left
    steps:
      - wait: enter_workbench
      - {reach: place_left, place: left}
      - {reach: rest_on_bench}
      - {until: robot_at_table, timeout: 10, wait: at_workbench}
      - withdraw: true
      - walk: [aisle_left, aisle_right, bench_right]
      - {until: [part_at_right, robot_away_from_table], wait: 0.5}
      - {reach: take_right, take: right}
      - withdraw: true
  - id: operator_2
    start: second_start
    steps:
      - {until: robot_at_table, wait: 0.0}
      - walk: [gate_outside, gate]
      - wait: enter_cell
      - walk: [cell_inside]
      - {until: welder_sparks, timeout: 10, wait: 0.0}
      - walk: [weld_spot]
      - wait: at_welder
      - walk: [cell_inside, gate, gate_outside, second_start]
