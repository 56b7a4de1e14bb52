# A signal to the human operator, on the cell display or at the workbench.

uint8 CELL=0
uint8 WORKBENCH=1

uint8 OK=0
uint8 LEAVE_AREA=1
uint8 RESET_CTR=2

std_msgs/Header header

# One of CELL, WORKBENCH.
uint8 channel

# One of OK, LEAVE_AREA, RESET_CTR.
uint8 signal

# Who sends it.
string requester

# Human-readable text shown with the signal; may be empty.
string text
