"""Deploy on a real cell: `python -m cobot_safety.deploy --controller FILE`.

Starts the nodes a real cell needs from this project -- the safety controller,
the range classifier and the snooper (the recorder) -- live on the ROS clock,
all in this one process on one executor, against whatever drivers are on the
domain.  Nothing leads them: no clock node, no lockstep, no members to wait
for; they start at once and stop on Ctrl-C (SIGINT) or SIGTERM, and then the
bag is closed and renamed from its ``.partial`` name, complete.

The domain is the environment's ROS_DOMAIN_ID: a real cell has its own, so
nothing is leased here.  A policy table synthesised from other model files
than the loaded ones is refused (exit 2, both hashes named), as in run_graph,
unless ``--allow-model-mismatch``, which the bag's metadata records.

With ``--robot ur`` the ur_adapter and ur_location start too (before the recorder), against
whatever UR driver (ur_robot_driver) is on the domain: the adapter maps the controller's
safety modes onto the driver's services and wiring (config/ur.yaml), ur_location reports the
robot's location.  A driver service that is not there within the file's
startup_wait is an error naming it (exit 3), with no bag written.

The process controller is not offered: it is one of the twin's nodes
(cobot_twin), and this module imports neither the twin nor pybullet, so that a
cell's computer needs neither.  A cell's own process control drives the devices.

Exit status: 0 stopped by a signal, the bag complete; 2 bad input (a missing or
unreadable table, a table of another model, a bad --interface or --remap, a bag
path that exists), with nothing written; 3 (--robot ur) the UR driver missing.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import shlex
import sys
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from cobot_safety.config.folder import ConfigFolder
from cobot_safety.controller import node as controller_node
from cobot_safety.controller.provenance import (
    ALLOW_FLAG,
    check_model,
    model_files,
    recorded_cell,
    refusal,
)
from cobot_safety.controller.table import PolicyTable
from cobot_safety.interface.topics import Channel, Device
from cobot_safety.model.source import ModelError
from cobot_safety.perception import node as classifier_node
from cobot_safety.record import bags
from cobot_safety.record import snooper as snooper_node
from cobot_safety.record.stamps import stamp_skew
from cobot_safety.sim.hosting import LIVE_FLAG, add_host_options, make_hosted
from cobot_safety.sim.spin import StopFlag, spin
from cobot_safety.ur_adapter import location as ur_location_node
from cobot_safety.ur_adapter import node as ur_adapter_node
from cobot_safety.ur_adapter.calls import DriverMissing

EXIT_USAGE = 2
# a table that cannot be read (TableError), a missing configuration (ConfigNotFound), a bad file
BAD_INPUT = (ValueError, ModelError, OSError)
PROG = "python -m cobot_safety.deploy"
ROS_ARGS = "--ros-args"

# The deployed nodes, in the order they start: the recorder last, so that nothing fails after
# its bag exists (the UR adapter, with --robot ur, before it: it may find no driver).
DEPLOYED = (controller_node, classifier_node, snooper_node)
WITH_UR = (controller_node, classifier_node, ur_adapter_node, ur_location_node, snooper_node)


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    p.add_argument("--controller", type=Path, required=True, help="the policy table to enforce (a JSON file)")
    p.add_argument(ALLOW_FLAG, action="store_true",
                   help="run a policy table whose recorded model hashes differ from the loaded model's "
                        "(for experiments; a warning, and the mismatch is written into the bag's metadata)")
    p.add_argument("--config", type=Path, default=None, help="configuration folder (default: the installed one)")
    p.add_argument("--interface", type=Path, default=None,
                   help="the cell's topic map (default: the configuration's interface.yaml)")
    p.add_argument("--remap", action="append", default=[], metavar="FROM:=TO", help="remap a topic for every node")
    p.add_argument("--bag", type=Path, default=None, help="the bag to write (default runs/cell-<time>; must not exist)")
    p.add_argument("--storage", choices=("mcap", "sqlite3"), default="mcap")
    p.add_argument("--robot", choices=("none", "ur"), default="none",
                   help="ur: start the ur_adapter too, against the UR driver on the domain (config/ur.yaml)")
    return p


@dataclass(frozen=True)
class Deployment:
    """What to start, checked before anything is started or written."""

    controller: Path
    config: Path | None
    bag: Path
    storage: str
    remaps: tuple[str, ...]
    allow_model_mismatch: bool
    meta: dict[str, str] = field(default_factory=dict)  # the bag's custom data
    topics: dict[str, str] = field(default_factory=dict)  # interface key -> topic, as the nodes see it
    stamp_skew_limit: float = 1.0  # config/nodes.yaml recording.stamp_skew_limit: stamps further off are reported
    robot: str = "none"  # ur: the ur_adapter starts too


def plan(args: argparse.Namespace, command: list[str]) -> Deployment:
    """The deployment the command line asks for; one of BAD_INPUT on bad input."""
    if not args.controller.is_file():
        raise ValueError(f"--controller: expected a policy table file, found no file {args.controller}")
    bag = args.bag or Path("runs") / f"cell-{datetime.now(timezone.utc):%Y%m%d-%H%M%S}"
    if bag.exists():
        raise ValueError(f"--bag: expected a path that does not exist yet, found {bag}")
    folder = ConfigFolder.shared(args.config)
    if args.interface is not None:
        if not args.interface.is_file():
            raise ValueError(f"--interface: expected a topic map file, found no file {args.interface}")
        folder.use_interface(args.interface)
    topics = folder.topics.remapped(args.remap)
    table = PolicyTable.load(args.controller)
    meta = {bags.META_CONTROLLER: str(args.controller),
            bags.META_CONTROLLER_SHA256: hashlib.sha256(args.controller.read_bytes()).hexdigest(),
            bags.META_COMMAND: shlex.join(["python", "-m", "cobot_safety.deploy", *command])}
    if mismatches := check_model(table.meta, model_files(recorded_cell(folder, table.meta))):
        message = refusal(args.controller, mismatches)
        if not args.allow_model_mismatch:
            raise ValueError(message)
        print(f"deploy: warning: {ALLOW_FLAG}: {message}", file=sys.stderr, flush=True)
        meta[bags.META_MODEL_MISMATCH] = message
    return Deployment(args.controller, args.config, bag, args.storage, tuple(args.remap),
                      bool(mismatches), meta, {key: t.name for key, t in topics.topics.items()},
                      folder.nodes.recording.stamp_skew_limit, args.robot)


def node_args(deployment: Deployment) -> dict[str, list[str]]:
    """Each deployed node's own command line (module name -> arguments), live and unled."""
    config = ["--config", str(deployment.config)] if deployment.config else []
    controller = ["--controller", str(deployment.controller), *config]
    if deployment.allow_model_mismatch:
        controller.append(ALLOW_FLAG)
    snooper = ["--bag", str(deployment.bag), "--storage", deployment.storage, *config]
    snooper += [x for k, v in sorted(deployment.meta.items()) for x in ("--meta", f"{k}={v}")]
    return {controller_node.__name__: [*controller, LIVE_FLAG], classifier_node.__name__: [*config, LIVE_FLAG],
            ur_adapter_node.__name__: [*config, LIVE_FLAG], ur_location_node.__name__: [*config, LIVE_FLAG],
            snooper_node.__name__: [*snooper, LIVE_FLAG]}


