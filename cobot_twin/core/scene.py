"""A pybullet world of the cell: static bodies, the robot, the people (DIRECT mode, headless).

Each node that needs geometry (the robot's contact checks, the laser's ray
casts, the light barrier's beams, the welder's spark zone, the snapshots)
builds its own Scene from config/cell.yaml and poses it from what it hears on
topics: no node reads another node's memory.  The cores use only the few
methods below.

A closed Scene's pybullet connection is not disconnected but emptied
(``resetSimulation``: a new, empty dynamics world) and kept for the next Scene of
the process: a campaign's warm worker builds four scenes a test, and a DIRECT
connect and disconnect cost several times more than the reset.  Nothing of the
old world survives the reset, so a scene on a kept connection is a fresh one.
"""

from __future__ import annotations

import atexit
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pybullet as pb

from cobot_twin.core.config.cell import CellConfig


@dataclass(frozen=True)
class Contact:
    robot_link: str
    human_link: str
    point: tuple[float, float, float]  # on the robot
    distance: float  # <= 0: touching or penetrating


@dataclass(frozen=True)
class Rays:
    batches: tuple[tuple[list[list[float]], list[list[float]]], ...]  # (starts, ends) per rayTestBatch call


_IDLE_CLIENTS: list[int] = []  # emptied DIRECT connections of closed scenes, for the next ones


@atexit.register
def _disconnect_idle() -> None:
    """A node's process ends with no connection left open, as it did when a scene disconnected on close."""
    while _IDLE_CLIENTS:
        pb.disconnect(physicsClientId=_IDLE_CLIENTS.pop())


