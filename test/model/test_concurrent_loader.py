"""Clear errors for broken files of the Table 4 increments: the concurrent format's loader and checks.

Each error names the file, line and field of the mistake, also when the
value is inherited through ``extends``.
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Callable

import pytest

from cobot_safety.model.concurrent.loader import load_concurrent_risk
from cobot_safety.model.source import ModelError

INCREMENTS = Path(__file__).resolve().parents[2] / "config" / "workcell" / "increments"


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
