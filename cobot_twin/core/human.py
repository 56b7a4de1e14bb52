"""Kinematics of the human operator (cobot_twin/urdf/human.urdf): planar base, reaching arms.

The pose is a vector of joint positions in JOINTS order, as the humans'
JointState carries it.  Reaching is analytic inverse kinematics of the right
arm (shoulder yaw and pitch, elbow), so a hand target in world coordinates
gives the same pose in every node.  The arm's dimensions are read from the
URDF's joint origins: the body has one home.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

JOINTS = ("base_x", "base_y", "base_yaw", "r_shoulder_yaw", "r_shoulder_pitch", "r_elbow",
          "l_shoulder_yaw", "l_shoulder_pitch", "l_elbow")


@dataclass(frozen=True)
class Body:
    """The right arm of the URDF: the shoulder in the base frame, and the two segments."""

    shoulder: tuple[float, float, float]
    upper_arm: float
    forearm: float  # elbow to the centre of the hand

    @property
    def reach(self) -> float:
        return self.upper_arm + self.forearm


@lru_cache(maxsize=None)
def body_of(urdf: Path) -> Body:
    joints = {j.get("name"): j for j in ET.parse(urdf).getroot().iter("joint")}

    def origin(name: str) -> tuple[float, float, float]:
        element = joints[name].find("origin")
        if element is None:
            raise ValueError(f"{urdf}: joint {name}: expected an origin, found none")
        x, y, z = (float(v) for v in element.get("xyz", "0 0 0").split())
        return (x, y, z)

    try:
        return Body(origin("r_shoulder_yaw"), -origin("r_elbow")[2], -origin("r_wrist")[2])
    except KeyError as missing:
        raise ValueError(f"{urdf}: expected the joint {missing.args[0]} of the operator's right arm, found none") from None


@dataclass(frozen=True)
class Pose:
    x: float
    y: float
    yaw: float
    right_arm: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def joints(self) -> list[float]:
        return [self.x, self.y, self.yaw, *self.right_arm, 0.0, 0.0, 0.0]

    def shoulder(self, body: Body) -> np.ndarray:
        """World position of the right shoulder."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        bx, by, bz = body.shoulder
        return np.array([self.x + c * bx - s * by, self.y + s * bx + c * by, bz])

    def hand(self, body: Body) -> np.ndarray:
        """World position of the right hand (forward kinematics of the arm).  A positive
        rotation about the joints' y axes swings the arm backwards, so the forward angles
        of the upper arm and the forearm (from hanging down) are -pitch and -(pitch + elbow)."""
        shoulder_yaw, pitch, elbow = self.right_arm
        upper, fore = -pitch, -(pitch + elbow)
        forward = body.upper_arm * math.sin(upper) + body.forearm * math.sin(fore)
        up = -body.upper_arm * math.cos(upper) - body.forearm * math.cos(fore)
        heading = self.yaw + shoulder_yaw
        return self.shoulder(body) + np.array([math.cos(heading) * forward, math.sin(heading) * forward, up])


def reach(body: Body, base: Pose, target: np.ndarray) -> tuple[float, float, float] | None:
    """Right-arm joints that put the hand at ``target`` with the elbow below the line from
    shoulder to hand, as people reach; None if the target is out of reach."""
    a, b = body.upper_arm, body.forearm
    v = np.asarray(target, float) - base.shoulder(body)
    forward = math.hypot(v[0], v[1])
    d = math.hypot(forward, v[2])
    if d > a + b - 1e-6 or d < 0.05:
        return None
    towards = math.atan2(forward, -v[2])  # the target's angle from straight down
    inner = math.acos(max(-1.0, min(1.0, (a**2 + d**2 - b**2) / (2 * a * d))))
    upper = towards - inner
    elbow_at = a * np.array([math.sin(upper), -math.cos(upper)])
    to_hand = np.array([forward, v[2]]) - elbow_at
    fore = math.atan2(to_hand[0], -to_hand[1])
    shoulder_yaw = _wrap(math.atan2(v[1], v[0]) - base.yaw)
    return (shoulder_yaw, -upper, upper - fore)


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi
