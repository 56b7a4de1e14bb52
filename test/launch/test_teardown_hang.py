"""The launcher tells a node that hung in its teardown after a complete run from one that failed.

Real child processes under the real launcher; they are not ROS nodes (no
discovery to wait for), because what is judged is how a process ends and
what its summary says.  The lead ("clock") ends the run once the other node
has written its summary, or has ended.
"""

from __future__ import annotations

import io
import json
import sys
from pathlib import Path

from cobot_safety.launch import LaunchOptions, run_launch
from cobot_safety.launch.shutdown import StopCause
from cobot_safety.launch.spec import NodeSpec
from cobot_safety.sim.spin import EXIT_TEARDOWN_HUNG, STOPPED_CLEANLY, stopped_cleanly

# The lead: waits (bounded) until the file exists, then ends the run cleanly.
LEAD = """
import pathlib, sys, time
deadline = time.monotonic() + 30
while not pathlib.Path(sys.argv[1]).exists() and time.monotonic() < deadline:
    time.sleep(0.02)
"""

# A node that wrote its summary and then will not exit: SIGINT and SIGTERM only set a flag
# and SIGUSR1 dumps its stacks, as in a node stuck in a C call during its teardown.
STUBBORN = """
import json, sys, time
from pathlib import Path
from cobot_safety.sim.spin import StopFlag, write_summary
StopFlag().install()
data = json.loads(sys.argv[2])
if data is not None:
    write_summary(Path(sys.argv[1]), data)
else:
    Path(sys.argv[1] + ".started").write_text("")
time.sleep(600)
"""

# A node whose work was complete and whose teardown hangs: the bounded teardown ends it.
HUNG_TEARDOWN = """
import sys, threading
from pathlib import Path
from cobot_safety.sim.spin import teardown

class HangingNode:
    def destroy_node(self):
        threading.Event().wait()

Path(sys.argv[1]).write_text('{"stopped_cleanly": true}')
teardown(HangingNode(), clean=True)
"""

OPTIONS = LaunchOptions(discovery_timeout_s=5.0, sigint_timeout_s=0.5, sigterm_timeout_s=0.5,
                        poll_interval_s=0.02, lead="clock", essential=frozenset({"clock"}))


class NoGraph:
    def visible_nodes(self) -> set[str]:
        return set()

    def close(self) -> None:
        pass


def launch(worker: tuple[str, ...], wait_for: Path, summary: Path):
    specs = [NodeSpec("clock", (sys.executable, "-c", LEAD, str(wait_for))),
             NodeSpec("worker", (sys.executable, "-c", *worker))]
    return run_launch(specs, 0, lambda _domain: NoGraph(), OPTIONS, output=io.StringIO(), log_sink=io.StringIO(),
                      work_done=lambda name: name == "worker" and stopped_cleanly(summary))


def test_a_node_killed_after_a_complete_run_only_hung_in_its_teardown(tmp_path: Path) -> None:
    summary = tmp_path / "worker.json"
    result = launch((STUBBORN, str(summary), json.dumps({STOPPED_CLEANLY: True})), summary, summary)
    assert result.ok, result.reason
    assert result.teardown_hangs == ["worker"]
    worker = next(o for o in result.outcomes if o.name == "worker")
    assert worker.stopped_by is StopCause.SIGKILL  # it really would not exit


def test_a_node_killed_after_an_unclean_run_fails_the_launch(tmp_path: Path) -> None:
    summary = tmp_path / "worker.json"
    result = launch((STUBBORN, str(summary), json.dumps({STOPPED_CLEANLY: False})), summary, summary)
    assert not result.ok
    assert result.failed_nodes == ["worker"] and "did not stop cleanly" in result.reason
    assert result.teardown_hangs == []


def test_a_node_killed_before_it_wrote_a_summary_fails_the_launch(tmp_path: Path) -> None:
    summary = tmp_path / "worker.json"
    started = tmp_path / "worker.json.started"
    result = launch((STUBBORN, str(summary), "null"), started, summary)
    assert not result.ok
    assert result.failed_nodes == ["worker"]
    assert result.teardown_hangs == []


def test_a_node_ended_by_its_bounded_teardown_before_the_lead_is_no_departure(tmp_path: Path) -> None:
    summary = tmp_path / "worker.json"
    gone = tmp_path / "gone"
    # the lead waits for a file nobody writes: the launch goes on until the worker has ended (3 s)
    specs = [NodeSpec("clock", (sys.executable, "-c", LEAD + "\nimport sys; sys.exit(0)", str(gone))),
             NodeSpec("worker", (sys.executable, "-c", HUNG_TEARDOWN, str(summary)))]

    def poll(children) -> None:
        worker = next(c for c in children if c.name == "worker")
        if worker.poll() is not None:
            gone.write_text("")

    result = run_launch(specs, 0, lambda _domain: NoGraph(), OPTIONS, output=io.StringIO(), log_sink=io.StringIO(),
                        on_poll=poll, work_done=lambda _name: stopped_cleanly(summary))
    assert result.ok, result.reason
    assert result.departed == []
    assert result.teardown_hangs == ["worker"]
    assert next(o for o in result.outcomes if o.name == "worker").returncode == EXIT_TEARDOWN_HUNG
