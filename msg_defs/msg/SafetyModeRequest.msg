# A safety mode, used both to request a mode (safety controller to robot)
# and to report the mode in force (robot to everyone).

uint8 NORMAL=0
uint8 HGUID=1
uint8 SSMON=2
uint8 PFLIM=3
uint8 SRMST=4
uint8 STOPPED=5

std_msgs/Header header

# One of NORMAL, HGUID, SSMON, PFLIM, SRMST, STOPPED.
uint8 mode

# Who requests or reports it.
string requester

# Why, in a few words, for logs and traces; may be empty.
string reason
