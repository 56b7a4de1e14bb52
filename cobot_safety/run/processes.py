"""Every node of the graph in its own process, under the launcher (run_graph without --compose).

The launcher knows processes, not runs: this host turns the graph into
process specs, kills a node's process when a ``kill`` fault's sim time
passes (following /clock from outside, like any observer), and says how the
run ended in the same terms as the composed host.  A node that dies unplanned
(killed from outside, crashed) leaves the run as a killed one does: only the
clock and the snooper are essential to it.
"""

from __future__ import annotations

import sys

from cobot_safety.launch import LaunchOptions, run_launch
from cobot_safety.launch.spec import NodeSpec
from cobot_safety.run.faults import Killer, SimTimeWatcher
from cobot_safety.run.graph import CLOCK, SNOOPER, Node
from cobot_safety.run.outcome import RunOutcome
from cobot_safety.run.plan import RunPlan


def run_separate(nodes: list[Node], domain_id: int, plan: RunPlan) -> RunOutcome:
    from cobot_safety.launch.graph_probe import RclpyGraphProbe

    specs = []
    for node in nodes:
        ros = ["--ros-args", "-r", f"__node:={node.name}", *[x for r in plan.remaps for x in ("-r", r)]]
        specs.append(NodeSpec(node.name, (sys.executable, "-m", node.module, *node.args, *ros), node.name))
    watcher = SimTimeWatcher(domain_id) if plan.kills else None
    killer = Killer(plan.kills, (lambda: watcher.now) if watcher else (lambda: 0.0))
    try:
        result = run_launch(specs, domain_id, RclpyGraphProbe,
                            LaunchOptions(discovery_timeout_s=plan.discovery_timeout_s, lead=CLOCK,
                                          essential=frozenset({CLOCK, SNOOPER})),
                            output=sys.stderr, on_poll=killer.poll, tolerated=killer.killed)
    finally:
        if watcher is not None:
            watcher.close()
    died = {d.name: d.how for d in result.departed}
    return RunOutcome(result.ok, result.reason, result.exit_code, len(specs), dict(killer.times), died)
