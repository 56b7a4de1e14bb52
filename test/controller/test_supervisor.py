"""The deployed safety layer: turns, lost sensors, unknown observations, resets, and the two baselines."""

from __future__ import annotations

from cobot_safety.controller.baselines import AlwaysStop, NoController
from cobot_safety.controller.core import Controller, Unknown
from cobot_safety.controller.layer import Arrivals, SafetyLayer
from cobot_safety.controller.policy import Response
from cobot_safety.controller.supervisor import FailSafeSupervisor
from cobot_safety.interface.convert import model_initial

SENSORS = ["lgtBar", "rngDet"]




def v(table, **names) -> list[tuple[str, int]]:
    return [(k, table.encodings[k].index(x) if isinstance(x, str) else x) for k, x in names.items()]


def started(cell, table, policy=None, settle=1.0) -> SafetyLayer:
    a = SafetyLayer(cell, policy if policy is not None else FailSafeSupervisor(cell, table, settle), sensor_timeout=0.5)
    a.start({**model_initial(cell), **dict(v(table, wact="idle"))})
    assert respond(a, 0.0, [], SENSORS, False).commands == []
    return a


def respond(layer: SafetyLayer, now: float, changes, heard, reset: bool) -> Response:
    return layer.respond(Arrivals(changes, heard, reset), now)


def test_a_detection_runs_every_turn_of_the_mitigation_at_once(cell, table) -> None:
    a = started(cell, table)
    d = respond(a, 0.1, v(table, rloc="sharedTbl", lgtBar=1), SENSORS, False)
    assert ("safmod", table.encodings["safmod"].index("pflim")) in d.commands and ("notif_leaveWrkb", 1) in d.commands
    assert [t["HRWp"] for t in d.trail][:3] == [1, 2, 3]  # act, mit1, mit2: detection and mitigation in one step
    assert d.actions[0] == "si_HRWact" and a.policy.failsafe is None


def test_a_silent_sensor_is_a_detection_and_holds_the_cell_until_reset(cell, table) -> None:
    a = started(cell, table)
    d = respond(a, 0.3, [], ["lgtBar"], False)
    assert d.commands == []
    d = respond(a, 0.6, [], ["lgtBar"], False)
    assert "sensor rngDet silent for more than 0.5 s: counted as a detection" in d.events
    assert d.commands == [("safmod", table.encodings["safmod"].index("stopped"))]
    assert a.policy.view["rngDet"] == table.encodings["rngDet"].index("close")
    assert respond(a, 0.7, [], ["lgtBar"], True).commands == []  # reset refused: the scanner is still silent
    d = respond(a, 0.8, v(table, rngDet="far"), SENSORS, True)
    assert d.commands == [("safmod", 0), ("notif", 0), ("notif_leaveWrkb", 0)] and a.policy.failsafe is None


def test_an_observation_the_table_lacks_is_a_protective_stop(cell, table) -> None:
    a = started(cell, table)
    changes = v(table, lgtBar=1, rngDet="near")  # two people: one at the bench, one in the cell
    probe = Controller(table, {**a.policy.view, **dict(changes)})
    assert isinstance(probe.take_turn()[0], Unknown)
    d = respond(a, 0.1, changes, SENSORS, False)
    assert d.commands == [("safmod", table.encodings["safmod"].index("stopped"))] and a.policy.unknowns == 1
    assert d.events[0].startswith("protective stop: an observation the policy table lacks: HCp=inact")
    assert respond(a, 0.2, [], SENSORS, True).commands == []  # not clear yet


def test_devices_get_time_to_report_an_atomic_action(cell, table) -> None:
    a = started(cell, table, settle=0.3)
    d = respond(a, 0.1, v(table, safmod="srmst"), SENSORS, False)  # no factor explains srmst: the model never sees it
    assert d.commands == [] and d.events[0].startswith("settles:")
    assert respond(a, 0.3, [], SENSORS, False).commands == []
    d = respond(a, 0.5, [], SENSORS, False)
    assert d.commands == [("safmod", table.encodings["safmod"].index("stopped"))]
    assert "did not settle on a known observation within 0.3 s" in d.events[0]


def test_a_person_passing_between_two_sensor_values_is_no_event(cell, table) -> None:
    a = started(cell, table)
    respond(a, 0.1, v(table, ract="welding", rloc="atWeldSpot"), SENSORS, False)
    respond(a, 0.2, v(table, wact="welding"), SENSORS, False)
    respond(a, 0.3, v(table, rngDet="near"), SENSORS, False)
    d = respond(a, 0.4, v(table, rngDet="close"), SENSORS, False)
    assert a.phases["HCp"] == table.encodings["HCp"].index("mit2") and d.commands
    d = respond(a, 0.5, v(table, rngDet="near"), SENSORS, False)  # leaving: the model jumps from close to far
    assert d.commands == [] and d.events[0].startswith("waits:") and a.policy.failsafe is None
    d = respond(a, 0.6, v(table, rngDet="far"), SENSORS, False)
    assert a.policy.failsafe is None and a.phases["HCp"] == 0 and d.commands


def test_no_controller_never_acts(cell, table) -> None:
    a = started(cell, table, policy=NoController(cell))
    assert respond(a, 0.1, v(table, rloc="sharedTbl", lgtBar=1, rngDet="close"), SENSORS, False).commands == []
    assert set(a.phases.values()) == {0}


def test_always_stop_stops_on_any_trip_and_resumes_only_on_reset(cell, table) -> None:
    a = started(cell, table, policy=AlwaysStop(cell))
    d = respond(a, 0.1, v(table, lgtBar=1), SENSORS, False)
    assert d.commands == [("safmod", 5)] and a.phases["HRWp"] == 1
    respond(a, 0.2, v(table, safmod="stopped"), SENSORS, False)
    assert a.phases["HRWp"] == 4
    assert respond(a, 0.3, [], SENSORS, True).commands == []  # the arm is still across the bench
    d = respond(a, 0.4, v(table, lgtBar=0), SENSORS, True)
    assert d.commands == [("safmod", 0)] and set(a.phases.values()) == {0}
