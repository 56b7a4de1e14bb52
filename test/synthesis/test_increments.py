"""The Table 4 increments as the project's files, and the multi-event-concurrent design, without the reference.

Loading and merging (``extends``), the description for Table 4, the sizes
YAP's models have (known facts: PRISM 4.8.1 and Storm agree on them), the
generator on a tiny model of its own, and the command line.  The errors for
broken increment files are tested in test/model/test_concurrent_loader.py.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from cobot_safety.model import names
from cobot_safety.model.concurrent.loader import load_concurrent_risk
from cobot_safety.synthesis.concurrent.generator import generate
from cobot_safety.synthesis.storm import mdp as storm_mdp
from cobot_safety.synthesis.study import increments

from .increment_models import mdp

REPO = Path(__file__).resolve().parents[2]
INCREMENTS = REPO / "config" / "workcell" / "increments"
SIZES = {  # states / transitions of YAP's generated NN-mdp.pm (reference README, PRISM 4.8.1)
    1: (338, 1_084), 2: (1_034, 3_781), 3: (1_207, 4_197), 4: (7_605, 35_573),
    5: (21_001, 105_498), 6: (21_685, 106_937), 7: (17_149, 86_847),
}
DESCRIPTIONS = {  # factors, mitigations, resumptions, constraints, |R(F)|
    1: (("HC",), 3, 2, 0, 1),
    2: (("HC", "HS"), 6, 3, 2, 2),
    3: (("HC", "HS", "WS"), 7, 4, 3, 2),
    4: (("HC", "HRW", "HS", "WS"), 8, 5, 8, 7),
    5: (("HC", "HRW", "HS", "HW", "WS"), 9, 6, 9, 23),
    6: (("HC", "HRW", "HS", "HW", "RT", "WS"), 9, 6, 12, 23),
    7: (("HC", "HRW", "HS", "HW", "RC", "RT", "WS"), 9, 6, 20, 33),
}


def test_numbers() -> None:
    assert increments.NUMBERS == (1, 2, 3, 4, 5, 6, 7)
    with pytest.raises(ValueError, match="expected an increment number"):
        increments.generate(8)


@pytest.mark.parametrize("number", increments.NUMBERS)
def test_description(number: int) -> None:
    d = increments.describe(number)
    assert (d.factors, d.mitigations, d.resumptions, d.constraints, d.risk_states) == DESCRIPTIONS[number]


@pytest.mark.parametrize("number", increments.NUMBERS)
def test_generated_size_is_yaps(number: int) -> None:
    model = mdp(number, "project").model
    assert (model.nr_states, model.nr_transitions) == SIZES[number]


def test_extending_files_merge_what_they_change() -> None:
    two = increments.load(2)
    assert two.factor("HC").escalation.probability == 0.05  # changed in 02
    assert two.factor("HC").escalation.actions == ("h_exitPlant",)  # inherited from 01
    assert two.factor("HC").dependencies.requires == ("HS",)
    assert len(two.process.enums["notification"]) == 4
    exit_plant = next(c for c in two.process.module("humanOp").commands if c.name == "exitPlant")
    assert "CE" in exit_plant.guard.names and exit_plant.origin.file.endswith("02/process.yaml")
    assert len(two.process.module("humanOp").commands) == len(increments.load(1).process.module("humanOp").commands)
    seven = increments.load(7)
    assert seven.factor("RT").detector is None and not seven.factor("RT").mishap  # removed and unset in 07
    assert seven.factor("RC").mishap and seven.factor("WS").alleviations == ()
    assert increments.load(3).factor("WS").alleviations[0].name == "WSall"
    # an inherited value keeps its file
    assert seven.factor("HC").guard.origin.file.endswith("01/risk-model.yaml")


def test_generated_names_come_from_names() -> None:
    model = increments.load(7)
    text = generate(model)
    hc, hs = model.factor("HC"), model.factor("HS")
    for name in (names.detection(hc), names.mitigated(hc), names.mode_switch(hs, hs.mitigations[0]),
                 names.safety_function(hc, hc.resumptions[0]), names.activity_switch(hc, hc.mitigations[0])):
        assert f"[{name}]" in text
    for formula in (names.detected(hc), names.truth(hc), names.mitigation_allowed(hc), names.reward_guard(hc)):
        assert f"formula {formula} = " in text
    assert f"{names.activity_variable('robotArm')}: [off..welding] init off;" in text
    for label in (names.ANY_DETECTION, names.MISHAP, names.ACCIDENT, names.SAFE, "hFINAL_CUSTOM"):
        assert f'label "{label}"' in text
    for reward in (names.POTENTIAL, names.PROD, names.EFFORT, names.NUISANCE):
        assert f'rewards "{reward}"' in text
    assert "dp" not in {word[:2] for word in text.split()}, "no decision constants in this design"


# ------------------------------------------------------------------------------ a tiny model
TINY_PROCESS = """\
format: cobot-concurrent-process-model
version: 1
enums:
  place: [out, near]
