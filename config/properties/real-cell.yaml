# Properties a real cell's recordings are checked against: what the cell itself observes.
#
# runtime.yaml needs the twin's ground truth (truth/accidents, truth/operator_region) and
# the twin's process controller (process/status); a real cell has neither.  This file keeps
# the properties over what the deployed nodes and the cell's drivers publish: the sensors,
# the devices' statuses, and the safety controller's requests and risk phases.  It adds the
# controller's answer to a silent sensor, which the twin's file leaves to its fault runs.
#
#   python -m cobot_safety.deploy --controller TABLE --verify     (this file is the default)
#   python -m cobot_safety.verify BAG --props config/properties/real-cell.yaml --interface YOUR-INTERFACE.yaml
#
# Not here, and why:
#   <f>_belief, no_accident  need the ground truth, which only the twin has;
#   <f>_mitigated, _handled, cycle  are bounded by the end of a production cycle, which only
#                  the twin's process controller reports;
#   sensors_alive  a real cell's sensors start before or after deploy and stop when they
#                  will; what must hold is the answer to their silence (sensor_loss_stops).
# The signals are the verifier's (see runtime.yaml's header); times are seconds from the
# bag's first message, ROS time on a cell.
format: cobot-runtime-properties
version: 1

parameters:
  d: 0.5             # detection bound [s] (Formula 4), as in runtime.yaml
  comply: 1.0        # a device takes up a request of the safety controller within this [s]
  alive_within: 0.6  # a sensor silent longer is lost: the safety controller's sensor_timeout (nodes.yaml)

signals:
  stop_requested: "req_safmod=stopped"   # the safety controller asks for the protective stop

properties:
  # ---- detection (Formula 4) and mishap phases, per factor
  - name: hrw_detected
    factor: HRW
    description: when the detection condition of HRW holds and HRW is inactive, HRW becomes active within d
    formula: "G((hrw_detected & hrw_inactive) -> F[0,{d}](hrw_active))"
  - name: hrw_no_mishap
    factor: HRW
    description: the safety controller never puts HRW in its mishap phase
    formula: "G(~hrw_mishap)"
  - name: hs_detected
    factor: HS
    description: when the detection condition of HS holds and HS is inactive, HS becomes active within d
    formula: "G((hs_detected & hs_inactive) -> F[0,{d}](hs_active))"
  - name: hs_no_mishap
    factor: HS
    description: the safety controller never puts HS in its mishap phase
    formula: "G(~hs_mishap)"
  - name: hc_detected
    factor: HC
    description: when the detection condition of HC holds and HC is inactive, HC becomes active within d
    formula: "G((hc_detected & hc_inactive) -> F[0,{d}](hc_active))"
  - name: hc_no_mishap
    factor: HC
    description: the safety controller never puts HC in its mishap phase
    formula: "G(~hc_mishap)"

  # ---- the devices answer the safety controller
  - name: mode_compliance
    description: the robot reports every safety mode the safety controller requests within the comply bound
    formula: "G(safmod_requested -> F[0,{comply}](safmod_complied))"
  - name: robot_compliance
    description: the robot reports every activity the safety controller requests within the comply bound
    formula: "G(ract_requested -> F[0,{comply}](ract_complied))"
  - name: welder_compliance
    description: the welder reports every activity the safety controller requests within the comply bound
    formula: "G(wact_requested -> F[0,{comply}](wact_complied))"
  - name: mode_held
    description: a safety mode the robot took up under a mitigation stays in force until the safety controller requests another (its own protective stop excepted)
    formula: "G(safmod_held)"
  - name: robot_held
    description: an activity the robot took up under a mitigation stays until the safety controller requests another
    formula: "G(ract_held)"
  - name: welder_held
    description: an activity the welder took up under a mitigation stays until the safety controller requests another
    formula: "G(wact_held)"
  - name: notification_compliance
    description: the lamps report every notification the safety controller requests within the comply bound
    formula: "G((notif_requested -> F[0,{comply}](notif_complied)) & (notif_leavewrkb_requested -> F[0,{comply}](notif_leavewrkb_complied)))"

  # ---- the safety controller itself is alive
  - name: controller_alive
    description: the safety controller's risk state is heard at least every alive_within seconds, from its first on
    formula: "G(controller_alive)"

  # ---- the safety controller answers a silent sensor
  - name: sensor_loss_stops
    description: when the laser scanner or the light barrier is silent for alive_within, the safety controller asks for the protective stop within d
    formula: "G((~rngdet_alive | ~lgtbar_alive) -> F[0,{d}](stop_requested))"
