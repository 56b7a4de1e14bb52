"""The Pareto front and the choice on it; hard constraints are never relaxed."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from cobot_safety.synthesis.search.pareto import Candidate, choose, non_dominated

REPO = Path(__file__).resolve().parents[2]


def cand(name: str, productivity: float, nuisance: float, risk: float) -> Candidate:
    return Candidate({}, name, {}, productivity, nuisance, risk, 0.0, 0.0, 0.0, {})


def test_the_front_keeps_exactly_the_non_dominated() -> None:
    a, b, c = cand("a", 2.0, 1.0, 5.0), cand("b", 1.0, 1.0, 1.0), cand("c", 1.5, 2.0, 6.0)  # c is dominated by a
    d = cand("d", 2.0, 1.0, 5.0)  # equal to a: not dominated
    front = non_dominated([a, b, c, d])
    assert {x.label for x in front} == {"a", "b", "d"}


def test_the_choice_is_the_knee() -> None:
    front = [cand("prod", 3.0, 0.0, 10.0), cand("safe", 1.0, 0.0, 0.0), cand("knee", 2.8, 0.0, 1.0)]
    assert choose(front).label == "knee"
    assert choose([]) is None


def test_nothing_feasible_is_said_and_not_relaxed(tmp_path: Path) -> None:
    out = tmp_path / "front"
    done = subprocess.run(
        [sys.executable, "-m", "cobot_safety.synthesis", "pareto", "--const", "T=10", "--population", "4",
         "--generations", "1", "--max-risk", "-1", "--out", str(out)],
        cwd=REPO, capture_output=True, text=True, timeout=600,
    )
    assert done.returncode == 1
    assert "no configuration satisfies the hard constraints; nothing was relaxed" in done.stderr
    assert json.loads(done.stdout)["feasible"] == 0
    assert not out.exists()


def test_configurations_that_break_well_formedness_are_out(cell) -> None:
    """HS=stopped makes HC undetectable (HC needs a permissive mode): Table 3 asks EF(HC & !final)."""
    from cobot_safety.synthesis.generation.design_space import parse_controller
    from cobot_safety.synthesis.search.pareto import well_formedness_violations

    stops = parse_controller(cell, "HC=HCSrmstIdleVis,HCres=HCres2,HRW=HRWmit2,HS=stopped")
    limits = parse_controller(cell, "HC=HCSrmstIdleVis,HCres=HCres2,HRW=HRWmit2,HS=pflim")
    found = well_formedness_violations(cell, "dtmc", {"alarmIntensity1": 0.5, "alarmIntensity2": 0.5}, [stops, limits])
    assert any(v.startswith("HC can occur during a cycle (EF(HC & !final)") for v in found[stops.key()])
    assert found[limits.key()] == []