def start(deployment: Deployment) -> list[Any]:
    """The deployed nodes, hosted live and started; if one fails, those made are destroyed and
    no bag is left behind."""
    made: list[Any] = []
    arguments = node_args(deployment)
    try:
        for module in WITH_UR if deployment.robot == "ur" else DEPLOYED:
            args = add_host_options(module.build_parser()).parse_args(arguments[module.__name__])
            made.append(make_hosted(module.NODE, args))
    except BaseException:
        for host in reversed(made):
            _discard(host)
        raise
    return made


def _discard(host: Any) -> None:
    """Destroy a node that never ran; the recorder's unfinished bag goes with it."""
    host.destroy_node()
    holding = getattr(host.core, "holding", None)
    if isinstance(holding, Path):
        import shutil

        shutil.rmtree(holding, ignore_errors=True)


def stop(hosts: list[Any]) -> dict[str, Any]:
    """Let every core finish (the recorder last: it closes and renames the bag); their summaries."""
    summaries = {}
    for host in hosts:
        host.close()
        summaries[host.get_name()] = host.summary()
        host.destroy_node()
    return summaries


def announce(deployment: Deployment, hosts: list[Any]) -> None:
    """What runs, on which domain, and the topics that matter most when wiring a cell."""
    domain = os.environ.get("ROS_DOMAIN_ID") or "0 (ROS_DOMAIN_ID is not set)"
    names = ", ".join(h.get_name() for h in hosts)
    print(f"[deploy] started {names} live on ROS_DOMAIN_ID={domain}", file=sys.stderr, flush=True)
    print(f"[deploy] policy table {deployment.controller}; recording {deployment.bag}", file=sys.stderr, flush=True)
    shown = (Device.SCAN, Channel.DISTANCE, Channel.LIGHT_BARRIER, Channel.ROBOT_STATUS, Channel.ROBOT_REQUEST,
             Channel.MODE_REQUEST, Device.RISK_STATE)
    print("[deploy] topics: " + ", ".join(f"{k} {deployment.topics[k]}" for k in shown if k in deployment.topics)
          + "; Ctrl-C stops", file=sys.stderr, flush=True)


