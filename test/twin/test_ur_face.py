"""The robot twin's UR face as the driver's sources describe it (no ROS): the slider's limits,
set_io's functions, the wired safeguard stop and reduced mode, pause/play, speed scaling in
percent, and what the robot core makes of it (the trajectory held, resumed, capped by the slider)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cobot_safety.encodings import Activity, SafetyMode
from cobot_safety.ur_adapter.wiring import load_ur_config
from cobot_twin.core.robot import RobotInputs, RobotTwin
from cobot_twin.core.ur_face import FUN_SET_DIGITAL_OUT, FUN_SET_FLAG, UrFace, UrSafety

from .conftest import CONFIG

DT = 0.1


@pytest.fixture(scope="module")
def wiring():
    return load_ur_config(CONFIG / "ur.yaml", CONFIG / "safety-modes.yaml").wiring


@pytest.fixture
def face(wiring):
    return UrFace(wiring)


def safeguard(face, s, stop: bool):
    pin = face.wiring.safeguard_stop
    return face.set_io(s, FUN_SET_DIGITAL_OUT, pin.pin, float(pin.active if stop else not pin.active))


@pytest.mark.parametrize("fraction,accepted", [(0.0, False), (0.009, False), (0.01, True), (0.3, True), (1.0, True),
                                               (1.0001, False), (-0.5, False), (math.nan, False), (math.inf, False)])
def test_the_slider_takes_only_0_01_to_1_and_a_refusal_changes_nothing(face, fraction, accepted) -> None:
    s = face.initial()
    s2, ok = face.set_speed_slider(s, fraction)
    assert ok is accepted
    assert s2.slider == (fraction if accepted else s.slider)


def test_speed_scaling_is_the_slider_in_percent_and_0_while_paused(face) -> None:
    s, _ = face.set_speed_slider(face.initial(), 0.3)
    assert face.report(s).speed_scaling_percent == pytest.approx(30.0)
    s, _ = face.pause(s)
    report = face.report(s)
    assert report.speed_scaling_percent == 0.0 and not report.program_running and report.safety_mode == UrSafety.NORMAL


def test_set_io_sets_digital_outputs_and_refuses_flags_and_bad_pins(face) -> None:
    s = face.initial()
    s2, ok = face.set_io(s, FUN_SET_DIGITAL_OUT, 17, 1.0)
    assert ok and s2.outputs[17]
    assert face.set_io(s, FUN_SET_FLAG, 3, 1.0) == (s, False)
    assert face.set_io(s, FUN_SET_DIGITAL_OUT, 18, 1.0) == (s, False)


def test_power_on_with_every_output_low_is_a_safeguard_stop(face) -> None:
    s = face.powered_on()  # the safeguard output is active low: fail-safe
    assert face.report(s).safety_mode == UrSafety.SAFEGUARD_STOP and face.motion(s)[0] == SafetyMode.STOPPED


def test_the_safeguard_stop_holds_until_the_input_clears_and_play(face) -> None:
    s, ok = safeguard(face, face.initial(), stop=True)
    assert ok and face.report(s).safety_mode == UrSafety.SAFEGUARD_STOP and not face.report(s).program_running
    assert face.play(s) == (s, False)  # refused while the input is active
    assert face.unlock(s) == (s, False)
    s, _ = safeguard(face, s, stop=False)
    assert face.report(s).safety_mode == UrSafety.SAFEGUARD_STOP  # cleared input alone does not restart
    assert face.motion(s)[0] == SafetyMode.STOPPED
    s, ok = face.unlock(s)
    assert ok and face.report(s).safety_mode == UrSafety.NORMAL and face.motion(s)[0] == SafetyMode.SRMST  # still paused
    s, ok = face.play(s)
    assert ok and face.report(s).program_running and face.motion(s)[0] == SafetyMode.NORMAL


def test_the_reduced_mode_output_puts_the_robot_in_reduced_mode(face) -> None:
    pin = face.wiring.reduced_mode
    s, _ = face.set_io(face.initial(), FUN_SET_DIGITAL_OUT, pin.pin, float(pin.active))
    assert face.report(s).safety_mode == UrSafety.REDUCED and face.motion(s)[0] == SafetyMode.PFLIM


def test_the_light_curtain_input_is_high_while_clear(face) -> None:
    pin = face.wiring.light_curtain
    assert face.digital_inputs(curtain_clear=True)[pin.pin] is (not pin.active)
    assert face.digital_inputs(curtain_clear=False)[pin.pin] is pin.active


def test_pause_holds_the_trajectory_and_play_resumes_it_at_the_slider(face, cell_config, twin_config, modes,
                                                                       scene) -> None:
    robot = RobotTwin(cell_config, twin_config, modes, scene)
    rng = np.random.default_rng(1)
    points = (tuple(cell_config.robot.poses["table_approach"]),)
    state = robot.initial()
    s = face.initial()

    def turn(state, s, goal=None):
        mode, slider = face.motion(s)
        return robot.step(state, RobotInputs(goal=goal, process_activity=Activity.EXCH_WRKP, mode=mode, slider=slider),
                          DT, rng)[0]

    state = turn(state, s, goal=(points, (3.0,)))
    for _ in range(5):
        state = turn(state, s)
    assert state.trajectory is not None and 0 < state.trajectory.tau < 3.0
    s, _ = face.pause(s)
    for _ in range(10):  # the scaling ramps down, then the trajectory's time stands
        state = turn(state, s)
    held = state.trajectory.tau
    for _ in range(5):
        state = turn(state, s)
    assert state.trajectory.tau == held and state.scaling == 0.0
    s, _ = face.set_speed_slider(s, 0.3)
    s, _ = face.play(s)
    for _ in range(10):
        state = turn(state, s)
    assert state.trajectory.tau > held and state.scaling == pytest.approx(0.3)  # capped by the slider
