"""A node that raises once it sees its peer (argv --peer NAME) in the graph:
a crash after discovery, as a real node bug would look."""

from __future__ import annotations

import argparse
import time

import rclpy
from rclpy.utilities import remove_ros_args


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--peer", required=True)
    args = parser.parse_args(remove_ros_args()[1:])
    rclpy.init()
    node = rclpy.create_node("crash_after_peer")
    deadline = time.monotonic() + 60
    while args.peer not in node.get_node_names() and time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=0.05)
    raise RuntimeError(f"deliberate crash after seeing {args.peer!r}")


if __name__ == "__main__":
    main()
