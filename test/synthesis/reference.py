"""Test oracle: Storm on the models the paper's authors generated with YAP.

The reference files live outside the project (``../shared/reference/hrc2``);
tests that need them skip when they are absent.  The helpers here only
*modify the reference text in memory*: they fix constants, turn EvoChecker's
``evolve`` declarations into constants, and add the labels the project's
property suite reads (defined over the reference's own formulas).
"""

from __future__ import annotations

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
