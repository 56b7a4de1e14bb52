# How the process controller carries out the robot's and the welder's actions
# (the commands of config/workcell/process.yaml in the turn of domain wc): a
# path of named robot poses (config/cell.yaml) and the activities it requests.
# The process controller runs whichever action the process model enables, in
# the model's order, judging the guards on what the cell reports.
format: cobot-skills
version: 1

actions:
  r_moveToTable: {path: [table_approach]}
  r_grabLeftWorkpiece: {path: [pick_left]}
  r_placeWorkpieceRight: {path: [drop_right, table_approach, home]}
  r_moveToWelder: {robot: welding, path: [table_approach, weld_approach, weld]}
  rw_weldStep: {welder: welding}
  rw_leaveWelder: {welder: idle, robot: exchWrkp, path: [weld_approach, home]}

# The welder is off when the cell starts, as in the process model; the cycle's
# start (the model's h_start) switches it on, once the sensors have come up
# (the range classifier learns the empty cell in its first scans).
switch_on: {welder: idle, after: 0.5}

# The action the model takes when nothing else is enabled: nothing to do.
idle_action: wc_idle

# Process variables the process controller cannot observe, with the value it
# assumes in the guards and the end of the cycle: the operator's maintenance
# is not the cell program's business.
assume: {mntDone: 1}

# Re-send the current motion when the robot has stood still this long although
# the action is not done (a stop cancelled it).
resend_after: 1.0
