"""The controller core and the sensor watchdog on their own: no cell run, time passed in."""

from __future__ import annotations

from pathlib import Path

from cobot_safety.controller.baselines import AlwaysStop, NoController
from cobot_safety.controller.core import Controller, Move, Outcome
from cobot_safety.controller.layer import ALWAYS_STOP, NONE, load_policy
from cobot_safety.controller.supervisor import FailSafeSupervisor
from cobot_safety.controller.watchdog import SensorWatchdog
from cobot_safety.interface.convert import model_initial


def idle(cell, table) -> dict[str, int]:
    """The model's initial state with the welder reported idle, as the cell starts."""
    return {**model_initial(cell), "wact": table.encodings["wact"].index("idle")}


def test_react_takes_turns_until_one_changes_nothing(cell, table) -> None:
    controller = Controller(table, idle(cell, table))
    detected = {**controller.view, "rloc": table.encodings["rloc"].index("sharedTbl"), "lgtBar": 1}
    reaction = controller.react(detected)
    assert reaction.outcome is Outcome.SETTLED and all(isinstance(m, Move) for m in reaction.moves)
    assert [t["HRWp"] for t in reaction.trail][:3] == [1, 2, 3]
    assert controller.phases == reaction.trail[-1] and reaction.known_view == controller.view
    again = controller.react(controller.view)  # its own state is a fixpoint: one turn, no change
    assert again.outcome is Outcome.SETTLED and controller.phases == reaction.trail[-1]


def test_an_unknown_first_observation_is_reported_and_leaves_the_reported_phases(cell, table) -> None:
    controller = Controller(table, idle(cell, table))
    before = controller.phases
    odd = {**controller.view, "lgtBar": 1, "rngDet": table.encodings["rngDet"].index("near")}
    reaction = controller.react(odd)
    assert reaction.outcome is Outcome.UNKNOWN and reaction.unknown is not None and reaction.known_view is None
    assert controller.phases == before
    controller.overlook(odd)
    assert controller.view == odd


def test_the_watchdog_counts_from_the_first_time_it_hears_of() -> None:
    dog = SensorWatchdog(["b", "a", "a"], sensor_timeout=0.5)
    assert dog.sensors == ["a", "b"]
    dog.heard(["a"], 10.0)
    assert dog.check(10.5).lost == frozenset()  # exactly the timeout: not lost yet
    report = dog.check(10.6)
    assert report.lost == {"a", "b"} and report.events == (
        "sensor a silent for more than 0.5 s: counted as a detection",
        "sensor b silent for more than 0.5 s: counted as a detection")
    dog.heard(["b"], 10.7)
    assert dog.check(10.7).events == ("sensor b reports again",) and dog.lost == {"a"}


def test_the_controller_choice_is_read_once_into_a_policy(cell, shipped_table: Path) -> None:
    assert isinstance(load_policy(NONE, shipped_table, cell, 0.3).policy, NoController)
    assert isinstance(load_policy(ALWAYS_STOP, shipped_table, cell, 0.3).policy, AlwaysStop)
    chosen = load_policy(None, shipped_table, cell, 0.3)
    assert isinstance(chosen.policy, FailSafeSupervisor) and chosen.policy.settle_time == 0.3
    assert chosen.description == str(shipped_table) and chosen.table is not None and len(chosen.sha256 or "") == 64
