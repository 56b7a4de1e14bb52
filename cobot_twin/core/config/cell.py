"""config/cell.yaml, the cell's geometry: static bodies, the robot, the people's places,
the welder, the laser scanner, the light barrier and where accidents count.

Every value is checked on load; a mistake names the file, the line and the
field, what was expected and what was found (cobot_safety.model.source).
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

from cobot_safety.config.fields import positive, vec
from cobot_safety.encodings import Region
from cobot_safety.interface.bindings import member_name
from cobot_safety.model.source import Src, load_yaml
from cobot_twin.core.human import Body, body_of


def urdf_path(name: str) -> Path:
    """A URDF shipped with cobot_twin (package data)."""
    return Path(str(resources.files("cobot_twin") / "urdf" / name))


@dataclass(frozen=True, kw_only=True)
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
    return Box3(lo=lo, hi=hi)


@dataclass(frozen=True, kw_only=True)
class StaticBody:
    name: str
    shape: str  # "box" or "cylinder"
    size: tuple[float, ...]  # box: full extents; cylinder: (radius, length)
    at: tuple[float, ...]
    color: tuple[float, ...]


@dataclass(frozen=True, kw_only=True)
class RobotCell:
    urdf: Path
    base: tuple[float, ...]
    tcp_link: str
    joints: tuple[str, ...]
    poses: dict[str, tuple[float, ...]]
    start_pose: str
    regions: dict[Region, Box3]


@dataclass(frozen=True, kw_only=True)
class HumanCell:
    urdf: Path
    body: Body
    places: dict[str, tuple[float, ...]]  # x, y, yaw
    reach_targets: dict[str, tuple[float, ...]]
    cell: Box3
    weld_spot_center: tuple[float, ...]
    weld_spot_radius: float
    bench: Box3


@dataclass(frozen=True, kw_only=True)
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


@dataclass(frozen=True, kw_only=True)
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
    return StaticBody(name=src["name"].name(), shape=shape, size=size, at=vec(src["at"], 3), color=color)


def _regions(src: Src) -> dict[Region, Box3]:
    out = {}
    for name, item in src.items():
        member = member_name(name)
        if member not in Region.__members__:
            raise item.fail("a location of the process model (" + ", ".join(Region.__members__) + ")", repr(name))
        out[Region[member]] = _box(item, 3)
    return out


def load_cell_config(path: Path) -> CellConfig:
    doc = load_yaml(path)
    doc.header("cobot-cell", "static", "robot", "workpieces", "human", "welder", "laser_scanner",
                 "light_barrier", "accident_factors")
    robot = _robot(doc["robot"])
    wp = doc["workpieces"].only("left", "right", "tolerance")
    human = _human(doc["human"])
    w = doc["welder"].only("tip", "spark_zone_radius")
    laser = _laser(doc["laser_scanner"])
    lb = doc["light_barrier"].only("gate_id", "emitter", "receiver", "heights")
    heights = tuple(i.number() for i in lb["heights"].seq("a list of beam heights"))
    if not heights:
        raise lb["heights"].fail("at least one beam height", "none")
    af = doc["accident_factors"].only(*ACCIDENT_PLACES)
    factors = {k: af[k].name() for k in ACCIDENT_PLACES}
    return CellConfig(
        file=str(path), static=tuple(_static(s) for s in doc["static"].seq()), robot=robot,
        pick={"left": vec(wp["left"], 3), "right": vec(wp["right"], 3)}, pick_tolerance=positive(wp["tolerance"]),
        human=human, weld_tip=vec(w["tip"], 3), spark_zone_radius=positive(w["spark_zone_radius"]), laser=laser,
        barrier_id=lb["gate_id"].name(), barrier_emitter=vec(lb["emitter"], 2), barrier_receiver=vec(lb["receiver"], 2),
        barrier_heights=heights, accident_factors=factors)


def _robot(src: Src) -> RobotCell:
    r = src.only("urdf", "base", "tcp_link", "joints", "poses", "start_pose", "regions")
    joints = tuple(r["joints"].names())
    poses = {name: vec(item, len(joints)) for name, item in r["poses"].items()}
    start = r["start_pose"].name()
    if start not in poses:
        raise r["start_pose"].fail("one of the poses " + ", ".join(poses), repr(start))
    return RobotCell(urdf=urdf_path(r["urdf"].text()), base=vec(r["base"], 3), tcp_link=r["tcp_link"].name(),
                     joints=joints, poses=poses, start_pose=start, regions=_regions(r["regions"]))


def _human(src: Src) -> HumanCell:
    h = src.only("urdf", "places", "reach_targets", "regions")
    regions = h["regions"].only("cell", "weld_spot", "bench")
    spot = regions["weld_spot"].only("center", "radius")
    human_urdf = urdf_path(h["urdf"].text())
    return HumanCell(
        urdf=human_urdf, body=body_of(human_urdf),
        places={n: vec(i, 3) for n, i in h["places"].items()},
        reach_targets={n: vec(i, 3) for n, i in h["reach_targets"].items()},
        cell=_box(regions["cell"], 2), weld_spot_center=vec(spot["center"], 2),
        weld_spot_radius=positive(spot["radius"]), bench=_box(regions["bench"], 3))


def _laser(src: Src) -> LaserCell:
    ls = src.only("frame_id", "position", "heading", "field_of_view", "increment", "range_min", "range_max",
                  "noise_sd")
    return LaserCell(frame_id=ls["frame_id"].name(), position=vec(ls["position"], 3), heading=ls["heading"].number(),
                     field_of_view=positive(ls["field_of_view"]), increment=positive(ls["increment"]),
                     range_min=positive(ls["range_min"]), range_max=positive(ls["range_max"]),
                     noise_sd=ls["noise_sd"].number())
