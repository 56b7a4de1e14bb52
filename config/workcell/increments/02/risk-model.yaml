# Table 4, increment 02: 01 plus the operator in the safeguarded area (HS).
# HC now requires HS (an operator at the weld spot is in the area), and HC's
# mitigation stands in the way of HS's.
format: cobot-concurrent-risk-model
version: 1
extends: ../01/risk-model.yaml
name: increment-02
process: process.yaml

detectors:
  HSdet: {description: range detector, guard: "hACT_WORKING & (rngDet=near | rngDet=close)"}

options:
  ssmon:
    description: speed and separation monitoring
    target: {safety_mode: ssmon}
    disruption: 9
    nuisance: 9
    effort: 8
  srmst:
    description: safety-rated monitored stop
    target: {safety_mode: srmst}
    disruption: 5
    nuisance: 9
    effort: 5
  stopped:
    description: protective emergency stop
    target: {safety_mode: stopped}
    disruption: 2
    nuisance: 6
    effort: 3
  HSres:
    guard: "!hST_HOinSGA"  # the operator has left the safeguarded area
    target: {safety_mode: normal}

factors:
  - name: HC
    escalation: {probability: 0.05}
    requires: [HS]
    mit_prevents_mit: [HS]
    resumption_risk_states: [{HS: act}]
  - name: HS
    description: (H)uman in (S)afeguarded area while robot working or welding
    relevant_in: [moving]
    guard: "hACT_WORKING & (hloc=inCell | hloc=atWeldSpot)"
    detector: HSdet
    mitigations: [ssmon, srmst, stopped]
    resumptions: [HSres]
    escalation: {actions: [h_approachWeldSpot, h_exitPlant], probability: 0.025}
    severity: 2
    resumption_risk_states: [{HC: inact}]
