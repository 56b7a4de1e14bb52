"""The twin's node graph end to end: real processes, real DDS, real pybullet, real bags.

The default run (use case U, the shipped controller, every node in its own
process) is the one `make run` makes; the other tests vary one thing each.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from twin_run import canonical_stream, controller_decisions, messages, run_graph

from cobot_safety.encodings import SafetyMode

FACTORS = ("HC", "HRW", "HS")


@pytest.fixture(scope="module")
def default_run(tmp_path_factory, ros_child_env_module, ros_domain_module):
    bag = tmp_path_factory.mktemp("default") / "bag"
    done, summary = run_graph("--verify", "--bag", str(bag), "--domain-id", str(ros_domain_module), env=ros_child_env_module)
    assert done.returncode == 0, done.stdout + done.stderr[-4000:]
    assert summary is not None
    return bag, summary, done.stderr


@pytest.fixture(scope="module")
def composed_run(tmp_path_factory, ros_child_env_module, ros_domain_module):
    """The default run composed, taking snapshots: the recorder only reads what it renders, so the
    messages must still be those of the separate run (one run serves both tests)."""
    folder = tmp_path_factory.mktemp("composed")
    done, summary = run_graph("--compose", "--snapshots", str(folder / "snaps"), "--bag", str(folder / "bag"),
                              "--domain-id", str(ros_domain_module), env=ros_child_env_module)
    assert done.returncode == 0, done.stderr[-3000:]
    return folder, summary


def test_use_case_u_handles_every_factor_without_accident(default_run) -> None:
    _bag, s, _ = default_run
    assert s["accidents"] == [] and s["cycle_completed"] is True
    for name in FACTORS:
        outcome = s["factors"][name]
        assert outcome["activated"] >= 1 and outcome["mitigated"] >= 1 and outcome["resumed"] >= 1, (name, outcome)


def test_the_default_run_passes_every_runtime_property(default_run) -> None:
    import subprocess
    import sys

    bag, s, _ = default_run
    assert s["verification"]["verdict"] == "PASS", [p for p in s["verification"]["properties"] if p["verdict"] != "PASS"]
    done = subprocess.run([sys.executable, "-m", "cobot_safety.verify", "--json", str(bag)], capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stdout + done.stderr
    assert json.loads(done.stdout)["properties"] == s["verification"]["properties"]


def test_every_node_has_its_own_process(default_run) -> None:
    _bag, s, stderr = default_run
    assert s["processes"] == len(s["nodes"]) == 10 and not s["composed"]
    pids = {line.split("(pid ")[1].split(")")[0] for line in stderr.splitlines() if line.startswith("[launch] started ")}
    assert len(pids) == 10
    assert stderr.count("exit code 0, stopped by itself") == 10


def test_the_bag_holds_every_message_published(default_run) -> None:
    bag, s, _ = default_run
    assert s["lost"] == {} and len(s["recorded"]) >= 8
    assert sum(s["recorded"].values()) == len(messages(bag))


def test_standard_readers_read_the_bag(default_run) -> None:
    from mcap.reader import make_reader
    from rosbags.highlevel import AnyReader

    bag, s, _ = default_run
    with AnyReader([bag]) as reader:
        counts = {c.topic: c.msgcount for c in reader.connections}
        scans = [reader.deserialize(raw, c.msgtype) for c, _, raw in reader.messages() if c.topic == "/scan"]
    assert counts == s["recorded"]
    assert scans and len(scans[0].ranges) == 271 and scans[0].header.frame_id == "laser"
    mcap_file = next(bag.glob("*.mcap"))
    with mcap_file.open("rb") as handle:
        reader = make_reader(handle)
        by_channel: dict[str, int] = {}
        for _schema, channel, _message in reader.iter_messages():
            by_channel[channel.topic] = by_channel.get(channel.topic, 0) + 1
        schemas = {schema.name for schema in reader.get_summary().schemas.values()}
    assert by_channel == {t: n for t, n in s["recorded"].items() if n}
    assert "cobot_msgs/msg/RiskState" in schemas and "sensor_msgs/msg/LaserScan" in schemas


def test_the_bag_names_seed_scenario_and_controller(default_run) -> None:
    import hashlib

    from cobot_safety.record import bags

    bag, s, _ = default_run
    meta = bags.custom_data(bag)
    assert meta[bags.META_SEED] == str(s["seed"]) and meta[bags.META_SCENARIO].endswith("U.yaml")
    controller = Path(meta[bags.META_CONTROLLER])
    assert meta[bags.META_CONTROLLER_SHA256] == hashlib.sha256(controller.read_bytes()).hexdigest()


def test_composed_and_separate_runs_record_the_same_messages(default_run, composed_run) -> None:
    bag, s, _ = default_run
    folder, c = composed_run
    assert c["processes"] == 1 and c["phase_changes"] == s["phase_changes"] and c["factors"] == s["factors"]
    assert canonical_stream(folder / "bag") == canonical_stream(bag)


def test_without_a_controller_the_operator_is_hurt(run_without_controller) -> None:
    done, s, _bag = run_without_controller
    assert done.returncode == 1, done.stderr[-3000:]  # the run went fine, the verification failed
    assert {a["kind"] for a in s["accidents"]} >= {"WS"}
    assert all(v == {"activated": 0, "mitigated": 0, "resumed": 0} for v in s["factors"].values())
    failed = {p["name"]: p for p in s["verification"]["properties"] if p["verdict"] == "FAIL"}
    first_accident = min(a["time"] for a in s["accidents"])
    assert failed["no_accident"]["first_violation"] == pytest.approx(first_accident, abs=1e-3)
    detected = [p for name, p in failed.items() if name.endswith("_detected")]
    assert detected and all(p["factor"] in FACTORS and p["first_violation"] > 0 for p in detected)


def test_always_stop_is_safe_and_slower(default_run, tmp_path, ros_child_env, ros_domain) -> None:
    done, s = run_graph("--compose", "--controller", "always-stop", "--bag", str(tmp_path / "bag"), "--domain-id",
                        str(ros_domain), env=ros_child_env)
    assert done.returncode == 0, done.stderr[-3000:]
    assert s["accidents"] == [] and s["cycle_completed"] and s["hard_stops"] >= 2
    assert s["cycle_time"] > default_run[1]["cycle_time"] * 1.5


@pytest.mark.parametrize("fault", ["kill:safety_controller@8", "silence:laser_scanner@8", "kill:light_barrier@8"])
def test_a_fault_ends_with_the_robot_stopped_and_nobody_hurt(fault, tmp_path, ros_child_env, ros_domain) -> None:
    bag = tmp_path / "bag"
    done, s = run_graph("--fault", fault, "--sim-limit", "30", "--bag", str(bag), "--domain-id", str(ros_domain),
                        env=ros_child_env)
    assert done.returncode == 0, (s and {k: s.get(k) for k in ("ok", "reason", "lost", "killed")}, done.stderr[-3000:])
    assert s["accidents"] == [] and s["lost"] == {}
    node = fault.split(":")[1].split("@")[0]
    at = 8.0
    assert s["killed"] == ({node: at} if fault.startswith("kill") else {})  # the clock held for the kill
    modes = messages(bag, "/safety/mode_status")
    assert SafetyMode(modes[-1][2].mode) == SafetyMode.STOPPED and at < modes[-1][1] <= at + 1.0
    joints = messages(bag, "/joint_states")
    assert all(abs(v) < 1e-9 for _, t, m in joints if t > at + 2.0 for v in m.velocity)


def test_a_replayed_laser_gives_the_same_decisions(default_run, tmp_path, ros_child_env, ros_domain) -> None:
    """The laser twin leaves; a node outside run_graph replays its recorded scans on the same domain."""
    import subprocess
    import sys

    bag, _s, _ = default_run
    replay = subprocess.Popen([sys.executable, "-m", "replay_scans", "--bag", str(bag), "--ros-args", "-r",
                               "__node:=scan_replay"], env=ros_child_env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              text=True)
    try:
        second = tmp_path / "replayed"
        done, s = run_graph("--compose", "--without", "laser_scanner", "--member", "scan_replay", "--bag", str(second),
                            "--domain-id", str(ros_domain), env=ros_child_env)
        assert done.returncode == 0, done.stderr[-3000:]
    finally:
        replay.terminate()
        replay.wait(20)
    assert "laser_scanner" not in s["nodes"]
    assert controller_decisions(second) == controller_decisions(bag) != []


def test_a_topic_can_be_remapped_for_every_node(tmp_path, ros_child_env, ros_domain) -> None:
    """The summary and the verification read the bag under the remapped names."""
    done, s = run_graph("--compose", "--remap", "scan:=front/scan", "--remap", "robot/status:=ur/status", "--verify",
                        "--storage", "sqlite3", "--bag", str(tmp_path / "bag"), "--domain-id", str(ros_domain),
                        env=ros_child_env)
    assert done.returncode == 0, done.stdout + done.stderr[-3000:]
    assert "/front/scan" in s["recorded"] and "/scan" not in s["recorded"] and s["cycle_completed"]
    assert "/ur/status" in s["recorded"] and "/robot/status" not in s["recorded"]
    assert s["verification"]["verdict"] == "PASS"
    assert next((tmp_path / "bag").glob("*.db3")).stat().st_size > 0


def test_snapshots_show_every_change_of_risk_phase(composed_run) -> None:
    from PIL import Image

    folder, s = composed_run
    steps_with_changes = len({t for t, _f, _p in s["phase_changes"]})
    pictures = sorted((folder / "snaps").glob("*.png"))
    assert len(pictures) == steps_with_changes + 1  # and the first step
    assert Image.open(pictures[1]).size == (480, 360)


def test_a_bad_scenario_names_file_line_and_field(tmp_path, ros_child_env) -> None:
    text = (Path(__file__).resolve().parents[2] / "config" / "scenarios" / "U.yaml").read_text().replace("walk: [weld_spot]", "walk: [weld_spott]")
    scenario = tmp_path / "broken.yaml"
    scenario.write_text(text)
    done, s = run_graph("--scenario", str(scenario), "--bag", str(tmp_path / "bag"), env=ros_child_env)
    assert done.returncode == 2 and s is None
    assert f"{scenario}:" in done.stderr and "expected a place of config/cell.yaml" in done.stderr
    assert "found 'weld_spott'" in done.stderr and not (tmp_path / "bag").exists()


def robot_moving_near_people(bag: Path, after: float, margin: float = 0.15) -> list[float]:
    """Sim times after ``after`` at which the robot moved while a person was within ``margin`` of it."""
    from cobot_twin.core.config.cell import load_cell_config
    from cobot_twin.core.scene import Scene

    cell = load_cell_config(Path(__file__).resolve().parents[2] / "config" / "cell.yaml")
    scene = Scene(cell)
    times, people, robot = [], {}, None
    for topic, t, msg in messages(bag, "/joint_states", "/humans/joint_states"):
        if topic == "/humans/joint_states":
            people[msg.header.frame_id] = msg
            continue
        robot = msg
        if t <= after or not any(abs(v) > 1e-6 for v in robot.velocity):
            continue
        scene.set_robot(list(robot.position))
        for person, pose in people.items():
            scene.set_human(person, list(pose.name), list(pose.position))
            if scene.robot_contacts(person, margin):
                times.append(round(t, 2))
    scene.close()
    return times


@pytest.mark.parametrize("node", ["safety_controller", "laser_scanner", "light_barrier", "range_classifier", "welder",
                                  "process_controller"])
def test_killing_a_node_never_leaves_the_robot_moving_near_the_operator(node, tmp_path, ros_child_env, ros_domain) -> None:
    bag = tmp_path / "bag"
    done, s = run_graph("--compose", "--fault", f"kill:{node}@8", "--sim-limit", "40", "--bag", str(bag),
                        "--domain-id", str(ros_domain), env=ros_child_env)
    assert done.returncode == 0, done.stderr[-3000:]
    assert list(s["killed"]) == [node] and node in s["dropped"]
    assert s["accidents"] == [] and robot_moving_near_people(bag, after=8.0) == []


def test_the_rate_holds_sim_time_to_the_wall_clock(tmp_path, ros_child_env, ros_domain) -> None:
    done, s = run_graph("--compose", "--rate", "4", "--sim-limit", "3", "--bag", str(tmp_path / "bag"), "--domain-id",
                        str(ros_domain), env=ros_child_env)
    assert done.returncode == 0, done.stderr[-3000:]
    # The rate is a ceiling: sim time never runs ahead of 4x the wall clock.  How far below it a run
    # stays depends on the machine and its load (these machines differ 4x), so only the ceiling is a
    # property of the code; a loaded 2-core machine measured 2.99 here.
    assert s["sim_seconds"] == pytest.approx(3.0) and s["real_time_factor"] <= 4.05
