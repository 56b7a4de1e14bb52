# A workpiece was placed, taken or welded: what the part-present sensors of the
# receptacles, the gripper and the weld seam report.

uint8 LEFT=0     # the workbench's left receptacle (raw parts, from the operator)
uint8 RIGHT=1    # the workbench's right receptacle (welded parts, from the robot)
uint8 GRIPPER=2  # the robot's gripper

uint8 PLACED=0
uint8 TAKEN=1
uint8 WELDED=2

std_msgs/Header header

# Who handled the part, e.g. "operator", "robot", "welder".
string actor_id

# One of LEFT, RIGHT, GRIPPER.
uint8 place

# One of PLACED, TAKEN, WELDED.
uint8 action
