"""What every node of the graph shares, the twin's as well as the deployed ones: the common
arguments, filling a message, and the safety controller's node name.

It lives in cobot_safety, not in the twin, because the deployed nodes (safety controller,
range classifier, snooper) run on a real cell without any twin.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from pathlib import Path
from typing import Any

SAFETY_CONTROLLER = "safety_controller"  # default node name of the safety controller (its requests win)
ROS_ARGS = "--ros-args"


def remap_args(remaps: Sequence[str]) -> list[str]:
    """The ROS arguments of remap rules ``FROM:=TO`` (``--ros-args -r ... -r ...``; none without rules)."""
    return [ROS_ARGS, *[x for r in remaps for x in ("-r", r)]] if remaps else []


def add_common(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    parser.add_argument("--seed", type=int, default=0, help="the run's seed (each node derives its own stream)")
    parser.add_argument("--config", type=Path, default=None, help="configuration folder (default: the installed one)")
    return parser


def fill(msg: Any, stamp: Any, **fields: Any) -> Any:
    """``msg`` stamped and with ``fields`` set (the messages' constructors take no header)."""
    msg.header.stamp = stamp
    for key, value in fields.items():
        setattr(msg, key, value)
    return msg
