"""Test oracle: Storm on the models the paper's authors generated with YAP.

The reference files live outside the project (``../shared/reference/hrc2``);
tests that need them skip when they are absent.  The helpers here only
*modify the reference text in memory*: they fix constants, turn EvoChecker's
``evolve`` declarations into constants, and add the labels the project's
property suite reads (defined over the reference's own formulas).  The
comparison (:func:`differences`) is shared by the test, which checks a sample
of configurations, and test/benchmarks/bench_reference_oracle.py, which
checks every configuration under every set of constants.
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Mapping

import numpy as np
import pytest
import stormpy

from cobot_safety.synthesis.storm.engine import model_file
from cobot_safety.synthesis.storm.evaluate import property_suite

HERE = Path(__file__).resolve()
REFERENCE = HERE.parents[2].parent / "shared" / "reference" / "hrc2"
MODELS = {"mdp": REFERENCE / "generated" / "workcell-mdp.pm", "dtmc": REFERENCE / "generated" / "workcell-pdtmc.pm"}

needs_reference = pytest.mark.skipif(
    not MODELS["mdp"].exists(), reason=f"reference case study not found at {REFERENCE} (only in the development workspace)"
)

LABELS = """
label "MISHAP" = MISHAP;
label "SAFE" = !CE & !MISHAP;
label "FINAL" = CYCLEEND;
label "final" = hFINAL_CUSTOM;
label "hazard" = RCE & !MISHAP;
"""


DECISIONS = ("dpSC", "dpHCmit", "dpHCres", "dpHRWmit", "dpHSmit")


def reference_text(setting: str, constants: Mapping[str, float | int]) -> str:
    """The reference model with ``constants`` fixed and the decision parameters left open."""
    text = MODELS[setting].read_text()
    text = re.sub(r"evolve (int|double) (\w+) \[[^\]]*\];", r"const \1 \2;", text)
    for name in DECISIONS:
        text = re.sub(rf"const int {name}\s*=[^;]*;", f"const int {name};", text)
    for name, value in constants.items():
        pattern = re.compile(rf"const (int|double) {name}\s*(=[^;]*)?;")
        if not pattern.search(text):
            raise KeyError(f"the reference has no constant {name}")
        text = pattern.sub(lambda m, n=name, v=value: f"const {m.group(1)} {n} = {v};", text, count=1)
    return text + LABELS


class ReferenceModel:
    """The reference model of one setting under fixed constants, parsed once."""

    def __init__(self, cell, setting: str, constants: Mapping[str, float | int]) -> None:
        self.cell, self.setting = cell, setting
        with model_file(reference_text(setting, constants)) as path:
            self.program = stormpy.parse_prism_program(path)
        self.suite = property_suite(cell, setting)

    def figures(self, decisions: Mapping[str, int]) -> dict[str, object]:
        """The project's figures, computed by Storm on the reference for one configuration."""
        program, _ = stormpy.instantiate_constants(self.program, dict(decisions))
        options = stormpy.BuilderOptions()
        options.set_build_all_labels()
        options.set_build_all_reward_models()
        model = stormpy.build_model(program, options=options)
        props = stormpy.parse_properties(";".join(self.suite.values()), program)
        values = {
            name: np.asarray(stormpy.model_checking(model, p).get_value_vector())
            for name, p in zip(self.suite, props, strict=True)
        }
        s0 = model.initial_states[0]
        hazard = np.zeros(model.nr_states, dtype=bool)
        hazard[list(model.labeling.get_states("hazard"))] = True
        freedom = 1.0 - values["mishap_before_safe"][hazard]
        figures: dict[str, object] = {name: float(v[s0]) for name, v in values.items() if name != "mishap_before_safe"}
        figures["mishap_freedom"] = (
            {"min": float(freedom.min()), "mean": float(freedom.mean()), "max": float(freedom.max())} if freedom.size else None
        )
        figures["hazard_states"] = int(hazard.sum())
        figures["states"] = model.nr_states
        figures["transitions"] = model.nr_transitions
        return figures


def decision_constants(config_json: dict[str, str] | None, cell) -> dict[str, int]:
    """The reference's decision constants for one of the project's configurations."""
    from cobot_safety.synthesis.generation.design_space import slots

    if config_json is None:
        return {"dpSC": 0, **{s.decision: 0 for s in slots(cell)}}
    return {"dpSC": 1, **{s.decision: s.options.index(config_json[s.key]) for s in slots(cell)}}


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
    """Rewards within 1e-6 relative, probabilities within 1e-4, counts exactly."""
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


def differences(cell, setting: str, constants: Mapping[str, float | int], configs) -> tuple[int, list[str]]:
    """How many configurations ``evaluate`` gave figures for, and every one whose figures differ
    from the reference's (all of them, not only the first, so a sweep names the whole damage)."""
    from cobot_safety.synthesis.storm.evaluate import Evaluator

    ours = Evaluator(cell, setting, constants).evaluate(configs)
    reference = ReferenceModel(cell, setting, constants)
    found = []
    for figures in ours:
        data = figures.to_json()
        theirs = reference.figures(decision_constants(data["controller"], cell))
        try:
            assert_same(data, theirs, f"{setting} {dict(constants)} {data['controller']}")
        except AssertionError as difference:
            found.append(str(difference))
    return len(ours), found
