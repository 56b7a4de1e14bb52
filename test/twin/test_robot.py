"""The robot twin's step function: speed per safety mode, resets, contacts, reporting as the model sees it."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from cobot_safety.encodings import (
    AccidentKind,
    Activity,
    Region,
    SafetyMode,
    WorkpieceAction,
    WorkpiecePlace,
    contact_kind,
)
from cobot_twin.core.human import Pose
from cobot_twin.core.robot import RobotInputs, RobotTwin

DT = 0.1


@pytest.fixture
def robot(cell_config, twin_config, modes, scene):
    return RobotTwin(cell_config, twin_config, modes, scene)


def goal(cell, *poses, seconds=1.5):
    return (tuple(tuple(cell.robot.poses[p]) for p in poses), tuple(seconds * (i + 1) for i in range(len(poses))))


def run(robot, state, rng, steps, **inputs):
    outs = []
    for _ in range(steps):
        state, out = robot.step(state, RobotInputs(heard_safety=True, **inputs), DT, rng)
        outs.append(out)
    return state, outs


def arrival(robot, state, rng, mode, limit=200):
    state = replace(state, mode=mode)
    state, _ = robot.step(state, RobotInputs(goal=goal(robot.cell, "table_approach"), heard_safety=True), DT, rng)
    for k in range(limit):
        if state.trajectory is None:
            return k, state
        state, _ = robot.step(state, RobotInputs(heard_safety=True), DT, rng)
    raise AssertionError("the robot never arrived")


def test_pflim_is_slower_than_normal_and_srmst_holds(robot, rng) -> None:
    normal, at_table = arrival(robot, robot.initial(), rng, SafetyMode.NORMAL)
    pflim, _ = arrival(robot, robot.initial(), rng, SafetyMode.PFLIM)
    assert at_table.region == Region.SHARED_TBL
    assert pflim > 2.5 * normal
    s = replace(robot.initial(), mode=SafetyMode.SRMST)
    s, _ = robot.step(s, RobotInputs(goal=goal(robot.cell, "table_approach"), heard_safety=True), DT, rng)
    start = s.q
    s, _ = run(robot, s, rng, 10)
    assert s.q == start and s.trajectory is not None  # paused, not cancelled


def test_leaving_a_protective_stop_needs_a_reset_and_the_restart_time(robot, rng) -> None:
    s, _ = robot.step(robot.initial(), RobotInputs(goal=goal(robot.cell, "table_approach"), heard_safety=True), DT, rng)
    s, _ = robot.step(s, RobotInputs(mode=SafetyMode.STOPPED, heard_safety=True), DT, rng)
    assert s.trajectory is None  # drives off: the motion is cancelled
    s, _ = robot.step(s, RobotInputs(mode=SafetyMode.NORMAL, goal=goal(robot.cell, "table_approach"), heard_safety=True), DT, rng)
    waited = 0
    while robot.target_scaling(s) == 0.0:
        s, _ = robot.step(s, RobotInputs(heard_safety=True), DT, rng)
        waited += 1
    assert waited * DT == pytest.approx(robot.twin.restart_time, abs=DT)


def test_speed_and_separation_monitoring_follows_the_measured_distance(robot, modes) -> None:
    s = replace(robot.initial(), mode=SafetyMode.SSMON)
    assert robot.target_scaling(replace(s, separation=None)) == 0.0
    assert robot.target_scaling(replace(s, separation=0.5)) == 0.0
    assert 0.0 < robot.target_scaling(replace(s, separation=0.75)) < 1.0
    assert robot.target_scaling(replace(s, separation=2.0)) == 1.0


@pytest.mark.parametrize(("mode", "kind"), [(SafetyMode.NORMAL, AccidentKind.RC), (SafetyMode.PFLIM, AccidentKind.RT)])
def test_a_person_in_the_way_is_hit_once_per_contact(robot, rng, mode, kind) -> None:
    person = (("op", tuple(Pose(0.0, 0.85, 0.0).joints())),)  # standing where the TCP goes
    s, _ = robot.step(replace(robot.initial(), mode=mode, scaling=1.0 if mode == SafetyMode.NORMAL else 0.3),
                      RobotInputs(goal=goal(robot.cell, "table_approach"), heard_safety=True, humans=person), DT, rng)
    s, outs = run(robot, s, rng, 60, humans=person)
    accidents = [a for o in outs for a in o.accidents]
    assert [a.kind for a in accidents] == [kind]
    assert accidents[0].human == "op" and accidents[0].mode == mode


@pytest.mark.parametrize(("mode", "kind"), [(SafetyMode.STOPPED, AccidentKind.PC), (SafetyMode.SRMST, AccidentKind.PC),
                                            (SafetyMode.PFLIM, AccidentKind.RT)])
def test_a_person_walking_into_a_robot_that_stands_still_is_a_passive_contact_in_a_stop_mode(robot, rng, mode, kind) -> None:
    """The live kill run: the robot held its protective stop and the operator walked into its wrist at 0.00 m/s."""
    _, s = arrival(robot, robot.initial(), rng, SafetyMode.NORMAL)
    s = replace(s, mode=mode, scaling=0.0)
    found = []
    for y in (2.0, 1.5, 1.2, 1.0):  # the operator walks up to the robot at the table
        s, outs = run(robot, s, rng, 3, humans=(("op", tuple(Pose(0.0, y, 0.0).joints())),))
        found += [a for o in outs for a in o.accidents]
    assert [(a.kind, a.speed, a.mode) for a in found] == [(kind, 0.0, mode)]


@pytest.mark.parametrize(("speed", "kind"), [(0.23, AccidentKind.RT), (0.5, AccidentKind.RC)])
def test_pflim_tolerates_a_touch_under_its_contact_speed_and_no_faster(modes, speed, kind) -> None:
    """The 1,000-test run's test 216 (0.23 m/s in pflim) is a touch, an incident; at 0.5 m/s it is an accident."""
    assert contact_kind(speed, modes.modes[SafetyMode.PFLIM].contact_speed, SafetyMode.PFLIM) is kind