def report(summaries: dict[str, Any], signal_number: int | None, skew_limit_s: float) -> list[str]:
    """What the operator sees at the end: the bag, the drivers whose stamps are far from this
    computer's clock, and the controller's last events."""
    recorder = summaries.get(snooper_node.NODE.default_name, {})
    recorded = recorder.get("recorded", {})
    why = f"signal {signal_number}" if signal_number is not None else "request"
    lines = [f"[deploy] stopped by {why}; bag {recorder.get('bag')} "
             f"{'complete' if recorder.get('complete') else 'INCOMPLETE'}: "
             f"{sum(recorded.values())} messages on {len(recorded)} topics"]
    if recorder.get("complete"):
        skewed = stamp_skew(Path(recorder["bag"]), skew_limit_s)
        lines += [f"[deploy]   stamp skew: {skew.describe(topic)}" for topic, skew in skewed.items()]
    controller = summaries.get(controller_node.NODE.default_name, {})
    lines += [f"[deploy]   {line}" for line in controller.get("log", [])[-10:]]
    return lines


def main(argv: list[str] | None = None) -> int:
    command = list(sys.argv[1:] if argv is None else argv)
    # ours up to --ros-args, the rest for every node (not rclpy's filter: it would take the
    # value of --remap FROM:=TO for a remap rule of its own)
    cut = command.index(ROS_ARGS) if ROS_ARGS in command else len(command)
    args = parser().parse_args(command[:cut])
    try:
        deployment = plan(args, command)
    except BAD_INPUT as exc:
        print(f"deploy: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    return run(deployment, command[cut:])


def run(deployment: Deployment, ros_args: list[str]) -> int:
    """Start, spin until a signal, stop: the bag is complete when this returns."""
    import rclpy
    from rclpy.signals import SignalHandlerOptions

    signals = StopFlag()
    signals.install()
    remaps = [ROS_ARGS, *[x for r in deployment.remaps for x in ("-r", r)]] if deployment.remaps else []
    rclpy.init(args=[PROG, *ros_args, *remaps], signal_handler_options=SignalHandlerOptions.NO)
    try:
        try:
            deployment.bag.parent.mkdir(parents=True, exist_ok=True)
            hosts = start(deployment)
        except BAD_INPUT as exc:
            print(f"deploy: error: {exc}", file=sys.stderr)
            return EXIT_USAGE
        except DriverMissing as exc:
            print(f"deploy: error: {exc}", file=sys.stderr)
            return ur_adapter_node.EXIT_DRIVER_MISSING
        announce(deployment, hosts)
        try:
            spin(hosts, signals)
        finally:
            summaries = stop(hosts)
        print("\n".join(report(summaries, signals.signal, deployment.stamp_skew_limit)), flush=True)
    finally:
        rclpy.try_shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
