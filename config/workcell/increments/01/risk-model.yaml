# Table 4, increment 01: the operator close to the active welder (HC), alone.
# Translated from the authors' YAP case study (hrc example of YAP 0.7.1);
# the controller is generated in the multi-event-concurrent design: every
# option is a nondeterministic choice of the MDP.  Increments 02-07 extend
# this file with what they add or change.
format: cobot-concurrent-risk-model
version: 1
name: increment-01
process: process.yaml

# The activity graph; an actor's activities are restricted to those reachable
# from start.  rank: the risk reduction of switching to off (first column of
# the risk gradient; the whole gradient is the pairwise difference of ranks).
start: off
activities:
  - {name: off, rank: 0, successors: [welding]}
  - {name: idle, rank: 1, successors: [exchWrkp]}
  - {name: exchWrkp, rank: 3, groups: [moving], successors: [welding, idle]}
  - {name: welding, rank: 5, groups: [moving]}

# Safety modes in ascending order of influence on productivity; rank as for activities, to normal.
safety_modes:
  - {name: normal, rank: 0}
  - {name: hguid, rank: -2}
  - {name: ssmon, rank: -1}
  - {name: pflim, rank: -2}
  - {name: srmst, rank: -3}
  - {name: stopped, rank: -4}

predicates:
  hACT_WORKING: "ract=exchWrkp | ract=welding | wact=welding"
  hST_HOatShTbl: "hloc=sharedTbl"
  hACT_WELDING: "ract=welding & wact=welding"
  hSM_PERM: "safmod=normal | safmod=srmst | safmod=hguid | safmod=ssmon | safmod=pflim"
  hFINAL_CUSTOM: "wpfin & wps=empty & !reffocc & mntDone"
  hST_HOinSGA: "hloc=inCell | hloc=atWeldSpot"

# The end of a production cycle.
final: hFINAL_CUSTOM

# Modules of the process that have an activity; agents switch activity when the controller asks.
actors:
  - {module: robotArm, kind: agent, activities: [exchWrkp, welding, off]}
  - {module: weldingMachine, kind: agent, activities: [welding, idle, off]}
  - {module: humanOp, kind: human}

# The controller's safety-related effectors.
controller_variables:
  notif: {type: notification, init: ok}
  notif_leaveWrkb: {type: bool, init: false}

# Weights (contribution to productivity) and durations of macro- and micro-steps.
reward_constants: {none: 0, vl: 1, l: 3, m: 5, h: 7, vh: 10, micro: 1, macro: 5}

# Per plant action: productivity, plant time, and the risk weight per factor.
actions:
  r_moveToTable: {prod: h, plant_time: 2*macro, risk: {HC: 5}}
  r_grabLeftWorkpiece: {prod: m, plant_time: macro, risk: {HC: 0}}
  r_placeWorkpieceRight: {prod: h, plant_time: macro, risk: {HC: 0}}
  r_moveToWelder: {prod: h, plant_time: 2*macro, risk: {HC: 5}}
  rw_weldStep: {prod: h, plant_time: 3*macro, risk: {HC: 10}}
  rw_leaveWelder: {prod: h, plant_time: macro, risk: {HC: 5}}
  h_start: {prod: l, plant_time: macro, risk: {HC: 0}}
  h_placeWorkpieceLeft: {prod: h, plant_time: 2*macro, risk: {HC: 0}}
  h_withDrawArm: {prod: l, plant_time: macro, risk: {HC: 0}}
  h_grabRightWorkpiece: {prod: h, plant_time: macro, risk: {HC: 0}}
  h_enterCell: {prod: none, plant_time: none, risk: {HC: 0}}
  h_approachWeldSpot: {prod: h, plant_time: 2*macro, risk: {HC: 7}}
  h_exitPlant: {guard: "notif=leaveArea", prod: none, plant_time: none, risk: {HC: 0}}

detectors:
  HCdet: {description: light barrier, guard: "hACT_WELDING & rngDet=close"}

# Mitigation and resumption options; disruption, nuisance, effort on a scale 0 (worst) .. 10 (best).
options:
  HCStOffVis:
    description: emergency stop of the cell, robot and welder off, visual notification
    event: stop
    update: {notif: leaveArea}
    target: {activity: off, safety_mode: stopped}
    disruption: 2
    nuisance: 5
    effort: 6
  HCSrmstIdleVis:
    description: safety-rated monitored stop of the robot, robot and welder idle, visual notification
    event: halt
    update: {notif: leaveArea}
    target: {activity: idle, safety_mode: srmst}
    disruption: 5
    nuisance: 4
    effort: 8
  HCStOffAud:
    description: emergency stop of the cell, robot and welder off, audio-visual notification
    event: stop2
    update: {notif: leaveArea}
    target: {activity: off, safety_mode: stopped}
    disruption: 3
    nuisance: 6
    effort: 5
  HCres:
    description: exchange the workpiece and start over
    event: resume
    guard: "!hST_HOinSGA"  # the hazard is gone
    update: {notif: ok}  # the safety function is switched off
    target: {activity: exchWrkp, safety_mode: normal}
    disruption: 2
    nuisance: 5
    effort: 1
  HCres2:
    description: continue welding if the workpiece is still unfinished
    event: resume2
    guard: "!hST_HOinSGA"
    update: {notif: ok}
    target: {activity: welding, safety_mode: normal}
    disruption: 7
    nuisance: 7
    effort: 7

factors:
  - name: HC
    description: (H)uman (C)lose to active welder and robot working
    relevant_in: [moving]
    guard: "hACT_WELDING & hloc=atWeldSpot"
    detector: HCdet
    mitigations: [HCStOffVis, HCSrmstIdleVis, HCStOffAud]
    resumptions: [HCres, HCres2]
    escalation: {actions: [h_exitPlant], probability: 0.1}  # mishap if unrecognised, or active and unmitigated
    severity: 5
    resumption_risk_states: [{}]  # no other factor
