# An accident observed in the digital twin: the ground truth that trace
# verification checks the controller against.

uint8 RC=0  # harsh collision between robot and human
uint8 RT=1  # touch: robot-human contact below harsh-collision severity
uint8 WS=2  # human exposed to welding sparks

std_msgs/Header header

# One of RC, RT, WS.
uint8 kind

# The risk factor this accident belongs to, e.g. "HC".
string factor

# The bodies involved, e.g. ["robot/tool0", "operator/hand_left"].
string[] bodies

# Relative speed of the bodies at contact [m/s]; 0 when not a contact.
float32 relative_speed

# Contact force [N]; 0 when not a contact.
float32 force

# Safety mode in force when it happened: a SafetyModeRequest mode constant.
uint8 safety_mode

# Human-readable description.
string description
