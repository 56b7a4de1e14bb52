"""The generated model agrees with the authors' YAP-generated model, figure by figure.

Every figure of ``evaluate`` must equal what Storm computes on the reference
model for the same constants: rewards within 1e-6 relative, probabilities
within 1e-4, counts exactly.  The sweep varies the horizon, the alarm
intensities, sensor failures and human error.

Here a sample: with the default constants, ``none`` and nine controllers in
which every pair of options of any two slots occurs; under each of the other
constants, two of five telling controllers.  Storm builds the reference once
per configuration, so all 37 under every set of constants (some three
minutes) is test/benchmarks/bench_reference_oracle.py, which exits 1 on any
difference.
"""

from __future__ import annotations

import itertools
from pathlib import Path

import pytest

from cobot_safety.model.cell import load_cell
from cobot_safety.synthesis.generation.configuration import Configuration
from cobot_safety.synthesis.generation.design_space import all_configurations, slots

from .reference import DEFAULTS, VARIANTS, differences, needs_reference

CELL = load_cell(Path(__file__).resolve().parents[2] / "config" / "workcell" / "risk-model.yaml")
# Indices into all_configurations: none, then a pairwise covering array of the 36 controllers.
PAIRWISE = (0, 1, 2, 12, 15, 16, 23, 26, 31, 36)
# none, the all-stop controller, the most productive one, hand-guided HC (early deadlocks), the last one
NONE, ALL_STOP, PRODUCTIVE, HAND_GUIDED, LAST = 0, 1, 12, 26, 36
# Two per variant and setting; each setting sees all five under some variant.
VARIANT_PICKS = {
    ("alarms", "mdp"): (NONE, PRODUCTIVE), ("alarms", "dtmc"): (ALL_STOP, HAND_GUIDED),
    ("human-error", "mdp"): (ALL_STOP, HAND_GUIDED), ("human-error", "dtmc"): (NONE, LAST),
    ("sensor-faults", "mdp"): (LAST, NONE), ("sensor-faults", "dtmc"): (PRODUCTIVE, ALL_STOP),
    ("short-horizon", "mdp"): (HAND_GUIDED, LAST), ("short-horizon", "dtmc"): (NONE, PRODUCTIVE),
}


def option_pairs(config: Configuration) -> set[tuple[str, int, str, int]]:
    chosen = [(s.decision, config.value(s.decision)) for s in slots(CELL)]
    return {(a, x, b, y) for (a, x), (b, y) in itertools.combinations(chosen, 2)}


def test_the_sample_covers_every_pair_of_options() -> None:
    configs = all_configurations(CELL)
    assert len(configs) == 37
    every = set().union(*(option_pairs(c) for c in configs[1:]))
    assert set().union(*(option_pairs(configs[i]) for i in PAIRWISE if i != NONE)) == every
    for setting in ("mdp", "dtmc"):
        picked = set().union(*(VARIANT_PICKS[v, setting] for v in VARIANTS))
        assert picked == {NONE, ALL_STOP, PRODUCTIVE, HAND_GUIDED, LAST}, setting


@needs_reference
@pytest.mark.parametrize("setting", ["mdp", "dtmc"])
def test_a_pairwise_sample_of_configurations_matches_the_reference(setting: str) -> None:
    configs = all_configurations(CELL)
    count, found = differences(CELL, setting, DEFAULTS, [configs[i] for i in PAIRWISE])
    assert found == [] and count == len(PAIRWISE)


@needs_reference
@pytest.mark.parametrize("setting", ["mdp", "dtmc"])
@pytest.mark.parametrize("variant", sorted(VARIANTS))
def test_constant_variants_match_the_reference(variant: str, setting: str) -> None:
    configs = all_configurations(CELL)
    count, found = differences(CELL, setting, VARIANTS[variant], [configs[i] for i in VARIANT_PICKS[variant, setting]])
    assert found == [] and count == 2
