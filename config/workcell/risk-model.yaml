# Risk model of the welding work cell (CSI:Cobot case study, Gleirscher et al.).
#
# Three latent causes of accidents (paper Table 1): HS (operator in the
# safeguarded area), HC (operator close to the active spot welder) and HRW
# (operator and robot on the shared workbench).  Each factor lists its ground
# truth, its detector, its causal factor, the mitigation and resumption options
# of the controller design space, and its mishap.  Option order is the encoding
# of the decision parameter dp<factor>mit / dp<factor>res.
format: cobot-risk-model
version: 1
name: workcell
process: process.yaml

# Activities in encoding order; "groups" name the activity groups an activity
# belongs to (factors are relevant in activities or groups).
activities:
  - {name: off, successors: [idle]}
  - {name: idle, successors: [exchWrkp, off]}
  - {name: exchWrkp, groups: [moving], successors: [welding, idle]}
  - {name: welding, groups: [moving], successors: [exchWrkp, idle]}

# Safety modes in encoding order (ascending influence on productivity).
safety_modes: [normal, hguid, ssmon, pflim, srmst, stopped]

# Predicates over the process state, usable in every guard.
predicates:
  hACT_WORKING: "ract=exchWrkp | ract=welding | wact=welding"
  hST_HOatShTbl: "hloc=sharedTbl"
  hACT_WELDING: "ract=welding & wact=welding"
  hACT_IDLE: "!hACT_WORKING"
  hSM_PERM: "safmod=normal | safmod=hguid | safmod=ssmon | safmod=pflim"
  hFINAL_CUSTOM: "wpfin=1 & wps=empty & reffocc=0 & mntDone=1"
  hST_HOinSGA: "hloc=inCell | hloc=atWeldSpot"

# The end of a production cycle: all tasks done.
final: hFINAL_CUSTOM

# Where an unhandled critical event escalates into a mishap: in the operator's
# turn while the operator has formed no intent.
mishap_escalation: {turn: op, guard: "dntFlg=0"}

