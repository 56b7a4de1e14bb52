"""config/ur.yaml: the driver's names, the timeouts, and the cell's wiring into the robot's I/O.

A mistake names the file, the line, the field, what was expected and what was found
(cobot_safety.model.source).  The separation rule comes from config/safety-modes.yaml, the
same figures the twin's robot obeys.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from cobot_safety.config.fields import positive
from cobot_safety.model.separation import SeparationRule, load_separation_rule
from cobot_safety.model.source import Src, load_yaml

DIGITAL_PINS = range(18)  # set_io accepts digital outputs 0-17 (standard, configurable, tool)
SLIDER_MIN, SLIDER_MAX = 0.01, 1.0  # the driver refuses any other slider


@dataclass(frozen=True)
class Pin:
    pin: int
    active: bool  # the state that acts (stops, reduces, lights, means broken)


@dataclass(frozen=True, kw_only=True)
class DriverNames:
    set_speed_slider: str
    set_io: str
    io_states: str
    safety_mode: str
    robot_program_running: str
    speed_scaling: str
    pause: str
    play: str
    # the rest of the driver's interface that the cell uses: the robot twin's UR face serves it
    robot_mode: str
    stop: str
    unlock_protective_stop: str
    joint_trajectory: str
    joint_states: str
    tcp_pose: str


@dataclass(frozen=True, kw_only=True)
class UrTiming:
    service_timeout: float
    startup_wait: float
    io_states_timeout: float
    heartbeat: float
    rate: float
    controller_watchdog: float
    driver_rate: float


@dataclass(frozen=True, kw_only=True)
class UrWiring:
    safeguard_stop: Pin
    reduced_mode: Pin
    cell_lamp: Pin
    workbench_lamp: Pin
    light_curtain: Pin
    gate_id: str


@dataclass(frozen=True, kw_only=True)
class UrConfig:
    file: str
    driver: DriverNames
    timing: UrTiming
    wiring: UrWiring
    ssmon_slider_step: float
    pflim_slider: float
    separation: SeparationRule
    motion_end_tolerance: float
    robot_id: str


def _pin(src: Src, *extra: str) -> Pin:
    src.only("pin", "active", *extra)
    pin = src["pin"].integer()
    if pin not in DIGITAL_PINS:
        raise src["pin"].fail("a digital pin 0-17", repr(pin))
    return Pin(pin, src["active"].flag())


def _slider(src: Src) -> float:
    value = src.number()
    if not SLIDER_MIN <= value <= SLIDER_MAX:
        raise src.fail(f"a speed slider in [{SLIDER_MIN}, {SLIDER_MAX}] (the driver refuses others)", repr(value))
    return value


def load_ur_config(path: Path, safety_modes: Path) -> UrConfig:
    doc = load_yaml(path)
    doc.header("cobot-ur", "driver", "timing", "wiring", "ssmon_slider_step", "pflim_slider", "motion_end_tolerance",
               "robot_id")
    fields = DriverNames.__dataclass_fields__
    d = doc["driver"].only(*fields)
    driver = DriverNames(**{key: d[key].text("a topic or service name") for key in fields})
    t = doc["timing"].only(*UrTiming.__dataclass_fields__)
    timing = UrTiming(**{key: positive(t[key]) for key in UrTiming.__dataclass_fields__})
    w = doc["wiring"].only("safeguard_stop", "reduced_mode", "cell_lamp", "workbench_lamp", "light_curtain")
    outputs = {key: _pin(w[key]) for key in ("safeguard_stop", "reduced_mode", "cell_lamp", "workbench_lamp")}
    seen: dict[int, str] = {}
    for key, pin in outputs.items():
        if pin.pin in seen:
            raise w[key]["pin"].fail(f"an output of its own (not {seen[pin.pin]}'s)", repr(pin.pin))
        seen[pin.pin] = key
    curtain = _pin(w["light_curtain"], "gate_id")
    wiring = UrWiring(**outputs, light_curtain=curtain, gate_id=w["light_curtain"]["gate_id"].name())
    step = doc["ssmon_slider_step"]
    if not 0 < step.number() <= 1:
        raise step.fail("a slider step in (0, 1]", repr(step.value))
    modes = load_yaml(safety_modes)
    if modes["format"].value != "cobot-safety-modes":
        raise modes["format"].fail("'cobot-safety-modes'")
    return UrConfig(file=str(path), driver=driver, timing=timing, wiring=wiring, ssmon_slider_step=step.number(),
                    pflim_slider=_slider(doc["pflim_slider"]), separation=load_separation_rule(modes["separation"]),
                    motion_end_tolerance=positive(doc["motion_end_tolerance"]), robot_id=doc["robot_id"].name())
