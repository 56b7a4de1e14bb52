"""cobot-launch: start ROS 2 nodes as separate processes and supervise them.

    cobot-launch [options] 'NAME=MODULE [ARG ...]' ...

Each node runs as `python -m MODULE ARG ... --ros-args -r __node:=NAME` with
this interpreter, on a ROS_DOMAIN_ID of its own unless --domain-id is given.
"""

from __future__ import annotations

import argparse
import shlex
import sys

from cobot_safety.launch.domain import DomainUnavailableError, environment_note, lease_domain_id
from cobot_safety.launch.graph_probe import RclpyGraphProbe
from cobot_safety.launch.result import LaunchOptions
from cobot_safety.launch.spec import NodeSpec, SpecError, module_node
from cobot_safety.launch.supervisor import run_launch

EXIT_USAGE = 2


def parse_node(text: str) -> NodeSpec:
    """'NAME=MODULE [ARG ...]' -> NodeSpec, with errors that show the form."""
    name, sep, command = text.partition("=")
    if not sep or not command.strip():
        raise SpecError(f"expected a node as 'NAME=MODULE [ARG ...]', found {text!r}")
    try:
        words = shlex.split(command)
    except ValueError as exc:
        raise SpecError(f"expected shell-quoted arguments for node {name!r}: {exc}") from exc
    return module_node(name.strip(), words[0], *words[1:])


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="cobot-launch",
        description=__doc__.split("\n\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog=__doc__.split("\n\n", 1)[1],
    )
    parser.add_argument("nodes", nargs="+", metavar="'NAME=MODULE [ARG ...]'")
    parser.add_argument(
        "--domain-id",
        type=int,
        default=None,
        help="use this ROS_DOMAIN_ID instead of leasing a free one",
    )
    parser.add_argument(
        "--duration",
        type=float,
        default=None,
        help="stop the nodes after this many seconds (default: run until signal)",
    )
    parser.add_argument(
        "--discovery-timeout",
        type=float,
        default=20.0,
        help="seconds to wait for every node to appear in the graph",
    )
    parser.add_argument(
        "--sigint-timeout",
        type=float,
        default=5.0,
        help="seconds a node gets to stop after the first signal (SIGINT, or SIGTERM if the "
        "launcher got SIGTERM) before the next",
    )
    parser.add_argument(
        "--sigterm-timeout",
        type=float,
        default=3.0,
        help="seconds a node gets to stop after SIGTERM before SIGKILL",
    )
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        specs = [parse_node(text) for text in args.nodes]
        options = LaunchOptions(
            discovery_timeout_s=args.discovery_timeout,
            duration_s=args.duration,
            sigint_timeout_s=args.sigint_timeout,
            sigterm_timeout_s=args.sigterm_timeout,
        )
        lease = lease_domain_id(args.domain_id)
    except (SpecError, ValueError, DomainUnavailableError) as exc:
        print(f"cobot-launch: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    with lease:
        print(f"[launch] {lease.describe()}", file=sys.stderr, flush=True)
        if note := environment_note(args.domain_id):
            print(f"[launch] note: {note}", file=sys.stderr, flush=True)
        try:
            result = run_launch(specs, lease.domain_id, RclpyGraphProbe, options)
        except (SpecError, OSError) as exc:
            print(f"cobot-launch: error: {exc}", file=sys.stderr)
            return EXIT_USAGE
    return result.exit_code


if __name__ == "__main__":
    sys.exit(main())
