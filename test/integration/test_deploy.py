"""`python -m cobot_safety.deploy` on a cell of stand-in drivers: real processes, real DDS, a real bag.

The drivers (test/integration/helpers/cell_drivers.py) are shaped like the ones a real cell
runs: a sick_safetyscanners2-like scanner (reliable, depth 1, now() stamps, 551 beams), the
light curtain's PLC bridge and the process control's one request; the robot is the twin, run
live on its own.  Deploy starts the safety controller, the range classifier and the recorder
in one process, with no lead and on the environment's domain.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import selectors
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from twin_run import messages

from cobot_safety.encodings import DistanceClass, SafetyMode

DEPLOY = [sys.executable, "-m", "cobot_safety.deploy"]
DRIVERS_TIMEOUT_S = 30
STOP_TIMEOUT_S = 20
START_TIMEOUT_S = 30
# the risk states of the drivers' ready heartbeats and the intrusion, its requests and the devices' answers
MONITOR_SAW_AT_LEAST = 40  # about 80 here


def default_table() -> Path:
    from cobot_safety.config.folder import ConfigFolder

    return ConfigFolder.installed().default_controller


def test_deploy_imports_no_twin_and_no_pybullet() -> None:
    """A fresh interpreter that imports deploy (and with it every node it starts) holds neither."""
    code = ("import json, sys, cobot_safety.deploy.cli, cobot_safety.deploy.plan as d\n"
            "print(json.dumps({'nodes': [m.__name__ for m in d.DEPLOYED],\n"
            "                  'forbidden': sorted(m for m in sys.modules if m.split('.')[0] in ('cobot_twin', 'pybullet'))}))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr[-3000:]
    found = json.loads(done.stdout.splitlines()[-1])
    assert found["nodes"] == ["cobot_safety.controller.node", "cobot_safety.perception.node", "cobot_safety.record.snooper"]
    assert found["forbidden"] == []


def _table_of_another_model(tmp_path: Path) -> tuple[Path, str, str]:
    data = json.loads(default_table().read_text())
    actual = data["model"]["risk_model"]["sha256"]
    data["model"]["risk_model"]["sha256"] = recorded = "e" * 64
    table = tmp_path / "other-model.json"
    table.write_text(json.dumps(data))
    return table, recorded, actual


@pytest.mark.parametrize("case", ["missing table", "another model", "bad remap", "bag exists", "missing interface",
                                  "missing properties", "bad properties"])
def test_bad_input_is_refused_with_nothing_written(case: str, tmp_path: Path) -> None:
    bag = tmp_path / "bag"
    table, expected = default_table(), []
    extra: list[str] = []
    if case == "missing table":
        table, expected = tmp_path / "nowhere.json", ["--controller", "nowhere.json"]
    elif case == "another model":
        table, recorded, actual = _table_of_another_model(tmp_path)
        expected = [recorded, actual, "risk-model.yaml", "--allow-model-mismatch"]
    elif case == "bad remap":
        extra, expected = ["--remap", "scan=laser/scan"], ["--remap", "FROM:=TO", "'scan=laser/scan'"]
    elif case == "bag exists":
        bag.mkdir()
        (bag / "keep.txt").write_text("mine")
        expected = ["--bag", str(bag)]
    elif case == "missing interface":
        extra, expected = ["--interface", str(tmp_path / "cell.yaml")], ["--interface", "cell.yaml"]
    elif case == "missing properties":
        extra, expected = ["--verify", "--props", str(tmp_path / "props.yaml")], ["--props", "props.yaml"]
    else:  # a formula over a signal no bag gives, on the file's line 7
        props = tmp_path / "props.yaml"
        props.write_text("format: cobot-runtime-properties\nversion: 1\nproperties:\n  - name: odd\n"
                         "    description: a signal nobody defines\n"
                         "    formula: \"G(nobody_here)\"\n")
        extra, expected = ["--monitor", "--props", str(props)], ["props.yaml", "nobody_here"]
    done = subprocess.run([*DEPLOY, "--controller", str(table), "--bag", str(bag), *extra], capture_output=True,
                          text=True, timeout=60, env={**os.environ, "PYTHONUNBUFFERED": "1"})
    assert done.returncode == 2, done.stderr[-3000:]
    assert "deploy: error:" in done.stderr and all(e in done.stderr for e in expected), done.stderr
    assert "[deploy] started" not in done.stderr  # no node was started
    assert not bag.with_name("bag.partial").exists()
    if case == "bag exists":
        assert [p.name for p in bag.iterdir()] == ["keep.txt"]  # left as it was
    else:
        assert not bag.exists()


def test_deploy_decides_on_the_first_intrusion_and_leaves_a_complete_bag(tmp_path: Path, ros_child_env,
                                                                         ros_domain) -> None:
    """The cell's own topic names: the scanner's from an --interface file, the curtain's by --remap."""
    from cobot_safety.record import bags

    bag, drivers_file, table = tmp_path / "bag", tmp_path / "drivers.json", default_table()
    interface = tmp_path / "interface.yaml"
    shipped = default_table().parents[1] / "interface.yaml"
    interface.write_text(shipped.read_text().replace("{topic: scan,", "{topic: sick/scan,"))
    assert interface.read_text() != shipped.read_text()
    robot = subprocess.Popen([sys.executable, "-m", "cobot_twin.nodes.robot_node", "--live"], env=ros_child_env,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deploy = subprocess.Popen([*DEPLOY, "--controller", str(table), "--bag", str(bag), "--interface", str(interface),
                               "--remap", "cell/light_barrier:=plc/curtain", "--verify", "--monitor"], env=ros_child_env,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        drivers = subprocess.run([sys.executable, "-m", "cell_drivers", "--summary", str(drivers_file),
                                  "--scan-topic", "sick/scan", "--curtain-topic", "plc/curtain",
                                  "--monitored"],
                                 env=ros_child_env, capture_output=True, text=True, timeout=DRIVERS_TIMEOUT_S)
        deploy.send_signal(signal.SIGINT)
        out, err = deploy.communicate(timeout=STOP_TIMEOUT_S)
    finally:
        for process in (deploy, robot):
            if process.poll() is None:
                process.terminate()
                process.wait(timeout=STOP_TIMEOUT_S)
    sent = json.loads(drivers_file.read_text())
    assert drivers.returncode == 0 and sent["done"], (drivers.stderr[-2000:], err[-4000:], sent["decision"])
    assert deploy.returncode == 0, out[-4000:] + err[-4000:]
    assert f"ROS_DOMAIN_ID={ros_domain}" in err and "safety_controller, range_classifier, snooper" in err, err[-2000:]
    assert "[deploy] monitor started in its own process" in err and "ended early" not in err, err[-2000:]
    assert "incompatible" not in err.lower(), err[-4000:]

    # the decision came from the first scan with a person in it: the drivers held the next scan until it arrived
    intrusion = sent["intrusion_stamp"]
    first = sent["scans"].index(intrusion)
    assert sent["decision"] is not None and sent["decision"]["scans_sent_before"] == first + 1, sent["decision"]

    # the bag is complete (renamed from .partial, readable) and holds every scan the scanner sent
    assert bag.is_dir() and not bag.with_name("bag.partial").exists(), out
    assert "complete" in out
    scans = [m for _t, _s, m in messages(bag, "/sick/scan")]
    assert [stamp(m) for m in scans] == sent["scans"]
    assert {len(m.ranges) for m in scans} == {sent["beams"]}
    distances = [m for _t, _s, m in messages(bag, "/cell/distance")]
    near = [m for m in distances if m.classification == int(DistanceClass.NEAR)]
    assert near and stamp(near[0]) == intrusion, [(stamp(m), m.classification) for m in distances]
    assert all(m.classification == int(DistanceClass.FAR) for m in distances if stamp(m) < intrusion)
    # ...and the controller's answer, stamped after that scan and before the next one
    following = sent["scans"][first + 1]
    # Before it, the bag may hold the start-up stop (the sensors were silent when the controller started)
    # and the reset that lifted it, depending on when the recorder joined; nothing else.
    answers = [m for _t, _s, m in messages(bag, "/safety/mode_request") if m.requester == "safety_controller"]
    before = [m for m in answers if stamp(m) < intrusion]
    assert all("lost sensor" in m.reason or m.reason.startswith("reset:") for m in before), [(stamp(m), m.reason) for m in before]
    answers = answers[len(before):]
    assert answers and intrusion <= stamp(answers[0]) < following, [(stamp(m), m.mode, m.reason) for m in answers]
    assert answers[0].mode == int(SafetyMode.PFLIM), answers[0].reason  # the shipped table mitigates HS so
    risk = [m for _t, _s, m in messages(bag, "/safety/risk_state")]
    hs = [(stamp(m), dict(zip(m.factor_names, m.phases, strict=True))["HS"]) for m in risk]
    assert all(phase == 0 for t, phase in hs if t < intrusion) and any(phase != 0 for t, phase in hs if t < following)
    assert bags.custom_data(bag)[bags.META_CONTROLLER_SHA256] == hashlib.sha256(table.read_bytes()).hexdigest()

    # --verify: the cell's properties on the bag, with the cell's own topic names (the interface file and the
    # remap); --monitor: the same properties online, with the same verdicts
    verdicts = {line.split()[1].rstrip(":"): line.split()[0] for line in out.splitlines()
                if line.split() and line.split()[0] in ("PASS", "FAIL", "INCONCLUSIVE")}
    cell = _cell_properties()
    assert "[deploy] verification: PASS" in out and sorted(verdicts) == cell and set(verdicts.values()) == {"PASS"}, out
    # the monitor judged the intrusion, not an empty run: the drivers held it until the monitor judged
    judged = next(line for line in out.splitlines() if line.startswith("[deploy] monitor: "))
    assert judged.startswith(f"[deploy] monitor: {len(cell)} of {len(cell)} properties passed"), out
    assert int(judged.split(" passed, ")[1].split()[0]) >= MONITOR_SAW_AT_LEAST, judged
    monitored = [m for _t, _s, m in messages(bag, "/monitor/verdicts")]
    assert {m.property for m in monitored} <= set(cell), [(m.property, m.state) for m in monitored]
    # ...and offline, by the verifier, given the same topic map and remap
    props = ["--props", str(_cell_properties_file()), "--interface", str(interface)]
    later = subprocess.run([sys.executable, "-m", "cobot_safety.verify", str(bag), *props,
                            "--remap", "cell/light_barrier:=plc/curtain"], capture_output=True, text=True, timeout=60)
    assert later.returncode == 0 and f": PASS ({len(cell)} properties" in later.stdout, later.stdout + later.stderr
    unmapped = subprocess.run([sys.executable, "-m", "cobot_safety.verify", str(bag), *props], capture_output=True,
                              text=True, timeout=60)
    assert unmapped.returncode == 2 and "the bag has no topic /cell/light_barrier" in unmapped.stderr, unmapped.stderr


def _cell_properties_file() -> Path:
    from cobot_safety.config.folder import ConfigFolder

    return ConfigFolder.installed().cell_properties


def _cell_properties() -> list[str]:
    from cobot_safety.verify.run import shipped_plan

    return sorted(p.name for p in shipped_plan(str(_cell_properties_file())).properties.properties)


def stamp(msg) -> float:
    return msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9


def test_a_table_of_another_model_runs_when_allowed_stops_on_sigterm_and_the_bag_says_so(tmp_path: Path, ros_child_env) -> None:
    from cobot_safety.record import bags

    table, recorded, actual = _table_of_another_model(tmp_path)
    bag = tmp_path / "bag"
    with _deployed("--controller", str(table), "--allow-model-mismatch", "--bag", str(bag), env=ros_child_env) as deploy:
        started = _wait_for_line(deploy, "[deploy] started")
        deploy.send_signal(signal.SIGTERM)
        out, err = deploy.communicate(timeout=STOP_TIMEOUT_S)
    assert started and deploy.returncode == 0, err[-3000:]
    assert "deploy: warning: --allow-model-mismatch" in started
    assert "complete" in out and not bag.with_name("bag.partial").exists()
    mismatch = bags.custom_data(bag)[bags.META_MODEL_MISMATCH]
    assert recorded in mismatch and actual in mismatch and str(table) in mismatch


def test_a_monitor_that_dies_leaves_the_deployed_nodes_running(tmp_path: Path, ros_child_env) -> None:
    """--monitor runs in a process of its own: killed, it is reported, and the safety controller goes on."""
    bag = tmp_path / "bag"
    with _deployed("--controller", str(default_table()), "--bag", str(bag), "--monitor", env=ros_child_env) as deploy:
        started = _wait_for_line(deploy, "[deploy] monitor started in its own process (pid ")
        assert started, "the monitor did not start"
        pid = int(started.rsplit("(pid ", 1)[1].split(")")[0])
        os.kill(pid, signal.SIGKILL)
        ended = _wait_for_line(deploy, "[deploy] monitor: ended early")
        assert "ended early (exit -9); the deployed nodes go on" in ended and deploy.poll() is None, ended
        deploy.send_signal(signal.SIGTERM)
        out, err = deploy.communicate(timeout=STOP_TIMEOUT_S)
    assert deploy.returncode == 0, err[-3000:]
    assert "complete" in out and "[deploy] monitor: no verdicts (it ended with exit -9 and wrote no summary)" in out, out


@contextlib.contextmanager
def _deployed(*args: str, env: dict[str, str]) -> Iterator[subprocess.Popen]:
    """deploy with ``args``, its output piped; killed at the end if it still runs (a failed assertion)."""
    process = subprocess.Popen([*DEPLOY, *args], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        yield process
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()


def _wait_for_line(process: subprocess.Popen, text: str, timeout_s: float = START_TIMEOUT_S) -> str:
    """stderr up to the first line holding ``text`` ("" if the process ends or the time is up first)."""
    assert process.stderr is not None
    seen: list[str] = []
    deadline = time.monotonic() + timeout_s
    with selectors.DefaultSelector() as selector:
        selector.register(process.stderr, selectors.EVENT_READ)
        while (left := deadline - time.monotonic()) > 0:
            if not selector.select(timeout=left):
                continue
            line = process.stderr.readline()
            if not line:
                return ""
            seen.append(line)
            if text in line:
                return "".join(seen)
    return ""
