"""Every node of the graph in its own process, under the launcher (run_graph without --compose).

The launcher knows processes, not runs: this host turns the graph into
process specs, kills a node's process for a ``kill`` fault while the clock
holds before the fault's step (cobot_safety.run.kill_link), and says how the
run ended in the same terms as the composed host.  A node that dies unplanned
(killed from outside, crashed) leaves the run as a killed one does: only the
clock and the snooper are essential to it.  A node whose summary says its
part of the run was complete but whose teardown then hung (sim.spin) does not
fail the run: the launcher lists it, and the summary reports it.
"""

from __future__ import annotations

import sys
from pathlib import Path

from cobot_safety.launch import LaunchOptions, run_launch
from cobot_safety.launch.spec import NodeSpec
from cobot_safety.node_common import remap_args
from cobot_safety.run.graph import CLOCK, SNOOPER, Node
from cobot_safety.run.kill_link import HoldLink, Killer
from cobot_safety.run.outcome import RunOutcome
from cobot_safety.run.plan import RunPlan
from cobot_safety.sim.spin import stopped_cleanly


def run_separate(nodes: list[Node], domain_id: int, plan: RunPlan) -> RunOutcome:
    from cobot_safety.launch.graph_probe import RclpyGraphProbe

    specs = []
    for node in nodes:
        ros = remap_args([f"__node:={node.name}", *plan.remaps])
        holds = ("--hold-at", ",".join(repr(f.at) for f in plan.kills)) if node.name == CLOCK and plan.kills else ()
        specs.append(NodeSpec(node.name, (sys.executable, "-m", node.module, *node.args, *holds, *ros), node.name))
    link = HoldLink(domain_id) if plan.kills else None
    killer = Killer(plan.kills, link)
    summaries = {node.name: _summary_path(node) for node in nodes}
    try:
        result = run_launch(specs, domain_id, RclpyGraphProbe,
                            LaunchOptions(discovery_timeout_s=plan.discovery_timeout_s, lead=CLOCK,
                                          essential=frozenset({CLOCK, SNOOPER})),
                            output=sys.stderr, on_poll=killer.poll, tolerated=killer.killed,
                            work_done=lambda name: summaries[name] is not None and stopped_cleanly(summaries[name]))
    finally:
        if link is not None:
            link.close()
    died = {d.name: d.how for d in result.departed}
    return RunOutcome(result.ok, result.reason, result.exit_code, len(specs), dict(killer.times), died,
                      result.teardown_hangs)


def _summary_path(node: Node) -> Path | None:
    """Where the node writes its summary (graph.build gives every node one)."""
    args = list(node.args)
    return Path(args[args.index("--summary") + 1]) if "--summary" in args else None
