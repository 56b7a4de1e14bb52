"""Drivers that no one here wrote, on the run's domain: real processes, real DDS.

A best-effort LaserScan publisher (what many LiDAR drivers and simulator
bridges offer) replaces the laser twin.  A reliable subscription would get
nothing from it; the range classifier and the recorder must get its scans.
It stamps them with its own wall clock inside a sim-time run: the summary
reports those stamps (and the measurements that carry them) as skewed.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from twin_run import messages, run_graph

from cobot_safety.encodings import DistanceClass

SIM_LIMIT_S = "4"


@pytest.mark.parametrize("offered", ["best-effort", "reliable"])
def test_an_outside_scanner_replaces_the_laser_twin(offered: str, tmp_path: Path, ros_child_env, ros_domain) -> None:
    """Its scans are classified (an object at 1.0 m is near) and the bag holds them, whether
    the driver offers best-effort (many LiDARs) or reliable delivery (sick_safetyscanners2)."""
    summary_file = tmp_path / "scanner.json"
    extra = ["--reliable"] if offered == "reliable" else []
    scanner = subprocess.Popen([sys.executable, "-m", "best_effort_scanner", "--object-at", "1.0", *extra,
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
    sent = json.loads(summary_file.read_text())
    assert scans and {len(m.ranges) for _t, _s, m in scans} == {sent["beams"]}, scanner_log
    assert s["recorded"]["/scan"] == len(scans)
    distances = [m for _t, _s, m in messages(bag, "/cell/distance")]
    near = [m for m in distances if m.classification == int(DistanceClass.NEAR)]
    assert near, [(m.distance, m.classification) for m in distances]
    assert all(abs(m.distance - 1.0) < 0.01 and m.header.frame_id == "laser" for m in near)
    # The recorder finds an outside topic in the graph once the run has started, so the scans
    # the classifier took before that are not in the bag; from then on none is missing, and each
    # measurement carries the stamp of a scan that was sent.
    recorded = [stamp(m) for _t, _s, m in scans]
    assert [t for t in sent["stamps"] if recorded[0] <= t <= recorded[-1]] == recorded
    assert {stamp(m) for m in near} <= set(sent["stamps"])
    assert max(stamp(m) for m in near) >= recorded[0]
    # Wall-clock stamps in a sim-time bag: reported per topic, nothing else is skewed.
    skew = s["stamp_skew"]
    wall_stamped = [m for m in distances if stamp(m) in set(sent["stamps"])]
    assert set(skew) == {"/scan", "/cell/distance"}, skew
    assert skew["/scan"]["messages"] == skew["/scan"]["skewed"] == len(scans)
    assert skew["/cell/distance"]["skewed"] == len(wall_stamped) > 0
    assert skew["/cell/distance"]["messages"] == len(distances)
    # the largest offset is a wall-clock stamp less a log time of the run's sim time
    assert min(recorded) - s["sim_seconds"] <= skew["/scan"]["largest_s"] <= max(recorded)


def stamp(msg) -> float:
    return msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9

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
