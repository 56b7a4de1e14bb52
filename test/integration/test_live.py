"""run_graph --live: the same nodes, event-driven on the ROS clock, in wall time.

Short runs (--sim-limit is wall seconds live): the first factor of U comes
within seconds.  The whole cycle live, separate and composed, is measured by
test/benchmarks/bench_live_run.py.
"""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

from live_run import LiveRun, log_times

from cobot_safety.config.folder import ConfigFolder
from cobot_safety.encodings import DistanceClass, SafetyMode
from cobot_safety.interface.topics import Channel, Device
from cobot_twin.core.config.folder import TwinFolder

FOLDER = ConfigFolder.installed()
TWIN = TwinFolder.installed().twin
RISK = "/" + FOLDER.topic(Device.RISK_STATE)
MODE_REQUEST = "/" + FOLDER.topic(Channel.MODE_REQUEST)
SCAN = "/" + FOLDER.topic(Device.SCAN)
MODE_STATUS = "/" + FOLDER.topic(Channel.MODE_STATUS)
JOINTS = "/" + FOLDER.topic(Device.JOINT_STATES)
DISTANCE = "/" + FOLDER.topic(Channel.DISTANCE)
SENSOR_TIMEOUT = FOLDER.nodes.safety_controller.sensor_timeout
HEARTBEAT_S = 1.0 / FOLDER.nodes.safety_controller.heartbeat_rate
MARGIN_S = 0.1  # the bound: the timeout plus this
DETECTION = re.compile(r"\[INFO\] \[([0-9.]+)\] \[safety_controller\]: sensor rngDet silent for more than")


def test_a_live_run_decides_on_arrival_and_beats(tmp_path: Path, ros_child_env, ros_domain) -> None:
    """Composed, 8 s of wall time: the first factor is activated and mitigated, nothing is lost,
    every stamp is ROS time, and the risk state beats on wall time between the decisions."""
    bag, kept = tmp_path / "bag", tmp_path / "nodes"
    before = time.time()
    run = LiveRun("--compose", "--sim-limit", "8", "--bag", str(bag), "--keep-summaries", str(kept),
                  "--domain-id", str(ros_domain), env=ros_child_env)
    code, s, log = run.finish(timeout=120)
    after = time.time()
    assert code == 0 and s is not None, log[-4000:]
    assert s["lost"] == {} and s["accidents"] == [], s
    assert s["factors"]["HRW"]["activated"] >= 1, s["phase_changes"]
    assert any(kind.startswith("MIT") for _t, factor, kind in s["phase_changes"] if factor == "HRW"), s["phase_changes"]
    risk = log_times(bag, RISK)
    times = [t for t, _m in risk]
    assert before < times[0] and times[-1] < after, "log times are ROS (wall) time"
    assert all(abs(m.header.stamp.sec + m.header.stamp.nanosec * 1e-9 - t) < 1.0 for t, m in risk)
    gaps = [b - a for a, b in zip(times, times[1:], strict=False)]
    assert max(gaps) < TWIN.robot_watchdog, max(gaps)  # the devices' watchdogs never starve
    controller = json.loads((kept / "safety_controller.json").read_text())
    assert controller["host"] == "live"
    assert 0 < controller["arrival_turns"] < controller["turns"], controller["turns"]
    assert controller["turns"] - controller["arrival_turns"] >= 0.5 * 8 / HEARTBEAT_S, "the heartbeat timer ran"


def test_a_hung_laser_scanner_is_a_detection_within_the_timeout(tmp_path: Path, ros_child_env, ros_domain) -> None:
    """Separate processes; the laser scanner's process is stopped (SIGSTOP: it hangs and stays in
    the graph).  From its last scan, the controller counts it as a detection and requests a
    protective stop within sensor_timeout + 0.1 s, on wall time, with no message arriving."""
    bag = tmp_path / "bag"
    run = LiveRun("--sim-limit", "9", "--bag", str(bag), "--domain-id", str(ros_domain), env=ros_child_env)
    try:
        started, _ = run.wait_for("the live run starts", timeout=90)
        time.sleep(2.0)  # live: wall time is the run's time; let the scanner scan for a while
        pid = run.pids["laser_scanner"]
        os.kill(pid, signal.SIGSTOP)
        try:
            run.wait_for("rngDet silent for more than", timeout=10, after=started)
        finally:
            os.kill(pid, signal.SIGCONT)
        code, s, log = run.finish(timeout=120)
    finally:
        run.kill()
    assert code == 0 and s is not None, log[-4000:]
    scans = [t for t, _m in log_times(bag, SCAN)]
    # the scanner's gap: the longest silence between two scans in the bag
    gap, (last, resumed) = max((b - a, (a, b)) for a, b in zip(scans, scans[1:], strict=False))
    assert gap > SENSOR_TIMEOUT, gap
    # the detection: the controller's log line, stamped with the ROS (wall) time it was decided at
    detected = [float(m.group(1)) for m in DETECTION.finditer(log) if last < float(m.group(1)) < resumed]
    assert detected and detected[0] - last <= SENSOR_TIMEOUT + MARGIN_S, (detected, last, log[-3000:])
    # the protective stop: requested then, or already in force
    stopped = int(SafetyMode.STOPPED)
    requests = [t for t, m in log_times(bag, MODE_REQUEST) if m.mode == stopped and last < t <= detected[0] + MARGIN_S]
    modes = [m.mode for t, m in log_times(bag, MODE_STATUS) if t <= detected[0] + MARGIN_S]
    assert requests or modes[-1:] == [stopped], (requests, modes[-5:])


