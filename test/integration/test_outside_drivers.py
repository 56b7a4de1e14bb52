"""Drivers that no one here wrote, on the run's domain: real processes, real DDS.

A best-effort LaserScan publisher (what many LiDAR drivers and simulator
bridges offer) replaces the laser twin.  A reliable subscription would get
nothing from it; the range classifier and the recorder must get its scans.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from twin_run import messages, run_graph

from cobot_safety.encodings import DistanceClass

SIM_LIMIT_S = "4"


def test_a_best_effort_scanner_replaces_the_laser_twin(tmp_path: Path, ros_child_env, ros_domain) -> None:
    """Its scans are classified (an object at 1.0 m is near) and the bag holds them."""
    summary_file = tmp_path / "scanner.json"
    scanner = subprocess.Popen([sys.executable, "-m", "best_effort_scanner", "--object-at", "1.0",
                                "--summary", str(summary_file)], env=ros_child_env,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        bag = tmp_path / "bag"
        done, s = run_graph("--compose", "--without", "laser_scanner", "--rate", "1", "--sim-limit", SIM_LIMIT_S,
                            "--bag", str(bag), "--domain-id", str(ros_domain), env=ros_child_env, timeout=120)
    finally:
        scanner.terminate()
        scanner_log, _ = scanner.communicate(timeout=20)
    assert s is not None, done.stdout[-2000:] + done.stderr[-4000:]
    assert "laser_scanner" not in s["nodes"]
    assert "incompatible" not in done.stderr.lower(), done.stderr[-4000:]
    scans = messages(bag, "/scan")
    beams = json.loads(summary_file.read_text())["beams"]
    assert scans and {len(m.ranges) for _t, _s, m in scans} == {beams}, scanner_log
    assert s["recorded"]["/scan"] == len(scans)
    distances = [m for _t, _s, m in messages(bag, "/cell/distance")]
    near = [m for m in distances if m.classification == int(DistanceClass.NEAR)]
    assert near, [(m.distance, m.classification) for m in distances]
    assert all(abs(m.distance - 1.0) < 0.01 and m.header.frame_id == "laser" for m in near)
    # derived from the scans: each measurement carries the stamp of a scan the bag holds
    scan_stamps = {(m.header.stamp.sec, m.header.stamp.nanosec) for _t, _s, m in scans}
    assert {(m.header.stamp.sec, m.header.stamp.nanosec) for m in near} <= scan_stamps


def test_a_publisher_a_subscription_cannot_match_is_named_once(tmp_path: Path, ros_child_env, ros_domain) -> None:
    """A best-effort publisher on a topic the run reads reliably (the welder's sparks): every
    subscription that cannot match it logs the topic and the policy, once."""
    flag = subprocess.Popen([sys.executable, "-m", "best_effort_flag", "--topic", "welder/sparks"], env=ros_child_env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        done, s = run_graph("--compose", "--sim-limit", "2", "--bag", str(tmp_path / "bag"),
                            "--domain-id", str(ros_domain), env=ros_child_env, timeout=120)
    finally:
        flag.terminate()
        flag.communicate(timeout=20)
    assert s is not None, done.stderr[-4000:]
    told = [line for line in done.stderr.splitlines() if "incompatible" in line]
    nodes = sorted(line.split("] [")[-1].split("]")[0] for line in told)
    assert nodes == ["operator", "snooper"], told
    assert all("/welder/sparks" in line and "RELIABILITY" in line for line in told), told
