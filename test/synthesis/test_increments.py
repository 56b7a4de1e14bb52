"""The Table 4 increments as the project's files, and the multi-event-concurrent design, without the reference.

Loading and merging (``extends``), the description for Table 4, the sizes
YAP's models have (known facts: PRISM 4.8.1 and Storm agree on them), clear
errors for broken model files, the generator on a tiny model of its own, and
the command line.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Callable

import pytest

from cobot_safety.model import names
from cobot_safety.model.concurrent.loader import load_concurrent_risk
from cobot_safety.model.source import ModelError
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


# ------------------------------------------------------------------------------ broken files
Edit = Callable[[str, str, str], Path]


@pytest.fixture
def broken(tmp_path: Path) -> Edit:
    """Copy the increments, replace one text in one file, return increment ``07``'s risk model."""
    root = tmp_path / "increments"
    shutil.copytree(INCREMENTS, root)

    def make(file: str, old: str, new: str) -> Path:
        target = root / file
        content = target.read_text()
        assert old in content, f"test setup: {old!r} not in {file}"
        target.write_text(content.replace(old, new, 1))
        return root / "07" / "risk-model.yaml"

    return make


def _error(path: Path) -> ModelError:
    with pytest.raises(ModelError) as err:
        load_concurrent_risk(path)
    return err.value


def _line(path: Path, text: str) -> int:
    return next(i for i, line in enumerate(path.read_text().splitlines(), 1) if text in line)


@pytest.mark.parametrize("file, old, new, field, expected, found", [
    ("07/risk-model.yaml", "requires: [RT]", "requires: [RX]", "factors[RC].requires[0]",
     "the name of another factor", "'RX'"),
    ("07/risk-model.yaml", "requires_n_of: {n: 1, of: [HRW, HS, HC]}\n    requires:",
     "requires_n_of: {n: 4, of: [HRW, HS, HC]}\n    requires:", "factors[RC].requires_n_of.n", "a number from 1 to 3", "4"),
    ("07/risk-model.yaml", "prevents_mit: [RT]", "prevents_mit: [RC]", "factors[RC].prevents_mit[0]",
     "the name of another factor", "'RC'"),
    ("07/risk-model.yaml", "excludes: [HW]", "excludes: [HW, HW]", "factors[HS].excludes",
     "each factor named once", "HW, HW"),
    ("07/risk-model.yaml", "detector: RCdet", "detector: RXdet", "factors[RC].detector",
     "the name of a detector", "'RXdet'"),
    ("05/risk-model.yaml", "mitigations: [HWmit]", "mitigations: [HWmitt]", "factors[HW].mitigations[0]",
     "the name of an option", "'HWmitt'"),
    ("07/risk-model.yaml", "HRW: [inact, mitigated], HS: inact,", "HRW: [inact, mitigated], HX: inact,",
     "factors[HW].resumption_risk_states[0].HX", "the name of another factor", "'HX'"),
    ("07/risk-model.yaml", "[{HRW: [inact, mitigated], HS: inact,", "[{HRW: [inact, mitigated], HS: mit,",
     "factors[HW].resumption_risk_states[0].HS", "a phase inact, act, mitigated", "'mit'"),
    ("07/risk-model.yaml", "[{HRW: [inact, mitigated], HS: inact,", "[{HRW: [inact, mitigated], RC: act, HS: inact,",
     "factors[HW].resumption_risk_states[0].RC", "inact for RC (an accident", "'act'"),
    ("07/risk-model.yaml", "      - {HS: [act, mitigated], HW: inact,", "      - {HS: [inact, act, mitigated], HW: inact,",
     "factors[HRW].resumption_risk_states[1]", "risk states that no other entry gives too", "also in entry 0"),
    ("07/risk-model.yaml", "    mit_prevents_mit: [RC]", "    mit_prevents_mit: [RC]\n    resumption_risk_states: [{}]",
     "factors[RT].resumption_risk_states", "no risk states for an accident or a factor without resumptions", "a list"),
    ("07/risk-model.yaml", "    mishap: true\n", "    mishap: yes\n", "factors[RC].mishap", "true or false", "'yes'"),
    ("07/risk-model.yaml", "severity: 10", "severty: 10", "factors[RC].severty", "one of the fields", "unknown field"),
])
def test_a_broken_construct_names_file_line_field(broken: Edit, file: str, old: str, new: str, field: str,
                                                  expected: str, found: str) -> None:
    path = broken(file, old, new)
    err = _error(path)
    assert err.file == str(path.parents[1] / file), str(err)
    assert field in err.field and expected in err.expected and found in err.found, str(err)
    lines = (path.parents[1] / file).read_text().splitlines()
    key = field.rsplit(".", 1)[-1].split("[")[0]
    assert err.line is not None and (key in lines[err.line - 1] or field.endswith("]")), str(err)


