"""Kinematics of the human operator (cobot_twin/urdf/human.urdf): planar base, reaching arms.

The pose is a vector of joint positions in JOINTS order, as the humans'
JointState carries it.  Reaching is analytic inverse kinematics of the right
arm (shoulder yaw and pitch, elbow), so a hand target in world coordinates
gives the same pose in every node.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

JOINTS = ("base_x", "base_y", "base_yaw", "r_shoulder_yaw", "r_shoulder_pitch", "r_elbow",
          "l_shoulder_yaw", "l_shoulder_pitch", "l_elbow")
UPPER_ARM = 0.33
FOREARM = 0.34  # elbow to the centre of the hand
SHOULDER_OFFSET = 0.25  # lateral, from the body axis
REST = np.zeros(3)  # arm hanging down


@dataclass(frozen=True)
class Pose:
    x: float
    y: float
    yaw: float
    right_arm: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def joints(self) -> list[float]:
        return [self.x, self.y, self.yaw, *self.right_arm, 0.0, 0.0, 0.0]

    def shoulder(self, height: float) -> np.ndarray:
        """World position of the right shoulder (on the body's -y side)."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return np.array([self.x + s * SHOULDER_OFFSET, self.y - c * SHOULDER_OFFSET, height])

    def hand(self, height: float) -> np.ndarray:
        """World position of the right hand (forward kinematics of the arm).  A positive
        rotation about the joints' y axes swings the arm backwards, so the forward angles
        of the upper arm and the forearm (from hanging down) are -pitch and -(pitch + elbow)."""
        shoulder_yaw, pitch, elbow = self.right_arm
        upper, fore = -pitch, -(pitch + elbow)
        forward = UPPER_ARM * math.sin(upper) + FOREARM * math.sin(fore)
        up = -UPPER_ARM * math.cos(upper) - FOREARM * math.cos(fore)
        heading = self.yaw + shoulder_yaw
        return self.shoulder(height) + np.array([math.cos(heading) * forward, math.sin(heading) * forward, up])


def reach(base: Pose, target: np.ndarray, height: float) -> tuple[float, float, float] | None:
    """Right-arm joints that put the hand at ``target`` with the elbow below the line from
    shoulder to hand, as people reach; None if the target is out of reach."""
    v = np.asarray(target, float) - base.shoulder(height)
    forward = math.hypot(v[0], v[1])
    d = math.hypot(forward, v[2])
    if d > UPPER_ARM + FOREARM - 1e-6 or d < 0.05:
        return None
    towards = math.atan2(forward, -v[2])  # the target's angle from straight down
    inner = math.acos(max(-1.0, min(1.0, (UPPER_ARM**2 + d**2 - FOREARM**2) / (2 * UPPER_ARM * d))))
    upper = towards - inner
    elbow_at = UPPER_ARM * np.array([math.sin(upper), -math.cos(upper)])
    to_hand = np.array([forward, v[2]]) - elbow_at
    fore = math.atan2(to_hand[0], -to_hand[1])
    shoulder_yaw = _wrap(math.atan2(v[1], v[0]) - base.yaw)
    return (shoulder_yaw, -upper, upper - fore)


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi
