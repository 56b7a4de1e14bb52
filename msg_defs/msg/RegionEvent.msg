# A body (robot, operator, workpiece) entered or left a region of the cell.
# Leaving a region puts the body back in IN_CELL.

uint8 AT_TABLE=0
uint8 SHARED_TBL=1
uint8 IN_CELL=2
uint8 AT_WELD_SPOT=3

std_msgs/Header header

# Which body or actor crossed the region boundary.
string body_id

# One of AT_TABLE, SHARED_TBL, IN_CELL, AT_WELD_SPOT.
uint8 region

# True when the body entered the region, false when it left it.
bool entered
