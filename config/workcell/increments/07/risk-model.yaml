# Table 4, increment 07: 06 plus the robot harshly colliding with the
# operator (RC), the accident that a touch (RT) leads to.  RT becomes a
# latent cause without detector, and HS now excludes HW, which removes the
# risk states with both present.
format: cobot-concurrent-risk-model
version: 1
extends: ../06/risk-model.yaml
name: increment-07
process: process.yaml

activities:  # more edges, no more reachable activities
  - {name: off, successors: [idle, exchWrkp, welding]}
  - {name: idle, successors: [welding, off, exchWrkp]}
  - {name: exchWrkp, successors: [welding, off, idle]}
  - {name: welding, successors: [exchWrkp, off, idle]}

detectors:
  RCdet: {description: touch and vibration sensor, guard: "hACT_WORKING"}

factors:
  - name: RC
    description: (R)obot arm harshly (C)ollides with operator
    mishap: true
    requires_n_of: {n: 1, of: [HRW, HS, HC]}
    requires: [RT]
    excludes: [RT]
    prevents: [RT]
    prevents_mit: [RT]
    relevant_in: [exchWrkp]
    guard: "hACT_WORKING & (hST_HOinSGA | hloc=sharedTbl)"
    detector: RCdet
    severity: 10  # the tool also gives prob=0.01, which nothing uses (RC names no escalation actions)
  - name: RT
    mishap: false
    detector: null
    guard: "hACT_WORKING & (hST_HOinSGA | hloc=sharedTbl)"
    severity: 1
    mit_prevents_mit: [RC]
  - name: HC
    mit_prevents_mit: [HS, HW, HRW, RT, RC]
    resumption_risk_states: [{HS: act, HW: inact, RT: [inact, act, mitigated]}]
  - name: HS
    excludes: [HW]
    resumption_risk_states: [{HRW: [inact, act, mitigated], HW: inact, RT: [inact, act, mitigated]}]
  - name: HRW
    resumption_risk_states:
      - {HS: inact, HW: [inact, act, mitigated], RT: [inact, act, mitigated]}
      - {HS: [act, mitigated], HW: inact, RT: [inact, act, mitigated]}
  - name: HW
    resumption_risk_states: [{HRW: [inact, mitigated], HS: inact, RT: [inact, act, mitigated]}]
