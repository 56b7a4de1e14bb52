"""Policy extraction where states the controller cannot tell apart differ in what it cannot see."""

from __future__ import annotations

from cobot_safety.synthesis.search.policy import _common_action

ORDER = {"a": 0, "b": 1, "c": 2}


def _state(**regret: float) -> list:
    return [(i, action, [(0, 1.0)], r) for i, (action, r) in enumerate(regret.items())]


def test_states_whose_first_optimal_action_agrees_keep_it() -> None:
    assert _common_action([_state(a=0.0, b=0.0), _state(a=0.0, b=0.3)], ORDER) == ("a", 0.0)


def test_an_action_optimal_in_every_state_wins_over_each_ones_first() -> None:
    # the first state alone would take a, the second c; b is optimal in both
    assert _common_action([_state(a=0.0, b=0.0, c=0.2), _state(a=0.4, b=0.0, c=0.0)], ORDER) == ("b", 0.0)


def test_without_one_the_least_regret_wins_and_is_reported() -> None:
    assert _common_action([_state(a=0.0, b=0.01), _state(a=0.3, b=0.0)], ORDER) == ("b", 0.01)


def test_regret_within_the_tolerance_counts_as_none() -> None:
    assert _common_action([_state(a=1e-12, b=0.0), _state(a=0.0, b=0.0)], ORDER) == ("a", 0.0)


def test_no_action_offered_in_every_state_is_a_conflict() -> None:
    assert _common_action([_state(a=0.0), _state(b=0.0)], ORDER) == (None, 0.0)
