"""Putting a core into its host: lockstep (the default) or live (``--live``).

One function builds the node for a process of its own and for a composed
run alike, so a node's command line means the same wherever it runs.  A ROS
parameter the core refuses (cobot_safety.sim.parameters) ends the process
with the parameter's name and exit status 2.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from cobot_safety.sim.core import NodeCore
from cobot_safety.sim.parameters import ParameterError
from cobot_safety.sim.spin import node_process

LIVE_FLAG = "--live"
LED_FLAG = "--live-lead"
EXIT_BAD_PARAMETER = 2  # as run_graph's bad input


def add_host_options(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    parser.add_argument(LIVE_FLAG, action="store_true",
                        help="run live on the ROS clock (default: a member of the lockstep run)")
    parser.add_argument(LED_FLAG, action="store_true",
                        help="live: declare to a lead and wait for its start (run_graph --live does this)")
    return parser


def make_hosted(core_class: type[NodeCore], args: argparse.Namespace, name: str | None = None) -> Any:
    """The host node with its core attached, ready to spin (declared, or started)."""
    from cobot_safety.sim.live import LiveHost
    from cobot_safety.sim.member import LockstepHost

    name = name or core_class.default_name
    host = LiveHost(name, led=args.live_lead) if args.live else LockstepHost(name, core_class.phase)
    try:
        host.attach(core_class(args, host))
    except BaseException:
        host.destroy_node()
        raise
    if args.live and not args.live_lead:
        host.start()
    else:
        host.declare()
    return host


def hosted_process(parser: argparse.ArgumentParser, core_class: type[NodeCore], argv: list[str] | None = None) -> int:
    """The main of a node process (spin.node_process) with its core in the host its flags ask for;
    a refused parameter exits 2, naming it."""
    add_host_options(parser)
    try:
        return node_process(parser, lambda args: make_hosted(core_class, args), argv)
    except ParameterError as exc:
        print(f"{exc.node}: error: {exc}", file=sys.stderr)
        return EXIT_BAD_PARAMETER