modules:
  - name: robot
    variables:
      done: {type: bool, init: false}
    commands:
      - {action: start, guard: "!CYCLEEND & ract=off & !done", updates: {ract: work}}
      - {action: step, guard: "!CYCLEEND & ract=work & safmod=normal & !done", updates: {done: true}}
  - name: human
    variables:
      hpos: {type: place, init: out}
    commands:
      - action: move
        guard: "!CYCLEEND & hpos=out & !done"
        updates: [{probability: "0.5", set: {hpos: near}}, {probability: "0.5"}]
      - {action: leave, guard: "!CYCLEEND & hpos=near", updates: {hpos: out}}
"""
TINY_RISK = """\
format: cobot-concurrent-risk-model
version: 1
name: tiny
process: process.yaml
start: off
activities:
  - {name: off, rank: 0, successors: [work]}
  - {name: work, rank: 2}
safety_modes: [{name: normal, rank: 0}, {name: stopped, rank: -1}]
predicates: {hFINAL_CUSTOM: "done"}
final: hFINAL_CUSTOM
actors:
  - {module: robot, kind: agent, activities: [off, work]}
  - {module: human, kind: human}
controller_variables:
  alarm: {type: bool, init: false}
reward_constants: {micro: 1}
actions:
  step: {prod: "3", plant_time: "1", risk: {F: 1}}
detectors:
  Fdet: {guard: "hpos=near & ract=work"}
options:
  Fstop: {event: stop, update: {alarm: true}, target: {activity: off, safety_mode: stopped}, effort: 2, nuisance: 1}
  Fgo: {event: go, guard: "hpos=out", update: {alarm: false}, target: {activity: work, safety_mode: normal}, effort: 1}
factors:
  - name: F
    relevant_in: [work]
    guard: "hpos=near & ract=work"
    detector: Fdet
    mitigations: [Fstop]
    resumptions: [Fgo]
    escalation: {actions: [leave], probability: 0.1}
    severity: 2
    resumption_risk_states: [{}]
"""


def test_the_generator_on_a_tiny_model(tmp_path: Path) -> None:
    (tmp_path / "process.yaml").write_text(TINY_PROCESS)
    (tmp_path / "risk-model.yaml").write_text(TINY_RISK)
    model = load_concurrent_risk(tmp_path / "risk-model.yaml")
    text = generate(model)
    f = model.factor("F")
    stop, go = f.mitigations[0], f.resumptions[0]
    assert f"[{names.activity_switch(f, stop)}] !CYCLEEND & ract=work -> (ract'=off);" in text
    assert f"[{names.activity_switch(f, go)}] !CYCLEEND & ract=off -> (ract'=work);" in text
    assert f"[{names.mode_switch(f, stop)}] !CYCLEEND & safmod=normal & Fp=act -> (safmod'=stopped);" in text
    assert "[leave] true -> ((!(Fp=mis) & (CE_F | RCE_F))?0.1:0):(Fp'=mis)" in text
    built = storm_mdp.build_text(text)
    figures = storm_mdp.figures(built)
    assert figures.finish_max == pytest.approx(1.0) and figures.finish_min < 1.0
    assert figures.unsafe_region > 0 and figures.mishap_freedom is not None
    # (a) and (c) are unbounded here: detection and resumption can repeat forever while the cycle
    # can still be finished; the productivity of (b) is earned once
    [(prod, finish)] = storm_mdp.pareto(built, storm_mdp.QUERIES["b"])
    assert prod == pytest.approx(3.0, rel=1e-4) and finish == pytest.approx(1.0, rel=1e-4)


# ------------------------------------------------------------------------------ command line
def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "cobot_safety.synthesis", *args], cwd=REPO, text=True,
                          capture_output=True, timeout=600)


def test_export_prism_in_the_concurrent_design(tmp_path: Path) -> None:
    out = tmp_path / "01.pm"
    done = _run("export-prism", "--design", "multi-event-concurrent", "--model",
                str(INCREMENTS / "01" / "risk-model.yaml"), "--out", str(out))
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["design"] == "multi-event-concurrent"
    assert out.read_text() == increments.generate(1)
    done = _run("export-prism", "--design", "multi-event-concurrent", "--controller", "none", "--out", str(out))
    assert done.returncode == 2 and "leaves every option to the MDP's scheduler" in done.stderr


def test_factors_share_a_detector_and_an_option(tmp_path: Path) -> None:
    """Declared once, named by two factors: the second factor G detects with F's detector and
    mitigates with F's option, which requires F and which F's activity prevents."""
    (tmp_path / "process.yaml").write_text(TINY_PROCESS)
    shared = TINY_RISK + """\
  - name: G
    relevant_in: [work]
    guard: "hpos=near"
    detector: Fdet
    mitigations: [Fstop]
    severity: 1
    requires: [F]
"""
    (tmp_path / "risk-model.yaml").write_text(shared.replace("    severity: 2\n", "    severity: 2\n    prevents: [G]\n", 1))
    model = load_concurrent_risk(tmp_path / "risk-model.yaml")
    f, g = model.factor("F"), model.factor("G")
    assert g.detector is f.detector and g.mitigations == f.mitigations
    text = generate(model)
    assert "formula CE_G = (hpos=near & ract=work) & (Fp=act) & (Fp!=act);" in text
    assert "formula RCE_G = (hpos=near) & RCE_F & (Fp!=act);" in text
    assert f"[{names.activity_switch(g, g.mitigations[0])}] !CYCLEEND & ract=work -> (ract'=off);" in text
    assert storm_mdp.build_text(text).model.nr_states > 0
