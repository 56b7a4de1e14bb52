# Process model of the welding work cell with two people (issue 19).
#
# The one-operator process (../process.yaml) with a second person, who has a
# domain of its own (op2: it takes its turn after the first operator) and its
# own location hloc2.  It is no actor of the process: actors are what has an
# activity of the risk model, and the second person does none of the cell's
# activities (it only walks in and out).  The second person
# never works at the bench: from outside the cell (atTable stands for
# "outside the safeguarded area") it may enter the cell, walk up to the weld
# spot and leave, notified by the same cell alarm as the first operator.  The
# two sensors cannot tell the people apart: the range finder reports the
# nearest person (close if anyone is at the weld spot, near if anyone is in
# the cell), so every command that moves a person in or out of the cell
# updates rngDet from both locations.  MODEL.md lists the decisions.
format: cobot-process-model
version: 1
name: workcell

enums:
  LOC: [atTable, sharedTbl, inCell, atWeldSpot]
  RNGDET: [far, near, close]
  NOTIF: [ok, leaveArea, resetCtr]
  WPS: [empty, left, right, both]

# Design-space parameters: searched by the optimiser in the pDTMC setting.
parameters:
  alarmIntensity1:
    value: 0.5
    range: [0.05, 0.95]
    doc: loudness/brightness of the cell alarm (operator exits the plant)
  alarmIntensity2:
    value: 0.5
    range: [0.05, 0.95]
    doc: intensity of the workbench alarm (operator withdraws the arm)

