# Timing and behaviour of the digital twin's nodes.  Simulated seconds throughout.
# (The deployed nodes' settings, the same on a real cell, are in nodes.yaml.)
format: cobot-twin
version: 1

step: 0.1            # one lockstep step: every node samples, decides and acts once per step
sim_limit: 180.0     # the run ends after this much simulated time if the cycle has not completed
linger: 0.5          # simulated time to run on after the cycle completed

robot:
  substeps: 5              # motion and contact checks per step
  joint_speed: 0.9         # rad/s of the fastest joint at full speed (trajectory timing)
  scaling_rate: 5.0        # the speed scaling changes by at most this per second (braking ramp)
  restart_time: 1.0        # leaving a protective stop (a reset): brakes release for this long
  watchdog: 0.5            # the safety controller silent this long: protective stop

welder:
  weld_time: 6.0           # sparks needed to finish one workpiece
  watchdog: 0.5

light_barrier:
  heartbeat: 0.5           # published on change and at least this often

operator:
  walk_speed: 1.2          # m/s
  speed_jitter: 0.1        # fraction; each operator's speed is drawn once from the seed
  reach_time: 0.8          # s to move the hand to a target or back
  reset_delay: 2.0         # s from seeing a protective stop with the cell clear to pressing reset

live:                      # run_graph --live: each twin on its own timer, in Hz of wall time
  robot: 100               # joint states and the robot's channels, as the UR driver publishes them
  welder: 50
  laser_scanner: 25        # as a safety laser scanner scans
  light_barrier: 50        # sampled this often; published on change and every heartbeat
  operator: 50
  process_controller: 20