class Scene:
    def __init__(self, cell: CellConfig, robot: bool = True) -> None:
        self.cell = cell
        self.client = _IDLE_CLIENTS.pop() if _IDLE_CLIENTS else pb.connect(pb.DIRECT)
        # what each joint was last reset to, per body: a reset to the value a joint already has
        # leaves the world as it is (no stepping: nothing else moves a joint), so it is skipped
        self._joint_values: dict[int, dict[int, float]] = {}
        self._poses: dict[int, int] = {}  # movable body (robot, people) -> how often it was posed (RayCache)
        self.version = 0  # counts the changes of the world's poses: equal versions, equal world
        self._memo: dict[tuple, Any] = {}  # queries' answers in the world of version _memo_version
        self._memo_version = 0
        self._static: list[int] = [self._static_body(s) for s in cell.static]
        self.robot: int | None = None
        self._robot_joints: list[int] = []
        self._robot_links: dict[int, str] = {}
        self.tcp_index = -1
        if robot:
            self.robot = pb.loadURDF(str(cell.robot.urdf), basePosition=cell.robot.base, useFixedBase=True,
                                     physicsClientId=self.client)
            by_name = {}
            for j in range(pb.getNumJoints(self.robot, physicsClientId=self.client)):
                info = pb.getJointInfo(self.robot, j, physicsClientId=self.client)
                by_name[info[1].decode()] = j
                self._robot_links[j] = info[12].decode()
                if info[12].decode() == cell.robot.tcp_link:
                    self.tcp_index = j
            missing = [n for n in cell.robot.joints if n not in by_name]
            if missing or self.tcp_index < 0:
                raise ValueError(f"{cell.robot.urdf}: expected the joints {list(cell.robot.joints)} and the link "
                                 f"{cell.robot.tcp_link!r}, missing {missing or [cell.robot.tcp_link]}")
            self._robot_joints = [by_name[n] for n in cell.robot.joints]
            self.set_robot(cell.robot.poses[cell.robot.start_pose])
        self.humans: dict[str, int] = {}
        self._human_joints: dict[str, dict[str, int]] = {}
        self._human_links: dict[str, dict[int, str]] = {}

    def _static_body(self, s) -> int:  # noqa: ANN001 - StaticBody
        if s.shape == "box":
            half = [x / 2 for x in s.size]
            col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, physicsClientId=self.client)
            vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=half, rgbaColor=s.color, physicsClientId=self.client)
        else:
            col = pb.createCollisionShape(pb.GEOM_CYLINDER, radius=s.size[0], height=s.size[1], physicsClientId=self.client)
            vis = pb.createVisualShape(pb.GEOM_CYLINDER, radius=s.size[0], length=s.size[1], rgbaColor=s.color,
                                       physicsClientId=self.client)
        return pb.createMultiBody(0, col, vis, basePosition=s.at, physicsClientId=self.client)

    # ------------------------------------------------------------ robot
    def set_robot(self, q: Sequence[float]) -> None:
        assert self.robot is not None
        self._reset_joints(self.robot, self._robot_joints, [float(v) for v in q])

    def _reset_joints(self, body: int, joints: Sequence[int], values: Sequence[float]) -> None:
        """Pose ``joints`` of ``body``: the ones whose value changed, in one call."""
        last = self._joint_values.setdefault(body, {})
        changed = [(j, v) for j, v in zip(joints, values, strict=True) if not _same(last.get(j), v)]
        if not changed:
            return
        pb.resetJointStatesMultiDof(body, [j for j, _ in changed], [[v] for _, v in changed],
                                    physicsClientId=self.client)
        last.update(changed)
        self.version += 1
        self._poses[body] = self._poses.get(body, 0) + 1

    def _remembered(self, key: tuple, ask: Callable[[], Any]) -> Any:
        """A query's answer, asked of pybullet once per pose of the world (it is deterministic)."""
        if self._memo_version != self.version:
            self._memo, self._memo_version = {}, self.version
        if key not in self._memo:
            self._memo[key] = ask()
        return self._memo[key]

    def tcp(self) -> np.ndarray:
        return np.array(self._tcp_state()[4])

    def tcp_orientation(self) -> np.ndarray:
        """The TCP frame's orientation in the world, as a quaternion (x, y, z, w)."""
        return np.array(self._tcp_state()[5])

    def _tcp_state(self) -> Any:
        assert self.robot is not None
        return self._remembered(("tcp",), lambda: pb.getLinkState(self.robot, self.tcp_index, computeForwardKinematics=True,
                                                                   physicsClientId=self.client))

    def robot_link_positions(self) -> np.ndarray:
        """World positions of every robot link frame (for link speeds)."""
        assert self.robot is not None
        states = self._remembered(("links",), lambda: pb.getLinkStates(self.robot, list(self._robot_links),
                                                                        computeForwardKinematics=True,
                                                                        physicsClientId=self.client))
        return np.array([s[4] for s in states])

    def robot_link_names(self) -> list[str]:
        return list(self._robot_links.values())

    # ------------------------------------------------------------ humans
    def set_human(self, human_id: str, names: Sequence[str], positions: Sequence[float]) -> None:
        if human_id not in self.humans:
            body = pb.loadURDF(str(self.cell.human.urdf), useFixedBase=True, physicsClientId=self.client)
            joints, links = {}, {}
            for j in range(pb.getNumJoints(body, physicsClientId=self.client)):
                info = pb.getJointInfo(body, j, physicsClientId=self.client)
                joints[info[1].decode()] = j
                links[j] = info[12].decode()
            self.humans[human_id], self._human_joints[human_id], self._human_links[human_id] = body, joints, links
            self.version += 1
            self._poses[body] = self._poses.get(body, 0) + 1
        body, joints = self.humans[human_id], self._human_joints[human_id]
        known = [(joints[n], float(v)) for n, v in zip(names, positions, strict=True) if n in joints]
        self._reset_joints(body, [j for j, _ in known], [v for _, v in known])

    def human_link_position(self, human_id: str, link: str) -> np.ndarray:
        body = self.humans[human_id]
        index = next(i for i, n in self._human_links[human_id].items() if n == link)
        return np.array(pb.getLinkState(body, index, computeForwardKinematics=True, physicsClientId=self.client)[4])

    def robot_contacts(self, human_id: str, margin: float = 0.0) -> list[Contact]:
        """Robot-human pairs of links closer than ``margin``."""
        if self.robot is None or human_id not in self.humans:
            return []
        found = []
        links = self._human_links[human_id]
        points = self._remembered(("contacts", human_id, margin), lambda: pb.getClosestPoints(
            self.robot, self.humans[human_id], margin, physicsClientId=self.client))
        for pt in points:
            found.append(Contact(self._robot_links.get(pt[3], "base_link"), links.get(pt[4], "pelvis"), tuple(pt[5]), pt[8]))
        return found

    def human_within(self, human_id: str, center: Sequence[float], radius: float) -> bool:
        """Is any part of the person within ``radius`` of ``center``?"""
        if human_id not in self.humans:
            return False
        self.version += 1  # a probe comes and goes: what was remembered is asked afresh
        probe = pb.createCollisionShape(pb.GEOM_SPHERE, radius=radius, physicsClientId=self.client)
        body = pb.createMultiBody(0, probe, -1, basePosition=center, physicsClientId=self.client)
        try:
            return bool(pb.getClosestPoints(body, self.humans[human_id], 0.0, physicsClientId=self.client))
        finally:
            pb.removeBody(body, physicsClientId=self.client)

    # ------------------------------------------------------------ sensing
    def pose_counts(self) -> dict[int, int]:
        """Movable body -> how often it was posed (or made): a body whose count is unchanged has not moved."""
        return dict(self._poses)

    def link_boxes(self, body: int) -> np.ndarray:
        """The world-space bounding boxes of a body's base and links as posed now, shape (links, 2, 3)."""
        links = range(-1, pb.getNumJoints(body, physicsClientId=self.client))
        return np.array([pb.getAABB(body, link, physicsClientId=self.client) for link in links], dtype=float)

    @staticmethod
    def rays(starts: np.ndarray, ends: np.ndarray) -> Rays:
        """Rays in pybullet's batches, built once for the many casts of one sensor."""
        batch = pb.MAX_RAY_INTERSECTION_BATCH_SIZE
        return Rays(tuple((starts[lo:lo + batch].tolist(), ends[lo:lo + batch].tolist())
                          for lo in range(0, len(starts), batch)))

    def ray_cast(self, rays: Rays) -> tuple[np.ndarray, np.ndarray]:
        """(hit fraction along each ray, 1.0 for none; body id hit, -1 for none)."""
        hits = [hit for starts, ends in rays.batches
                for hit in pb.rayTestBatch(starts, ends, physicsClientId=self.client)]
        bodies = np.array([hit[0] for hit in hits], dtype=int)
        fractions = np.array([hit[2] if hit[0] >= 0 else 1.0 for hit in hits], dtype=float)
        return fractions, bodies

    def close(self) -> None:
        """The world goes; its emptied connection is kept for the process's next Scene."""
        if self.client >= 0:
            pb.resetSimulation(physicsClientId=self.client)
            _IDLE_CLIENTS.append(self.client)
            self.client = -1


def _same(old: float | None, new: float) -> bool:
    """The very value (a signed zero too: its sign can reach a sine), so a skipped reset is exact."""
    return old == new and (new != 0.0 or math.copysign(1.0, old) == math.copysign(1.0, new))
