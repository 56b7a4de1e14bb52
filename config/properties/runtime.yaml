# Properties the recorded traces of the twin are checked against (paper Sec. 6.3
# and 7.2.2: Formulas 4 and 5, translated from Table 3 and the authors'
# runtime-verification properties), one block per factor, then the cell's.
#
# Formulas are in the syntax of metric-temporal-logic (python -m cobot_safety.verify
# evaluates them with mtl), over the signals of cobot_safety.verify.signals:
#   <f>_detected   the controller's detection condition of factor f (CE_f)
#   <f>_inactive, <f>_active (act, mit1, mit2), <f>_mitigated, <f>_resuming, <f>_mishap
#                  the controller's phase of f
#   <f>_true       the ground truth of f (a person truly where f arises)
#   no_accident    no accident so far: RC (a contact faster than the mode tolerates) or WS (sparks on a person)
#   no_active_contact  no incident so far: RT (an active touch within the mode's limits)
#   cycle_completed
#   <v>_requested  true for an instant when the safety controller asks for a new value of v
#   <v>_complied   the device reports the value of v the safety controller last asked for
#   <v>_held       a value of v the device took up while a mitigation was in force is still
#                  reported, until the safety controller asks for another (for safmod, the
#                  robot's own protective stop is no departure)
#   <s>_alive      sensor s reported within alive_within
#   controller_alive  the safety controller's risk state was heard within alive_within, from its first on
# and over the signals this file defines.  A property's severity is required (the
# default: a failure fails the run) or incident (its verdict is reported, and a campaign
# fails on it only with fail_on: [accident, incident]).  Signal names are in lower case: mtl
# reads only those as atomic propositions.  {name} stands for a parameter.
format: cobot-runtime-properties
version: 1

parameters:
  d: 0.5             # detection and belief bound, seconds of sim time (Formula 4; the paper used 0.25 ms in real time)
  comply: 1.0        # a device takes up a request of the safety controller within this
  alive_within: 0.6  # a sensor reports at least this often: the safety controller's sensor_timeout (nodes.yaml)

properties:
  # ---- HRW: the operator's arm and the robot on the shared workbench
  - name: hrw_detected
    factor: HRW
    description: when the detection condition of HRW holds and HRW is inactive, HRW becomes active within d (Formula 4)
    formula: "G((hrw_detected & hrw_inactive) -> F[0,{d}](hrw_active))"
  - name: hrw_mitigated
    factor: HRW
    description: an active HRW is mitigated before the cycle completes (Formula 5)
    formula: "G(hrw_active -> (~cycle_completed U hrw_mitigated))"
  - name: hrw_handled
    factor: HRW
    description: a mitigated HRW is inactive again before the cycle completes (Formula 5)
    formula: "G(hrw_mitigated -> (~cycle_completed U hrw_inactive))"
  - name: hrw_no_mishap
    factor: HRW
    description: HRW never reaches its mishap phase (Formula 5)
    formula: "G(~hrw_mishap)"
  - name: hrw_belief
    factor: HRW
    description: when HRW truly holds for d (a person is there and the cell works), the controller's HRW was not inactive within that d
    formula: "G((G[0,{d}](hrw_true)) -> F[0,{d}](~hrw_inactive))"

  # ---- HS: the operator in the safeguarded area while the cell works
  - name: hs_detected
    factor: HS
    description: when the detection condition of HS holds and HS is inactive, HS becomes active within d (Formula 4)
    formula: "G((hs_detected & hs_inactive) -> F[0,{d}](hs_active))"
  - name: hs_mitigated
    factor: HS
    description: an active HS is mitigated before the cycle completes (Formula 5)
    formula: "G(hs_active -> (~cycle_completed U hs_mitigated))"
  - name: hs_handled
    factor: HS
    description: a mitigated HS is inactive again before the cycle completes (Formula 5)
    formula: "G(hs_mitigated -> (~cycle_completed U hs_inactive))"
  - name: hs_no_mishap
    factor: HS
    description: HS never reaches its mishap phase (Formula 5)
    formula: "G(~hs_mishap)"
  - name: hs_belief
    factor: HS
    description: when HS truly holds for d (a person is there and the cell works), the controller's HS was not inactive within that d
    formula: "G((G[0,{d}](hs_true)) -> F[0,{d}](~hs_inactive))"

  # ---- HC: the operator close to the welder while it welds
  - name: hc_detected
    factor: HC
    description: when the detection condition of HC holds and HC is inactive, HC becomes active within d (Formula 4)
    formula: "G((hc_detected & hc_inactive) -> F[0,{d}](hc_active))"
  - name: hc_mitigated
    factor: HC
    description: an active HC is mitigated before the cycle completes (Formula 5)
    formula: "G(hc_active -> (~cycle_completed U hc_mitigated))"
  - name: hc_handled
    factor: HC
    description: a mitigated HC is inactive again before the cycle completes (Formula 5)
    formula: "G(hc_mitigated -> (~cycle_completed U hc_inactive))"
  - name: hc_no_mishap
    factor: HC
    description: HC never reaches its mishap phase (Formula 5)
    formula: "G(~hc_mishap)"
  - name: hc_belief
    factor: HC
    description: when HC truly holds for d (a person is there and the cell works), the controller's HC was not inactive within that d
    formula: "G((G[0,{d}](hc_true)) -> F[0,{d}](~hc_inactive))"

  # ---- the cell
  - name: no_accident
    description: no accident happens (the twin's ground truth, AccidentEvent)
    formula: "G(no_accident)"
  - name: no_active_contact
    description: the robot never touches a person while it moves, even within its mode's limits (an incident, RT)
    severity: incident
    formula: "G(no_active_contact)"
  - name: mode_compliance
    description: the robot takes up every safety mode the safety controller requests within the comply bound
    formula: "G(safmod_requested -> F[0,{comply}](safmod_complied))"
  - name: robot_compliance
    description: the robot takes up every activity the safety controller requests within the comply bound
    formula: "G(ract_requested -> F[0,{comply}](ract_complied))"
  - name: welder_compliance
    description: the welder takes up every activity the safety controller requests within the comply bound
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
    description: the lamps show every notification the safety controller requests within the comply bound
    formula: "G((notif_requested -> F[0,{comply}](notif_complied)) & (notif_leavewrkb_requested -> F[0,{comply}](notif_leavewrkb_complied)))"
  - name: sensors_alive
    description: the laser scanner and the light barrier report at least every alive_within seconds
    formula: "G(rngdet_alive & lgtbar_alive)"
  - name: controller_alive
    description: the safety controller's risk state is heard at least every alive_within seconds, from its first on (a controller that dies shows in the bag)
    formula: "G(controller_alive)"
  - name: cycle
    description: the production cycle completes
    formula: "F(cycle_completed)"