factors:
  - name: HC
    description: Human close to the active spot welder while the robot is working
    relevant_in: [moving]
    guard: "hSM_PERM & hACT_WELDING & hloc=atWeldSpot"
    detector: {name: HCdet, guard: "hSM_PERM & hACT_WELDING & rngDet=close", sensor: rngDet}
    causal_factor: hST_HOinSGA
    requires_occ: [HS]
    mit_prevents_mit: [HS]
    mitigations:
      - name: HCSrmstIdleVis
        description: safety-rated monitored stop of the robot, robot and welder idle, visual notification
        event: halt
        target: {activity: idle, safety_mode: srmst}
        safety_function: {notif: leaveArea}
        rewards: {disruption: 7.5, nuisance: "alarmIntensity1 * 6", effort: 6.5}
      - name: HCStOffVis
        description: emergency stop of the cell, robot and welder off, visual notification
        event: stop
        target: {activity: off, safety_mode: stopped}
        safety_function: {notif: leaveArea}
        rewards: {disruption: 9, nuisance: "alarmIntensity1 * 5", effort: 5.5}
      - name: HCHguidAud
        description: hand-guided welding, moderate notification
        target: {safety_mode: hguid}
        safety_function: {notif: leaveArea}
        rewards: {disruption: 2.5, nuisance: "alarmIntensity1 * 1", effort: 4}
    resumptions:
      - name: HCres2
        description: continue welding if the workpiece is still unfinished
        event: resume2
        target: {activity: welding, safety_mode: normal}
        safety_function: {notif: ok}
        rewards: {disruption: 6, nuisance: 0, effort: 4}
      - name: HCres
        description: exchange the workpiece and start over
        event: resume
        target: {activity: exchWrkp, safety_mode: normal}
        safety_function: {notif: ok}
        rewards: {disruption: 3, nuisance: 0, effort: 7.5}
    mishap: {actions: [h_exitPlant], probability: 0.2, severity: 9}

  - name: HRW
    description: Human arm and robot on the shared workbench
    relevant_in: [exchWrkp]
    guard: "hSM_PERM & hACT_WORKING & rloc=sharedTbl & hloc=sharedTbl"
    detector: {name: HRWdet, guard: "hSM_PERM & hACT_WORKING & rloc=sharedTbl & lgtBar=1", sensor: lgtBar}
    causal_factor: hST_HOatShTbl
    prevents: [HC]
    mit_prevents_mit: [HS, HC]
    mitigations:
      - name: HRWmit3
        description: protective stop in the current activity
        target: {safety_mode: stopped}
        safety_function: {notif_leaveWrkb: 1}
        rewards: {disruption: 5, nuisance: "alarmIntensity2 * 2", effort: 4}
      - name: HRWmit2
        description: power and force limiting in the current activity
        target: {safety_mode: pflim}
        safety_function: {notif_leaveWrkb: 1}
        rewards: {disruption: 2, nuisance: "alarmIntensity2 * 4", effort: 7}
    resumptions:
      - name: HRWres
        target: {safety_mode: normal}
        safety_function: {notif_leaveWrkb: 0}
    mishap: {actions: [h_placeWorkpieceLeft, h_grabRightWorkpiece], probability: 0.1, severity: 5}

  - name: HS
    description: Human in the safeguarded area while the robot works or the welder welds
    relevant_in: [moving]
    guard: "hSM_PERM & hACT_WORKING & (hloc=inCell | hloc=atWeldSpot)"
    detector: {name: HSdet, guard: "hSM_PERM & hACT_WORKING & (rngDet=near | rngDet=close)", sensor: rngDet}
    causal_factor: hST_HOinSGA
    mitigations:
      - name: stopped
        description: protective emergency stop, minor alarm
        event: stopped
        target: {safety_mode: stopped}
        safety_function: {notif: leaveArea}
        rewards: {disruption: 9, nuisance: "alarmIntensity1 * 1", effort: 5.5}
      - name: pflim
        description: power and force limiting, loud audio warning
        event: pflim
        target: {safety_mode: pflim}
        safety_function: {notif: leaveArea}
        rewards: {disruption: 2.5, nuisance: "alarmIntensity1 * 8", effort: 4.5}
      - name: ssmon
        description: speed and separation monitoring, audio warning
        event: ssmon
        target: {safety_mode: ssmon}
        safety_function: {notif: leaveArea}
        rewards: {disruption: 3, nuisance: "alarmIntensity1 * 6", effort: 7.5}
    resumptions:
      - name: HSres
        target: {safety_mode: normal}
        rewards: {disruption: 0, nuisance: 0, effort: 2}
    mishap: {actions: [h_exitPlant, h_approachWeldSpot], probability: 0.1, severity: 7}

# Categorical risk gradient (paper Sec. 4.2.2): the entry row -> column is the
# risk reduction of switching from the row's value to the column's value; the
# reverse switch is its negation (the matrices are skew-symmetric).
risk_gradient:
  activities:
    idle: {off: 1}
    exchWrkp: {off: 3, idle: 2}
    welding: {off: 5, idle: 4, exchWrkp: 2}
  safety_modes:
    hguid: {normal: -2}
    ssmon: {normal: -1, hguid: 1}
    pflim: {normal: -2, hguid: 0, ssmon: -1}
    srmst: {normal: -3, hguid: -1, ssmon: -2, pflim: -1}
    stopped: {normal: -4, hguid: -2, ssmon: -3, pflim: -2, srmst: -1}

