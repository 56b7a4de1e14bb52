"""Teardown hangs planted in nodes after their run is complete: reported, and no failure.

The hang is planted from the test, not in the project: a ``sitecustomize`` on
PYTHONPATH (every child Python reads it) makes ``rclpy.node.Node.destroy_node``
block forever in the nodes named in the environment, as rclpy does when DDS
hangs while destroying a publisher.  In separate processes it is planted in
the clock (the lead, whose end ends the run) and in the robot (a member);
composed, in the robot.  Everything else is the real run: real
processes (or the composed host), real DDS, the real bag and verifier.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from twin_run import run_graph

HANG_NODE = "COBOT_TEST_HANG_IN_DESTROY"
CRASH_NODE = "COBOT_TEST_CRASH_IN_RUN"
SITECUSTOMIZE = f'''
import os
if os.environ.get("{HANG_NODE}"):
    import threading
    import rclpy.node

    _destroy = rclpy.node.Node.destroy_node

    def destroy_node(self):
        if self.get_name() in os.environ["{HANG_NODE}"].split(","):
            print("planted: destroy_node of " + self.get_name() + " hangs", flush=True)
            threading.Event().wait()
        return _destroy(self)

    rclpy.node.Node.destroy_node = destroy_node
if os.environ.get("{CRASH_NODE}"):
    import cobot_safety.sim.spin as _spin

    _spin_all = _spin.spin

    def spin(nodes, stop, context=None, until=None, pollers=()):
        if nodes[0].get_name() != os.environ["{CRASH_NODE}"]:
            return _spin_all(nodes, stop, context, until, pollers)
        _spin_all(nodes, stop, context, lambda: nodes[0].steps_run >= 20, pollers)
        print("planted: " + nodes[0].get_name() + " crashes 20 steps into the run", flush=True)
        raise RuntimeError("planted crash")  # its traceback comes after the teardown, which hangs

    _spin.spin = spin
'''


@pytest.fixture
def hang_env(tmp_path: Path, ros_child_env: dict[str, str]) -> dict[str, str]:
    """The environment of a run whose clock and robot hang in destroy_node."""
    site = tmp_path / "site"
    site.mkdir()
    (site / "sitecustomize.py").write_text(SITECUSTOMIZE)
    env = dict(ros_child_env)
    env["PYTHONPATH"] = os.pathsep.join([str(site), *filter(None, [env.get("PYTHONPATH")])])
    env[HANG_NODE] = "clock,robot"
    return env


def test_a_campaign_test_whose_nodes_hang_in_teardown_passes_with_the_hangs_counted(tmp_path, hang_env) -> None:
    out = tmp_path / "c"
    done = subprocess.run([sys.executable, "-m", "cobot_safety.campaign", "--use-case", "U", "--tests", "1", "--seed",
                           "11", "--jobs", "1", "--out", str(out), "--json"],
                          capture_output=True, text=True, timeout=600, env=hang_env)
    result = json.loads((out / "tests" / "001" / "result.json").read_text())
    log = (out / "tests" / "001" / "log.txt").read_text()
    for node in ("clock", "robot"):  # the hangs really happened, in separate processes
        assert f"planted: destroy_node of {node} hangs" in log
    assert result["exit_code"] == 0, log[-3000:]  # run_graph passed
    hangs = result["teardown_hangs"]  # the planted two; under load a real DDS hang of another node may join them
    assert result["status"] == "passed" and {"clock", "robot"} <= set(hangs), hangs
    assert result["summary"]["lost"] == {} and result["verification"]["verdict"] == "PASS"  # the bag is complete
    summary = json.loads((out / "summary.json").read_text())
    assert summary["passed"] == 1 and summary["failed"] == []
    assert summary["teardown_hangs"] == {"count": len(hangs), "tests": {"1": hangs}}
    assert done.returncode == 0
    assert "teardown hangs" in Path(summary["report"]).read_text()


def test_a_composed_run_whose_robot_hangs_in_teardown_ends_and_reports_it(tmp_path, hang_env) -> None:
    hang_env[HANG_NODE] = "robot"
    done, summary = run_graph("--compose", "--sim-limit", "8", "--bag", str(tmp_path / "b"), env=hang_env, timeout=120)
    assert summary is not None, done.stderr[-3000:]
    assert "planted: destroy_node of robot hangs" in done.stdout + done.stderr
    assert summary["teardown_hangs"] == ["robot"]
    assert summary["ok"] and summary["lost"] == {} and summary["factors"] is not None  # the bag is complete
    assert done.returncode == 0, done.stderr[-3000:]


def test_a_node_that_crashed_and_then_hangs_in_teardown_still_fails_the_run(tmp_path, hang_env) -> None:
    hang_env.update({HANG_NODE: "robot", CRASH_NODE: "robot"})
    done, summary = run_graph("--sim-limit", "6", "--bag", str(tmp_path / "b"), env=hang_env, timeout=240)
    assert summary is not None, done.stderr[-3000:]
    assert "planted: robot crashes" in done.stderr and "planted: destroy_node of robot hangs" in done.stderr
    assert done.returncode == 1 and not summary["ok"]
    # the robot's hang is no teardown hang: it never finished its part (another node's real DDS hang may be listed)
    assert summary["died"]["robot"]["how"] == "exit code 1" and "robot" not in summary.get("teardown_hangs", [])
