"""A node that ignores SIGINT and SIGTERM, so only SIGKILL stops it; on SIGUSR1 it dumps its stacks and goes on."""

from __future__ import annotations

import faulthandler
import signal

import rclpy
from rclpy.signals import SignalHandlerOptions


def main() -> None:
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    faulthandler.register(signal.SIGUSR1, all_threads=True)
    node = rclpy.create_node("stubborn_node")
    print("stubborn_node: ignoring SIGINT and SIGTERM", flush=True)
    rclpy.spin(node)


if __name__ == "__main__":
    main()
