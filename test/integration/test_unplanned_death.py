"""A node that dies unplanned leaves the run as a ``--fault kill:`` does: the others go on to the run's end,
the summary names the node, run_graph exits 1, and the bag is complete (no ``.partial``)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
from pathlib import Path

from launcher_run import STARTED
from twin_run import messages

from cobot_safety.encodings import SafetyMode

# The operator reacts to the workbench notification the safety controller requested (at 3.1 s sim,
# use case U, seed 1): the run is under way and the controller has acted in it.
UNDER_WAY = "workbench notification:"
HANG_GUARD_S = 240.0
# The deaths come at 3-5 s sim; 10 s leaves the others time to go on (and the controller's stop to show).
SIM_LIMIT_S = 10.0


def launcher_pid(line: str, node: str) -> int | None:
    """The pid from the launcher's "[launch] started NODE (pid N): ..." line."""
    started = STARTED.match(line)
    return int(started.group(2)) if started and started.group(1) == node else None


def test_a_node_killed_from_outside_leaves_the_run_and_the_run_fails(tmp_path, ros_child_env, ros_domain) -> None:
    bag, summary = tmp_path / "bag", tmp_path / "summary.json"
    with summary.open("w") as out:
        run = subprocess.Popen([sys.executable, "-m", "cobot_safety.run_graph", "--json", "--sim-limit", str(SIM_LIMIT_S),
                                "--bag", str(bag), "--domain-id", str(ros_domain)], env=ros_child_env, stdout=out,
                               stderr=subprocess.PIPE, text=True)
    stderr: list[str] = []
    killed = threading.Event()

    def follow() -> None:  # kill the controller from outside once the run is under way, read on to the end
        assert run.stderr is not None
        pid = None
        for line in run.stderr:
            stderr.append(line)
            pid = pid or launcher_pid(line, "safety_controller")
            if UNDER_WAY in line and pid is not None and not killed.is_set():
                os.kill(pid, signal.SIGKILL)
                killed.set()

    reader = threading.Thread(target=follow, daemon=True)
    reader.start()
    try:
        run.wait(timeout=HANG_GUARD_S)
    finally:
        run.kill()
    reader.join(10)
    log = "".join(stderr)[-4000:]
    assert killed.is_set(), log
    assert run.returncode == 1, log
    s = json.loads(next(line for line in summary.read_text().splitlines() if line.startswith("{")))
    death = s["died"]["safety_controller"]
    assert list(s["died"]) == ["safety_controller"] and death["how"] == "killed by SIGKILL", s["died"]
    assert 3.0 < death["at"] < SIM_LIMIT_S and s["killed"] == {} and "safety_controller" in s["dropped"]
    assert not s["ok"] and s["sim_seconds"] == SIM_LIMIT_S and s["lost"] == {}  # the others went on to the run's end
    assert s["accidents"] == []
    assert bag.is_dir() and not list(tmp_path.glob("*.partial"))
    modes = messages(bag, "/safety/mode_status")  # the rosbags Reader opens the bag
    assert SafetyMode(modes[-1][2].mode) == SafetyMode.STOPPED and death["at"] < modes[-1][1] <= death["at"] + 1.0
    assert sum(s["recorded"].values()) == len(messages(bag))


def test_a_node_that_raises_composed_leaves_the_run_and_the_run_fails(tmp_path, ros_child_env, ros_domain) -> None:
    """A bug in the light barrier's step (written in the helper) at 5 s sim; every node in one process."""
    bag = tmp_path / "bag"
    done = subprocess.run([sys.executable, "-m", "crashing_node", "light_barrier", "5", "--", "--compose", "--json",
                           "--sim-limit", str(SIM_LIMIT_S), "--bag", str(bag), "--domain-id", str(ros_domain)], env=ros_child_env,
                          capture_output=True, text=True, timeout=HANG_GUARD_S)
    assert done.returncode == 1, done.stderr[-4000:]
    s = json.loads(next(line for line in done.stdout.splitlines() if line.startswith("{")))
    death = s["died"]["light_barrier"]
    assert list(s["died"]) == ["light_barrier"] and death["how"] == "raised RuntimeError: deliberate crash at 5 s"
    assert death["at"] == 5.0 and "light_barrier" in s["dropped"] and s["killed"] == {}
    assert not s["ok"] and s["sim_seconds"] == SIM_LIMIT_S and s["lost"] == {}
    assert "node 'light_barrier' crashed and leaves the run" in done.stderr and "Traceback" in done.stderr
    barrier = [t for _, t, _ in messages(bag, "/cell/light_barrier")]
    assert barrier and max(barrier) < 5.0 and Path(bag).is_dir() and not list(tmp_path.glob("*.partial"))
    assert max(t for _, t, _ in messages(bag, "/scan")) >= SIM_LIMIT_S - 0.1  # the others went on
