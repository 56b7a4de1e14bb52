"""The ROS-free part of the demo: a synthetic distance profile and the toy
mapping from distance class to safety mode."""

from __future__ import annotations

from cobot_safety.encodings import DistanceClass, SafetyMode

NEAREST_M = 0.2
FARTHEST_M = 3.5

# A toy reaction for the demo only; the real one is the synthesised policy.
DEMO_MODE_FOR_CLASS: dict[DistanceClass, SafetyMode] = {
    DistanceClass.FAR: SafetyMode.NORMAL,
    DistanceClass.NEAR: SafetyMode.SSMON,
    DistanceClass.CLOSE: SafetyMode.SRMST,
}


def approach_profile(tick: int, ticks_per_period: int) -> float:
    """Distance of a person walking from FARTHEST_M to NEAREST_M and back once
    per period (a triangle wave), so every class occurs in a short run."""
    if ticks_per_period < 2:
        raise ValueError(f"expected at least 2 ticks per period, found {ticks_per_period}")
    phase = (tick % ticks_per_period) / ticks_per_period
    return NEAREST_M + (FARTHEST_M - NEAREST_M) * abs(2.0 * phase - 1.0)
