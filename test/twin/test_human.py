"""The operator's arm: inverse kinematics from the URDF's dimensions, checked against pybullet."""

from __future__ import annotations

import numpy as np
import pytest

from cobot_twin.core.human import JOINTS, Pose, reach


@pytest.mark.parametrize("target", ["place_left", "rest_on_bench", "take_right"])
def test_reaching_puts_the_hand_on_the_target_in_pybullet_too(scene, cell_config, target) -> None:
    body = cell_config.human.body
    place = "bench_right" if target == "take_right" else "bench_left"
    base = Pose(*cell_config.human.places[place])
    goal = np.array(cell_config.human.reach_targets[target])
    arm = reach(body, base, goal)
    pose = Pose(base.x, base.y, base.yaw, arm)
    assert np.allclose(pose.hand(body), goal, atol=1e-9)
    scene.set_human("op", JOINTS, pose.joints())
    assert np.allclose(scene.human_link_position("op", "r_hand"), goal, atol=1e-6)


def test_out_of_reach_is_none(cell_config) -> None:
    body = cell_config.human.body
    assert body.reach == pytest.approx(0.67)
    assert reach(body, Pose(0.0, 0.0, 0.0), np.array([2.0, 0.0, 1.0])) is None


def test_the_body_comes_from_the_urdf(cell_config) -> None:
    assert cell_config.human.body.shoulder == (0.0, -0.25, 1.4)
