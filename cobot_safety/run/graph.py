"""The node graph of a run, as data: which nodes, which modules, which arguments.

One home for the node names: the graph below is what run_graph launches (as
processes) or composes (in one process), what the clock waits for, and what
--without may leave out.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from cobot_safety.controller.provenance import ALLOW_FLAG
from cobot_safety.node_common import SAFETY_CONTROLLER
from cobot_safety.run.ur_robot import UR_FACE_ARGS, UR_NODES
from cobot_safety.sim.hosting import LED_FLAG, LIVE_FLAG

CLOCK = "clock"
SNOOPER = "snooper"
MONITOR = "monitor"  # with --monitor: the runtime properties checked while the run goes on
MONITOR_MODULE = "cobot_safety.monitor.node"

# name -> module; the operators come from the scenario (one node per person).
NODES: dict[str, str] = {
    "robot": "cobot_twin.nodes.robot_node",
    "welder": "cobot_twin.nodes.welder_node",
    "laser_scanner": "cobot_twin.nodes.laser_scanner",
    "light_barrier": "cobot_twin.nodes.light_barrier",
    "range_classifier": "cobot_safety.perception.node",
    SAFETY_CONTROLLER: "cobot_safety.controller.node",
    "process_controller": "cobot_twin.nodes.process_node",
    SNOOPER: "cobot_safety.record.snooper",
}
# the nodes a silence fault can quiet: the sensor twins (cobot_twin.nodes.sensor_nodes)
SENSORS = ("laser_scanner", "light_barrier")
OPERATOR_MODULE = "cobot_twin.nodes.operator_node"
CLOCK_MODULE = "cobot_safety.sim.clock_node"


@dataclass(frozen=True)
class Node:
    name: str
    module: str
    args: tuple[str, ...]


@dataclass
class GraphOptions:
    scenario: str
    operators: list[str]
    seed: int
    rate: float
    step: float
    sim_limit: float
    linger: float
    controller: str | None  # policy table path, "none", "always-stop"
    constants: dict[str, float]  # design parameters for the people's obedience
    bag: Path
    storage: str
    waits: list[float] | None = None
    snapshots: Path | None = None
    without: list[str] = field(default_factory=list)
    silence: dict[str, float] = field(default_factory=dict)  # sensor node -> sim time it falls silent
    meta: dict[str, str] = field(default_factory=dict)
    config: Path | None = None
    process_status: str = "process/status"  # the process controller's status topic: it ends the run
    outside_members: list[str] = field(default_factory=list)  # nodes started elsewhere that join the lockstep run
    allow_model_mismatch: bool = False  # the controller runs a table synthesised from other model files
    live: bool = False  # every node live on the ROS clock; the clock node only leads the start and the end
    robot: str = "direct"  # the robot twin's face: direct (robot/*), or ur (the UR driver's, with the ur_adapter)
    monitor: bool = False  # the online monitor joins the run
    props: Path | None = None  # the monitor's properties file (default: the shipped one)


def operator_node_name(person: str) -> str:
    return person


def all_names(operators: list[str], robot: str = "direct") -> list[str]:
    return [operator_node_name(p) for p in operators] + list(NODES) + (list(UR_NODES) if robot == "ur" else [])


def build(opts: GraphOptions, summaries: Path) -> list[Node]:
    """The nodes to run, the clock first; each writes its summary into ``summaries``."""
    names = all_names(opts.operators, opts.robot)
    unknown = sorted(set(opts.without) - set(names))
    if unknown:
        raise ValueError(f"--without: expected nodes of the graph ({', '.join(names)}), "
                         f"found {', '.join(unknown)}")
    common = ["--seed", str(opts.seed)] + (["--config", str(opts.config)] if opts.config else [])
    nodes: list[Node] = []
    for person in opts.operators:
        args = [*common, "--scenario", opts.scenario, "--operator-id", person]
        if opts.waits is not None:
            args += ["--waits", ",".join(f"{w:g}" for w in opts.waits)]
        if opts.constants:
            args += ["--const", ",".join(f"{k}={v!r}" for k, v in sorted(opts.constants.items()))]
        nodes.append(Node(operator_node_name(person), OPERATOR_MODULE, tuple(args)))
    for name, module in NODES.items():
        args = list(common)
        if name == SAFETY_CONTROLLER and opts.controller is not None:
            args += ["--controller", opts.controller]
        if name == SAFETY_CONTROLLER and opts.allow_model_mismatch:
            args += [ALLOW_FLAG]
        if name in opts.silence:
            args += ["--silence-at", f"{opts.silence[name]:g}"]
        if name == SNOOPER:
            args = ["--bag", str(opts.bag), "--storage", opts.storage] + (["--config", str(opts.config)] if opts.config else [])
            args += [x for k, v in sorted(opts.meta.items()) for x in ("--meta", f"{k}={v}")]
            if opts.snapshots is not None:
                args += ["--snapshots", str(opts.snapshots)]
        if name == "robot" and opts.robot == "ur":
            args += UR_FACE_ARGS
        nodes.append(Node(name, module, tuple(args)))
        if name == "robot" and opts.robot == "ur":  # after the robot: the adapter waits for the face's services
            nodes += [Node(ur, module, (*common, *ur_args)) for ur, (module, ur_args) in UR_NODES.items()]
    if opts.monitor:
        nodes.append(Node(MONITOR, MONITOR_MODULE, (*common, *(["--props", str(opts.props)] if opts.props else []))))
    nodes = [n for n in nodes if n.name not in opts.without]
    members = [n.name for n in nodes] + list(opts.outside_members)
    clock_args = ["--members", ",".join(members), "--step", f"{opts.step:g}", "--rate", f"{opts.rate:g}",
                  "--sim-limit", f"{opts.sim_limit:g}", "--linger", f"{opts.linger:g}", "--until-cycle",
                  "--process-status", opts.process_status]
    if opts.live:
        clock_args.append(LIVE_FLAG)
        nodes = [Node(n.name, n.module, (*n.args, LIVE_FLAG, LED_FLAG)) for n in nodes]
    clock = Node(CLOCK, CLOCK_MODULE, tuple(clock_args))
    return [Node(n.name, n.module, (*n.args, "--summary", str(summaries / f"{n.name}.json"))) for n in [clock, *nodes]]
