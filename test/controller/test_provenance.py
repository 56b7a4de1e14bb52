"""A policy table belongs to the model it was synthesised from: the check of its recorded model hashes."""

from __future__ import annotations

import copy
from collections.abc import Callable
from pathlib import Path

from cobot_safety.controller.provenance import (
    PROCESS_MODEL,
    RISK_MODEL,
    check_model,
    model_files,
    refusal,
    verified_figures,
)
from cobot_safety.controller.table import PolicyTable
from cobot_safety.model.cell import Cell, load_cell


def test_the_shipped_table_belongs_to_the_shipped_model(table: PolicyTable, cell: Cell) -> None:
    files = model_files(cell)
    assert [f.role for f in files] == [RISK_MODEL, PROCESS_MODEL]
    assert [f.path.name for f in files] == ["risk-model.yaml", "process.yaml"]
    assert check_model(table.meta, files) == []


def test_a_different_recorded_hash_is_a_mismatch_naming_both_hashes_and_files(table: PolicyTable, cell: Cell) -> None:
    meta = copy.deepcopy(table.meta)
    meta["model"][RISK_MODEL]["sha256"] = "0" * 64
    files = model_files(cell)
    mismatches = check_model(meta, files)
    assert len(mismatches) == 1
    only = mismatches[0]
    assert only.loaded == files[0] and only.recorded_sha256 == "0" * 64 and only.recorded_file == "risk-model.yaml"
    message = refusal("tables/x.json", mismatches)
    assert "tables/x.json" in message and str(files[0].path) in message
    assert "0" * 64 in message and files[0].sha256 in message and "--allow-model-mismatch" in message
    assert "process.yaml" not in message  # the process model matches: not named


def test_an_edited_process_model_is_a_mismatch(table: PolicyTable, broken: Callable[[str, str, str], Path]) -> None:
    risk = broken("process.yaml", "name:", "name:  ")  # the same model, other bytes
    mismatches = check_model(table.meta, model_files(load_cell(risk)))
    assert [m.loaded.role for m in mismatches] == [PROCESS_MODEL]
    assert mismatches[0].recorded_sha256 == table.meta["model"][PROCESS_MODEL]["sha256"] != mismatches[0].loaded.sha256


def test_a_table_that_records_no_model_hash_is_a_mismatch(table: PolicyTable, cell: Cell) -> None:
    for meta in ({}, {"model": {"name": "workcell"}}, {"model": {RISK_MODEL: {"file": "risk-model.yaml"}}}):
        mismatches = check_model(meta, model_files(cell))
        assert [m.loaded.role for m in mismatches] == [RISK_MODEL, PROCESS_MODEL]
        assert all(m.recorded_sha256 is None for m in mismatches)
        assert refusal("t.json", mismatches).count("the table records no model hash") == 2


def test_the_verified_figures_in_one_line(table: PolicyTable) -> None:
    line = verified_figures(table.meta)
    assert "\n" not in line
    assert "HC=HCSrmstIdleVis, HCres=HCres2, HRW=HRWmit2, HS=pflim" in line
    assert "mdp: min 0 mean 0.2294 max 1" in line and "dtmc: min 0.9264 mean 0.9585 max 1" in line
    assert verified_figures({}) == "configuration not recorded; verified mishap freedom not recorded"
