"""Test vectors: uniform waits with a fixed sum, inside their bounds, the same for the same seed."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from cobot_safety.campaign.vectors import draw


def test_every_vector_sums_to_the_total_within_its_bounds(campaign_u) -> None:
    vectors = draw(campaign_u, 200, seed=7)
    for v in vectors:
        assert sum(v.waits) == pytest.approx(campaign_u.total, abs=1e-6)
        assert all(lo - 1e-3 <= w <= hi + 1e-3 for w, lo, hi in zip(v.waits, campaign_u.lower, campaign_u.upper, strict=True))
    assert [v.index for v in vectors] == list(range(1, 201))
    assert len({v.seed for v in vectors}) == 200


def test_the_same_seed_gives_the_same_vectors_whatever_the_number_of_tests(campaign_u) -> None:
    assert draw(campaign_u, 5, seed=3) == draw(campaign_u, 12, seed=3)[:5]
    assert draw(campaign_u, 5, seed=3) != draw(campaign_u, 5, seed=4)


def test_the_waits_spread_over_the_whole_simplex(campaign_u) -> None:
    """Uniform on the simplex: each wait's mean is the total over four (the lower bound shifts one)."""
    waits = np.array([v.waits for v in draw(campaign_u, 2000, seed=1)])
    free = campaign_u.total - sum(campaign_u.lower)
    expected = np.array(campaign_u.lower) + free / len(campaign_u.wait_names)
    assert np.allclose(waits.mean(axis=0), expected, atol=0.25)
    assert waits.max(axis=0).min() > 0.8 * free  # every wait sometimes takes most of the total


def test_at_least_one_test(campaign_u) -> None:
    with pytest.raises(ValueError, match="--tests: expected at least 1, found 0"):
        draw(campaign_u, 0, seed=1)


def test_each_test_draws_its_variant_with_the_weights_and_the_waits_do_not_depend_on_them(campaign_u) -> None:
    vectors = draw(campaign_u, 2000, seed=1)
    for k, weight in enumerate(campaign_u.weights):
        assert sum(v.variant == k for v in vectors) / len(vectors) == pytest.approx(weight, abs=0.03)
    single = replace(campaign_u, scenarios=campaign_u.scenarios[:1], weights=(1.0,))
    assert [(v.seed, v.waits) for v in draw(single, 50, seed=1)] == [(v.seed, v.waits) for v in vectors[:50]]
    assert {v.variant for v in draw(single, 50, seed=1)} == {0}