# Uncontrollable parameters: what the controller has to be resilient against.
constants:
  T: {type: int, value: 50, range: [1, 100000], doc: model execution period (time bound of the rewards)}
  dpMaint: {type: int, value: 1, range: [0, 1], doc: include the cell maintenance task (the second person's visit)}
  pf_rngDetEnterCell: {value: 0, range: [0, 1], doc: the range finder misses the operator entering the cell}
  pf_rngDetApproachWeldspot: {value: 0, range: [0, 1], doc: the range finder misses the operator approaching the weld spot}
  pf_lgtBar: {value: 0, range: [0, 1], doc: the light barrier misses the operator's arm}
  pf_opGrabRightWorkpiece: {value: "1 * (1 - alarmIntensity2)", range: [0, 1], doc: operator grabs the workpiece although notified to leave}
  pf_opWithDrawArm: {value: "1 * (1 - alarmIntensity2)", range: [0, 1], doc: operator keeps the arm on the workbench although notified}
  pf_opEnterCell: {value: 0.5, range: [0, 1], doc: operator enters the cell while it is working}
  pf_opApproachWeldSpot: {value: "0.3 * (1 - alarmIntensity1)", range: [0, 1], doc: operator approaches the weld spot although notified to leave}
  pf_opExitPlant: {value: "0.3 * (1 - alarmIntensity1)", range: [0, 1], doc: operator stays in the cell although notified to leave}
  prOpIdle_ExitPlant: {value: 0.5, range: [0, 1], doc: operator not reacting when not stimulated}
  prOpIdle_WithDrawArm: {value: 0.5, range: [0, 1], doc: approximates human productivity}
  pr_op2EnterCell: {value: 0.2, range: [0, 1], doc: the second person enters the cell (per turn outside it)}
  pr_op2ApproachWeldSpot: {value: 0.6, range: [0, 1], doc: the second person in the cell walks up to the weld spot when not notified}
  pr_op2ExitCell: {value: 0.1, range: [0, 1], doc: the second person in the cell leaves when not notified}

# Turn order after the safety controller (turn 0): one domain per turn.
domains: [wc, op, op2]

actors:
  humanOp:
    domain: op
    activity_variable: hact
    initial_activity: off
  robotArm:
    domain: wc
    activity_variable: ract
    initial_activity: exchWrkp
    controllable: true
    valid_activities: [exchWrkp, welding, off]
  weldingMachine:
    domain: wc
    activity_variable: wact
    initial_activity: off
    controllable: true
    valid_activities: [welding, idle, off]

variables:
  rloc: {range: [0, 3], init: 2, enum: LOC, doc: robot location}
  hloc: {range: [0, 3], init: 0, enum: LOC, doc: operator location}
  reffocc: {range: [0, 1], init: 0, doc: end effector holds a workpiece}
  wps: {range: [0, 3], init: 0, enum: WPS, doc: workpiece support status}
  wpfin: {range: [0, 1], init: 0, doc: workpiece welded}
  mntDone: {range: [0, 1], init: 0, doc: maintenance task done}
  dntFlg: {range: [0, 2], init: 0, doc: "operator intent (0 none, 1 and 2 the two intended actions)"}
  hloc2: {range: [0, 3], init: 0, enum: LOC, doc: "second person's location (atTable: outside the cell; never sharedTbl)"}
  visited2: {range: [0, 1], init: 0, doc: "the second person has been in and left: one visit per cycle"}
  lgtBar: {range: [0, 1], init: 0, doc: light barrier broken}
  rngDet: {range: [0, 2], init: 0, enum: RNGDET, doc: range finder signal}
  notif: {range: [0, 2], init: 0, enum: NOTIF, doc: cell notification to the operator}
  notif_leaveWrkb: {range: [0, 1], init: 0, doc: workbench notification to the operator}

# Commands.  "turn" is the domain whose turn it is (sc: the controller's turn,
# used for the end of the cycle).  A branch ends the actor's turn unless
# "ends_turn: false" (a logical action, e.g. forming an intent).
commands:
  # ---- cycle control -------------------------------------------------------
  - action: h_start
    turn: op
    guard: "safmod!=stopped & wpfin=0 & hact=off & ract=exchWrkp & wact=off"
    do: {wact: idle, ract: exchWrkp, hact: idle}
  - action: p_final
    turn: sc
    guard: "CYCLEEND & !(ract=off & wact=off) & !CE & hFINAL_CUSTOM"
    do: {hact: off, ract: off, wact: off}

  # ---- robot arm -------------------------------------------------------------
  - action: wc_idle
    turn: wc
    doc: the work cell idles when none of its actions is enabled
    guard: >-
      !((safmod=normal|safmod=ssmon|safmod=pflim) & ract=exchWrkp & (rloc != sharedTbl) & (((wps!=right) & reffocc=1) | (wps=left & (reffocc=0))))
      & !((safmod=normal|safmod=ssmon|safmod=pflim|safmod=hguid) & ract=exchWrkp & rloc=sharedTbl & reffocc=0 & wps=left)
      & !((safmod=normal|safmod=ssmon|safmod=pflim|safmod=hguid) & ract=exchWrkp & rloc=sharedTbl & reffocc=1 & wpfin=1 & wps=empty)
      & !((safmod=normal|safmod=ssmon|safmod=pflim|safmod=hguid) & ract=exchWrkp & rloc=sharedTbl & reffocc=1 & wpfin=1 & wps=left)
      & !((safmod=normal|safmod=ssmon|safmod=pflim) & ract=exchWrkp & reffocc=1 & wpfin=0)
      & !((safmod=normal|safmod=ssmon) & ract=welding & (wact=idle|wact=welding) & wpfin=0)
      & !((safmod=normal|safmod=ssmon|safmod=pflim) & ract=welding & (wact=welding | wact=idle) & wps!=both & wpfin=1)
    do: {}
  - action: r_moveToTable
    turn: wc
    guard: "(safmod=normal|safmod=ssmon|safmod=pflim) & ract=exchWrkp & (rloc != sharedTbl) & (((wps!=right) & reffocc=1) | (wps=left & (reffocc=0)))"
    do: {rloc: sharedTbl}
  - action: r_grabLeftWorkpiece
    turn: wc
    guard: "(safmod=normal|safmod=ssmon|safmod=pflim|safmod=hguid) & ract=exchWrkp & rloc=sharedTbl & reffocc=0 & wps=left"
    do: {reffocc: 1, wpfin: 0, wps: empty}
  - action: r_placeWorkpieceRight
    turn: wc
    guard: "(safmod=normal|safmod=ssmon|safmod=pflim|safmod=hguid) & ract=exchWrkp & rloc=sharedTbl & reffocc=1 & wpfin=1 & wps=empty"
    do: {reffocc: 0, wps: right}
  - action: r_placeWorkpieceRight
    turn: wc
    guard: "(safmod=normal|safmod=ssmon|safmod=pflim|safmod=hguid) & ract=exchWrkp & rloc=sharedTbl & reffocc=1 & wpfin=1 & wps=left"
    do: {reffocc: 0, wps: both}
  - action: r_moveToWelder
    turn: wc
    guard: "(safmod=normal|safmod=ssmon|safmod=pflim) & ract=exchWrkp & reffocc=1 & wpfin=0"
    do: {ract: welding, rloc: atWeldSpot}

  # ---- robot arm and spot welder ---------------------------------------------
  - action: rw_weldStep
    turn: wc
    guard: "(safmod=normal|safmod=ssmon|safmod=pflim) & ract=welding & (wact=idle|wact=welding) & wpfin=0"
    do: {wpfin: 1, wact: welding}
  - action: rw_leaveWelder
    turn: wc
    guard: "(safmod=normal|safmod=ssmon|safmod=pflim) & ract=welding & (wact=welding | wact=idle) & wps!=both & wpfin=1"
    do: {ract: exchWrkp, rloc: inCell, wact: idle}

  # ---- operator ----------------------------------------------------------------
  - action: h_idle
    turn: op
    doc: the operator idles when no other intent applies, or while there is a hazard
    guard: >-
      !CE
      & !((hact=idle|hact=exchWrkp) & hloc=atTable & wps=empty & reffocc=0 & wpfin=0)
      & !(dntFlg=0 & hloc=sharedTbl)
      & !(dntFlg=1 & hloc=sharedTbl)
      & !(dntFlg=0 & (hloc=atTable|hloc=sharedTbl) & (hact=idle|hact=exchWrkp) & wps=right)
      & !(dntFlg=2 & (hloc=atTable|hloc=sharedTbl) & (hact=idle|hact=exchWrkp) & wps=right)
    do: {}
  # main work: placing the workpiece breaks the light barrier (sensor may fail)
  - action: h_placeWorkpieceLeft
    turn: op
    guard: "(hact=idle|hact=exchWrkp) & hloc=atTable & wps=empty & reffocc=0 & wpfin=0"
    branches:
      - prob: "1-pf_lgtBar"
        do: {hact: exchWrkp, hloc: sharedTbl, wps: left, lgtBar: 1}
      - prob: pf_lgtBar
        do: {hact: exchWrkp, hloc: sharedTbl, wps: left}
  # intent to withdraw the arm: depends on the workbench notification
  - action: hi_mayWithDrawArm
    turn: op
    guard: "dntFlg=0 & hloc=sharedTbl & !((hloc=atTable|hloc=sharedTbl) & (hact=idle|hact=exchWrkp) & wps=right)"
    branches:
      - prob: "notif_leaveWrkb=1?(1-pf_opWithDrawArm):(1-prOpIdle_WithDrawArm)"
        do: {dntFlg: 1}
        ends_turn: false
      - prob: "notif_leaveWrkb=1?pf_opWithDrawArm:prOpIdle_WithDrawArm"
        do: {}
  - action: h_withDrawArm
    turn: op
    guard: "dntFlg=1 & hloc=sharedTbl"
    do: {hact: idle, hloc: atTable, lgtBar: 0, dntFlg: 0}
  # intent to grab the finished workpiece (human error under notification)
  - action: hi_mayGrabRightWorkpiece
    turn: op
    guard: "dntFlg=0 & (hloc=atTable|hloc=sharedTbl) & (hact=idle|hact=exchWrkp) & wps=right & !(hloc=sharedTbl)"
    branches:
      - prob: "notif_leaveWrkb=1?pf_opGrabRightWorkpiece:(rloc=sharedTbl?0.5:1)"
        do: {dntFlg: 2}
        ends_turn: false
      - prob: "notif_leaveWrkb=1?(1-pf_opGrabRightWorkpiece):(rloc=sharedTbl?0.5:0)"
        do: {}
  # grabbing the workpiece is HRW-accident prone
  - action: h_grabRightWorkpiece
    turn: op
    guard: "dntFlg=2 & (hloc=atTable|hloc=sharedTbl) & (hact=idle|hact=exchWrkp) & wps=right"
    branches:
      - prob: "(HRWp!=mis & (CE_HRW|RCE_HRW))?prMisHRW:0"
        do: {HRWp: mis, hact: idle, hloc: atTable, wps: empty, lgtBar: 0}
      - prob: "(HRWp!=mis & (CE_HRW|RCE_HRW))?(1-prMisHRW):1"
        do: {hact: idle, hloc: atTable, wps: empty, lgtBar: 0, dntFlg: 0}
  - action: hi_mayWithdrawOrGrab
    turn: op
    guard: "dntFlg=0 & (hloc=atTable|hloc=sharedTbl) & (hact=idle|hact=exchWrkp) & wps=right & (hloc=sharedTbl)"
    branches:
      - prob: "notif_leaveWrkb=1?pf_opGrabRightWorkpiece * pf_opWithDrawArm:(rloc=sharedTbl?0.3:0.3)"
        do: {dntFlg: 2}
        ends_turn: false
      - prob: "notif_leaveWrkb=1?(1-pf_opGrabRightWorkpiece) * (1-pf_opWithDrawArm):(rloc=sharedTbl?0.3:0.3)"
        do: {dntFlg: 1}
        ends_turn: false
      - prob: "notif_leaveWrkb=1?1-(pf_opGrabRightWorkpiece * pf_opWithDrawArm + (1-pf_opGrabRightWorkpiece) * (1-pf_opWithDrawArm)):(rloc=sharedTbl?0.4:0.4)"
        do: {}
  # ---- second person -------------------------------------------------------------
  # The second person forms no intents of its own: each turn it moves or stays, with
  # the probabilities below, in one step (a smaller state space than the first
  # operator's intent steps; escalation is judged by the first operator's intent).
  # Outside the cell: enter, or stay; after one visit the second person stays out.
  - action: h2_idle
    turn: op2
    guard: "hloc2=atTable & visited2=1"
    do: {}
  - action: h2_enterCell
    turn: op2
    guard: "dpMaint=1 & hloc2=atTable & visited2=0"
    branches:
      - prob: "pr_op2EnterCell * (1-pf_rngDetEnterCell)"
        do: {hloc2: inCell, rngDet: "rngDet=close?close:near"}
      - prob: "pr_op2EnterCell * pf_rngDetEnterCell"
        do: {hloc2: inCell}
      - prob: "1-pr_op2EnterCell"
        do: {}
  # in the cell: walk up to the weld spot, leave, or stay (the cell alarm asks to leave);
  # approaching the weld spot is HS-accident prone, for anyone; the range finder may fail
  - action: h2_walkInCell
    turn: op2
    guard: "hloc2=inCell"
    branches:
      - prob: "(notif=leaveArea?pf_opApproachWeldSpot:pr_op2ApproachWeldSpot) * ((HSp!=mis & (CE_HS|RCE_HS))?prMisHS:0) * (1-pf_rngDetApproachWeldspot)"
        do: {HSp: mis, hloc2: atWeldSpot, mntDone: 1, rngDet: close}
      - prob: "(notif=leaveArea?pf_opApproachWeldSpot:pr_op2ApproachWeldSpot) * ((HSp!=mis & (CE_HS|RCE_HS))?prMisHS:0) * pf_rngDetApproachWeldspot"
        do: {HSp: mis, hloc2: atWeldSpot, mntDone: 1}
      - prob: "(notif=leaveArea?pf_opApproachWeldSpot:pr_op2ApproachWeldSpot) * ((HSp!=mis & (CE_HS|RCE_HS))?(1-prMisHS):1) * (1-pf_rngDetApproachWeldspot)"
        do: {hloc2: atWeldSpot, mntDone: 1, rngDet: close}
      - prob: "(notif=leaveArea?pf_opApproachWeldSpot:pr_op2ApproachWeldSpot) * ((HSp!=mis & (CE_HS|RCE_HS))?(1-prMisHS):1) * pf_rngDetApproachWeldspot"
        do: {hloc2: atWeldSpot, mntDone: 1}
      - prob: "(notif=leaveArea?1-pf_opExitPlant:pr_op2ExitCell)"
        do: {hloc2: atTable, visited2: 1, rngDet: "hloc=atWeldSpot?close:(hloc=inCell?near:far)"}
      - prob: "1-(notif=leaveArea?pf_opApproachWeldSpot:pr_op2ApproachWeldSpot)-(notif=leaveArea?1-pf_opExitPlant:pr_op2ExitCell)"
        do: {}
  # at the weld spot: walk back into the cell (the only way out is the gate), or stay
  - action: h2_leaveWeldSpot
    turn: op2
    guard: "hloc2=atWeldSpot"
    branches:
      - prob: "notif=leaveArea?(1-pf_opExitPlant):(1-prOpIdle_ExitPlant)"
        do: {hloc2: inCell, rngDet: "hloc=atWeldSpot?close:near"}
      - prob: "notif=leaveArea?pf_opExitPlant:prOpIdle_ExitPlant"
        do: {}
