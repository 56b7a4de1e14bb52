# Increments 02 and 03: the process of 01 with a fourth notification and an
# operator who may leave whenever a critical event is present.
format: cobot-concurrent-process-model
version: 1
extends: ../01/process.yaml

enums:
  notification: [ok, leaveArea, leaveWrkb, resetCtr]

modules:
  - name: humanOp
    commands:
      - name: exitPlant
        guard: "dntFlg_exitPlant & !CYCLEEND & hact!=off & (hloc=inCell | hloc=atWeldSpot) & (mntDone | CE)"
