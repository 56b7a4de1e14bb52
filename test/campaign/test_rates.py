"""A campaign's event rates: per 1,000 tests, with the Wilson 95 % interval."""

from __future__ import annotations

import pytest

from cobot_safety.campaign.rates import Rate, event_rates, wilson
from cobot_safety.encodings import EventClass


@pytest.mark.parametrize(("k", "n", "lo", "hi"), [
    (1, 1000, 0.000177, 0.005643),  # the 1,000-test run's one incident
    (0, 1000, 0.0, 0.003827),  # none in 1,000 is not "never": below 3.8 per 1,000
    (5, 10, 0.236593, 0.763407),
    (10, 10, 0.722467, 1.0),
])
def test_the_wilson_interval_has_its_textbook_values(k, n, lo, hi) -> None:
    got = wilson(k, n)
    assert got == (pytest.approx(lo, abs=1e-6), pytest.approx(hi, abs=1e-6))


@pytest.mark.parametrize(("k", "n"), [(1, 0), (-1, 10), (11, 10)])
def test_a_proportion_that_is_none_is_refused(k, n) -> None:
    with pytest.raises(ValueError, match="expected 0 <= k <= n and n > 0"):
        wilson(k, n)


def test_rates_count_tests_with_events_and_the_events_and_leave_out_errors() -> None:
    def result(accidents, incidents, passive):
        return {"summary": {"accidents": [{}] * accidents, "incidents": [{}] * incidents, "passive_contacts": [{}] * passive}}

    results = [result(0, 2, 0), result(0, 1, 1), result(1, 0, 0), result(0, 0, 0), {"summary": None}, {}]
    rates = event_rates(results)
    assert rates[EventClass.INCIDENT] == Rate(events=3, tests_with=2, tests=4)
    assert rates[EventClass.ACCIDENT].per_1000 == 250.0 and rates[EventClass.PASSIVE].tests_with == 1
    assert rates[EventClass.INCIDENT].to_json()["interval_95"][0] > 0
