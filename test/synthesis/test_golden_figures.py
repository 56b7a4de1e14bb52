"""Every figure of ``evaluate --all --json`` for the case study, against committed golden files.

The reference oracle checks the figures against the paper's authors' models,
but only where ``../shared`` is present; Table 6 checks only productivity and
risk.  These golden files let a clean clone check every figure of all 37
configurations in both settings: rewards, probabilities, mishap freedom and
state counts.  Integers must match exactly, other numbers within 1e-9
relative.

``--jobs 1`` is fixed because unbounded probabilities depend, within the
solver's precision, on which configurations share a build (value iteration
stops on a criterion over the whole family), and the default splits by the
machine's cores.  The output holds no timings or paths (progress goes to
stderr), so the files are the command's stdout as it is.  Regenerate them
only when a figure is meant to change, and say so in the commit:

    .venv/bin/python -m cobot_safety.synthesis evaluate --model config/workcell/risk-model.yaml \
        --all --json --jobs 1 --setting mdp > test/synthesis/golden/evaluate_all_mdp.json
    (and the same with dtmc)
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
GOLDEN = Path(__file__).resolve().parent / "golden"
MODEL = REPO / "config" / "workcell" / "risk-model.yaml"  # the checkout's, not an installed copy
REL_TOL = 1e-9


def mismatches(expected: object, found: object, where: str = "") -> list[str]:
    """Where ``found`` differs from ``expected``: structure and integers exactly, floats within REL_TOL."""
    here = where or "document"
    if isinstance(expected, dict) and isinstance(found, dict):
        if expected.keys() != found.keys():
            return [f"{here}: fields {sorted(expected)} expected, found {sorted(found)}"]
        return [m for key in expected for m in mismatches(expected[key], found[key], f"{where}.{key}")]
    if isinstance(expected, list) and isinstance(found, list):
        if len(expected) != len(found):
            return [f"{here}: {len(expected)} items expected, found {len(found)}"]
        return [m for i, (e, f) in enumerate(zip(expected, found, strict=True)) for m in mismatches(e, f, f"{where}[{i}]")]
    if isinstance(expected, float) and isinstance(found, (int, float)) and not isinstance(found, bool):
        return [] if math.isclose(expected, found, rel_tol=REL_TOL, abs_tol=0.0) else [f"{here}: {expected!r} expected, found {found!r}"]
    if type(expected) is not type(found) or expected != found:
        return [f"{here}: {expected!r} expected, found {found!r}"]
    return []


@pytest.mark.parametrize("setting", ["mdp", "dtmc"])
def test_every_figure_of_evaluate_all_is_unchanged(setting: str) -> None:
    done = subprocess.run(
        [sys.executable, "-m", "cobot_safety.synthesis", "evaluate", "--model", str(MODEL.relative_to(REPO)),
         "--all", "--json", "--jobs", "1", "--setting", setting],
        cwd=REPO, capture_output=True, text=True, timeout=600,
    )
    assert done.returncode == 0, done.stderr[-3000:]
    expected = json.loads((GOLDEN / f"evaluate_all_{setting}.json").read_text())
    found = json.loads(done.stdout)
    assert len(expected) == 37
    labels = [json.dumps(row["controller"]) if row["controller"] else "none" for row in expected]
    problems = [f"{labels[int(m[1:m.index(']')])]}{m[m.index(']') + 1:]}" if m.startswith("[") else m
                for m in mismatches(expected, found)]
    assert not problems, f"{len(problems)} figure(s) changed in the {setting} setting:\n" + "\n".join(problems[:40])


def test_the_comparison_notices_a_change() -> None:
    golden = json.loads((GOLDEN / "evaluate_all_mdp.json").read_text())
    row = golden[3]
    assert mismatches(golden, json.loads(json.dumps(golden))) == []
    for field, value in (("productivity", row["productivity"] * (1 + 1e-8)), ("states", row["states"] + 1),
                         ("states", float(row["states"])), ("controller", None)):
        changed = json.loads(json.dumps(golden))
        changed[3][field] = value
        assert [m.split(":")[0] for m in mismatches(golden, changed)] == [f"[3].{field}"], field
    changed = json.loads(json.dumps(golden))
    changed[3]["mishap_freedom"]["mean"] *= 1 + 1e-10  # within the tolerance
    assert mismatches(golden, changed) == []
    del changed[3]["risk_HC"]
    assert mismatches(golden, changed)
