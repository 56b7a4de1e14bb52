# A contact or an exposure observed in the digital twin: the ground truth that
# trace verification checks the controller against.  RC and WS are accidents,
# RT is an incident (an active touch within the mode's limits), PC a passive
# contact (a person touches a robot that stands still in a stop mode).

uint8 RC=0  # harsh collision: the robot moves faster than the mode tolerates at the contact
uint8 RT=1  # active touch: the robot moves, and the contact stays within the mode's limits
uint8 WS=2  # human exposed to welding sparks
uint8 PC=3  # passive contact: below 1 mm/s at the contact, in a stop mode (srmst, stopped)

std_msgs/Header header

# One of RC, RT, WS, PC.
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
