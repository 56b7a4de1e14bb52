# The welding cell as concurrent plant modules (Table 4 increments 01 and 04-07;
# 02 and 03 change the notifications and the operator's exit, see ../02).
# Translated from the authors' process template of the YAP case study: the
# modules synchronise on shared actions; the generator adds the actors'
# activity variables (ract, wact, hact), their part in the controller's
# activity switches, and the controller module safetyCtr.
format: cobot-concurrent-process-model
version: 1

# Named constants, encoded 0, 1, ... in this order.
enums:
  location: [atTable, sharedTbl, inCell, atWeldSpot]
  support: [empty, left, right, both]  # the workpiece support
  range: [far, near, close]  # the range finder
  notification: [ok, leaveArea, resetCtr]

formulas:
  req_enterCell: "true"  # the cell needs maintenance (always, in these increments)
  prm_enterCell: "!hACT_WORKING"  # entering the cell is permitted

modules:
  - name: robotArm
    variables:
      reffocc: {type: bool, init: false}  # the effector holds a workpiece
      wpfin: {type: bool, init: false}  # the workpiece is welded
      rloc: {type: location, init: inCell}
    commands:
      - {action: h_start, guard: "!CYCLEEND & safmod!=stopped & ract=off", updates: {ract: exchWrkp}}
      # exchange the workpiece
      - action: r_moveToTable
        guard: "!CYCLEEND & (safmod=normal|safmod=ssmon|safmod=pflim) & ract=exchWrkp & !(rloc=sharedTbl) & ((wps!=right&reffocc)|wps=left&!reffocc)"
        updates: {rloc: sharedTbl}
      - action: r_grabLeftWorkpiece
        guard: "!CYCLEEND & (safmod=normal|safmod=ssmon|safmod=pflim|safmod=hguid) & ract=exchWrkp & rloc=sharedTbl & !reffocc & wps=left"
        updates: {reffocc: true, wpfin: false}
      - action: r_placeWorkpieceRight
        guard: "!CYCLEEND & (safmod=normal|safmod=ssmon|safmod=pflim|safmod=hguid) & ract=exchWrkp & rloc=sharedTbl & reffocc & wpfin"
        updates: {reffocc: false}
      # welding
      - action: r_moveToWelder
        guard: "!CYCLEEND & (safmod=normal|safmod=ssmon|safmod=pflim) & ract=exchWrkp & reffocc & !wpfin"
        updates: {ract: welding, rloc: atWeldSpot}
      - action: rw_weldStep
        guard: "!CYCLEEND & (safmod=normal|safmod=ssmon|safmod=pflim) & ract=welding & !wpfin"
        updates: {wpfin: true}
      - action: rw_leaveWelder
        guard: "!CYCLEEND & (safmod=normal|safmod=ssmon|safmod=pflim) & ract=welding & wps!=both & wpfin"
        updates: {ract: exchWrkp, rloc: inCell}

  - name: weldingMachine
    commands:
      - {action: h_start, guard: "!CYCLEEND & safmod!=stopped & wact=off & !wpfin", updates: {wact: idle}}
      - {action: rw_weldStep, guard: "!CYCLEEND & (safmod=normal|safmod=ssmon) & (wact=idle|wact=welding)", updates: {wact: welding}}
      # as in the template: & binds before |, so an idle welder can always leave
      - {action: rw_leaveWelder, guard: "!CYCLEEND & wact=welding | wact=idle", updates: {wact: idle}}

  - name: humanOp
    variables:
      hloc: {type: location, init: atTable}
      mntDone: {type: bool, init: false}  # maintenance at the weld spot done
      dntFlg_enterCell: {type: bool, init: false}  # deontic flag: the operator has decided to enter
      dntFlg_exitPlant: {type: bool, init: false}  # deontic flag: the operator has decided to leave
    commands:
      - {action: h_start, guard: "!CYCLEEND & !CE", updates: {hact: idle}}
      - {action: p_final, guard: "CYCLEEND", updates: {hact: off}}
      # exchange the workpiece
      - action: h_placeWorkpieceLeft
        guard: "!CYCLEEND & (hact=idle|hact=exchWrkp) & hloc=atTable & wps=empty & !reffocc & !wpfin"
        updates: {hact: exchWrkp, hloc: sharedTbl}
      - {action: h_withDrawArm, guard: "!CYCLEEND & hloc=sharedTbl", updates: {hact: idle, hloc: atTable}}
      - action: h_grabRightWorkpiece
        guard: "!CYCLEEND & (hact=idle|hact=exchWrkp) & (hloc=atTable|hloc=sharedTbl) & wps=right"
        updates: {hact: idle, hloc: atTable}
      # maintain the plant: the decision to enter is likelier when entering is permitted and required
      - action: hi_mayEnterCell
        guard: "!dntFlg_enterCell & !mntDone & !CYCLEEND & wps!=empty & hact=idle & (hloc!=inCell & hloc!=atWeldSpot) & !wpfin"
        updates:
          - {probability: "(prm_enterCell&req_enterCell)?0.9:0.2", set: {dntFlg_enterCell: true}}
          - {probability: "(prm_enterCell&req_enterCell)?0.1:0.8"}
      - action: h_enterCell
        guard: "dntFlg_enterCell & hact=idle & (hloc!=inCell & hloc!=atWeldSpot) & !wpfin"
        updates: {hloc: inCell}
      - action: h_approachWeldSpot
        guard: "!CYCLEEND & !mntDone & hact=idle & hloc=inCell"
        updates: {hloc: atWeldSpot, mntDone: true, dntFlg_enterCell: false}
      # leaving: likelier when the controller asks the operator to leave
      - action: hi_mayExitPlant
        guard: "!dntFlg_exitPlant & !CYCLEEND & (hloc=inCell | hloc=atWeldSpot)"
        updates:
          - {probability: "(notif=leaveArea)?0.9:0.6", set: {dntFlg_exitPlant: true}}
          - {probability: "(notif=leaveArea)?0.1:0.4"}
      - name: exitPlant
        action: h_exitPlant
        guard: "dntFlg_exitPlant & !CYCLEEND & hact!=off & (hloc=inCell | hloc=atWeldSpot) & (mntDone | notif=leaveArea)"
        updates: {hloc: atTable, dntFlg_enterCell: false, dntFlg_exitPlant: false}

  - name: sensorUnit  # observers: no physical effect, they follow the plant's actions
    variables:
      lgtBar: {type: bool, init: false}  # light curtain at the shared table
      rngDet: {type: range, init: far}  # range detector
    commands:
      - {action: h_placeWorkpieceLeft, guard: "true", updates: {lgtBar: true}}
      - {action: h_grabRightWorkpiece, guard: "true", updates: {lgtBar: false}}
      - {action: h_withDrawArm, guard: "true", updates: {lgtBar: false}}
      # the range detector misses an approach with probability 0.05
      - action: h_enterCell
        guard: "true"
        updates: [{probability: "0.95", set: {rngDet: near}}, {probability: "0.05"}]
      - action: h_approachWeldSpot
        guard: "true"
        updates: [{probability: "0.95", set: {rngDet: close}}, {probability: "0.05"}]
      - {action: h_exitPlant, guard: "hloc!=inCell | hloc!=atWeldSpot", updates: {rngDet: far}}

  - name: workpieceSupport
    variables:
      wps: {type: support, init: empty}
    commands:
      - {action: r_grabLeftWorkpiece, guard: "wps=left", updates: {wps: empty}}
      - {action: r_grabLeftWorkpiece, guard: "wps=both", updates: {wps: right}}
      - {action: r_placeWorkpieceRight, guard: "wps=empty", updates: {wps: right}}
      - {action: r_placeWorkpieceRight, guard: "wps=left", updates: {wps: both}}
      - {action: h_placeWorkpieceLeft, guard: "wps=empty", updates: {wps: left}}
      - {action: h_placeWorkpieceLeft, guard: "wps=right", updates: {wps: both}}
      - {action: h_grabRightWorkpiece, guard: "wps=right", updates: {wps: empty}}
      - {action: h_grabRightWorkpiece, guard: "wps=both", updates: {wps: right}}
