"""The deployed controller's layer around the policy table: turns, lost sensors, unknown observations, resets."""

from __future__ import annotations

from pathlib import Path

import pytest

from cobot_safety.controller.adapter import ALWAYS_STOP, NONE, SafetyAdapter
from cobot_safety.controller.core import Controller, Unknown
from cobot_safety.controller.table import PolicyTable
from cobot_safety.interface.convert import model_initial
from cobot_safety.model.cell import load_cell

CONFIG = Path(__file__).resolve().parents[2] / "config"
SENSORS = ["lgtBar", "rngDet"]


@pytest.fixture(scope="module")
def cell():
    return load_cell(CONFIG / "workcell" / "risk-model.yaml")


@pytest.fixture(scope="module")
def table():
    return PolicyTable.load(CONFIG / "controllers" / "default.json")


def v(table, **names) -> list[tuple[str, int]]:
    return [(k, table.encodings[k].index(x) if isinstance(x, str) else x) for k, x in names.items()]


def started(cell, table, policy=None, settle=1.0) -> SafetyAdapter:
    a = SafetyAdapter(cell, policy if policy is not None else table, sensor_timeout=0.5, settle_time=settle)
    a.initialise({**model_initial(cell), **dict(v(table, wact="idle"))})
    assert a.step(0.0, [], SENSORS, False).commands == []
    return a


def test_a_detection_runs_every_turn_of_the_mitigation_at_once(cell, table) -> None:
    a = started(cell, table)
    d = a.step(0.1, v(table, rloc="sharedTbl", lgtBar=1), SENSORS, False)
    assert ("safmod", table.encodings["safmod"].index("pflim")) in d.commands and ("notif_leaveWrkb", 1) in d.commands
    assert [t["HRWp"] for t in d.trail][:3] == [1, 2, 3]  # act, mit1, mit2: detection and mitigation in one step
    assert d.actions[0] == "si_HRWact" and a.failsafe is None


def test_a_silent_sensor_is_a_detection_and_holds_the_cell_until_reset(cell, table) -> None:
    a = started(cell, table)
    d = a.step(0.3, [], ["lgtBar"], False)
    assert d.commands == []
    d = a.step(0.6, [], ["lgtBar"], False)
    assert "sensor rngDet silent for more than 0.5 s: counted as a detection" in d.events
    assert d.commands == [("safmod", table.encodings["safmod"].index("stopped"))]
    assert a.view["rngDet"] == table.encodings["rngDet"].index("close")
    assert a.step(0.7, [], ["lgtBar"], True).commands == []  # reset refused: the scanner is still silent
    d = a.step(0.8, v(table, rngDet="far"), SENSORS, True)
    assert d.commands == [("safmod", 0), ("notif", 0), ("notif_leaveWrkb", 0)] and a.failsafe is None


def test_an_observation_the_table_lacks_is_a_protective_stop(cell, table) -> None:
    a = started(cell, table)
    changes = v(table, lgtBar=1, rngDet="near")  # two people: one at the bench, one in the cell
    probe = Controller(table, {**a.view, **dict(changes)})
    assert isinstance(probe.take_turn()[0], Unknown)
    d = a.step(0.1, changes, SENSORS, False)
    assert d.commands == [("safmod", table.encodings["safmod"].index("stopped"))] and a.unknowns == 1
    assert d.events[0].startswith("protective stop: an observation the policy table lacks: HCp=inact")
    assert a.step(0.2, [], SENSORS, True).commands == []  # not clear yet


def test_devices_get_time_to_report_an_atomic_action(cell, table) -> None:
    a = started(cell, table, settle=0.3)
    d = a.step(0.1, v(table, safmod="srmst"), SENSORS, False)  # no factor explains srmst: the model never sees it
    assert d.commands == [] and d.events[0].startswith("settles:")
    assert a.step(0.3, [], SENSORS, False).commands == []
    d = a.step(0.5, [], SENSORS, False)
    assert d.commands == [("safmod", table.encodings["safmod"].index("stopped"))]
    assert "did not settle on a known observation within 0.3 s" in d.events[0]


def test_a_person_passing_between_two_sensor_values_is_no_event(cell, table) -> None:
    a = started(cell, table)
    a.step(0.1, v(table, ract="welding", rloc="atWeldSpot"), SENSORS, False)
    a.step(0.2, v(table, wact="welding"), SENSORS, False)
    a.step(0.3, v(table, rngDet="near"), SENSORS, False)
    d = a.step(0.4, v(table, rngDet="close"), SENSORS, False)
    assert a.phases["HCp"] == table.encodings["HCp"].index("mit2") and d.commands
    d = a.step(0.5, v(table, rngDet="near"), SENSORS, False)  # leaving: the model jumps from close to far
    assert d.commands == [] and d.events[0].startswith("waits:") and a.failsafe is None
    d = a.step(0.6, v(table, rngDet="far"), SENSORS, False)
    assert a.failsafe is None and a.phases["HCp"] == 0 and d.commands


def test_no_controller_never_acts(cell, table) -> None:
    a = started(cell, table, policy=NONE)
    assert a.step(0.1, v(table, rloc="sharedTbl", lgtBar=1, rngDet="close"), SENSORS, False).commands == []
    assert set(a.phases.values()) == {0}


def test_always_stop_stops_on_any_trip_and_resumes_only_on_reset(cell, table) -> None:
    a = started(cell, table, policy=ALWAYS_STOP)
    d = a.step(0.1, v(table, lgtBar=1), SENSORS, False)
    assert d.commands == [("safmod", 5)] and a.phases["HRWp"] == 1
    a.step(0.2, v(table, safmod="stopped"), SENSORS, False)
    assert a.phases["HRWp"] == 4
    assert a.step(0.3, [], SENSORS, True).commands == []  # the arm is still across the bench
    d = a.step(0.4, v(table, lgtBar=0), SENSORS, True)
    assert d.commands == [("safmod", 0)] and set(a.phases.values()) == {0}
