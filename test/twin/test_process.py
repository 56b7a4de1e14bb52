"""The process controller runs the process model's robot and welder actions on what the cell reports."""

from __future__ import annotations

import pytest

from cobot_safety.encodings import Activity, Region, WorkpieceAction, WorkpiecePlace
from cobot_safety.interface.convert import model_initial
from cobot_safety.model.cell import load_cell
from cobot_twin.core.process import ProcessController, ProcessInputs, load_skills

from .conftest import CONFIG


@pytest.fixture(scope="module")
def process(cell_config, twin_config):
    cell = load_cell(CONFIG / "workcell" / "risk-model.yaml")
    return ProcessController(cell, cell_config, load_skills(cell, cell_config, CONFIG / "skills.yaml"), twin_config.joint_speed)


def test_one_cycle_from_the_events_of_the_cell(process, cell_config, rng) -> None:
    q = tuple(cell_config.robot.poses["home"])
    s = process.initial(model_initial(process.cell))
    s, out = process.step(s, ProcessInputs(robot_activity=Activity.EXCH_WRKP, welder_activity=Activity.IDLE, robot_q=q), 0.1, rng)
    assert s.action is None and process.waiting_for(s) == "a workpiece in the left receptacle"
    feed = [
        (ProcessInputs(workpieces=[(WorkpiecePlace.LEFT, WorkpieceAction.PLACED)], robot_q=q), "r_moveToTable"),
        (ProcessInputs(robot_region=[(Region.SHARED_TBL, True)], robot_q=q), "r_grabLeftWorkpiece"),
        (ProcessInputs(workpieces=[(WorkpiecePlace.LEFT, WorkpieceAction.TAKEN)], robot_q=q), "r_moveToWelder"),
        (ProcessInputs(robot_activity=Activity.WELDING, robot_region=[(Region.SHARED_TBL, False), (Region.AT_WELD_SPOT, True)],
                       robot_q=q), "rw_weldStep"),
        (ProcessInputs(welder_activity=Activity.WELDING, workpieces=[(WorkpiecePlace.GRIPPER, WorkpieceAction.WELDED)],
                       robot_q=q), "rw_leaveWelder"),
        (ProcessInputs(robot_activity=Activity.EXCH_WRKP, welder_activity=Activity.IDLE,
                       robot_region=[(Region.AT_WELD_SPOT, False)], robot_q=q), "r_moveToTable"),
        (ProcessInputs(robot_region=[(Region.SHARED_TBL, True)], robot_q=q), "r_placeWorkpieceRight"),
        (ProcessInputs(workpieces=[(WorkpiecePlace.RIGHT, WorkpieceAction.PLACED)], robot_q=q), None),
    ]
    goals = []
    for inputs, expected in feed:
        s, out = process.step(s, inputs, 0.1, rng)
        assert s.action == expected
        goals.append(out.goal)
        if expected == "r_moveToWelder":
            assert out.robot == Activity.WELDING and len(out.goal[0]) == 3
        assert not out.cycle_completed
    assert process.waiting_for(s) == "the operator to take the welded workpiece"
    s, out = process.step(s, ProcessInputs(workpieces=[(WorkpiecePlace.RIGHT, WorkpieceAction.TAKEN)], robot_q=q), 0.1, rng)
    assert out.cycle_completed and s.cycles == 1
    s, out = process.step(s, ProcessInputs(robot_q=q), 0.1, rng)
    assert not out.cycle_completed and s.cycles == 1
    assert goals[0][0] == (tuple(cell_config.robot.poses["table_approach"]),)


def test_a_stalled_motion_is_sent_again(process, cell_config, rng) -> None:
    q = tuple(cell_config.robot.poses["home"])
    s = process.initial(model_initial(process.cell))
    s, out = process.step(s, ProcessInputs(workpieces=[(WorkpiecePlace.LEFT, WorkpieceAction.PLACED)], robot_q=q), 0.1, rng)
    assert out.goal is not None
    resent = 0
    for _ in range(int(process.skills.resend_after / 0.1) + 1):
        s, out = process.step(s, ProcessInputs(robot_q=q, robot_moving=False), 0.1, rng)
        resent += out.goal is not None
    assert resent == 1



def test_the_welder_is_switched_on_once_the_sensors_are_up(process, rng) -> None:
    """The process model starts with the welder off; the cycle's start (h_start) switches it on."""
    s = process.initial(model_initial(process.cell))
    assert process.skills.switch_on == Activity.IDLE and process.skills.switch_on_after > 0
    asked = []
    for _ in range(10):
        s, out = process.step(s, ProcessInputs(welder_activity=Activity.OFF), 0.1, rng)
        asked.append(out.welder)
    first = next(i for i, a in enumerate(asked) if a is not None)
    assert asked[first] == Activity.IDLE and (first + 1) * 0.1 >= process.skills.switch_on_after - 1e-9
    assert asked.count(Activity.IDLE) == 1
