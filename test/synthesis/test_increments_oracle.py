"""Test oracle for Table 4: the project's seven increments against the MDPs YAP 0.7.1 generated.

The reference models live outside the project
(``../shared/reference/hrc-increments/generated/NN-mdp.pm``); these tests
skip when they are absent.  The reference is only read: Storm's parser needs
``!x=v`` written ``!(x=v)`` (:func:`storm_mdp.storm_readable`), nothing else
is changed.  The sizes alone are checked without the reference in
``test_increments.py``.
"""

from __future__ import annotations

import json
import re

import pytest
import stormpy

from cobot_safety.synthesis.storm import mdp as storm_mdp
from cobot_safety.synthesis.storm.engine import builder_options, model_file
from cobot_safety.synthesis.study import increments

from .increment_models import GENERATED, REFERENCE, figures, mdp, text

needs_reference = pytest.mark.skipif(
    not (GENERATED / "07-mdp.pm").exists(),
    reason=f"reference increments not found at {REFERENCE} (only in the development workspace)",
)
pytestmark = needs_reference

FIGURE_TOLERANCE = 1e-6
# Storm's multi-objective engine approximates the curve to a relative precision of 1e-4; two
# copies of one MDP whose commands come in another order can give vertices that far apart.
PARETO_TOLERANCE = storm_mdp.PRECISION


@pytest.mark.parametrize("number", increments.NUMBERS)
def test_same_size_as_yap(number: int) -> None:
    ours, theirs = mdp(number, "project").model, mdp(number, "reference").model
    assert (ours.nr_states, ours.nr_transitions) == (theirs.nr_states, theirs.nr_transitions)
    assert ours.nr_choices == theirs.nr_choices


@pytest.mark.parametrize("number", increments.NUMBERS)
def test_same_figures_as_yap(number: int) -> None:
    ours, theirs = figures(number, "project"), figures(number, "reference")
    assert ours.unsafe_region == theirs.unsafe_region
    assert ours.unsafe_region > 0
    for which in ("min", "mean", "max"):
        assert getattr(ours.mishap_freedom, which) == pytest.approx(getattr(theirs.mishap_freedom, which), abs=FIGURE_TOLERANCE)
    assert ours.finish_min == pytest.approx(theirs.finish_min, abs=FIGURE_TOLERANCE)
    assert ours.finish_max == pytest.approx(theirs.finish_max, abs=FIGURE_TOLERANCE)


def _close(ours: tuple[float, ...], theirs: tuple[float, ...]) -> bool:
    return all(abs(a - b) <= PARETO_TOLERANCE * max(1.0, abs(a), abs(b)) for a, b in zip(ours, theirs, strict=True))


@pytest.mark.parametrize("number", (1, 7))
@pytest.mark.parametrize("query", sorted(storm_mdp.QUERIES))
def test_same_pareto_curves_as_yap(number: int, query: str) -> None:
    ours = storm_mdp.pareto(mdp(number, "project"), storm_mdp.QUERIES[query])
    theirs = storm_mdp.pareto(mdp(number, "reference"), storm_mdp.QUERIES[query])
    assert ours, "the curve has at least one point"
    assert len(ours) == len(theirs), (ours, theirs)
    for p, q in zip(ours, theirs, strict=True):
        assert _close(p, q), (p, q)


def _choices(number: int, source: str) -> dict[tuple, list[tuple[float, ...]]]:
    """Every choice as (state, its labels, its distribution) -> the rewards it earns, by state valuation."""
    with model_file(text(number, source)) as path:
        program = stormpy.parse_prism_program(path)
    model = stormpy.build_model(program, options=builder_options(state_valuations=True, choice_labels=True))
    valuations, labels, matrix = model.state_valuations, model.choice_labeling, model.transition_matrix
    names = sorted(model.reward_models)
    key = [json.dumps(json.loads(str(valuations.to_json(s))), sort_keys=True) for s in range(model.nr_states)]
    out: dict[tuple, list[tuple[float, ...]]] = {("reward models",): [tuple(names)]}
    for s in range(model.nr_states):
        for row in range(matrix.get_row_group_start(s), matrix.get_row_group_end(s)):
            target = tuple(sorted((key[e.column], round(e.value, 12)) for e in matrix.get_row(row)))
            earned = []
            for name in names:
                reward = model.get_reward_model(name)
                earned.append(round(reward.get_state_action_reward(row), 12) if reward.has_state_action_rewards else 0.0)
                earned.append(round(reward.get_state_reward(s), 12) if reward.has_state_rewards else 0.0)
            out.setdefault((key[s], tuple(sorted(labels.get_labels_of_choice(row))), target), []).append(tuple(earned))
    return {k: sorted(v) for k, v in out.items()}


@pytest.mark.parametrize("number", (1, 2, 3))
def test_same_mdp_as_yap_with_every_reward(number: int) -> None:
    """Beyond the figures: the same states, choices with their action labels, distributions, and
    the rewards of every reward structure, up to the numbering of the states."""
    assert _choices(number, "project") == _choices(number, "reference")


RESUMPTION = re.compile(r"^\[(si_\w+safmod)\] (.*) -> (.*);$")


def _resumptions(model_text: str) -> set[tuple[str, frozenset[str], str]]:
    """The resumption safety-mode commands (guard mentions ``Fp=mit``) as (action, conjuncts, update)."""
    out = set()
    for line in model_text.splitlines():
        match = RESUMPTION.match(line.strip())
        if not match or "p=mit" not in match.group(2):
            continue
        conjuncts = set()
        for c in match.group(2).split(" & "):
            c = c.strip()
            if c.startswith("(") and c.endswith(")") and c.count("(") == 1:
                c = c[1:-1]  # the project parenthesises an option's guard and safety-function test
            conjuncts.add(c)
        out.add((match.group(1), frozenset(conjuncts), match.group(3).replace(" ", "")))
    return out


@pytest.mark.parametrize("number", increments.NUMBERS)
def test_resumption_risk_states_are_yaps(number: int) -> None:
    """R(F) is data (YAP-SEMANTICS.md 2.9); its every risk state, reachable or not (RT in 07), gives
    YAP's resumption commands."""
    ours = _resumptions(text(number, "project"))
    assert ours and ours == _resumptions(text(number, "reference"))
