"""The misuse case MU under the two-operator controller: one direct-engine run, verified.

Under the shipped one-operator controller every MU run fails hs_detected and
hrw_mitigated (the controller meets an observation its model never reaches and
stops the cell); the two-operator controller must pass every property with no
accident, handling HRW and HS at once.  The 100-test campaign is in
test/benchmarks/bench_two_operators.py.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from twin_run import run_graph

TABLE = Path(__file__).resolve().parents[2] / "config" / "controllers" / "two-operators.json"


@pytest.fixture(scope="module")
def mu_run(tmp_path_factory, ros_child_env_module) -> dict:
    bag = tmp_path_factory.mktemp("mu") / "bag"
    done, summary = run_graph("--scenario", "MU", "--controller", str(TABLE), "--engine", "direct", "--verify",
                              "--bag", str(bag), env=ros_child_env_module)
    assert done.returncode == 0 and summary is not None, done.stderr[-3000:]
    return summary


def test_mu_passes_every_property_without_accident(mu_run) -> None:
    failed = [p["name"] for p in mu_run["verification"]["properties"] if p["verdict"] != "PASS"]
    assert failed == [] and mu_run["accidents"] == [] and mu_run["cycle_completed"]


def test_hrw_and_hs_are_handled_at_once(mu_run) -> None:
    phase: dict[str, str] = {}
    together = False
    for _, factor, new in mu_run["phase_changes"]:
        phase[factor] = new
        together |= phase.get("HRW", "INACT") != "INACT" and phase.get("HS", "INACT") != "INACT"
    assert together
    assert all(mu_run["factors"][f]["activated"] >= 1 for f in ("HRW", "HS", "HC"))
