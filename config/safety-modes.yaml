# What each safety mode lets the robot do (ISO 10218-1, ISO/TS 15066), in the twin.
#
# speed_limit: the robot's speed scaling (fraction of programmed speed) in the mode, or
#   "separation" for speed and separation monitoring (below).
# contact_speed: the relative speed [m/s] at or below which a robot-human contact is a
#   touch (RT); above it, a harsh collision (RC).  0: no contact is tolerated.
# autonomous: the robot may follow its programme; powered: drives are on;
# reset: leaving the mode needs a reset (a request from the safety controller), after
#   which the brakes need the robot's restart time.
format: cobot-safety-modes
version: 1

modes:
  normal:  {speed_limit: 1.0, contact_speed: 0.0, autonomous: true, powered: true, reset: false}
  hguid:   {speed_limit: 0.0, contact_speed: 0.25, autonomous: false, powered: true, reset: false}
  ssmon:   {speed_limit: separation, contact_speed: 0.0, autonomous: true, powered: true, reset: false}
  pflim:   {speed_limit: 0.3, contact_speed: 0.25, autonomous: true, powered: true, reset: false}
  srmst:   {speed_limit: 0.0, contact_speed: 0.0, autonomous: false, powered: true, reset: false}
  stopped: {speed_limit: 0.0, contact_speed: 0.0, autonomous: false, powered: false, reset: true}

# Speed and separation monitoring: the protective separation distance of ISO/TS 15066,
#   S_p = v_h (T_r + T_s) + v_r T_s + C + Z,
# solved for the robot speed v_r that the measured separation allows, as a fraction of
# max_robot_speed.  At or below S_p(0) the robot stands still.
separation:
  human_speed: 1.6         # v_h [m/s]
  reaction_time: 0.1       # T_r [s]: one step of the twin
  stopping_time: 0.2       # T_s [s]
  intrusion: 0.1           # C [m]
  uncertainty: 0.05        # Z [m]
  max_robot_speed: 1.0     # v_r at full speed scaling [m/s]

# The force of a contact, for the AccidentEvent: the transient contact model of
# ISO/TS 15066 (Annex E), F = v sqrt(m k), with the hand's effective mass and
# spring constant.
contact:
  effective_mass: 0.6      # kg
  stiffness: 75000.0       # N/m
