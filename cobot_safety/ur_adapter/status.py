"""What the robot reports, as the cell's channels: the safety mode in force (SafetyModeRequest on
safety/mode_status) and the light curtain's input (LightGateTrigger).  No ROS here.

The driver's safety_mode is latched and published only on change, so the last one received is
the robot's mode until another comes.  speed_scaling comes in percent (its docs say 0-1; the
code multiplies by 100): 30.0 is 0.3, and 0 while the program is paused.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

from cobot_safety.encodings import SafetyMode
from cobot_safety.ur_adapter.wiring import Pin


class UrSafety(IntEnum):
    """ur_dashboard_msgs/SafetyMode's values: the one home of the driver's safety-mode codes (the
    adapter reads them, the twin's UR face reports them; test_type_hashes pins them to the
    message's constants).  Every mode but NORMAL and REDUCED stops the robot."""

    NORMAL = 1
    REDUCED = 2
    PROTECTIVE_STOP = 3
    RECOVERY = 4
    SAFEGUARD_STOP = 5
    SYSTEM_EMERGENCY_STOP = 6
    ROBOT_EMERGENCY_STOP = 7
    VIOLATION = 8
    FAULT = 9
    VALIDATE_JOINT_ID = 10
    UNDEFINED_SAFETY_MODE = 11
    AUTOMATIC_MODE_SAFEGUARD_STOP = 12
    SYSTEM_THREE_POSITION_ENABLING_STOP = 13


def _ur_name(mode: int) -> str:
    """A safety mode's name as the driver's message spells it; the number for one it does not define."""
    try:
        return UrSafety(mode).name
    except ValueError:
        return str(mode)


SCALING_STEP = 0.1  # a change of the speed scaling by this much is reported (a resume ramps it)


def scaling_fraction(percent: float) -> float:
    """speed_scaling as the driver publishes it (percent) as a fraction of full speed."""
    return percent / 100.0


@dataclass(frozen=True)
class ModeStatus:
    mode: SafetyMode
    reason: str


class StatusReader:
    """The robot's safety mode, speed scaling and program state, as the cell's safety mode."""

    def __init__(self) -> None:
        self.ur_mode: int | None = None
        self.scaling: float | None = None  # fraction
        self.running: bool | None = None
        self._reported: tuple[SafetyMode, float | None] | None = None

    def current(self, requested: SafetyMode | None, tripped: str | None) -> ModeStatus | None:
        """The mode in force (None until the robot's safety mode is known)."""
        if self.ur_mode is None:
            return None
        name = _ur_name(self.ur_mode)
        scaling = "unknown" if self.scaling is None else f"{self.scaling:.2f}"
        program = {None: "unknown", True: "running", False: "not running"}[self.running]
        reason = f"ur {name}, speed scaling {scaling}, program {program}"
        if tripped is not None:
            return ModeStatus(SafetyMode.STOPPED, f"{reason}; adapter tripped the safeguard stop: {tripped}")
        if self.ur_mode not in (UrSafety.NORMAL, UrSafety.REDUCED):
            return ModeStatus(SafetyMode.STOPPED, reason)
        if self.ur_mode == UrSafety.REDUCED:
            return ModeStatus(SafetyMode.PFLIM, reason)
        moving = bool(self.running) and (self.scaling is None or self.scaling > 0)
        if not moving:
            # ssmon stands still by itself at a small separation: still ssmon in force
            held = requested if requested in (SafetyMode.SRMST, SafetyMode.HGUID, SafetyMode.SSMON) else SafetyMode.SRMST
            return ModeStatus(held, reason)
        return ModeStatus(SafetyMode.SSMON if requested == SafetyMode.SSMON else SafetyMode.NORMAL, reason)

    def changed(self, requested: SafetyMode | None, tripped: str | None) -> ModeStatus | None:
        """The status, if its mode or its speed scaling (by SCALING_STEP) changed since the last report."""
        status = self.current(requested, tripped)
        if status is None:
            return None
        if self._reported is not None:
            mode, scaling = self._reported
            same_scaling = (scaling is None) == (self.scaling is None) and (
                scaling is None or self.scaling is None or abs(self.scaling - scaling) < SCALING_STEP - 1e-9)
            if mode == status.mode and same_scaling:
                return None
        self._reported = (status.mode, self.scaling)
        return status


class CurtainReader:
    """The light curtain's digital input in io_states, published on change and every heartbeat
    while io_states keeps coming; silent when io_states stops (the controller's sensor timeout
    then counts it as a detection), never a guess."""

    def __init__(self, pin: Pin, heartbeat: float, timeout: float) -> None:
        self.pin = pin
        self.heartbeat = heartbeat
        self.timeout = timeout
        self.broken: bool | None = None
        self.last_io: float | None = None  # receive time of the last io_states
        self._published: float | None = None
        self.missing_pin = False

    def io_states(self, now: float, digital_in: list[tuple[int, bool]]) -> bool | None:
        """io_states arrived: the curtain's state to publish now (on change), else None."""
        self.last_io = now
        states = dict(digital_in)
        if self.pin.pin not in states:
            self.missing_pin = True
            return None
        broken = states[self.pin.pin] == self.pin.active
        if broken != self.broken or self._published is None:
            self.broken = broken
            self._published = now
            return broken
        return None

    def stale(self, now: float) -> bool:
        return self.last_io is None or now - self.last_io > self.timeout

    def tick(self, now: float) -> bool | None:
        """A heartbeat to publish now, if one is due and io_states is fresh."""
        if self.broken is None or self.stale(now) or self._published is None:
            return None
        if now - self._published >= self.heartbeat:
            self._published = now
            return self.broken
        return None
