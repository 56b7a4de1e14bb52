"""The welder twin: it welds a held part at the weld spot, and sparks hurt whoever stands in them."""

from __future__ import annotations

import pytest

from cobot_safety.encodings import Activity, Region, WorkpieceAction, WorkpiecePlace
from cobot_twin.core.human import Pose
from cobot_twin.core.scene import Scene
from cobot_twin.core.welder import WelderInputs, WelderState, WelderTwin

DT = 0.1
HELD = ((WorkpiecePlace.LEFT, WorkpieceAction.TAKEN),)
AT_SPOT = (Region.AT_WELD_SPOT, True)


@pytest.fixture
def welder(cell_config, twin_config):
    scene = Scene(cell_config, robot=False)
    yield WelderTwin(cell_config, twin_config, scene)
    scene.close()


def steps(welder, s, rng, n, **inputs):
    outs = []
    for _ in range(n):
        s, out = welder.step(s, WelderInputs(heard_safety=True, **inputs), DT, rng)
        outs.append(out)
    return s, outs


def test_it_welds_only_a_held_part_at_the_weld_spot(welder, rng) -> None:
    s, _ = welder.step(WelderState(), WelderInputs(process_activity=Activity.WELDING, heard_safety=True), DT, rng)
    s, outs = steps(welder, s, rng, 5)
    assert not any(o.sparks for o in outs) and s.progress == 0.0  # no robot, no part
    s, _ = welder.step(s, WelderInputs(robot_region=AT_SPOT, workpieces=HELD, heard_safety=True), DT, rng)
    s, outs = steps(welder, s, rng, int(welder.twin.weld_time / DT) + 2)
    assert [o.welded for o in outs].count(True) == 1 and s.part_welded and not s.sparks


def test_sparks_on_a_person_are_one_ws_accident_per_exposure(welder, cell_config, rng) -> None:
    x, y, yaw = cell_config.human.places["weld_spot"]
    near = (("op", tuple(Pose(x, y, yaw).joints())),)
    far = (("op", tuple(Pose(3.0, 3.0, 0.0).joints())),)
    s, _ = welder.step(WelderState(), WelderInputs(process_activity=Activity.WELDING, robot_region=AT_SPOT,
                                                   workpieces=HELD, heard_safety=True), DT, rng)
    s, outs = steps(welder, s, rng, 5, humans=near)
    s, outs2 = steps(welder, s, rng, 2, humans=far)
    s, outs3 = steps(welder, s, rng, 2, humans=near)
    assert [h for o in outs + outs2 + outs3 for h in o.exposures] == ["op", "op"]


def test_the_safety_controller_wins_and_silence_stops_the_sparks(welder, rng) -> None:
    s, _ = welder.step(WelderState(), WelderInputs(process_activity=Activity.WELDING, safety_activity=Activity.IDLE,
                                                   heard_safety=True), DT, rng)
    assert s.activity == Activity.IDLE
    s, _ = welder.step(s, WelderInputs(process_activity=Activity.WELDING, robot_region=AT_SPOT, workpieces=HELD,
                                       heard_safety=True), DT, rng)
    assert s.sparks
    for _ in range(int(welder.twin.welder_watchdog / DT) + 2):
        s, _ = welder.step(s, WelderInputs(), DT, rng)
    assert s.activity == Activity.IDLE and not s.sparks and s.watchdog_tripped
