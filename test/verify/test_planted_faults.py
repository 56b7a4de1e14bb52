"""One planted fault per property kind: exactly that property fails, at the time the fault arose.

The nominal story passes every property, so each fault, once removed, passes too.
"""

from __future__ import annotations

import pytest

from cobot_safety.verify.run import verify

FAULTS = {
    # fault: (how the story changes, {property: (verdict, first violation)})
    "detection comes too late": ({"detect_at": 3.6}, {"hrw_detected": ("FAIL", 3.0)}),
    "detection never comes": ({"detect_at": None}, {"hrw_detected": ("FAIL", 3.0), "hrw_belief": ("FAIL", 3.3)}),
    "mitigation never happens": ({"mitigate_at": None}, {"hrw_mitigated": ("FAIL", 3.4)}),
    "never inactive again": ({"resume_at": None}, {"hrw_handled": ("FAIL", 5.1)}),
    "mishap phase": ({"mishap_at": 4.5}, {"hrw_no_mishap": ("FAIL", 4.5)}),
    "accident": ({"accident_at": 4.0}, {"no_accident": ("FAIL", 4.0)}),
    "mode request never complied with": ({"mode_complies": False}, {"mode_compliance": ("FAIL", 3.4)}),
    "lamp request never complied with": ({"lamp_complies": False}, {"notification_compliance": ("FAIL", 3.4)}),
    "light barrier falls silent": ({"light_barrier_until": 6.0}, {"sensors_alive": ("FAIL", 6.6)}),  # + alive_within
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
    assert result.verdict == ("FAIL" if any(v == "FAIL" for v, _ in expected.values()) else "INCONCLUSIVE")


def test_a_factor_property_names_its_factor_and_shows_the_signals_around_the_violation(story_bag, shipped) -> None:
    result = verify(story_bag(detect_at=3.6), shipped)
    v = next(v for v in result.verdicts if v.name == "hrw_detected")
    assert v.factor == "HRW"
    times = [row["t"] for row in v.context]
    assert 3.0 in times and times[0] < 3.0 < times[-1]
    at = next(row for row in v.context if row["t"] == 3.0)["signals"]
    assert at == {"hrw_detected": 1, "hrw_inactive": 1, "hrw_active": 0}
