"""A node process whose rclpy teardown hangs still ends, with its stacks, within TEARDOWN_S."""

from __future__ import annotations

import subprocess
import sys
import time

from cobot_safety.launch import LaunchOptions
from cobot_safety.sim.spin import TEARDOWN_S

HANGS = """
import time
import rclpy
from cobot_safety.sim.spin import teardown

class HangingNode:  # as a DDS call that never returns while destroying a publisher
    def destroy_node(self):
        time.sleep(600)

rclpy.init()
teardown(HangingNode())
"""


def test_a_hung_teardown_ends_the_process_with_its_stacks() -> None:
    began = time.monotonic()
    done = subprocess.run([sys.executable, "-c", HANGS], capture_output=True, text=True, timeout=60)
    assert time.monotonic() - began < 30  # not the 600 s of the hang
    assert done.returncode == 1
    assert "Timeout" in done.stderr and "destroy_node" in done.stderr, done.stderr[-2000:]
    assert TEARDOWN_S < LaunchOptions().sigint_timeout_s  # the launcher never has to kill it
