"""The generated model agrees with the authors' YAP-generated model, figure by figure.

Every figure of ``evaluate`` must equal what Storm computes on the reference
model for the same constants: rewards within 1e-6 relative, probabilities
within 1e-4, counts exactly.  The sweep varies the horizon, the alarm
intensities, sensor failures and human error.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from cobot_safety.model.cell import load_cell
from cobot_safety.synthesis.generation.design_space import all_configurations
from cobot_safety.synthesis.storm.evaluate import Evaluator

from .reference import ReferenceModel, decision_constants, needs_reference

CELL = load_cell(Path(__file__).resolve().parents[2] / "config" / "workcell" / "risk-model.yaml")
REWARDS = ("productivity", "risk_HC", "risk_HRW", "risk_HS", "nuisance", "disruption", "effort")
PROBABILITIES = ("p_finish",)
DEFAULTS = {"T": 50, "alarmIntensity1": 0.5, "alarmIntensity2": 0.5}

VARIANTS = {
    "short-horizon": {"T": 20, "alarmIntensity1": 0.5, "alarmIntensity2": 0.5},
    "alarms": {"T": 50, "alarmIntensity1": 0.2, "alarmIntensity2": 0.85},
    "sensor-faults": {
        "T": 40, "alarmIntensity1": 0.5, "alarmIntensity2": 0.5,
        "pf_lgtBar": 0.05, "pf_rngDetEnterCell": 0.05, "pf_rngDetApproachWeldspot": 0.05,
    },
    "human-error": {
        "T": 60, "alarmIntensity1": 0.7, "alarmIntensity2": 0.3,
        "pf_opEnterCell": 0.3, "prOpIdle_ExitPlant": 0.2, "pf_opGrabRightWorkpiece": 0.3, "pf_opApproachWeldSpot": 0.1,
    },
}


def assert_same(ours: dict, theirs: dict, where: str) -> None:
    for key in REWARDS:
        a, b = ours[key], theirs[key]
        assert math.isclose(a, b, rel_tol=1e-6, abs_tol=1e-9), f"{where}: {key} {a} != reference {b}"
    for key in PROBABILITIES:
        assert abs(ours[key] - theirs[key]) <= 1e-4, f"{where}: {key} {ours[key]} != reference {theirs[key]}"
    assert abs(ours["p_early_deadlock"] - theirs["early_deadlock"]) <= 1e-4, f"{where}: early deadlock"
    for key in ("hazard_states", "states", "transitions"):
        assert ours[key] == theirs[key], f"{where}: {key} {ours[key]} != reference {theirs[key]}"
    if theirs["mishap_freedom"] is None:
        assert ours["mishap_freedom"] == {"min": None, "mean": None, "max": None}, where
    else:
        for agg in ("min", "mean", "max"):
            a, b = ours["mishap_freedom"][agg], theirs["mishap_freedom"][agg]
            assert abs(a - b) <= 1e-4, f"{where}: mishap freedom {agg} {a} != reference {b}"


def compare(setting: str, constants: dict, configs) -> int:
    ours = Evaluator(CELL, setting, constants).evaluate(configs)
    reference = ReferenceModel(CELL, setting, constants)
    for figures in ours:
        data = figures.to_json()
        theirs = reference.figures(decision_constants(data["controller"], CELL))
        assert_same(data, theirs, f"{setting} {constants} {data['controller']}")
    return len(ours)


@needs_reference
@pytest.mark.parametrize("setting", ["mdp", "dtmc"])
def test_every_configuration_matches_the_reference(setting: str) -> None:
    configs = all_configurations(CELL)
    assert compare(setting, DEFAULTS, configs) == len(configs) == 37


@needs_reference
@pytest.mark.parametrize("setting", ["mdp", "dtmc"])
@pytest.mark.parametrize("variant", sorted(VARIANTS))
def test_constant_variants_match_the_reference(variant: str, setting: str) -> None:
    configs = all_configurations(CELL)
    # none, the all-stop controller, the most productive one, and hand-guided HC (early deadlocks)
    picked = [configs[0], configs[1], configs[12], configs[-1], configs[26]]
    compare(setting, VARIANTS[variant], picked)
