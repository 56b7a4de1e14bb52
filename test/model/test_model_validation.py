"""Every bad model file gives an error naming the file, the line or field, the expectation and the finding."""

from __future__ import annotations

from pathlib import Path
from typing import Callable

import pytest

from cobot_safety.model.cell import Cell, load_cell
from cobot_safety.model.source import ModelError


def test_the_work_cell_loads(cell: Cell) -> None:
    assert [f.name for f in cell.factors] == ["HC", "HRW", "HS"]
    assert [o.name for o in cell.risk.factor("HC").mitigations] == ["HCSrmstIdleVis", "HCStOffVis", "HCHguidAud"]
    assert cell.risk.mode_gradient.d("normal", "srmst") == 3
    assert cell.risk.mode_gradient.d("srmst", "normal") == -3
    assert cell.risk.activity_gradient.d("welding", "off") == 5
    assert len(cell.activity_tuples()) == 9
    assert {f.name: len(cell.tuples_for(f)) for f in cell.factors} == {"HC": 7, "HRW": 3, "HS": 7}


CASES = [
    # (file, old, new, line or None, field, text in the message)
    ("risk-model.yaml", "target: {activity: idle, safety_mode: srmst}", "target: {activity: idle, safety_mode: srmt}",
     True, "factors[0].mitigations[0].target.safety_mode", "found 'srmt'"),
    ("risk-model.yaml", "    causal_factor: hST_HOatShTbl", "    causal_factor: hST_nowhere",
     True, "factors[1].causal_factor", "the name of a predicate"),
    ("risk-model.yaml", "    stopped: {normal: -4, hguid: -2, ssmon: -3, pflim: -2, srmst: -1}",
     "    stopped: {normal: -4, hguid: -2, ssmon: -3, pflim: -2}", True, "risk_gradient.safety_modes", "no entry for srmst -> stopped"),
    ("risk-model.yaml", "    relevant_in: [moving]\n    guard: \"hSM_PERM & hACT_WELDING",
     "    relevant_in: [moving]\n    gaurd: \"hSM_PERM & hACT_WELDING", True, "factors[0].gaurd", "unknown field 'gaurd'"),
    ("risk-model.yaml", 'guard: "hSM_PERM & hACT_WELDING & hloc=atWeldSpot"', 'guard: "hSM_PERM & hACT_WELDING & hloc=atWeldSpt"',
     True, "factors[0].guard", "unknown name 'atWeldSpt'"),
    ("risk-model.yaml", 'guard: "hSM_PERM & hACT_WELDING & hloc=atWeldSpot"', 'guard: "hSM_PERM & & hloc=atWeldSpot"',
     True, "factors[0].guard", "syntax error at column 12"),
    ("risk-model.yaml", "probability: 0.2, severity: 9}", "probability: 1.2, severity: 9}",
     True, "factors[0].mishap.probability", "a probability in [0, 1]"),
    ("risk-model.yaml", "    r_moveToTable: {prod: h,", "    r_moveToTabel: {prod: h,",
     True, "rewards.actions.r_moveToTabel", "rewards for unknown action 'r_moveToTabel'"),
    ("risk-model.yaml", "rewards: {disruption: 0, nuisance: 0, effort: 2}", "rewards: {disruption: 0, nuisance: 3, effort: 2}",
     True, "factors[2].resumptions[0].rewards.nuisance", "a safety function for a nuisance reward"),
    ("risk-model.yaml", "    hST_HOinSGA: \"rngDet!=far\"", "    hST_HOinSGA: \"hloc!=atTable\"",
     True, "interface.sensor_predicates.hST_HOinSGA", "unknown name 'hloc'"),
    ("risk-model.yaml", "process: process.yaml", "process: missing.yaml", False, "file", "a readable YAML file"),
    ("risk-model.yaml", "safety_modes: [normal,", "safety_modes: [normal,,", True, "syntax", "valid YAML"),
    ("process.yaml", "  rloc: {range: [0, 3], init: 2,", "  rloc: {range: [0, 3], init: 7,", True, "variables.rloc.init", "a value in [0, 3]"),
    ("process.yaml", "    turn: wc\n    guard: \"(safmod=normal|safmod=ssmon|safmod=pflim) & ract=exchWrkp & reffocc=1",
     "    turn: ww\n    guard: \"(safmod=normal|safmod=ssmon|safmod=pflim) & ract=exchWrkp & reffocc=1",
     True, "commands[7].turn", "one of wc, op, sc"),
    ("process.yaml", "do: {ract: welding, rloc: atWeldSpot}", "do: {ract: welding, rlock: atWeldSpot}",
     True, "commands[7]", "state variables as update targets"),
    ("process.yaml", '      - prob: pf_lgtBar\n        do: {hact: exchWrkp', '      - do: {hact: exchWrkp',
     True, "commands[11].branches", "a 'prob' on every branch"),
    ("process.yaml", "    valid_activities: [exchWrkp, welding, off]", "    valid_activities: [exchWrkp, welding, of]",
     True, "actors.robotArm", "found 'of'"),
]


@pytest.mark.parametrize("file, old, new, has_line, field, text", CASES, ids=[c[4] for c in CASES])
def test_bad_input_is_reported_precisely(
    broken: Callable[[str, str, str], Path], file: str, old: str, new: str, has_line: bool, field: str, text: str
) -> None:
    path = broken(file, old, new)
    with pytest.raises(ModelError) as err:
        load_cell(path)
    error = err.value
    assert Path(error.file).name == (file if field != "file" else "missing.yaml"), str(error)
    assert (error.line is not None) == has_line, str(error)
    assert error.field == field, str(error)
    assert text in str(error), str(error)
    assert str(error).startswith(error.file)


def test_the_line_points_at_the_mistake(broken: Callable[[str, str, str], Path]) -> None:
    path = broken("risk-model.yaml", "safety_mode: srmst}", "safety_mode: srmt}")
    with pytest.raises(ModelError) as err:
        load_cell(path)
    line = path.read_text().splitlines()[err.value.line - 1]
    assert "srmt" in line or "target" in line