def test_escalation_on_an_unknown_action(broken: Edit) -> None:
    path = broken("04/risk-model.yaml", "actions: [h_placeWorkpieceLeft, h_grabRightWorkpiece]",
                  "actions: [h_placeWorkpieceLeft, h_grabRightWorkpice]")
    err = _error(path)
    assert err.file.endswith("04/risk-model.yaml") and err.found == "'h_grabRightWorkpice'"
    assert err.field == "factors[HRW].escalation.actions[1]" and "an action of the process" in err.expected


def test_two_options_of_a_factor_with_one_event(broken: Edit) -> None:
    path = broken("01/risk-model.yaml", "event: stop2", "event: stop")
    err = _error(path)
    assert err.file.endswith("01/risk-model.yaml") and "event 'stop' for both HCStOffVis and HCStOffAud" in err.found


def test_missing_risk_states_are_an_error(broken: Edit) -> None:
    path = broken("01/risk-model.yaml", "    resumption_risk_states: [{}]  # no other factor\n", "")
    err = _error(path.parents[1] / "01" / "risk-model.yaml")
    assert err.field == "factors[HC]" and "resumption_risk_states" in err.expected


def test_an_error_in_an_inherited_value_names_the_file_that_holds_it(broken: Edit) -> None:
    path = broken("01/risk-model.yaml", 'guard: "hACT_WELDING & hloc=atWeldSpot"', 'guard: "hACT_WELDING & hloc=atWeldSpott"')
    err = _error(path)
    assert err.file.endswith("01/risk-model.yaml") and err.line == _line(Path(err.file), "hloc=atWeldSpott")
    assert "'atWeldSpott'" in err.found


def test_process_errors(broken: Edit) -> None:
    path = broken("01/process.yaml", "updates: {reffocc: false}", "updates: {refocc: false}")
    err = _error(path)
    assert err.file.endswith("01/process.yaml") and err.line == _line(Path(err.file), "refocc")
    assert "unknown variable 'refocc'" in err.found and "modules[robotArm].commands[3].updates.refocc" in err.field


def test_unknown_variable_of_a_safety_function(broken: Edit) -> None:
    path = broken("04/risk-model.yaml", "update: {notif_leaveWrkb: true}", "update: {notif_leaveWb: true}")
    err = _error(path)
    assert err.file.endswith("04/risk-model.yaml") and "notif_leaveWb" in err.found


def test_extends_a_missing_file(broken: Edit) -> None:
    err = _error(broken("07/risk-model.yaml", "extends: ../06/risk-model.yaml", "extends: ../08/risk-model.yaml"))
    assert err.field == "extends" and "no file" in err.found and err.line == _line(Path(err.file), "../08/")


def test_extends_in_a_cycle(broken: Edit) -> None:
    err = _error(broken("01/risk-model.yaml", "version: 1\n", "version: 1\nextends: ../07/risk-model.yaml\n"))
    assert err.field == "extends" and "a cycle" in err.found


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
