# Table 4, increment 04: 03 plus the operator's arm and the robot on the
# shared workbench (HRW).  The workpiece exchange becomes reachable, the
# robot counts as working only in the normal safety mode, and the welding
# sparks get a risk weight per action.
format: cobot-concurrent-risk-model
version: 1
extends: ../03/risk-model.yaml
name: increment-04
process: process.yaml

activities:
  - {name: off, successors: [welding, idle]}
  - {name: welding, successors: [exchWrkp]}

predicates:
  hACT_WORKING: "(ract=exchWrkp | ract=welding | wact=welding) & safmod=normal"

actions:
  r_moveToTable: {risk: {HC: 5, WS: 5}}
  r_grabLeftWorkpiece: {risk: {HC: 0, WS: 1}}
  r_placeWorkpieceRight: {risk: {HC: 0, WS: 1}}
  r_moveToWelder: {risk: {HC: 5, WS: 5}}
  rw_weldStep: {risk: {HC: 10, WS: 10}}
  rw_leaveWelder: {risk: {HC: 5, WS: 5}}
  h_start: {risk: {HC: 0, WS: 0}}
  h_placeWorkpieceLeft: {risk: {HC: 0, WS: 0}}
  h_withDrawArm: {risk: {HC: 0, WS: 0}}
  h_grabRightWorkpiece: {risk: {HC: 0, WS: 0}}
  h_enterCell: {risk: {HC: 0, WS: 5}}
  h_approachWeldSpot: {risk: {HC: 7, WS: 7}}
  h_exitPlant: {risk: {HC: 0, WS: 0}}

detectors:
  HRWdet: {description: cell observation system, guard: "hACT_WORKING & rloc=sharedTbl & lgtBar=true"}

options:
  HRWmit:
    description: safety-rated monitored stop in the current activity
    update: {notif_leaveWrkb: true}  # ask the operator to leave the workbench
    target: {safety_mode: srmst}
    disruption: 5
    nuisance: 1
    effort: 0.5
  HRWres:
    guard: "hloc!=sharedTbl"  # the operator has left the workbench
    update: {notif_leaveWrkb: false}
    target: {safety_mode: normal}

factors:
  - name: WS
    alleviations: null  # no longer declared
  - name: HC
    prevents: [HRW]
    mit_prevents_mit: [HS, HRW]
  - name: HRW
    description: (H)uman arm and (R)obot on shared (W)orkbench
    relevant_in: [exchWrkp]
    guard: "hACT_WORKING & rloc=sharedTbl & hloc=sharedTbl"
    detector: HRWdet
    mitigations: [HRWmit]
    resumptions: [HRWres]
    escalation: {actions: [h_placeWorkpieceLeft, h_grabRightWorkpiece], probability: 0.01}
    severity: 3
    prevents: [HC]
    mit_prevents_mit: [HS, HC]
    resumption_risk_states: [{HS: [inact, act, mitigated]}]
  - name: HS
    resumption_risk_states: [{HRW: [inact, act, mitigated]}]
