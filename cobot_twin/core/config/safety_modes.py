"""config/safety-modes.yaml: what each safety mode lets the robot do, and the parameters of
the separation rule (ssmon) and of a transient contact (pflim).

The physics that uses them (ISO/TS 15066) is the robot core's: cobot_twin.core.robot_limits; the
separation rule itself is cobot_safety.model.separation, which the UR adapter shares.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from cobot_safety.config.fields import positive
from cobot_safety.encodings import SafetyMode
from cobot_safety.interface.bindings import member_name
from cobot_safety.model.separation import SeparationRule, load_separation_rule
from cobot_safety.model.source import load_yaml


@dataclass(frozen=True, kw_only=True)
class ModeLimits:
    speed_limit: float | None  # None: from the separation (ssmon)
    contact_speed: float
    autonomous: bool
    powered: bool
    reset: bool


@dataclass(frozen=True, kw_only=True)
class SafetyModes:
    file: str
    modes: dict[SafetyMode, ModeLimits]
    separation: SeparationRule
    effective_mass: float
    stiffness: float


def load_safety_modes(path: Path) -> SafetyModes:
    doc = load_yaml(path)
    doc.header("cobot-safety-modes", "modes", "separation", "contact")
    modes: dict[SafetyMode, ModeLimits] = {}
    section = doc["modes"].mapping()
    for name, item in section.items():
        item.only("speed_limit", "contact_speed", "autonomous", "powered", "reset")
        member = member_name(name)
        if member not in SafetyMode.__members__:
            raise item.fail("a safety mode (" + ", ".join(m.lower() for m in SafetyMode.__members__) + ")", repr(name))
        limit_src = item["speed_limit"]
        if limit_src.value == "separation":
            limit = None
        else:
            limit = limit_src.number()
            if not 0.0 <= limit <= 1.0:
                raise limit_src.fail("a speed scaling in [0, 1] or 'separation'", repr(limit_src.value))
        modes[SafetyMode[member]] = ModeLimits(speed_limit=limit, contact_speed=item["contact_speed"].number(),
                                               autonomous=item["autonomous"].flag(), powered=item["powered"].flag(),
                                               reset=item["reset"].flag())
    missing = [m.name.lower() for m in SafetyMode if m not in modes]
    if missing:
        raise section.fail("limits for every safety mode", "none for " + ", ".join(missing))
    contact = doc["contact"].only("effective_mass", "stiffness")
    return SafetyModes(file=str(path), modes=modes, separation=load_separation_rule(doc["separation"]),
                       effective_mass=positive(contact["effective_mass"]), stiffness=positive(contact["stiffness"]))
