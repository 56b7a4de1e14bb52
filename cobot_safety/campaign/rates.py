"""How often a campaign's tests had an accident, an incident or a passive contact: per 1,000 tests, with a 95 % interval.

A campaign's tests are independent draws of the same use case, so the number
of tests with an event of a class is binomial; its rate is given with the
Wilson score interval, which stays inside [0, 1] and is not empty when no
test had one (0 of 1,000 is "below 3.8 per 1,000", not "never").  The events
themselves are counted too: one test may have several.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from cobot_safety.encodings import EventClass
from cobot_safety.verify.trace import COUNTERS

Z95 = 1.959963984540054  # the standard normal's 97.5 % quantile
PER = 1000  # rates are given per this many tests
# the RunSummary figure that lists each class's events: named as the trace's counters (test_encodings checks
# that RunSummary has each)
FIGURE = COUNTERS


def wilson(k: int, n: int, z: float = Z95) -> tuple[float, float]:
    """The Wilson score interval of a binomial proportion k of n (n > 0)."""
    if n <= 0 or not 0 <= k <= n:
        raise ValueError(f"a proportion: expected 0 <= k <= n and n > 0, found k = {k}, n = {n}")
    p, z2 = k / n, z * z
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = z * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    # at k = 0 (k = n) the bound is 0 (1) exactly; the formula gives it up to rounding
    return (0.0 if k == 0 else centre - half), (1.0 if k == n else centre + half)


@dataclass(frozen=True)
class Rate:
    """One class of events over a campaign's tests that ran (errors excluded: they have no bag to count)."""

    events: int
    tests_with: int
    tests: int

    @property
    def per_1000(self) -> float:
        return PER * self.tests_with / self.tests if self.tests else 0.0

    @property
    def interval(self) -> tuple[float, float]:
        """The 95 % interval of the rate, per 1,000 tests."""
        if not self.tests:
            return 0.0, float(PER)
        lo, hi = wilson(self.tests_with, self.tests)
        return PER * lo, PER * hi

    def to_json(self) -> dict[str, Any]:
        lo, hi = self.interval
        return {"events": self.events, "tests_with": self.tests_with, "tests": self.tests,
                "per_1000_tests": round(self.per_1000, 3), "interval_95": [round(lo, 3), round(hi, 3)]}

    def text(self) -> str:
        lo, hi = self.interval
        return (f"{self.events} in {self.tests_with} of {self.tests} tests: {self.per_1000:.1f} per 1,000 tests "
                f"(95 % interval {lo:.1f} to {hi:.1f})")


def event_rates(results: Iterable[dict[str, Any]]) -> dict[EventClass, Rate]:
    """Each class's rate over the results whose run summary counted events."""
    counted = [r["summary"] for r in results if (r.get("summary") or {}).get(FIGURE[EventClass.ACCIDENT]) is not None]
    out = {}
    for which, key in FIGURE.items():
        lists = [s.get(key) or [] for s in counted]
        out[which] = Rate(sum(len(e) for e in lists), sum(bool(e) for e in lists), len(counted))
    return out
