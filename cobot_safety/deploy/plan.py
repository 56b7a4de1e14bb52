"""What a deployment starts, read from the command line and checked before anything starts or is written.

Every bad input is refused here (one of BAD_INPUT, naming the option or the
file): the policy table and its model, the topic map and its remaps, the bag's
path, and with --verify or --monitor the properties file.
"""

from __future__ import annotations

import argparse
import hashlib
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
from cobot_safety.model.source import ModelError
from cobot_safety.node_common import remap_args
from cobot_safety.perception import node as classifier_node
from cobot_safety.record import bags
from cobot_safety.record import snooper as snooper_node
from cobot_safety.sim.hosting import LIVE_FLAG
from cobot_safety.ur_adapter import location as ur_location_node
from cobot_safety.ur_adapter import node as ur_adapter_node
from cobot_safety.verify.run import VerifyPlan, verify_plan

EXIT_NOT_VERIFIED = 1
EXIT_USAGE = 2
# a table that cannot be read (TableError), a missing configuration (ConfigNotFound), a bad file
BAD_INPUT = (ValueError, ModelError, OSError)
PROG = "python -m cobot_safety.deploy"

# The deployed nodes, in the order they start: the recorder last, so that nothing fails after
# its bag exists (the UR adapter, with --robot ur, before it: it may find no driver).  The
# monitor (--monitor) is not one of them: it runs in a process of its own (monitor_child.py).
DEPLOYED = (controller_node, classifier_node, snooper_node)
WITH_UR = (ur_adapter_node, ur_location_node)


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog=PROG, description="Deploy on a real cell: the safety controller, the range "
                                                       "classifier and the recorder, live.")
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
    p.add_argument("--verify", action="store_true",
                   help="at the end, check the bag against the properties a cell observes (exit 1 if one does not pass)")
    p.add_argument("--props", type=Path, default=None,
                   help="the properties file for --verify and --monitor (default config/properties/real-cell.yaml; "
                        "without --monitor it implies --verify)")
    p.add_argument("--monitor", action="store_true",
                   help="start the online monitor too: the same properties while the cell runs")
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
    checker: VerifyPlan | None = None  # --verify: the properties and the topic names the bag is checked with
    props: Path | None = None  # --verify or --monitor: the properties file
    monitor: bool = False  # --monitor: the online monitor starts too, in its own process
    interface: Path | None = None  # --interface: the cell's topic map (the monitor's process reads it too)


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
    props = (args.props or folder.cell_properties) if (args.verify or args.monitor or args.props) else None
    checker = _checker(props, topics, args.monitor) if props is not None else None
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
                      folder.nodes.recording.stamp_skew_limit, args.robot,
                      checker if _verifies(args) else None, props, bool(args.monitor), args.interface)


def _verifies(args: argparse.Namespace) -> bool:
    """--verify, or --props without --monitor (a properties file is for one of them)."""
    return bool(args.verify or (args.props and not args.monitor))


def _checker(props: Path, topics: Any, monitor: bool) -> VerifyPlan:
    """The properties file, read and checked (ModelError, naming the file and the line, if bad; the
    monitor's online fragment too with --monitor), with the names the deployment gives the topics."""
    if not props.is_file():
        raise ValueError(f"--props: expected a properties file, found no file {props}")
    checker = verify_plan(props, topics)
    if monitor:
        from cobot_safety.monitor.fragment import online_properties

        online_properties(checker.properties)
    return checker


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


def modules(deployment: Deployment) -> tuple[Any, ...]:
    """The node modules to start, in their order."""
    *first, recorder = DEPLOYED
    return (*first, *(WITH_UR if deployment.robot == "ur" else ()), recorder)


def monitor_command(deployment: Deployment, ros_args: list[str]) -> list[str]:
    """The monitor process's options and ROS arguments: the deployment's properties, configuration,
    topic map and remaps, live and unled."""
    config = ["--config", str(deployment.config)] if deployment.config else []
    interface = ["--interface", str(deployment.interface)] if deployment.interface else []
    return [*config, *interface, "--props", str(deployment.props), LIVE_FLAG, *ros_args, *remap_args(deployment.remaps)]


