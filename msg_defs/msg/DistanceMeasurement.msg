# Distance from a range finder to the nearest body it sees, with the
# three-way classification the safety controller reacts to.
# classification is FAR when distance > near_threshold, NEAR when
# close_threshold < distance <= near_threshold, CLOSE otherwise.

uint8 FAR=0
uint8 NEAR=1
uint8 CLOSE=2

float32 DEFAULT_NEAR_THRESHOLD=2.0
float32 DEFAULT_CLOSE_THRESHOLD=0.5

std_msgs/Header header

# Which range finder produced this measurement.
string sensor_id

# Distance to the nearest return [m]; +inf when nothing is in range.
float32 distance

# Bearing of the nearest return in the sensor frame [rad], 0 when unknown.
float32 bearing

# One of FAR, NEAR, CLOSE.
uint8 classification

# The thresholds this classification used [m].
float32 near_threshold 2.0
float32 close_threshold 0.5
