"""A node process whose rclpy teardown hangs still ends, with its stacks, within TEARDOWN_S;
after a complete run by EXIT_TEARDOWN_HUNG, after an incomplete one with exit 1."""

from __future__ import annotations

import subprocess
import sys
import time

import pytest

from cobot_safety.launch import LaunchOptions
from cobot_safety.sim.spin import EXIT_TEARDOWN_HUNG, TEARDOWN_S

HANGS = """
import sys, time
import rclpy
from cobot_safety.sim.spin import teardown

class HangingNode:  # as a DDS call that never returns while destroying a publisher
    def destroy_node(self):
        time.sleep(600)

rclpy.init()
teardown(HangingNode(), clean=sys.argv[1] == "clean")
"""


# faulthandler heads a dump on its timer "Timeout", one on a signal with the thread's stack alone
@pytest.mark.parametrize(("run", "status", "head"), [("clean", EXIT_TEARDOWN_HUNG, "Current thread"),
                                                     ("unclean", 1, "Timeout")])
def test_a_hung_teardown_ends_the_process_with_its_stacks(run: str, status: int, head: str) -> None:
    began = time.monotonic()
    done = subprocess.run([sys.executable, "-c", HANGS, run], capture_output=True, text=True, timeout=60)
    assert time.monotonic() - began < 30  # not the 600 s of the hang
    assert done.returncode == status
    assert head in done.stderr and "destroy_node" in done.stderr, done.stderr[-2000:]
    assert TEARDOWN_S < LaunchOptions().sigint_timeout_s  # the launcher never has to kill it


def test_a_teardown_that_returns_after_a_clean_run_exits_as_it_would() -> None:
    done = subprocess.run([sys.executable, "-c", HANGS.replace("time.sleep(600)", "pass") + "\nsys.exit(0)", "clean"],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr[-2000:]
