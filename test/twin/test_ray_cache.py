"""The ray cache casts again only the rays a moved body may cross, and its fractions are a full cast's, bit for bit."""

from __future__ import annotations

import numpy as np

from cobot_twin.core.human import JOINTS, Pose
from cobot_twin.core.ray_cache import Segments
from cobot_twin.core.sensors import LaserScanner, LightBarrier


def test_the_cached_fractions_are_a_full_casts_while_the_robot_and_a_person_move(scene, cell_config) -> None:
    scanner, barrier = LaserScanner(cell_config, scene), LightBarrier(cell_config, scene)
    rng = np.random.default_rng(3)
    start = np.array(cell_config.robot.poses[cell_config.robot.start_pose], dtype=float)
    places = list(cell_config.human.places.values())
    for turn in range(40):
        if turn % 3 != 2:  # some turns move nothing: the cache answers without pybullet
            scene.set_robot(start + rng.normal(0.0, 0.4, len(start)))
            x, y, yaw = places[turn % len(places)]
            scene.set_human("op", JOINTS, Pose(x + rng.normal(0.0, 0.3), y + rng.normal(0.0, 0.3), yaw).joints())
        for cache in (scanner._rays, barrier._rays):
            assert np.array_equal(cache.fractions(), scene.ray_cast(scene.rays(cache.starts, cache.ends))[0])


def test_the_box_test_finds_the_rays_through_a_box_and_only_those() -> None:
    starts = np.zeros((3, 3))
    ends = np.array([[2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [-2.0, 0.0, 0.0]])
    box = np.array([[[0.9, -0.1, -0.1], [1.1, 0.1, 0.1]]])  # on the first ray only
    assert Segments(starts, ends).crossing(box).tolist() == [True, False, False]
    beyond = np.array([[[2.5, -0.1, -0.1], [2.7, 0.1, 0.1]]])  # past the first ray's end
    assert Segments(starts, ends).crossing(beyond).tolist() == [False, False, False]
