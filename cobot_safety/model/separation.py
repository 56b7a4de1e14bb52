"""The protective separation distance of ISO/TS 15066 (speed and separation monitoring).

    S_p = v_h (T_r + T_s) + v_r T_s + C + Z

solved for the robot speed v_r that a measured separation allows, as a fraction of the
robot's full speed.  It lives here, below every node, because the twin's robot (which
obeys it) and the UR adapter (which sets the real robot's speed slider from it) must
compute the same figure; the parameters come from config/safety-modes.yaml.
"""

from __future__ import annotations

from dataclasses import dataclass

from cobot_safety.model.source import Src


@dataclass(frozen=True, kw_only=True)
class SeparationRule:
    human_speed: float  # v_h [m/s]
    reaction_time: float  # T_r [s]
    stopping_time: float  # T_s [s]
    intrusion: float  # C [m]
    uncertainty: float  # Z [m]
    max_robot_speed: float  # v_r at full speed scaling [m/s]

    @property
    def standstill_distance(self) -> float:
        """S_p(0): at or below this separation the robot must stand still."""
        return self.human_speed * (self.reaction_time + self.stopping_time) + self.intrusion + self.uncertainty

    def speed_fraction(self, separation: float) -> float:
        """The speed scaling in [0, 1] that ``separation`` [m] allows."""
        allowed = (separation - self.standstill_distance) / self.stopping_time
        return float(min(1.0, max(0.0, allowed / self.max_robot_speed)))


def load_separation_rule(src: Src) -> SeparationRule:
    """The ``separation`` section of config/safety-modes.yaml."""
    s = src.only("human_speed", "reaction_time", "stopping_time", "intrusion", "uncertainty", "max_robot_speed")

    def positive(key: str) -> float:
        value = s[key].number()
        if not value > 0:
            raise s[key].fail("a number > 0", repr(value))
        return value

    return SeparationRule(human_speed=positive("human_speed"), reaction_time=s["reaction_time"].number(),
                          stopping_time=positive("stopping_time"), intrusion=s["intrusion"].number(),
                          uncertainty=s["uncertainty"].number(), max_robot_speed=positive("max_robot_speed"))
