# Settings of the nodes a real cell deploys: the same on the twin and on a real cell.
# (The twin's own timing is in twin.yaml.)  Simulated or real seconds throughout.
format: cobot-nodes
version: 1

range_classifier:
  near: 2.0                # the original twin's nearDist
  close: 0.5               # the original twin's closeDist
  reference_scans: 3       # the first scans teach the background contour (nobody may be in the cell)
  reference_tolerance: 0.15  # a return this close to the contour is background

safety_controller:
  sensor_timeout: 0.6      # a sensor silent this long counts as a detection (and a fault); above the slowest heartbeat (the light barrier, 0.5 s)
  settle_time: 3.0         # the devices may take this long to report all effects of one process action
  heartbeat_rate: 20.0     # live: risk state at least this often (Hz); the devices' watchdogs wait for it

recording:
  stamp_skew_limit: 1.0    # a header stamp further than this from its message's log time is reported (a device's wrong clock)
