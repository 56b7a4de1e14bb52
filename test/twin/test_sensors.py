"""The sensor twins see the people through the scene: the scanner's ranges and the light curtain's beams."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cobot_safety.encodings import DistanceClass
from cobot_safety.perception.core import RangeClassifier
from cobot_twin.core.human import JOINTS, Pose, reach
from cobot_twin.core.sensors import LaserScanner, LightBarrier


def stand(scene, cell, place, target=None):
    x, y, yaw = cell.human.places[place]
    pose = Pose(x, y, yaw)
    if target:
        pose = Pose(x, y, yaw, reach(cell.human.body, pose, np.array(cell.human.reach_targets[target])))
    scene.set_human("op", JOINTS, pose.joints())


@pytest.mark.parametrize(("place", "expected"), [("bench_left", DistanceClass.FAR), ("gate", DistanceClass.NEAR),
                                                 ("cell_inside", DistanceClass.NEAR), ("weld_spot", DistanceClass.CLOSE)])
def test_the_scanner_classifies_the_operator_where_the_model_expects(scene, cell_config, range_settings, rng, place,
                                                                     expected) -> None:
    scanner = LaserScanner(cell_config, scene)
    classifier = RangeClassifier(range_settings.near, range_settings.close, range_settings.reference_scans,
                                 range_settings.reference_tolerance)
    stand(scene, cell_config, "second_start")  # outside, behind the fence: the background is taught without them
    for _ in range(range_settings.reference_scans):
        scan = scanner.scan(0.1, rng)
        assert classifier.classify(scan.ranges, scan.angle_min, scan.angle_increment) is None
    stand(scene, cell_config, place)
    scan = scanner.scan(0.1, rng)
    assert len(scan.ranges) == 271 and scan.angle_max - scan.angle_min == pytest.approx(math.radians(270))
    assert classifier.classify(scan.ranges, scan.angle_min, scan.angle_increment).classification == expected


@pytest.mark.parametrize(("target", "broken"), [(None, False), ("place_left", True), ("rest_on_bench", True)])
def test_the_curtain_breaks_when_an_arm_reaches_across(scene, cell_config, target, broken) -> None:
    stand(scene, cell_config, "bench_left", target)
    beams = LightBarrier(cell_config, scene).beams()
    assert (beams.broken > 0) is broken and beams.count == 8


def test_the_robot_never_breaks_the_curtain(scene, cell_config) -> None:
    stand(scene, cell_config, "second_start")
    for pose in cell_config.robot.poses.values():
        scene.set_robot(pose)
        assert LightBarrier(cell_config, scene).beams().broken == 0


def test_the_classifier_ignores_the_background_and_reports_the_nearest_intrusion() -> None:
    c = RangeClassifier(2.0, 0.5, 1, 0.15)
    background = np.array([3.0, 1.2, math.inf, 4.0])
    assert c.classify(background, -1.0, 0.5) is None
    far = c.classify(background + 0.05, -1.0, 0.5)
    assert far.classification == DistanceClass.FAR and far.distance == math.inf
    m = c.classify(np.array([3.0, 1.2, 1.8, 0.4]), -1.0, 0.5)
    assert (m.classification, m.distance, m.bearing) == (DistanceClass.CLOSE, 0.4, 0.5)
    with pytest.raises(ValueError, match="expected scans of 4 ranges"):
        c.classify(np.ones(5), -1.0, 0.5)


def test_a_sensor_casts_again_whenever_someone_moved_and_sees_what_a_new_one_sees(scene, cell_config) -> None:
    barrier, scanner = LightBarrier(cell_config, scene), LaserScanner(cell_config, scene)
    for target, broken in [(None, False), ("place_left", True), ("place_left", True), (None, False)]:
        stand(scene, cell_config, "bench_left", target)
        assert (barrier.beams().broken > 0) is broken
        quiet = np.random.default_rng(0)
        seen = scanner.scan(0.1, quiet).ranges
        assert np.array_equal(seen, LaserScanner(cell_config, scene).scan(0.1, np.random.default_rng(0)).ranges)
    for pose in cell_config.robot.poses.values():  # the robot moves too
        scene.set_robot(pose)
        assert np.array_equal(scanner.scan(0.1, np.random.default_rng(1)).ranges,
                              LaserScanner(cell_config, scene).scan(0.1, np.random.default_rng(1)).ranges)
