"""Which shipped cell model a policy table is checked against: the one whose hash it records."""

from __future__ import annotations

import json
from pathlib import Path

from cobot_safety.config.folder import ConfigFolder
from cobot_safety.controller.provenance import check_model, model_files, recorded_cell

CONFIG = Path(__file__).resolve().parents[2] / "config"


def _meta(name: str) -> dict:
    return json.loads((CONFIG / "controllers" / name).read_text())


def test_each_shipped_table_finds_its_own_model() -> None:
    folder = ConfigFolder(CONFIG)
    assert [p.parent.name for p in folder.cell_models()] == ["workcell", "two-operators"]
    one, two = recorded_cell(folder, _meta("default.json")), recorded_cell(folder, _meta("two-operators.json"))
    assert one is folder.cell and two.risk.name == "two_operators"
    assert check_model(_meta("two-operators.json"), model_files(two)) == []
    assert recorded_cell(folder, _meta("two-operators.json")) is two  # loaded once


def test_a_table_of_no_shipped_model_is_checked_against_the_case_studys() -> None:
    folder = ConfigFolder(CONFIG)
    meta = _meta("two-operators.json")
    meta["model"]["risk_model"]["sha256"] = "0" * 64
    assert recorded_cell(folder, meta) is folder.cell
    assert {m.loaded.role for m in check_model(meta, model_files(folder.cell))} == {"risk_model", "process_model"}
    assert recorded_cell(folder, {}) is folder.cell
