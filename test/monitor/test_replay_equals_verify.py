"""The monitor's replay against the offline verifier, property by property: verdict, first violation, context.

The bags: the verifier's nominal story and every planted fault of its tests
(test/verify/test_planted_faults.py).  The twin's bags are compared in
test/monitor/test_monitor_run.py and, 100 at a time, in test/benchmarks/bench_monitor.py.
"""

from __future__ import annotations

import pytest
from verify.test_planted_faults import FAULTS

from cobot_safety.encodings import AccidentKind, SafetyMode
from cobot_safety.monitor.replay import replay
from cobot_safety.verify.run import verify


def _same(bag, plan) -> None:
    offline, (online, _) = verify(bag, plan), replay(bag, plan)
    assert [v.to_json() for v in online.verdicts] == [v.to_json() for v in offline.verdicts]
    assert (online.verdict, online.change_points, online.signals) == (offline.verdict, offline.change_points,
                                                                      offline.signals)


def test_the_nominal_story_replays_as_it_verifies(story_bag, shipped) -> None:
    _same(story_bag(), shipped)


@pytest.mark.parametrize("fault", FAULTS)
def test_every_planted_fault_replays_as_it_verifies(fault, story_bag, shipped) -> None:
    change, expected = FAULTS[fault]
    bag = story_bag(**change)
    _same(bag, shipped)
    online, _ = replay(bag, shipped)
    assert {v.name for v in online.verdicts if v.verdict != "PASS"} == set(expected)


def test_a_fail_is_known_once_its_window_is_closed_not_at_the_end(story_bag, shipped) -> None:
    """Online means before the end: a bounded property is decided a window (plus two steps) after its key."""
    _, monitor = replay(story_bag(detect_at=None), shipped)
    known = {p.online.prop.name: p.status for p in monitor.properties if p.status.state == "FAIL"}
    assert known["hrw_detected"].first_violation == pytest.approx(3.0)
    assert 3.5 < known["hrw_detected"].known_at <= 3.5 + 0.1  # d = 0.5 s; the story's sensors report every 0.1 s
    assert known["hrw_belief"].known_at < 8.5  # the bag's end


def test_an_accident_is_known_at_its_message(story_bag, shipped) -> None:
    _, monitor = replay(story_bag(accident_at=4.0), shipped)
    status = next(p.status for p in monitor.properties if p.online.prop.name == "no_accident")
    assert status.state == "FAIL" and status.first_violation == pytest.approx(4.0)
    assert status.known_at == pytest.approx(4.0, abs=0.11)  # at the next message after it (sensors: 0.1 s)


@pytest.mark.parametrize(("kind", "speed", "mode", "failed"), [
    (AccidentKind.RT, 0.23, SafetyMode.PFLIM, {"no_active_contact"}),  # an incident: counted, the stream passes
    (AccidentKind.RC, 0.5, SafetyMode.PFLIM, {"no_accident"}),  # faster than pflim's 0.25 m/s: an accident
    (AccidentKind.RT, 0.0, SafetyMode.STOPPED, set()),  # a passive contact, as a bag before PC reports one
])
def test_each_class_of_contact_is_judged_online_as_offline(kind, speed, mode, failed, story_bag, shipped) -> None:
    bag = story_bag(accident_at=4.0, accident_kind=kind, accident_speed=speed, accident_mode=mode)
    _same(bag, shipped)
    online, monitor = replay(bag, shipped)
    assert {v.name for v in online.verdicts if v.verdict != "PASS"} == failed
    assert online.verdict == ("FAIL" if "no_accident" in failed else "PASS")
    status = next(p.status for p in monitor.properties if p.online.prop.name == "no_active_contact")
    assert status.state == ("FAIL" if "no_active_contact" in failed else "HOLDING")
