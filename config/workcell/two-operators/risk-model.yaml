# Risk model of the welding work cell with two people (issue 19): the
# one-operator model (../risk-model.yaml) with a second person who can enter
# the cell, walk up to the spot welder and leave (process.yaml).
#
# Only what differs from the one-operator model is given here; the rest is
# inherited (see cobot_safety/model/extends.py for the merge rules).  Each
# factor's ground truth now holds for anyone: HS for whoever is in the
# safeguarded area, HC for whoever is at the weld spot.  HRW stays the first
# operator's (the second never reaches across the bench).  The dependencies
# that encoded "one person cannot be at the bench and at the welder at once"
# are lifted, so HRW can be active together with HS or HC.  MODEL.md lists the
# modelling decisions and what the model still assumes.
format: cobot-risk-model
version: 1
extends: ../risk-model.yaml
name: two_operators
process: process.yaml

predicates:
  # anyone in the safeguarded area (in the cell or at the weld spot)
  hST_HOinSGA: "hloc=inCell | hloc=atWeldSpot | hloc2=inCell | hloc2=atWeldSpot"
  hST_AnyoneAtWeldSpot: "hloc=atWeldSpot | hloc2=atWeldSpot"

factors:
  - name: HC
    # anyone at the weld spot while the cell works, not only while it welds: the second
    # person walks up at any time, and one who is at the weld spot when the robot brings
    # the part is in the sparks the moment the welder starts
    guard: "hSM_PERM & hACT_WORKING & hST_AnyoneAtWeldSpot"
    detector: {guard: "hSM_PERM & hACT_WORKING & rngDet=close"}
    mishap: {actions: [h2_leaveWeldSpot]}
  - name: HRW
    # relevant in every working activity: with two people the controller may
    # interleave HRW's handling with HS's, whose steps hand the turn to the cell,
    # and the robot may have left the bench before HRW's mitigation is through
    relevant_in: [moving]
    # lifted: with two people an arm on the bench says nothing about the welder
    prevents: []
    mit_prevents_mit: []
  - name: HS
    guard: "hSM_PERM & hACT_WORKING & hST_HOinSGA"
    mishap: {actions: [h2_walkInCell, h2_leaveWeldSpot]}

rewards:
  actions:
    # the first operator's walk into the cell is the second person's now (process.yaml);
    # the second person's steps are exposed as the first operator's were, and
    # produce nothing
    h_enterCell: null
    h_approachWeldSpot: null
    h_exitPlant: null
    h2_enterCell: {prod: none, risk: {HC: 0, HS: 7, HRW: 0}}
    h2_walkInCell: {prod: none, risk: {HC: 7, HS: 4, HRW: 0}}
    h2_leaveWeldSpot: {prod: none, risk: {HC: 2, HS: 2, HRW: 0}}
