# The situations of the misuse case MU: the paper's (situations.yaml) and what only two
# people make: someone at the bench while someone is in the cell or at the welder (the
# light barrier broken with the range finder near or close), and HRW active or being
# handled together with HS or HC.  A one-operator model reaches none of the new pairs, so
# against it they count as unreachable; the two-operator model reaches them.
format: cobot-situations
version: 1
groups:
  - name: walking to the welder
    pairs: [[wact, hloc], [wact, rngDet], [rloc, rngDet], [rloc, hloc], [ract, rngDet], [ract, hloc]]
    values: [notif, safmod, HCp, HSp]
  - name: reaching across the workbench
    pairs: [[wact, lgtBar], [rloc, lgtBar], [ract, lgtBar]]
    values: [notif_leaveWrkb, safmod, HRWp]
  - name: two people at once
    pairs: [[lgtBar, rngDet], [HRWp, HSp], [HRWp, HCp]]
