# Table 4, increment 03: 02 plus welding sparks injuring the operator (WS),
# an accident in its own right: its occurrence ends the cycle.  It needs the
# operator close to the welder or in the safeguarded area.
format: cobot-concurrent-risk-model
version: 1
extends: ../02/risk-model.yaml
name: increment-03
process: process.yaml

detectors:
  WSdet: {description: image processing, guard: "hACT_WELDING"}

options:
  WSmit:
    event: WSstop
    target: {activity: idle, safety_mode: srmst}
    disruption: 5
    effort: 1
  WSres:  # an accident is never resumed from; declared for completeness
    event: WSres
    guard: "!hST_HOinSGA"
    target: {activity: welding, safety_mode: normal}
  WSall: {description: alleviation of the consequences (declared without effect on the plant)}

factors:
  - name: WS
    description: (W)elding (S)parks cause operator injuries
    mishap: true
    requires_n_of: {n: 1, of: [HC, HS]}
    relevant_in: [welding]
    guard: "hACT_WELDING"
    detector: WSdet
    mitigations: [WSmit]
    resumptions: [WSres]
    alleviations: [WSall]  # counts only in the controller's time
    escalation: {actions: [h_approachWeldSpot], probability: 0.01}
    severity: 5
