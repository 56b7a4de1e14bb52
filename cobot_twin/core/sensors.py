"""The sensors' twins: the laser scanner and the light barrier, as step functions over a Scene.

They see the cell only through the poses they were told (robot joint states,
people's joint states), as real sensors see the real cell.  Their outputs
have the shapes of the real devices' drivers: a LaserScan like a SICK safety
scanner's, and the state of a light curtain's beams.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cobot_twin.core.config.cell import CellConfig
from cobot_twin.core.ray_cache import RayCache
from cobot_twin.core.scene import Scene


@dataclass(frozen=True)
class Scan:
    """The fields of a sensor_msgs/LaserScan (REP 117: +inf where nothing returned)."""

    angle_min: float
    angle_max: float
    angle_increment: float
    scan_time: float
    range_min: float
    range_max: float
    ranges: np.ndarray


class LaserScanner:
    def __init__(self, cell: CellConfig, scene: Scene) -> None:
        self.cell, self.scene = cell, scene
        laser = cell.laser
        self.angles = -laser.field_of_view / 2 + np.arange(laser.rays) * laser.increment  # in the sensor frame
        world = laser.heading + self.angles
        self.origin = np.array(laser.position)
        self.starts = np.tile(self.origin, (laser.rays, 1))
        self.ends = self.origin + laser.range_max * np.stack([np.cos(world), np.sin(world), np.zeros(laser.rays)], axis=1)
        self._rays = RayCache(scene, self.starts, self.ends)  # cast again only where a body moved

    def scan(self, dt: float, rng: np.random.Generator) -> Scan:
        laser = self.cell.laser
        fractions = self._rays.fractions()
        ranges = fractions * laser.range_max
        if laser.noise_sd > 0:
            ranges = ranges + rng.normal(0.0, laser.noise_sd, len(ranges))
        ranges = np.where(fractions >= 1.0, math.inf, np.clip(ranges, laser.range_min, laser.range_max))
        return Scan(float(self.angles[0]), float(self.angles[-1]), laser.increment, dt, laser.range_min,
                    laser.range_max, ranges.astype(np.float32))


@dataclass(frozen=True)
class BeamState:
    broken: int
    count: int


class LightBarrier:
    def __init__(self, cell: CellConfig, scene: Scene) -> None:
        self.cell, self.scene = cell, scene
        (ex, ey), (rx, ry) = cell.barrier_emitter, cell.barrier_receiver
        self.starts = np.array([[ex, ey, z] for z in cell.barrier_heights])
        self.ends = np.array([[rx, ry, z] for z in cell.barrier_heights])
        self._rays = RayCache(scene, self.starts, self.ends)

    def beams(self) -> BeamState:
        """A beam is broken by anything between emitter and receiver."""
        return BeamState(int(np.sum(self._rays.fractions() < 1.0)), len(self.starts))