def test_a_request_with_a_motion_takes_effect_with_the_arrival(robot, rng) -> None:
    """r_moveToWelder is one action in the model: activity and location change together."""
    _, s = arrival(robot, robot.initial(), rng, SafetyMode.NORMAL)
    s, out = robot.step(s, RobotInputs(goal=goal(robot.cell, "weld_approach", "weld"), process_activity=Activity.WELDING,
                                       heard_safety=True), DT, rng)
    assert out.activity is None and s.activity == Activity.EXCH_WRKP
    seen = []
    for _ in range(100):
        s, out = robot.step(s, RobotInputs(heard_safety=True), DT, rng)
        if out.activity is not None or out.region is not None or out.region_left is not None:
            seen.append((out.activity, out.region, out.region_left))
    assert seen == [(Activity.WELDING, (Region.AT_WELD_SPOT, True), Region.SHARED_TBL)]


def test_the_safety_controller_wins_within_a_step(robot, rng) -> None:
    s, out = robot.step(robot.initial(), RobotInputs(safety_activity=Activity.IDLE, process_activity=Activity.WELDING,
                                                     heard_safety=True), DT, rng)
    assert s.activity == out.activity == Activity.IDLE


def test_a_silent_safety_controller_stops_the_robot(robot, rng) -> None:
    s, _ = robot.step(robot.initial(), RobotInputs(heard_safety=True), DT, rng)
    for _ in range(int(robot.twin.robot_watchdog / DT) + 1):
        s, out = robot.step(s, RobotInputs(), DT, rng)
    assert s.mode == SafetyMode.STOPPED and s.watchdog_tripped
    never = robot.step(robot.initial(), RobotInputs(), 10.0, rng)[0]
    assert never.mode == SafetyMode.NORMAL  # no watchdog before a controller was ever heard


def test_the_gripper_takes_and_places_parts(robot, rng) -> None:
    _, s = arrival(robot, robot.initial(), rng, SafetyMode.NORMAL)
    s, _ = robot.step(s, RobotInputs(workpieces=((WorkpiecePlace.LEFT, WorkpieceAction.PLACED),),
                                     goal=goal(robot.cell, "pick_left"), heard_safety=True), DT, rng)
    s, outs = run(robot, s, rng, 40)
    assert [w for o in outs for w in o.workpieces] == [(WorkpiecePlace.LEFT, WorkpieceAction.TAKEN)] and s.holding
    s, _ = robot.step(s, RobotInputs(goal=goal(robot.cell, "drop_right"), heard_safety=True), DT, rng)
    s, outs = run(robot, s, rng, 40)
    assert [w for o in outs for w in o.workpieces] == [(WorkpiecePlace.RIGHT, WorkpieceAction.PLACED)]
    assert not s.holding and s.part_right
    assert np.allclose(s.q, robot.cell.robot.poses["drop_right"])
