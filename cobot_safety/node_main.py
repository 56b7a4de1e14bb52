"""The common `main` of an rclpy node process: init, spin, clean stop.

A node stops on SIGINT or SIGTERM (rclpy's handlers shut the context down and
spin returns), writes its summary if asked to, and exits 0. Anything else that
ends the spin is a crash and propagates, so the launcher sees a non-zero exit.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any, Protocol


class SummarisingNode(Protocol):
    """A node that can say what it did, for the run's summary."""

    def summary(self) -> dict[str, Any]: ...


def split_ros_args(argv: list[str]) -> tuple[list[str], list[str]]:
    """(our arguments, full argv for rclpy.init). rclpy takes everything after
    --ros-args; argparse must not see it."""
    from rclpy.utilities import remove_ros_args

    return remove_ros_args(argv)[1:], argv


def run_node(
    parser: argparse.ArgumentParser,
    make_node: Callable[[argparse.Namespace], Any],
    argv: list[str] | None = None,
) -> int:
    """Parse arguments, run the node until it is asked to stop, write the
    summary to --summary if given. Returns the process exit code."""
    import rclpy
    from rclpy.executors import ExternalShutdownException

    full = list(sys.argv if argv is None else [sys.argv[0], *argv])
    ours, for_rclpy = split_ros_args(full)
    parser.add_argument(
        "--summary",
        type=Path,
        default=None,
        help="write a JSON summary of what the node did to this file on exit",
    )
    args = parser.parse_args(ours)
    rclpy.init(args=for_rclpy)
    node = None
    try:
        node = make_node(args)
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except Exception:
        # A signal shuts the context down from under the executor; rclpy then
        # sometimes raises from the entity it was taking ("Unable to convert
        # call argument"). After a requested shutdown that is a clean stop;
        # while the context is still up it is a real crash.
        if rclpy.ok():
            raise
    finally:
        if node is not None:
            if args.summary is not None:
                args.summary.write_text(json.dumps(node.summary(), indent=2, sort_keys=True))
            node.destroy_node()
        rclpy.try_shutdown()
    return 0
