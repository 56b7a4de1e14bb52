"""The robot twin's UR face: what the Universal Robots driver and the robot's safety system do with
the calls and the wiring, as a state machine with no ROS, so that every rule is tested in
milliseconds.

The rules are the driver's (its sources; see the README's UR how-to):
- set_speed_slider accepts only 0.01 <= fraction <= 1.0; anything else, 0 included, is refused
  (success false) and changes nothing, so a slider is never a stop.
- set_io sets a digital output 0-17 (FUN_SET_DIGITAL_OUT); analog outputs and the tool voltage are
  accepted; everything else, FUN_SET_FLAG included, is refused.
- speed_scaling is published in percent: the slider while the program plays, 0 while it is
  paused or stopped.
- The digital outputs are wired back into the robot's safety inputs (config/ur.yaml): the
  safeguard-stop output stops the robot and pauses its program; the stop stays until the input
  has cleared and play (or unlock_protective_stop, then play) is called; play is refused while the
  input is active.  The reduced-mode output puts the robot in reduced mode.
- pause holds the trajectory where it is, play resumes it (the scaled trajectory controller
  advances the trajectory by the speed scaling, which is 0 while paused).

The robot core is told what this means for the motion: the mode whose limits apply (stopped,
standstill, reduced, normal) and the slider that caps the speed.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from enum import IntEnum

from cobot_safety.encodings import SafetyMode
from cobot_safety.ur_adapter.status import UrSafety
from cobot_safety.ur_adapter.wiring import SLIDER_MAX, SLIDER_MIN, UrWiring

DIGITAL_PINS = 18  # digital_in_states and digital_out_states: pins 0-17
FUN_SET_DIGITAL_OUT, FUN_SET_FLAG, FUN_SET_ANALOG_OUT, FUN_SET_TOOL_VOLTAGE = 1, 2, 3, 4
ANALOG_OUT_PINS = range(3)  # the driver accepts 0..2 (sic)


class UrRobotMode(IntEnum):
    """ur_dashboard_msgs/RobotMode: the twin's arm is powered with its brakes released."""

    RUNNING = 7


@dataclass(frozen=True)
class UrFaceState:
    outputs: tuple[bool, ...] = (False,) * DIGITAL_PINS  # all low at power-on
    slider: float = 1.0
    playing: bool = False  # the program plays (not paused, not stopped)
    safeguard_latched: bool = True  # a safeguard stop not yet left by unlock/play


@dataclass(frozen=True)
class UrReport:
    """What the driver publishes from the state (latched ones only on change, by the node)."""

    safety_mode: UrSafety
    robot_mode: UrRobotMode
    program_running: bool
    speed_scaling_percent: float
    outputs: tuple[bool, ...]


class UrFace:
    """The calls and the wiring as a state: each call returns (new state, success)."""

    def __init__(self, wiring: UrWiring) -> None:
        self.wiring = wiring

    def powered_on(self) -> UrFaceState:
        """The robot as it powers on: every output low, so a fail-safe (active low) safeguard stops it."""
        return self.settle(UrFaceState())

    def initial(self) -> UrFaceState:
        """The robot as a run starts, as the model does: in normal, the program playing (the cell was
        brought up before the safety controller started; the direct face starts in normal too)."""
        outputs = [False] * DIGITAL_PINS
        for pin in (self.wiring.safeguard_stop, self.wiring.reduced_mode, self.wiring.cell_lamp,
                    self.wiring.workbench_lamp):
            outputs[pin.pin] = not pin.active
        return self.settle(UrFaceState(outputs=tuple(outputs), playing=True, safeguard_latched=False))

    # ------------------------------------------------------------ the wiring
    def safeguard_input(self, s: UrFaceState) -> bool:
        pin = self.wiring.safeguard_stop
        return s.outputs[pin.pin] == pin.active

    def reduced_input(self, s: UrFaceState) -> bool:
        pin = self.wiring.reduced_mode
        return s.outputs[pin.pin] == pin.active

    def settle(self, s: UrFaceState) -> UrFaceState:
        """The safety system's answer to its inputs: an active safeguard input stops and pauses."""
        if self.safeguard_input(s):
            return replace(s, safeguard_latched=True, playing=False)
        return s

    # ------------------------------------------------------------ the services
    def set_speed_slider(self, s: UrFaceState, fraction: float) -> tuple[UrFaceState, bool]:
        if not SLIDER_MIN <= fraction <= SLIDER_MAX:  # NaN fails both comparisons: refused too
            return s, False
        return replace(s, slider=float(fraction)), True

    def set_io(self, s: UrFaceState, fun: int, pin: int, state: float) -> tuple[UrFaceState, bool]:
        if fun == FUN_SET_DIGITAL_OUT and 0 <= pin < DIGITAL_PINS:
            outputs = list(s.outputs)
            outputs[pin] = state > 0.5
            return self.settle(replace(s, outputs=tuple(outputs))), True
        if fun == FUN_SET_ANALOG_OUT and pin in ANALOG_OUT_PINS:
            return s, True  # nothing of the cell is wired to an analog output
        if fun == FUN_SET_TOOL_VOLTAGE:
            return s, True
        return s, False

    def pause(self, s: UrFaceState) -> tuple[UrFaceState, bool]:
        return replace(s, playing=False), True

    def stop(self, s: UrFaceState) -> tuple[UrFaceState, bool]:
        return replace(s, playing=False), True

    def unlock(self, s: UrFaceState) -> tuple[UrFaceState, bool]:
        """unlock_protective_stop: leaves a stop whose cause is gone; the program stays paused."""
        if self.safeguard_input(s):
            return s, False
        return replace(s, safeguard_latched=False), True

    def play(self, s: UrFaceState) -> tuple[UrFaceState, bool]:
        """Refused while the safeguard input is active; once it has cleared, play leaves the stop."""
        if self.safeguard_input(s):
            return s, False
        return replace(s, safeguard_latched=False, playing=True), True

    # ------------------------------------------------------------ what the robot core and the topics see
    def motion(self, s: UrFaceState) -> tuple[SafetyMode, float]:
        """The mode whose limits the arm obeys, and the slider that caps its speed scaling."""
        if s.safeguard_latched:
            return SafetyMode.STOPPED, s.slider
        if not s.playing:
            return SafetyMode.SRMST, s.slider  # standstill, the trajectory held
        if self.reduced_input(s):
            return SafetyMode.PFLIM, s.slider
        return SafetyMode.NORMAL, s.slider

    def report(self, s: UrFaceState) -> UrReport:
        if s.safeguard_latched:
            safety = UrSafety.SAFEGUARD_STOP
        elif self.reduced_input(s):
            safety = UrSafety.REDUCED
        else:
            safety = UrSafety.NORMAL
        running = s.playing and not s.safeguard_latched
        return UrReport(safety_mode=safety, robot_mode=UrRobotMode.RUNNING, program_running=running,
                        speed_scaling_percent=round(s.slider * 100.0, 6) if running else 0.0, outputs=s.outputs)

    def digital_inputs(self, curtain_clear: bool) -> tuple[bool, ...]:
        """digital_in_states: the light curtain's input (high while clear, as its OSSD), others low."""
        pin = self.wiring.light_curtain
        inputs = [False] * DIGITAL_PINS
        inputs[pin.pin] = (not pin.active) if curtain_clear else pin.active
        return tuple(inputs)
