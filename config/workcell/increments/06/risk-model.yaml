# Table 4, increment 06: 05 plus the robot touching the operator (RT), an
# accident with no options of its own, possible only while the operator is
# exposed through HRW, HS or HC.  The risk states of 05 stay (RT inactive).
format: cobot-concurrent-risk-model
version: 1
extends: ../05/risk-model.yaml
name: increment-06
process: process.yaml

detectors:
  RTdet: {description: touch and image sensors, guard: "hACT_WORKING"}  # the tool ignores its prob=0.5

factors:
  - name: RT
    description: (R)obot arm (T)ouches the operator
    mishap: true
    requires_n_of: {n: 1, of: [HRW, HS, HC]}
    relevant_in: [exchWrkp]
    guard: "hACT_WORKING"
    detector: RTdet
    severity: 5
  - name: HC
    mit_prevents_mit: [HS, HW, HRW, RT]