rewards:
  # Factor of the mishap probability of each factor, and of productivity, in
  # each safety mode.
  mode_factors:
    normal: {HC: 1, HRW: 1, HS: 1, prod: 1}
    hguid: {HC: 0.4, HRW: 0.2, HS: 0.2, prod: 0.4}
    ssmon: {HC: 0.2, HRW: 0.3, HS: 0.4, prod: 0.8}
    pflim: {HC: 0.6, HRW: 0.3, HS: 0.3, prod: 0.7}
    srmst: {HC: 0.1, HRW: 0.05, HS: 0.1, prod: 0.1}
    stopped: {HC: 0, HRW: 0, HS: 0, prod: 0}
  # Named productivity levels.
  levels: {none: 0, vl: 1, l: 3, m: 5, h: 7, vh: 10}
  # Per process action: its productivity level (with an optional guard) and
  # its exposure to a mishap from each factor while the factor is present.
  actions:
    r_moveToTable: {prod: h, risk: {HC: 5, HS: 9, HRW: 3}}
    r_grabLeftWorkpiece: {prod: m, risk: {HC: 0, HS: 3, HRW: 4}}
    r_placeWorkpieceRight: {prod: h, risk: {HC: 0, HS: 3, HRW: 4}}
    r_moveToWelder: {prod: h, risk: {HC: 5, HS: 9, HRW: 1}}
    rw_weldStep: {prod: h, risk: {HC: 10, HS: 3, HRW: 0}}
    rw_leaveWelder: {prod: h, risk: {HC: 5, HS: 6, HRW: 0}}
    h_idle: {prod: none, risk: {HC: 1, HS: 1, HRW: 1}}
    h_start: {prod: l, risk: {HC: 0, HS: 0, HRW: 0}}
    h_placeWorkpieceLeft: {prod: h, risk: {HC: 0, HS: 0, HRW: 4}}
    h_withDrawArm: {prod: none, risk: {HC: 0, HS: 0, HRW: 2}}
    h_grabRightWorkpiece: {prod: h, risk: {HC: 0, HS: 0, HRW: 6}}
    h_enterCell: {prod: none, risk: {HC: 0, HS: 7, HRW: 0}}
    h_approachWeldSpot: {prod: h, prod_guard: "mntDone=0", risk: {HC: 7, HS: 4, HRW: 0}}
    h_exitPlant: {prod: none, risk: {HC: 2, HS: 2, HRW: 0}}
  # Scaling of each factor's risk in the overall risk objective (Formula 6).
  risk_scaling: {HC: 10, HRW: 1, HS: 1}
  # Duration of a controller step, for the controller up-time reward.
  controller_step: 1

# The controller's interface to the cell (paper Sec. 6.2).
interface:
  monitored: [ract, wact, safmod, rloc, lgtBar, rngDet, notif, notif_leaveWrkb]
  controlled: [ract, wact, safmod, notif, notif_leaveWrkb]
  # What stands in for each causal factor at run time, where the controller
  # cannot see the ground truth (the operator's location).
  sensor_predicates:
    hST_HOinSGA: "rngDet!=far"
    hST_HOatShTbl: "lgtBar=1"
  # Where each variable is read (channel, message) and commanded; "select" names the
  # message constants that pick the variable out of a shared message type.  Topics
  # and ROS types of the channels are in config/interface.yaml.
  channels:
    rngDet: {channel: distanceStatus, message: DistanceMeasurement}
    lgtBar: {channel: lightTriggerStatusChannel, message: LightGateTrigger}
    wact: {channel: welderStatusChannel, message: ActivityStatus, command_channel: welderModeRequestChannel, command_message: WelderModeRequest}
    ract: {channel: robotStatusChannel, message: ActivityStatus, command_channel: robotModeRequestChannel, command_message: RobotModeRequest}
    rloc: {channel: robotLocationChannel, message: RegionEvent}
    safmod: {channel: safetyModeStatusChannel, message: SafetyModeRequest, command_channel: safetyModeRequestChannel, command_message: SafetyModeRequest}
    notif: {channel: operatorFeedbackChannel, message: OperatorNotification, select: {channel: CELL}, command_channel: operatorInteractionChannel, command_message: OperatorNotification}
    notif_leaveWrkb: {channel: operatorWorkbenchFeedbackChannel, message: OperatorNotification, select: {channel: WORKBENCH}, command_channel: operatorWorkbenchInteractionChannel, command_message: OperatorNotification}