def test_a_killed_controller_stops_the_robot_and_the_welder_within_the_watchdog(tmp_path: Path, ros_child_env,
                                                                               ros_domain) -> None:
    """Separate processes; SIGKILL of the safety controller from outside while the robot moves.  The
    twins watch the risk state's heartbeat on wall time: from the last one, the robot reports a
    protective stop within watchdog + 0.1 s and moves no more, the welder's watchdog trips, no
    accident; the run goes on without the controller and fails (exit 1), the bag complete."""
    bag, kept = tmp_path / "bag", tmp_path / "nodes"
    run = LiveRun("--sim-limit", "9", "--bag", str(bag), "--keep-summaries", str(kept), "--domain-id", str(ros_domain),
                  env=ros_child_env)
    try:
        started, _ = run.wait_for("the live run starts", timeout=90)
        run.wait_for("workbench notification:", timeout=30, after=started)  # U: the robot fetches a part
        os.kill(run.pids["safety_controller"], signal.SIGKILL)
        code, s, log = run.finish(timeout=120)
    finally:
        run.kill()
    assert code == 1 and s is not None, log[-4000:]
    assert "safety_controller" in s["died"] and s["accidents"] == [] and s["lost"] == {}, s
    assert not Path(str(bag) + ".partial").exists()
    last = log_times(bag, RISK)[-1][0]
    trips = [t for t, m in log_times(bag, MODE_STATUS) if t > last and m.mode == int(SafetyMode.STOPPED)
             and "watchdog" in m.reason]
    assert trips and trips[0] - last <= TWIN.robot_watchdog + MARGIN_S, (trips, last)
    joints = [(t, tuple(m.position)) for t, m in log_times(bag, JOINTS)]
    assert len({q for t, q in joints if last - 1.0 < t < last}) > 1, "the robot moved before the kill"
    assert len({q for t, q in joints if t > trips[0] + 0.05}) <= 1, "and stands still after its watchdog tripped"
    welder = json.loads((kept / "welder.json").read_text())
    assert welder["watchdog_tripped"], welder


def test_an_outside_scanner_replaces_the_laser_twin_live(tmp_path: Path, ros_child_env, ros_domain) -> None:
    """Separate processes; a LaserScan driver written here, best-effort like many LiDARs and with a
    clock an hour ahead, replaces the laser twin: its scans are classified (an object at 1.0 m is
    near), the bag holds them, and the stamps far from the receiver's clock are reported in the
    summary, not mixed in silently (a driver with a right clock has none: test/record/test_stamps.py)."""
    ahead = 3600.0
    sent_file = tmp_path / "scanner.json"
    scanner = subprocess.Popen([sys.executable, "-m", "best_effort_scanner", "--object-at", "1.0", "--background", "50",
                                "--subscribers", "2", "--ahead", f"{ahead:g}", "--summary", str(sent_file)],
                               env=ros_child_env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    bag = tmp_path / "bag"
    run = LiveRun("--without", "laser_scanner", "--sim-limit", "5", "--bag", str(bag), "--domain-id", str(ros_domain),
                  env=ros_child_env)
    try:
        code, s, log = run.finish(timeout=120)
    finally:
        run.kill()
        scanner.terminate()
        scanner.communicate(timeout=20)
    assert s is not None, log[-4000:]
    assert "incompatible" not in log.lower(), log[-4000:]
    # the classifier and the recorder take the scans from the start of the run (the recorder finds
    # the driver's topic in the graph): the stand-in sends 2 s of an empty cell from then on
    scans = log_times(bag, SCAN)
    assert scans and s["recorded"][SCAN] == len(scans)
    assert {len(m.ranges) for _t, m in scans} == {json.loads(sent_file.read_text())["beams"]}
    near = [m for _t, m in log_times(bag, DISTANCE) if m.classification == int(DistanceClass.NEAR)]
    assert near and all(abs(m.distance - 1.0) < 0.01 for m in near)
    skew = s["stamp_skew"]
    assert set(skew) == {SCAN, DISTANCE}, skew  # the measurements carry the scans' stamps
    assert skew[SCAN]["skewed"] == skew[SCAN]["messages"] == len(scans)
    assert abs(skew[SCAN]["largest_s"] - ahead) < 5.0, skew
