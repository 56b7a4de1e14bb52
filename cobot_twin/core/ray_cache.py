"""A sensor's rays, cast again each step only where something moved: the laser's 271 rays cost most of a step.

A ray's hit fraction (the nearest hit along it) can change only if a body that
moved since the last cast crosses the ray now or crossed it then: a hit on a
body lies inside that body's bounding box, and a box that does not meet the
ray can hold no hit.  So after a first full cast, every cast asks pybullet only
for the rays that meet a box (before or after the move, a millimetre larger
each way) of a link of a moved body, and keeps the others' fractions.  pybullet
computes each ray of a batch alone and each body's hit along it alone, and the
nearest of the same hits is the same number, so the fractions are the very
ones a full cast gives; the hit bodies are not kept (a tie between two bodies
may name either), and no sensor reads them.
"""

from __future__ import annotations

import numpy as np

from cobot_twin.core.scene import Scene

BOX_MARGIN_M = 1e-3  # each box grown by this much, for the rounding of the box test against pybullet's own
FLAT = 1e-12  # a ray direction's component below this is parallel to the box's faces on that axis


class RayCache:
    """The rays from ``starts`` to ``ends`` in ``scene``, cast with ``fractions()``."""

    def __init__(self, scene: Scene, starts: np.ndarray, ends: np.ndarray) -> None:
        self.scene = scene
        self.starts, self.ends = np.asarray(starts, dtype=float), np.asarray(ends, dtype=float)
        self._segments = Segments(self.starts, self.ends)
        self._rays = scene.rays(self.starts, self.ends)
        self._fractions: np.ndarray | None = None
        self._poses: dict[int, int] = {}  # movable body -> its pose count at the last cast
        self._boxes: dict[int, np.ndarray] = {}  # movable body -> its links' boxes then, shape (links, 2, 3)

    def fractions(self) -> np.ndarray:
        """Each ray's hit fraction (1.0: no hit), as ``Scene.ray_cast`` gives it for the scene as posed now."""
        poses = self.scene.pose_counts()
        moved = [b for b, n in poses.items() if self._poses.get(b) != n]
        now = {b: self.scene.link_boxes(b) for b in moved}
        if self._fractions is None:
            self._fractions = self.scene.ray_cast(self._rays)[0]
        elif moved:
            boxes = [self._boxes[b] for b in moved if b in self._boxes]
            crossed = np.flatnonzero(self._segments.crossing(np.concatenate([*boxes, *now.values()])))
            if crossed.size:
                fractions = self._fractions.copy()
                fractions[crossed] = self.scene.ray_cast(self.scene.rays(self.starts[crossed], self.ends[crossed]))[0]
                self._fractions = fractions
        self._boxes.update(now)
        self._poses = poses
        return self._fractions


class Segments:
    """Fixed rays (segments start-end) and what the box test needs of them, computed once."""

    def __init__(self, starts: np.ndarray, ends: np.ndarray) -> None:
        self.starts = starts
        d = ends - starts
        self.flat = np.abs(d) < FLAT  # (rays, 3): parallel to the faces on that axis
        self.inv = np.where(self.flat, 0.0, 1.0 / np.where(self.flat, 1.0, d))
        self.lo, self.hi = np.minimum(starts, ends).min(axis=0), np.maximum(starts, ends).max(axis=0)

    def crossing(self, boxes: np.ndarray) -> np.ndarray:
        """For each ray, whether it meets any of ``boxes`` (shape (n, 2, 3): min, max), each grown by
        BOX_MARGIN_M: the slab test.  A box outside the box of all the rays meets none of them."""
        lo, hi = boxes[:, 0, :] - BOX_MARGIN_M, boxes[:, 1, :] + BOX_MARGIN_M
        near = np.all((lo <= self.hi) & (hi >= self.lo), axis=1)
        lo, hi = lo[near], hi[near]
        rays = len(self.starts)
        if not len(lo):
            return np.zeros(rays, dtype=bool)
        enter, leave = np.zeros((len(lo), rays)), np.ones((len(lo), rays))
        ok = np.ones((len(lo), rays), dtype=bool)
        for axis in range(3):
            s, flat = self.starts[:, axis], self.flat[:, axis]
            low, high = lo[:, axis, None], hi[:, axis, None]
            if flat.any():  # a parallel ray meets the slab only from within it
                ok &= ~flat | ((s >= low) & (s <= high))
            if flat.all():
                continue
            t1, t2 = (low - s) * self.inv[:, axis], (high - s) * self.inv[:, axis]
            np.maximum(enter, np.where(flat, -np.inf, np.minimum(t1, t2)), out=enter)
            np.minimum(leave, np.where(flat, np.inf, np.maximum(t1, t2)), out=leave)
        return (ok & (enter <= leave)).any(axis=0)
