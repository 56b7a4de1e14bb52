# The safety controller's view of the risk: the phase of every risk factor
# and the safety mode it currently enforces. factor_names and phases are
# parallel arrays of equal length.

uint8 INACT=0
uint8 ACT=1
uint8 MIT1=2
uint8 MIT2=3
uint8 MIT=4
uint8 RES=5
uint8 MIS=6

std_msgs/Header header

# Risk factor names, e.g. "HC", "HRW", "HS".
string[] factor_names

# Phase of each factor: one of INACT, ACT, MIT1, MIT2, MIT, RES, MIS.
uint8[] phases

# Safety mode in force: one of the SafetyModeRequest mode constants.
uint8 safety_mode
