"""One planted fault per property kind: exactly that property fails, at the time the fault arose.

The nominal story passes every property, so each fault, once removed, passes too.
"""

from __future__ import annotations

import pytest

from cobot_safety.encodings import AccidentKind, SafetyMode
from cobot_safety.verify.run import verify

INCIDENT_PROPERTIES = {"no_active_contact"}  # their FAIL is counted, not the bag's verdict

FAULTS = {
    # fault: (how the story changes, {property: (verdict, first violation)})
    "detection comes too late": ({"detect_at": 3.6}, {"hrw_detected": ("FAIL", 3.0)}),
    "detection never comes": ({"detect_at": None}, {"hrw_detected": ("FAIL", 3.0), "hrw_belief": ("FAIL", 3.3)}),
    "mitigation never happens": ({"mitigate_at": None}, {"hrw_mitigated": ("FAIL", 3.4)}),
    "never inactive again": ({"resume_at": None}, {"hrw_handled": ("FAIL", 5.1)}),
    "mishap phase": ({"mishap_at": 4.5}, {"hrw_no_mishap": ("FAIL", 4.5)}),
    "accident": ({"accident_at": 4.0}, {"no_accident": ("FAIL", 4.0)}),
    # test 216 of the 1,000-test run: a touch at 0.23 m/s in pflim (which tolerates 0.25 m/s)
    "incident": ({"accident_at": 4.0, "accident_kind": AccidentKind.RT, "accident_speed": 0.23,
                  "accident_mode": SafetyMode.PFLIM}, {"no_active_contact": ("FAIL", 4.0)}),
    "mode request never complied with": ({"mode_complies": False}, {"mode_compliance": ("FAIL", 3.4)}),
    "lamp request never complied with": ({"lamp_complies": False}, {"notification_compliance": ("FAIL", 3.4)}),
    "light barrier falls silent": ({"light_barrier_until": 6.0}, {"sensors_alive": ("FAIL", 6.6)}),  # + alive_within
    "the safety controller dies": ({"controller_until": 6.0}, {"controller_alive": ("FAIL", 6.6)}),
    "cycle never completes": ({"cycle_at": None}, {"cycle": ("INCONCLUSIVE", None)}),
}


def _not_passed(result) -> dict[str, tuple[str, float | None]]:
    return {v.name: (v.verdict, v.first_violation) for v in result.verdicts if v.verdict != "PASS"}


@pytest.mark.parametrize("storage", ["mcap", "sqlite3"])
def test_the_nominal_story_passes_every_property(story_bag, shipped, storage) -> None:
    result = verify(story_bag(storage=storage), shipped)
    assert result.verdict == "PASS" and _not_passed(result) == {}
    assert len(result.verdicts) == len(shipped.properties.properties) > 0


@pytest.mark.parametrize("fault", FAULTS)
def test_a_planted_fault_fails_exactly_its_property_at_its_time(fault, story_bag, shipped) -> None:
    change, expected = FAULTS[fault]
    result = verify(story_bag(**change), shipped)
    found = _not_passed(result)
    assert set(found) == set(expected), found
    for name, (verdict, at) in expected.items():
        assert found[name][0] == verdict
        assert found[name][1] == (pytest.approx(at, abs=1e-3) if at is not None else None)
    required = [v for name, (v, _) in expected.items() if name not in INCIDENT_PROPERTIES]
    assert result.verdict == ("FAIL" if "FAIL" in required else "INCONCLUSIVE" if required else "PASS")


@pytest.mark.parametrize(("kind", "mode"), [(AccidentKind.PC, SafetyMode.STOPPED),
                                            (AccidentKind.RT, SafetyMode.STOPPED),  # as a bag before PC reports one
                                            (AccidentKind.RT, SafetyMode.SRMST)])
def test_a_passive_contact_fails_nothing_and_is_counted_as_one(kind, mode, story_bag, shipped) -> None:
    """The live kill run's contact: the robot held its stop, the operator walked into it at 0.00 m/s."""
    result = verify(story_bag(accident_at=4.0, accident_kind=kind, accident_speed=0.0, accident_mode=mode), shipped)
    assert result.verdict == "PASS" and _not_passed(result) == {}
    assert [e["class"] for e in result.events] == ["passive"]


def test_an_old_rt_that_moved_in_a_stop_mode_is_still_an_incident(story_bag, shipped) -> None:
    result = verify(story_bag(accident_at=4.0, accident_kind=AccidentKind.RT, accident_speed=0.01,
                              accident_mode=SafetyMode.STOPPED), shipped)
    assert _not_passed(result) == {"no_active_contact": ("FAIL", pytest.approx(4.0, abs=1e-3))}
    assert result.verdict == "PASS" and [e["class"] for e in result.events] == ["incident"]


def test_a_factor_property_names_its_factor_and_shows_the_signals_around_the_violation(story_bag, shipped) -> None:
    result = verify(story_bag(detect_at=3.6), shipped)
    v = next(v for v in result.verdicts if v.name == "hrw_detected")
    assert v.factor == "HRW"
    times = [row["t"] for row in v.context]
    assert 3.0 in times and times[0] < 3.0 < times[-1]
    at = next(row for row in v.context if row["t"] == 3.0)["signals"]
    assert at == {"hrw_detected": 1, "hrw_inactive": 1, "hrw_active": 0}


def test_a_controller_that_starts_late_is_alive_from_its_first_risk_state(story_bag, shipped) -> None:
    """Its start-up (loading its table) is not its liveness; a sensor has the bound from the start."""
    result = verify(story_bag(controller_from=2.0), shipped)
    assert _not_passed(result) == {}
    late = verify(story_bag("late", controller_from=2.0, controller_until=4.0), shipped)
    assert _not_passed(late)["controller_alive"] == ("FAIL", pytest.approx(4.6, abs=1e-3))
