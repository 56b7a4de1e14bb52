"""A node that ignores SIGINT and SIGTERM, so only SIGKILL stops it."""

from __future__ import annotations

import signal

import rclpy
from rclpy.signals import SignalHandlerOptions


def main() -> None:
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    node = rclpy.create_node("stubborn_node")
    print("stubborn_node: ignoring SIGINT and SIGTERM", flush=True)
    rclpy.spin(node)


if __name__ == "__main__":
    main()
