"""Signals from a trace: the model's conditions over people and devices, liveness and request events."""

from __future__ import annotations

import pytest

from cobot_safety.encodings import Activity, Region, SafetyMode
from cobot_safety.verify.signals import PULSE, Signals, signal_name
from cobot_safety.verify.trace import Trace, requested


def trace(shipped, persons=None, reports=None, **values) -> Trace:
    from cobot_safety.interface.convert import model_initial

    initial = model_initial(shipped.cell)
    base = {v: [(0.0, initial[v])] for v in shipped.bindings}
    base.update({requested(v): [(0.0, initial[v])] for v in shipped.cell.risk.interface.controlled})
    base.update({f.phase: [(0.0, 0)] for f in shipped.cell.factors})
    base.update(accidents=[(0.0, 0)], cycle=[(0.0, 0)])
    base.update(values)
    return Trace("t", 10.0, base, persons or {}, reports or {s: [] for s in ("rngDet", "lgtBar")})


def test_names_are_lower_case_for_mtl() -> None:
    assert signal_name("HRW", "detected") == "hrw_detected"
    assert signal_name("notif_leaveWrkb", "complied") == "notif_leavewrkb_complied"


def test_the_truth_holds_if_it_holds_for_anyone(shipped) -> None:
    t = trace(shipped, persons={"a": [(0.0, int(Region.AT_TABLE))],
                                "b": [(1.0, int(Region.AT_TABLE)), (2.0, int(Region.SHARED_TBL)), (4.0, int(Region.AT_TABLE))]},
              ract=[(0.0, int(Activity.EXCH_WRKP))], rloc=[(0.0, int(Region.SHARED_TBL))],
              safmod=[(0.0, int(SafetyMode.NORMAL)), (3.0, int(SafetyMode.SRMST))])
    s = Signals(shipped.cell, t, {}, 0.5)
    # b at the shared table from 2 s; from 3 s the robot is in a safety-rated stop, so the hazard is gone
    assert s.get("hrw_true") == [(0.0, False), (2.0, True), (3.0, False)]


def test_a_sensor_is_alive_while_it_reports_within_the_bound(shipped) -> None:
    reports = [i / 10 for i in range(31)] + [4.0 + i / 10 for i in range(11)]
    s = Signals(shipped.cell, trace(shipped, reports={"rngDet": reports, "lgtBar": []}), {}, 0.5)
    assert s.get("rngdet_alive") == [(0.0, True), (pytest.approx(3.5), False), (4.0, True), (pytest.approx(5.5), False)]
    assert s.get("lgtbar_alive") == [(0.0, True), (0.5, False)]  # never reported: dead after the first bound


def test_a_request_is_an_instant_at_every_new_value(shipped) -> None:
    t = trace(shipped, **{requested("safmod"): [(0.0, 0), (3.0, int(SafetyMode.SRMST)), (5.0, int(SafetyMode.NORMAL))]})
    s = Signals(shipped.cell, t, {}, 0.5)
    assert s.get("safmod_requested") == [(0.0, False), (3.0, True), (3.0 + PULSE, False), (5.0, True), (5.0 + PULSE, False)]
    assert s.get("ract_requested") == [(0.0, False)]
