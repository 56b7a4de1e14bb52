# The UR adapter (cobot_safety.ur_adapter): how the safety controller's channels reach a
# Universal Robots arm through its ROS 2 driver (ur_robot_driver).
#
# A ROS node cannot command a protective stop: a real cell wires digital outputs of the
# controller box into the robot's configurable safety inputs (safeguard stop, reduced
# mode) and a light curtain's output into a digital input.  "wiring" says which pin is
# which; set the same in PolyScope's safety I/O configuration.
#
# Names are relative (as in interface.yaml), so a namespace or a remap moves them.  The
# defaults are the driver's when started by ur_control.launch.py.
format: cobot-ur
version: 1

driver:
  set_speed_slider: io_and_status_controller/set_speed_slider   # ur_msgs/srv/SetSpeedSliderFraction
  set_io: io_and_status_controller/set_io                       # ur_msgs/srv/SetIO
  io_states: io_and_status_controller/io_states                 # ur_msgs/msg/IOStates, every controller cycle
  safety_mode: io_and_status_controller/safety_mode             # ur_dashboard_msgs/msg/SafetyMode, latched
  robot_program_running: io_and_status_controller/robot_program_running  # std_msgs/Bool, latched
  speed_scaling: speed_scaling_state_broadcaster/speed_scaling  # std_msgs/Float64, in percent
  pause: dashboard_client/pause                                 # std_srvs/Trigger
  play: dashboard_client/play                                   # std_srvs/Trigger
  robot_mode: io_and_status_controller/robot_mode               # ur_dashboard_msgs/msg/RobotMode, latched
  stop: dashboard_client/stop                                   # std_srvs/Trigger
  unlock_protective_stop: dashboard_client/unlock_protective_stop  # std_srvs/Trigger
  joint_trajectory: scaled_joint_trajectory_controller/joint_trajectory  # trajectory_msgs/msg/JointTrajectory
  joint_states: joint_states                                    # sensor_msgs/msg/JointState (joint_state_broadcaster)
  tcp_pose: tcp_pose_broadcaster/pose                           # geometry_msgs/msg/PoseStamped, in the base frame

timing:
  # set_io and set_speed_slider wait up to ~0.55 s for the robot's confirmation
  service_timeout: 1.0     # s: a call unanswered this long counts as failed
  startup_wait: 10.0       # s: every service must be there within this, or the adapter exits
  io_states_timeout: 0.5   # s: io_states silent this long: the light curtain's input is unknown
  heartbeat: 0.5           # s: the light curtain's state is published on change and this often
  rate: 50.0               # Hz: the adapter's turns (timeouts, heartbeats)
  controller_watchdog: 0.5 # s: the safety controller's risk_state silent this long: the safeguard stop
  driver_rate: 125.0       # Hz: the robot's controller cycle, io_states every cycle (UR10; e-Series: 500);
                           # the robot twin's UR face runs live at this rate

wiring:
  # digital outputs (set_io FUN_SET_DIGITAL_OUT, pins 0-17) and the state that acts
  safeguard_stop: {pin: 0, active: false}   # wired to the safeguard-stop input: low stops (fail-safe)
  reduced_mode: {pin: 1, active: true}      # wired to the reduced-mode input
  cell_lamp: {pin: 2, active: true}         # the cell's notification lamp
  workbench_lamp: {pin: 3, active: true}    # the workbench's notification lamp
  # digital input (io_states digital_in_states): the light curtain's OSSD, low while broken
  light_curtain: {pin: 0, active: false, gate_id: workbench_curtain}

# ssmon: the slider follows the separation rule of safety-modes.yaml (section separation)
ssmon_slider_step: 0.05    # the slider moves in steps of this (each call takes up to ~0.55 s)
pflim_slider: 0.3         # pflim: reduced mode on and this slider (safety-modes.yaml: pflim speed_limit)

# The robot's location (RegionEvent on robot/region): the region of config/cell.yaml (robot.regions,
# with robot.base for the base frame) where the TCP is when a motion ends, i.e. when every joint is
# within this of the trajectory's last point.  Tight, so that the end is not reported while the
# robot is still closing in (the twin reaches the point exactly, and its activity changes then;
# a step early, and the process controller sees the location before the activity).  On a real
# robot set it to the arm's settling error (the driver's goal tolerance is 0.1 rad per joint).
motion_end_tolerance: 0.0001  # rad
robot_id: robot             # the robot's body_id in RegionEvents (the twin's robot node)
