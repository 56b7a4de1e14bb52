"""Each variant of U shows, in a real twin run (in memory), the combination it exists for, and passes."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from cobot_safety.campaign.coverage import names, shown
from cobot_safety.campaign.runner import trace_of
from cobot_safety.config.location import config_dir

# variant -> (the combination, its values by name) that only this variant shows in the twin
PURPOSE = {
    "U_late": (("rloc", "hloc"), ("sharedTbl", "atWeldSpot")),
    "U_early": (("wact", "hloc"), ("welding", "atWeldSpot")),
}


@pytest.mark.parametrize("variant", sorted(PURPOSE))
def test_the_variant_shows_its_combination_and_passes(variant, tmp_path, ros_child_env, cell) -> None:
    bag = tmp_path / "bag"
    done = subprocess.run([sys.executable, "-m", "cobot_safety.run_graph", "--engine", "direct", "--verify", "--json",
                           "--scenario", str(config_dir() / "scenarios" / f"{variant}.yaml"), "--seed", "3",
                           "--bag", str(bag)], capture_output=True, text=True, timeout=300, env=ros_child_env)
    assert done.returncode == 0, done.stderr[-3000:]
    summary = json.loads(done.stdout.strip().splitlines()[-1])
    assert summary["accidents"] == [] and summary["verification"]["verdict"] == "PASS"
    combo, expected = PURPOSE[variant]
    seen = {names(cell, combo, values) for values in shown(trace_of(bag), combo)}
    assert expected in seen, f"{variant}: expected {combo} = {expected} in the trace, found {sorted(seen)}"
