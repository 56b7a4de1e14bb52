"""The twin's configuration files (config/cell.yaml, twin.yaml, safety-modes.yaml) as dataclasses.

Every value is checked on load; a mistake names the file, the line and the
field, what was expected and what was found (cobot_safety.model.source).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

from cobot_safety.encodings import Region, SafetyMode
from cobot_safety.interface.bindings import member_name
from cobot_safety.model.source import Src, load_yaml
from cobot_safety.paths import config_file
from cobot_twin.core.human import Body, body_of


def _header(doc: Src, fmt: str, *fields: str) -> None:
    doc.only("format", "version", *fields)
    if doc["format"].value != fmt:
        raise doc["format"].fail(repr(fmt))
    if doc["version"].value != 1:
        raise doc["version"].fail("1")


def vec(src: Src, n: int) -> tuple[float, ...]:
    items = src.seq(f"a list of {n} numbers")
    if len(items) != n:
        raise src.fail(f"a list of {n} numbers", f"{len(items)} numbers")
    return tuple(i.number() for i in items)


def positive(src: Src) -> float:
    value = src.number()
    if not value > 0:
        raise src.fail("a number > 0", repr(src.value))
    return value


def urdf_path(name: str) -> Path:
    """A URDF shipped with cobot_twin (package data)."""
    return Path(str(resources.files("cobot_twin") / "urdf" / name))


@dataclass(frozen=True)
class Box3:
    lo: tuple[float, ...]
    hi: tuple[float, ...]

    def contains(self, point: np.ndarray) -> bool:
        return bool(np.all(point >= np.array(self.lo)) and np.all(point <= np.array(self.hi)))


def _box(src: Src, n: int) -> Box3:
    src.only("min", "max")
    lo, hi = vec(src["min"], n), vec(src["max"], n)
    if any(a >= b for a, b in zip(lo, hi, strict=True)):
        raise src.fail("min < max in every coordinate", f"min {lo}, max {hi}")
    return Box3(lo, hi)


@dataclass(frozen=True)
class StaticBody:
    name: str
    shape: str  # "box" or "cylinder"
    size: tuple[float, ...]  # box: full extents; cylinder: (radius, length)
    at: tuple[float, ...]
    color: tuple[float, ...]


@dataclass(frozen=True)
class RobotCell:
    urdf: Path
    base: tuple[float, ...]
    tcp_link: str
    joints: tuple[str, ...]
    poses: dict[str, tuple[float, ...]]
    start_pose: str
    regions: dict[Region, Box3]


@dataclass(frozen=True)
class HumanCell:
    urdf: Path
    body: Body
    places: dict[str, tuple[float, ...]]  # x, y, yaw
    reach_targets: dict[str, tuple[float, ...]]
    cell: Box3
    weld_spot_center: tuple[float, ...]
    weld_spot_radius: float
    bench: Box3


@dataclass(frozen=True)
class LaserCell:
    frame_id: str
    position: tuple[float, ...]
    heading: float
    field_of_view: float
    increment: float
    range_min: float
    range_max: float
    noise_sd: float

    @property
    def rays(self) -> int:
        return int(round(self.field_of_view / self.increment)) + 1


@dataclass(frozen=True)
class CellConfig:
    file: str
    static: tuple[StaticBody, ...]
    robot: RobotCell
    pick: dict[str, tuple[float, ...]]  # "left"/"right" -> grip point
    pick_tolerance: float
    human: HumanCell
    weld_tip: tuple[float, ...]
    spark_zone_radius: float
    laser: LaserCell
    barrier_id: str
    barrier_emitter: tuple[float, ...]
    barrier_receiver: tuple[float, ...]
    barrier_heights: tuple[float, ...]
    accident_factors: dict[str, str]


ACCIDENT_PLACES = ("contact_at_bench", "contact_in_cell", "sparks")


def _static(src: Src) -> StaticBody:
    src.only("name", "box", "cylinder", "at", "color")
    if src.has("box") == src.has("cylinder"):
        raise src.fail("exactly one of box or cylinder", "both" if src.has("box") else "neither")
    if src.has("box"):
        shape, size = "box", vec(src["box"], 3)
    else:
        cyl = src["cylinder"].only("radius", "length")
        shape, size = "cylinder", (positive(cyl["radius"]), positive(cyl["length"]))
    color = vec(src["color"], 4) if src.has("color") else (0.7, 0.7, 0.7, 1.0)
    return StaticBody(src["name"].name(), shape, size, vec(src["at"], 3), color)


def _regions(src: Src) -> dict[Region, Box3]:
    out = {}
    for name, item in src.items():
        member = member_name(name)
        if member not in Region.__members__:
            raise item.fail("a location of the process model (" + ", ".join(Region.__members__) + ")", repr(name))
        out[Region[member]] = _box(item, 3)
    return out


def load_cell_config(path: Path | None = None) -> CellConfig:
    path = path or config_file("cell.yaml")
    doc = load_yaml(path)
    _header(doc, "cobot-cell", "static", "robot", "workpieces", "human", "welder", "laser_scanner", "light_barrier",
            "accident_factors")
    r = doc["robot"].only("urdf", "base", "tcp_link", "joints", "poses", "start_pose", "regions")
    joints = tuple(r["joints"].names())
    poses = {name: vec(item, len(joints)) for name, item in r["poses"].items()}
    start = r["start_pose"].name()
    if start not in poses:
        raise r["start_pose"].fail("one of the poses " + ", ".join(poses), repr(start))
    robot = RobotCell(urdf_path(r["urdf"].text()), vec(r["base"], 3), r["tcp_link"].name(), joints, poses, start,
                      _regions(r["regions"]))
    wp = doc["workpieces"].only("left", "right", "tolerance")
    h = doc["human"].only("urdf", "places", "reach_targets", "regions")
    regions = h["regions"].only("cell", "weld_spot", "bench")
    spot = regions["weld_spot"].only("center", "radius")
    human_urdf = urdf_path(h["urdf"].text())
    human = HumanCell(
        human_urdf, body_of(human_urdf),
        {n: vec(i, 3) for n, i in h["places"].items()}, {n: vec(i, 3) for n, i in h["reach_targets"].items()},
        _box(regions["cell"], 2), vec(spot["center"], 2), positive(spot["radius"]), _box(regions["bench"], 3))
    w = doc["welder"].only("tip", "spark_zone_radius")
    ls = doc["laser_scanner"].only("frame_id", "position", "heading", "field_of_view", "increment", "range_min",
                                   "range_max", "noise_sd")
    laser = LaserCell(ls["frame_id"].name(), vec(ls["position"], 3), ls["heading"].number(), positive(ls["field_of_view"]),
                      positive(ls["increment"]), positive(ls["range_min"]), positive(ls["range_max"]), ls["noise_sd"].number())
    lb = doc["light_barrier"].only("gate_id", "emitter", "receiver", "heights")
    heights = tuple(i.number() for i in lb["heights"].seq("a list of beam heights"))
    if not heights:
        raise lb["heights"].fail("at least one beam height", "none")
    af = doc["accident_factors"].only(*ACCIDENT_PLACES)
    factors = {k: af[k].name() for k in ACCIDENT_PLACES}
    return CellConfig(
        str(path), tuple(_static(s) for s in doc["static"].seq()), robot,
        {"left": vec(wp["left"], 3), "right": vec(wp["right"], 3)}, positive(wp["tolerance"]), human,
        vec(w["tip"], 3), positive(w["spark_zone_radius"]), laser,
        lb["gate_id"].name(), vec(lb["emitter"], 2), vec(lb["receiver"], 2), heights, factors)


# ---------------------------------------------------------------- twin.yaml
@dataclass(frozen=True)
class TwinConfig:
    file: str
    step: float
    sim_limit: float
    linger: float
    robot_substeps: int
    joint_speed: float
    scaling_rate: float
    restart_time: float
    robot_watchdog: float
    weld_time: float
    welder_watchdog: float
    barrier_heartbeat: float
    near: float
    close: float
    reference_scans: int
    reference_tolerance: float
    sensor_timeout: float
    settle_time: float
    walk_speed: float
    speed_jitter: float
    reach_time: float
    reset_delay: float


def load_twin_config(path: Path | None = None) -> TwinConfig:
    path = path or config_file("twin.yaml")
    doc = load_yaml(path)
    _header(doc, "cobot-twin", "step", "sim_limit", "linger", "robot", "welder", "light_barrier", "range_classifier",
            "safety_controller", "operator")
    r = doc["robot"].only("substeps", "joint_speed", "scaling_rate", "restart_time", "watchdog")
    w = doc["welder"].only("weld_time", "watchdog")
    rc = doc["range_classifier"].only("near", "close", "reference_scans", "reference_tolerance")
    op = doc["operator"].only("walk_speed", "speed_jitter", "reach_time", "reset_delay")
    near, close = positive(rc["near"]), positive(rc["close"])
    if not close < near:
        raise rc["close"].fail(f"a close distance below the near distance {near}", repr(close))
    substeps = r["substeps"].integer()
    if substeps < 1:
        raise r["substeps"].fail("an integer >= 1", repr(substeps))
    scans = rc["reference_scans"].integer()
    if scans < 1:
        raise rc["reference_scans"].fail("an integer >= 1", repr(scans))
    return TwinConfig(
        str(path), positive(doc["step"]), positive(doc["sim_limit"]), doc["linger"].number(), substeps,
        positive(r["joint_speed"]), positive(r["scaling_rate"]), r["restart_time"].number(), positive(r["watchdog"]),
        positive(w["weld_time"]), positive(w["watchdog"]),
        positive(doc["light_barrier"].only("heartbeat")["heartbeat"]), near, close, scans,
        positive(rc["reference_tolerance"]),
        positive(doc["safety_controller"].only("sensor_timeout", "settle_time")["sensor_timeout"]),
        doc["safety_controller"]["settle_time"].number(),
        positive(op["walk_speed"]), op["speed_jitter"].number(), positive(op["reach_time"]), op["reset_delay"].number())


# ---------------------------------------------------------------- safety-modes.yaml
@dataclass(frozen=True)
class ModeLimits:
    speed_limit: float | None  # None: from the separation (ssmon)
    contact_speed: float
    autonomous: bool
    powered: bool
    reset: bool


@dataclass(frozen=True)
class SafetyModes:
    file: str
    modes: dict[SafetyMode, ModeLimits]
    human_speed: float
    reaction_time: float
    stopping_time: float
    intrusion: float
    uncertainty: float
    max_robot_speed: float
    effective_mass: float
    stiffness: float

    def contact_force(self, speed: float) -> float:
        """Peak force of a transient contact at ``speed`` (ISO/TS 15066 Annex E)."""
        return float(speed * math.sqrt(self.effective_mass * self.stiffness))

    def speed_limit(self, mode: SafetyMode, separation: float | None) -> float:
        """The speed scaling the mode allows; for ssmon, from the measured separation
        (None: nothing measured, the robot must stop)."""
        limit = self.modes[mode].speed_limit
        if limit is not None:
            return limit
        if separation is None:
            return 0.0
        reserve = self.human_speed * (self.reaction_time + self.stopping_time) + self.intrusion + self.uncertainty
        allowed = (separation - reserve) / self.stopping_time
        return float(min(1.0, max(0.0, allowed / self.max_robot_speed)))


def load_safety_modes(path: Path | None = None) -> SafetyModes:
    path = path or config_file("safety-modes.yaml")
    doc = load_yaml(path)
    _header(doc, "cobot-safety-modes", "modes", "separation", "contact")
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
        modes[SafetyMode[member]] = ModeLimits(limit, item["contact_speed"].number(), item["autonomous"].flag(),
                                               item["powered"].flag(), item["reset"].flag())
    missing = [m.name.lower() for m in SafetyMode if m not in modes]
    if missing:
        raise section.fail("limits for every safety mode", "none for " + ", ".join(missing))
    contact = doc["contact"].only("effective_mass", "stiffness")
    s = doc["separation"].only("human_speed", "reaction_time", "stopping_time", "intrusion", "uncertainty", "max_robot_speed")
    return SafetyModes(str(path), modes, positive(s["human_speed"]), s["reaction_time"].number(),
                       positive(s["stopping_time"]), s["intrusion"].number(), s["uncertainty"].number(),
                       positive(s["max_robot_speed"]), positive(contact["effective_mass"]), positive(contact["stiffness"]))
