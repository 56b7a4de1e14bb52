# The situations of the paper's campaigns (Sec. 6.3, after Alexander et al.):
# what the machines do, and where the robot is, while the operator reaches
# across the workbench or walks to the welder.  A campaign measures which of
# these value combinations its tests show, counting only those the model can
# reach.  Campaign files name this file in their "situations" field.
format: cobot-situations
version: 1
groups:
  - name: walking to the welder
    pairs: [[wact, hloc], [wact, rngDet], [rloc, rngDet], [rloc, hloc], [ract, rngDet], [ract, hloc]]
    values: [notif, safmod, HCp, HSp]
  - name: reaching across the workbench
    pairs: [[wact, lgtBar], [rloc, lgtBar], [ract, lgtBar]]
    values: [notif_leaveWrkb, safmod, HRWp]
