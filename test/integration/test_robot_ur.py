"""run_graph --robot ur: the robot twin behind its UR driver face, the ur_adapter between it and the
safety controller, over real DDS (composed: one process, the services served in it), real bags.
The seeds 1-10 sweep, the separate-process runs and all three faults: test/benchmarks/bench_ur_face.py."""

from __future__ import annotations

import json

import pytest
from twin_run import messages, run_graph
from ur_checks import safeguard_stop_problems

FACTORS = ("HC", "HRW", "HS")
UR_TOPICS = ("/io_and_status_controller/io_states", "/io_and_status_controller/safety_mode",
             "/io_and_status_controller/robot_program_running", "/speed_scaling_state_broadcaster/speed_scaling",
             "/scaled_joint_trajectory_controller/joint_trajectory")


@pytest.fixture(scope="module")
def ur_run(tmp_path_factory, ros_child_env_module, ros_domain_module):
    folder = tmp_path_factory.mktemp("ur")
    done, summary = run_graph("--compose", "--robot", "ur", "--verify", "--bag", str(folder / "bag"), "--keep-summaries",
                              str(folder / "summaries"), "--domain-id", str(ros_domain_module), env=ros_child_env_module)
    assert done.returncode == 0, done.stdout + done.stderr[-4000:]
    return folder, summary


def test_use_case_u_through_the_ur_face_handles_every_factor_and_passes(ur_run) -> None:
    _folder, s = ur_run
    assert s["accidents"] == [] and s["cycle_completed"] is True and s["lost"] == {}
    for name in FACTORS:
        outcome = s["factors"][name]
        assert outcome["activated"] >= 1 and outcome["mitigated"] >= 1 and outcome["resumed"] >= 1, (name, outcome)
    assert s["verification"]["verdict"] == "PASS", [p for p in s["verification"]["properties"] if p["verdict"] != "PASS"]


def test_the_bag_holds_the_ur_topics_and_the_adapter_reports_the_mode(ur_run) -> None:
    folder, s = ur_run
    for topic in UR_TOPICS:
        assert s["recorded"].get(topic, 0) > 0, topic
    assert "/joint_trajectory" not in s["recorded"] and "/speed_scaling" not in s["recorded"]
    statuses = messages(folder / "bag", "/safety/mode_status")
    assert statuses and {m.requester for _, _, m in statuses} == {"ur_adapter"}
    scaling = [m.data for _, _, m in messages(folder / "bag", "/speed_scaling_state_broadcaster/speed_scaling")]
    assert max(scaling) == pytest.approx(100.0) and any(0 < v < 100 for v in scaling)  # percent


def test_every_call_the_robot_served_was_accepted(ur_run) -> None:
    folder, _s = ur_run
    robot = json.loads((folder / "summaries" / "robot.json").read_text())
    calls = robot["ur_calls"]
    assert any(c.startswith("set_speed_slider") for c in calls) and any(c.startswith("play") for c in calls)
    assert all(c.endswith(": True") for c in calls), calls


def test_a_killed_controller_stops_the_robot_through_the_safeguard_input(tmp_path, ros_child_env, ros_domain) -> None:
    bag = tmp_path / "bag"
    done, s = run_graph("--compose", "--robot", "ur", "--fault", "kill:safety_controller@4", "--sim-limit", "8",
                        "--bag", str(bag), "--domain-id", str(ros_domain), env=ros_child_env)
    assert done.returncode == 0, done.stderr[-3000:]
    at = s["killed"]["safety_controller"]
    assert s["accidents"] == [] and s["lost"] == {}
    assert safeguard_stop_problems(bag, at) == []


def test_the_ur_face_needs_dds() -> None:
    from cobot_safety.run.option_checks import refused
    from cobot_safety.run_graph import parser

    problem = refused(parser().parse_args(["--engine", "direct", "--robot", "ur"]))
    assert problem is not None and "--robot ur" in problem and "services" in problem
