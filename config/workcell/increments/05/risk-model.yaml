# Table 4, increment 05: 04 plus the operator's arm on the shared workbench
# (HW), which HRW now requires.
format: cobot-concurrent-risk-model
version: 1
extends: ../04/risk-model.yaml
name: increment-05
process: process.yaml

detectors:
  HWdet: {description: light barrier, guard: "hACT_WORKING & lgtBar=true"}

options:
  HWmit:
    description: speed and separation monitoring (limits the robot)
    target: {safety_mode: ssmon}
    disruption: 1
    effort: 2
  HWres:
    guard: "hloc!=sharedTbl"
    target: {safety_mode: normal}

factors:
  - name: HW
    description: (H)uman (arm) on shared (W)orkbench
    relevant_in: [exchWrkp]
    guard: "hACT_WORKING & hloc=sharedTbl"
    detector: HWdet
    mitigations: [HWmit]
    resumptions: [HWres]
    severity: 1
    resumption_risk_states:
      - {HS: [inact, act, mitigated]}
      - {HRW: mitigated, HS: [inact, act, mitigated]}
      - {HC: [act, mitigated], HS: act}
  - name: HRW
    requires: [HW]
    resumption_risk_states: [{HS: [inact, act, mitigated], HW: [act, mitigated]}]
  - name: HC
    resumption_risk_states: [{HS: act, HW: [inact, act, mitigated]}]
  - name: HS
    resumption_risk_states:
      - {HW: [inact, act, mitigated]}
      - {HRW: [act, mitigated], HW: act}
      - {HRW: mitigated, HW: mitigated}
