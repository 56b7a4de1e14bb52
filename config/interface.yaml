# Topics of the cell, by name and ROS type.
#
# "channels" maps every logical channel of the risk model's interface
# (config/workcell/risk-model.yaml, interface.channels) to a topic; the message
# type must be the one the risk model names.  "topics" holds the device-facing
# and twin topics that the controller never reads: what real drivers publish
# (joint states, laser scans), and the twin's ground truth.
#
# Names are relative, so a namespace or a remap (run_graph --remap FROM:=TO)
# moves them.  To run against a real device, point its entry at the topic the
# driver uses, or remap it, and leave the twin out (run_graph --without NODE).
format: cobot-interface
version: 1

channels:
  distanceStatus: {topic: cell/distance, type: cobot_msgs/msg/DistanceMeasurement}
  lightTriggerStatusChannel: {topic: cell/light_barrier, type: cobot_msgs/msg/LightGateTrigger}
  robotStatusChannel: {topic: robot/status, type: cobot_msgs/msg/ActivityStatus}
  robotModeRequestChannel: {topic: robot/mode_request, type: cobot_msgs/msg/RobotModeRequest}
  robotLocationChannel: {topic: robot/region, type: cobot_msgs/msg/RegionEvent}
  welderStatusChannel: {topic: welder/status, type: cobot_msgs/msg/ActivityStatus}
  welderModeRequestChannel: {topic: welder/mode_request, type: cobot_msgs/msg/WelderModeRequest}
  safetyModeStatusChannel: {topic: safety/mode_status, type: cobot_msgs/msg/SafetyModeRequest}
  safetyModeRequestChannel: {topic: safety/mode_request, type: cobot_msgs/msg/SafetyModeRequest}
  operatorFeedbackChannel: {topic: cell/notification_status, type: cobot_msgs/msg/OperatorNotification}
  operatorInteractionChannel: {topic: cell/notification_request, type: cobot_msgs/msg/OperatorNotification}
  operatorWorkbenchFeedbackChannel: {topic: workbench/notification_status, type: cobot_msgs/msg/OperatorNotification}
  operatorWorkbenchInteractionChannel: {topic: workbench/notification_request, type: cobot_msgs/msg/OperatorNotification}

topics:
  # what a UR driver publishes and takes
  joint_states: {topic: joint_states, type: sensor_msgs/msg/JointState}
  joint_trajectory: {topic: joint_trajectory, type: trajectory_msgs/msg/JointTrajectory}
  speed_scaling: {topic: speed_scaling, type: std_msgs/msg/Float64}
  # what a safety laser scanner driver publishes
  scan: {topic: scan, type: sensor_msgs/msg/LaserScan}
  # the people in the cell, as a tracking system would publish them (frame_id = person)
  humans: {topic: humans/joint_states, type: sensor_msgs/msg/JointState}
  # part-present sensing of the receptacles, the gripper and the weld
  workpieces: {topic: cell/workpieces, type: cobot_msgs/msg/WorkpieceEvent}
  sparks: {topic: welder/sparks, type: std_msgs/msg/Bool}
  reset: {topic: cell/reset, type: cobot_msgs/msg/OperatorNotification}
  risk_state: {topic: safety/risk_state, type: cobot_msgs/msg/RiskState}
  process_status: {topic: process/status, type: cobot_msgs/msg/ProcessStatus}
  # ground truth: only the twin knows it, the controller never reads it
  operator_region: {topic: truth/operator_region, type: cobot_msgs/msg/RegionEvent}
  accidents: {topic: truth/accidents, type: cobot_msgs/msg/AccidentEvent}
  # the online monitor: the properties' verdicts while the cell runs, and as ROS diagnostics
  monitor_verdicts: {topic: monitor/verdicts, type: cobot_msgs/msg/MonitorVerdict}
  diagnostics: {topic: /diagnostics, type: diagnostic_msgs/msg/DiagnosticArray}
