# What the online monitor knows of one runtime property (config/properties/runtime.yaml),
# published on every change: the offline verifier's verdicts, known while the cell runs.

uint8 HOLDING=0  # nothing open: it holds so far
uint8 OPEN=1  # an obligation waits: what must happen, by when
uint8 PASS=2  # decided: it holds whatever comes
uint8 FAIL=3  # decided: it is violated (first_violation)
uint8 INCONCLUSIVE=4  # at the end: an obligation was still open (the verifier's finite-trace rule)

std_msgs/Header header

# The property's name and its risk factor ("" for the cell's).
string property
string factor

# One of HOLDING, OPEN, PASS, FAIL, INCONCLUSIVE.
uint8 state

# Seconds from the run's start (sim time, or ROS time since the monitor's start); NaN when not given.
float64 first_violation  # FAIL: the first violation, as the verifier reports it
float64 known_at  # PASS, FAIL: when the monitor decided it
float64 open_since  # OPEN, INCONCLUSIVE: since when the obligation waits
float64 due  # OPEN: when a bounded obligation is decided at the latest

# OPEN, INCONCLUSIVE: what must happen (INCONCLUSIVE: the verifier's obligation text).
string obligation
