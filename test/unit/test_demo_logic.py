"""The demo's pure parts."""

from __future__ import annotations

import pytest

from cobot_safety.demo.logic import FARTHEST_M, NEAREST_M, approach_profile
from cobot_safety.encodings import DistanceClass, classify_distance


def test_profile_covers_every_distance_class_in_one_period() -> None:
    classes = {classify_distance(approach_profile(k, 60)) for k in range(60)}
    assert classes == set(DistanceClass)


def test_profile_stays_within_its_range() -> None:
    values = [approach_profile(k, 37) for k in range(200)]
    assert min(values) >= NEAREST_M and max(values) <= FARTHEST_M


def test_profile_refuses_degenerate_periods() -> None:
    with pytest.raises(ValueError, match="expected at least 2 ticks per period, found 1"):
        approach_profile(0, 1)
