"""The two-operator cell (config/workcell/two-operators) and its shipped controller.

Regenerating config/controllers/two-operators.json (`make controller`) runs the
design-space search on a model of some 36,000 states and takes about ten
minutes, so the suite checks what keeps the table fresh cheaply: the table records
the model files as they are, and the model's figures are the table's.  The full
regeneration is in test/benchmarks/bench_two_operators.py.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pytest

from cobot_safety.controller.table import PolicyTable
from cobot_safety.model.cell import load_cell
from cobot_safety.synthesis.generation.design_space import parse_controller
from cobot_safety.synthesis.storm.evaluate import Evaluator

REPO = Path(__file__).resolve().parents[2]
MODEL = REPO / "config" / "workcell" / "two-operators" / "risk-model.yaml"
SHIPPED = REPO / "config" / "controllers" / "two-operators.json"


@pytest.fixture(scope="module")
def table() -> dict:
    return json.loads(SHIPPED.read_text())


def test_the_shipped_table_records_the_model_files_as_they_are(table) -> None:
    for role, path in (("risk_model", MODEL), ("process_model", MODEL.parent / "process.yaml")):
        recorded = table["model"][role]["sha256"]
        assert recorded == hashlib.sha256(path.read_bytes()).hexdigest(), f"{path.name} changed: run `make controller`"


def test_the_models_figures_are_the_tables(table) -> None:
    cell = load_cell(MODEL)
    config = parse_controller(cell, ",".join(f"{k}={v}" for k, v in table["configuration"].items()))
    figures = Evaluator(cell, "mdp", table["constants"]).evaluate([config])[0].to_json()
    shipped = table["verified"]["mdp"]
    assert figures.keys() == shipped.keys() and figures["controller"] == shipped["controller"]
    for key in ("states", "transitions", "hazard_states"):
        assert figures[key] == shipped[key], key
    floats = [k for k, v in shipped.items() if isinstance(v, float)]
    assert {k: figures[k] for k in floats} == pytest.approx({k: shipped[k] for k in floats}, rel=1e-9)
    assert figures["mishap_freedom"] == pytest.approx(shipped["mishap_freedom"], rel=1e-9)
    assert table["model"]["states"] == figures["states"] > 20 * 1161  # the one-operator model has 1161


def test_the_table_covers_two_people_at_once(table) -> None:
    """The observations only two people make: the barrier broken while the range finder sees
    someone, with HRW and HS (or HC) being handled together."""
    loaded = PolicyTable.from_json(table)
    names = loaded.encodings
    both = [k for k in loaded.entries if dict(zip(loaded.key_names, k, strict=True))["lgtBar"] == 1
            and names["rngDet"][dict(zip(loaded.key_names, k, strict=True))["rngDet"]] != "far"]
    assert both
    phases = [dict(zip(loaded.key_names, k, strict=True)) for k in loaded.entries]
    assert any(p["HRWp"] != 0 and p["HSp"] != 0 for p in phases)
    assert any(p["HRWp"] != 0 and p["HCp"] != 0 for p in phases)
