"""The shipped controller (config/controllers/default.json) is what the models give today.

It is the pareto choice, extracted as a policy table; regenerating it from
the models must give the same file, so it never goes stale when a model changes.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SHIPPED = REPO / "config" / "controllers" / "default.json"


def test_the_shipped_controller_is_regenerated_identically(tmp_path: Path) -> None:
    front = tmp_path / "front"
    for args in (["pareto", "--out", str(front)], ["policy", "--chosen", str(front / "chosen.json"), "--out", str(tmp_path / "t.json")]):
        done = subprocess.run([sys.executable, "-m", "cobot_safety.synthesis", *args], cwd=REPO, capture_output=True,
                              text=True, timeout=600)
        assert done.returncode == 0, done.stderr[-3000:]
    regenerated = json.loads((tmp_path / "t.json").read_text())
    shipped = json.loads(SHIPPED.read_text())
    assert regenerated == shipped, "config/controllers/default.json is stale: run `make controller`"
    assert shipped["configuration"] == json.loads((front / "chosen.json").read_text())["chosen"]["controller"]
