"""The properties file: the shipped defaults, and every mistake named with file, line and property."""

from __future__ import annotations

from pathlib import Path

import pytest

from cobot_safety.model.source import ModelError
from cobot_safety.verify.run import verify, verify_plan

HEAD = "format: cobot-runtime-properties\nversion: 1\n"


def write(tmp_path: Path, body: str) -> Path:
    path = tmp_path / "props.yaml"
    path.write_text(HEAD + body)
    return path


def load(tmp_path: Path, body: str, shipped):
    return verify_plan(write(tmp_path, body), shipped.topics)


def test_the_defaults_translate_table_3_for_every_factor(shipped) -> None:
    by_factor: dict[str | None, set[str]] = {}
    for p in shipped.properties.properties:
        by_factor.setdefault(p.factor, set()).add(p.name)
        assert p.description and p.line is not None
    for f in shipped.cell.factors:
        kinds = {name.split("_", 1)[1] for name in by_factor[f.name]}
        assert kinds == {"detected", "mitigated", "handled", "no_mishap", "belief"}, f.name
    assert {"no_accident", "mode_compliance", "robot_compliance", "welder_compliance", "cycle"} <= by_factor[None]
    assert shipped.properties.parameters["d"] == 0.5


def test_a_syntax_error_names_file_line_property_and_what_mtl_said(tmp_path, shipped) -> None:
    body = "properties:\n  - name: ok\n    formula: \"G(no_accident)\"\n  - name: broken\n    formula: \"G(no_accident & )\"\n"
    with pytest.raises(ModelError) as err:
        load(tmp_path, body, shipped)
    text = str(err.value)
    assert text.startswith(f"{tmp_path / 'props.yaml'}:7:") and "broken" in text and "mtl says" in text


def test_binary_operators_without_parentheses_are_a_syntax_error(tmp_path, shipped) -> None:
    with pytest.raises(ModelError, match="mtl says"):
        load(tmp_path, "properties:\n  - name: p\n    formula: \"F(cycle_completed) -> G(no_accident)\"\n", shipped)


@pytest.mark.parametrize(("body", "says"), [
    ("properties:\n  - name: p\n    formula: \"G(hrw_detectd)\"\n", "unknown signal hrw_detectd"),
    ("properties:\n  - name: p\n    formula: \"G(HRW_detected)\"\n", "mtl says"),  # upper case: G is an operator
    ("properties:\n  - name: p\n    formula: \"G(a -> F[0,{late}](b))\"\n", "{late}"),
    ("properties:\n  - name: p\n    formula: \"G(no_accident)\"\n  - name: p\n    formula: \"F(cycle_completed)\"\n",
     "a property name of its own"),
    ("signals:\n  Near: \"rngDet=near\"\nproperties:\n  - name: p\n    formula: \"G(no_accident)\"\n", "lower-case"),
    ("signals:\n  near: \"rngDett=near\"\nproperties:\n  - name: p\n    formula: \"G(near)\"\n", "unknown name rngDett"),
    ("signals:\n  no_accident: \"accidents=0\"\nproperties:\n  - name: p\n    formula: \"G(no_accident)\"\n", "not built in"),
    ("properties: []\n", "at least one property"),
    ("properties:\n  - name: p\n    formula: \"G(no_accident)\"\n    severity: high\n", "severity"),
])
def test_every_mistake_is_named(tmp_path, shipped, body, says) -> None:
    with pytest.raises(ModelError) as err:
        load(tmp_path, body, shipped)
    assert says in str(err.value) and str(tmp_path / "props.yaml") in str(err.value)


def test_a_file_may_define_signals_of_its_own_over_people_and_devices(tmp_path, shipped, story_bag) -> None:
    body = ("parameters: {late: 0.2}\n"
            "signals:\n  at_table: \"hloc=sharedTbl\"\n  in_cell: \"hloc=inCell | hloc=atWeldSpot\"\n"
            "  stopped: \"safmod=srmst | safmod=stopped\"\n"
            "properties:\n"
            "  - {name: never_in_cell, formula: \"G(~in_cell)\"}\n"
            "  - {name: never_at_table, formula: \"G(~at_table)\"}\n"
            "  - {name: stop_soon, formula: \"G(at_table -> F[0,{late}](stopped))\"}\n")
    result = verify(story_bag(), load(tmp_path, body, shipped))
    found = {v.name: (v.verdict, v.first_violation) for v in result.verdicts}
    assert found["never_in_cell"] == ("PASS", None) and found["never_at_table"] == ("FAIL", 3.3)
    assert found["stop_soon"] == ("FAIL", 3.3)  # the stop came 0.2 s after the arm, the bound is exclusive

