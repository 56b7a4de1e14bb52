"""What the adapter asks of the robot: a safety mode (and, in ssmon, the separation) as the
driver's actions, kept apart from ROS so that every mapping is tested in milliseconds.

The robot cannot be told to stop by a ROS call: the safeguard stop is a digital output wired
into the robot's safeguard-stop input, and the reduced mode another (config/ur.yaml).  The speed
slider slows the robot but never stops it (the driver refuses 0), so a standstill is a pause
of the program (dashboard), never a slider of 0.

The commander keeps what it last asked for and answers a change with the calls that differ, in
the order that matters: the safeguard stop first, then the outputs, the slider, and play last
(the robot refuses play while its safeguard input is active).  A call that fails or times out
trips the safeguard stop, which stays until the next mode request re-sends everything.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum

from cobot_safety.encodings import SafetyMode
from cobot_safety.ur_adapter.wiring import SLIDER_MAX, SLIDER_MIN, Pin, UrConfig


class Dashboard(Enum):
    PAUSE = "pause"
    PLAY = "play"


@dataclass(frozen=True)
class SetSlider:
    fraction: float  # always within SLIDER_MIN..SLIDER_MAX


@dataclass(frozen=True)
class SetOutput:
    pin: int
    state: bool
    purpose: str  # safeguard_stop, reduced_mode, cell_lamp, workbench_lamp (for logs)


@dataclass(frozen=True)
class Trigger:
    service: Dashboard


Action = SetSlider | SetOutput | Trigger


@dataclass(frozen=True)
class Target:
    """What the robot should be doing: safeguard stop, reduced mode, slider (None: keep), held."""

    safeguard: bool
    reduced: bool
    slider: float | None
    hold: bool


def clamp_slider(fraction: float) -> float | None:
    """A slider the driver accepts, or None where the robot must stand still (a pause instead)."""
    if not math.isfinite(fraction) or fraction < SLIDER_MIN:
        return None
    return min(SLIDER_MAX, fraction)


def output(pin: Pin, on: bool, purpose: str) -> SetOutput:
    """The output's electrical state for ``on`` (``active`` is the state that acts)."""
    return SetOutput(pin.pin, pin.active if on else not pin.active, purpose)


class UrCommander:
    """The safety mode requested, as the calls that bring the robot there."""

    def __init__(self, config: UrConfig) -> None:
        self.config = config
        self.mode: SafetyMode | None = None
        self.separation: float | None = None
        self.tripped: str | None = None  # why the safeguard stop was tripped by a failed call
        self._sent: Target | None = None
        self._slider: float | None = None

    def ssmon_slider(self, separation: float | None) -> float | None:
        """The slider the separation allows, in steps of ssmon_slider_step (rounded down, so never
        faster than the rule), or None: stand still (nothing measured, or at/below S_p(0))."""
        if separation is None:
            return None
        step = self.config.ssmon_slider_step
        fraction = math.floor(self.config.separation.speed_fraction(separation) / step + 1e-9) * step
        return clamp_slider(round(fraction, 6))

    def target(self) -> Target | None:
        if self.mode is None:
            return None
        if self.tripped is not None or self.mode == SafetyMode.STOPPED:
            return Target(safeguard=True, reduced=False, slider=None, hold=False)
        if self.mode == SafetyMode.NORMAL:
            return Target(safeguard=False, reduced=False, slider=1.0, hold=False)
        if self.mode == SafetyMode.PFLIM:
            return Target(safeguard=False, reduced=True, slider=clamp_slider(self.config.pflim_slider), hold=False)
        if self.mode == SafetyMode.SSMON:
            slider = self.ssmon_slider(self.separation)
            return Target(safeguard=False, reduced=False, slider=slider, hold=slider is None)
        return Target(safeguard=False, reduced=False, slider=None, hold=True)  # srmst, hguid: stand still

    # ------------------------------------------------------------ inputs
    def request(self, mode: SafetyMode) -> list[Action]:
        """A mode request: the calls that differ (a repeated request changes nothing, but after a
        failure everything is sent again, since the robot's state is then unknown)."""
        if self.tripped is not None:
            self.tripped = None
            self._sent = None
            self._slider = None
        self.mode = mode
        return self._apply()

    def distance(self, separation: float) -> list[Action]:
        self.separation = separation
        return self._apply() if self.mode == SafetyMode.SSMON else []

    def failed(self, action: Action, why: str) -> list[Action]:
        """A call failed or timed out: the safeguard stop (if that call was the safeguard stop
        itself, it is sent again: the adapter has no other way to stop the robot)."""
        if isinstance(action, SetOutput) and action.purpose == "safeguard_stop":
            self._sent = None
        return self.trip(why)

    def trip(self, why: str) -> list[Action]:
        """The safeguard stop for ``why`` (a failed call, the safety controller silent), until the
        next mode request."""
        self.tripped = why
        return self._apply()

    def lamp(self, workbench: bool, lit: bool) -> SetOutput:
        wiring = self.config.wiring
        if workbench:
            return output(wiring.workbench_lamp, lit, "workbench_lamp")
        return output(wiring.cell_lamp, lit, "cell_lamp")

    # ------------------------------------------------------------ the difference
    def _apply(self) -> list[Action]:
        target = self.target()
        if target is None:
            return []
        before = self._sent
        wiring = self.config.wiring
        actions: list[Action] = []
        if before is None or target.safeguard != before.safeguard:
            actions.append(output(wiring.safeguard_stop, target.safeguard, "safeguard_stop"))
        if target.safeguard:
            self._sent = Target(safeguard=True, reduced=before.reduced if before else False,
                                slider=None, hold=before.hold if before else False)
            return actions
        if before is None or target.reduced != before.reduced:
            actions.append(output(wiring.reduced_mode, target.reduced, "reduced_mode"))
        if target.slider is not None and target.slider != self._slider:
            actions.append(SetSlider(target.slider))
            self._slider = target.slider
        stood = before is None or before.hold or before.safeguard
        if target.hold and (before is None or not before.hold or before.safeguard):
            actions.append(Trigger(Dashboard.PAUSE))
        elif not target.hold and stood:
            actions.append(Trigger(Dashboard.PLAY))
        self._sent = target
        return actions
