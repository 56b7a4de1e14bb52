"""The robot's ISO/TS 15066 physics: the speed scaling a safety mode allows, and the force of a
transient contact.  The parameters come from config/safety-modes.yaml (core.config.safety_modes);
what they mean for the robot is decided here, in the robot core, not in the loader.
"""

from __future__ import annotations

import math

from cobot_safety.encodings import SafetyMode
from cobot_twin.core.config.safety_modes import SafetyModes


def contact_force(modes: SafetyModes, speed: float) -> float:
    """Peak force of a transient contact at ``speed`` (ISO/TS 15066 Annex E)."""
    return float(speed * math.sqrt(modes.effective_mass * modes.stiffness))


def speed_limit(modes: SafetyModes, mode: SafetyMode, separation: float | None) -> float:
    """The speed scaling the mode allows; for ssmon, from the measured separation
    (None: nothing measured, the robot must stop)."""
    limit = modes.modes[mode].speed_limit
    if limit is not None:
        return limit
    if separation is None:
        return 0.0
    return modes.separation.speed_fraction(separation)
