"""The robot's location as the process model sees it, from what the UR driver publishes: the region
where its last motion ended (RegionEvent), as the robot twin reports it with its direct face.

The TCP pose (tcp_pose_broadcaster, in the robot's base frame) is put into the cell's frame by the
robot's base position, and the region is the box of config/cell.yaml (robot.regions) that holds
it, or none (in the cell).  A motion ends when the joints reach the last point of the trajectory
sent to the driver (within motion_end_tolerance), or when it is cut short: a safeguard stop, or an
activity that is not a motion.  While a motion runs, the location stays the one where the last
motion ended.  No ROS here.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from cobot_safety.encodings import Region
from cobot_safety.interface.bindings import member_name
from cobot_safety.model.source import Src, load_yaml

Point = tuple[float, float, float]


@dataclass(frozen=True)
class Box:
    lo: Point
    hi: Point

    def contains(self, p: Sequence[float]) -> bool:
        return all(lo <= x <= hi for lo, x, hi in zip(self.lo, p, self.hi, strict=True))


@dataclass(frozen=True)
class RobotRegions:
    base: Point  # the robot's base frame in the cell's frame (no rotation)
    boxes: dict[Region, Box]

    def region(self, tcp_in_base: Sequence[float]) -> Region:
        p = [x + b for x, b in zip(tcp_in_base, self.base, strict=True)]
        return next((r for r, box in self.boxes.items() if box.contains(p)), Region.IN_CELL)


def _point(src: Src) -> Point:
    items = src.seq("a point [x, y, z]")
    if len(items) != 3:
        raise src.fail("a point [x, y, z]", repr(src.value))
    x, y, z = (i.number() for i in items)
    return (x, y, z)


def load_robot_regions(cell_file: Path) -> RobotRegions:
    """robot.base and robot.regions of config/cell.yaml (the cell's geometry, which the twin builds too)."""
    robot = load_yaml(cell_file)["robot"]
    boxes = {}
    for name, item in robot["regions"].items():
        try:
            region = Region[member_name(name)]
        except KeyError:
            raise item.fail("a region of the model (" + ", ".join(r.name for r in Region) + ")", repr(name)) from None
        item.only("min", "max")
        boxes[region] = Box(_point(item["min"]), _point(item["max"]))
    return RobotRegions(_point(robot["base"]), boxes)


class RegionTracker:
    """The region where the last motion ended; ``events`` are the RegionEvents of a change
    ((region, entered): leaving one, then entering the next, none for the cell itself)."""

    def __init__(self, regions: RobotRegions, tolerance: float) -> None:
        self.regions = regions
        self.tolerance = tolerance
        self.region: Region | None = None  # None until the first TCP pose: the start is not an event
        self.goal: dict[str, float] | None = None  # the running motion's last point, by joint
        self.tcp: tuple[float, ...] | None = None

    def trajectory(self, joint_names: Sequence[str], last_point: Sequence[float]) -> None:
        self.goal = dict(zip(joint_names, map(float, last_point), strict=True)) if joint_names else None

    def pose(self, tcp_in_base: Sequence[float]) -> list[tuple[Region, bool]]:
        self.tcp = tuple(tcp_in_base)
        if self.region is None:
            self.region = self.regions.region(self.tcp)
        return []

    def joints(self, names: Sequence[str], positions: Sequence[float]) -> list[tuple[Region, bool]]:
        """joint_states: the motion has ended when every joint of its last point is there."""
        if self.goal is None:
            return []
        at = dict(zip(names, positions, strict=False))
        if all(n in at and abs(at[n] - q) <= self.tolerance for n, q in self.goal.items()):
            return self.ended()
        return []

    def ended(self) -> list[tuple[Region, bool]]:
        """The motion ended (or was cut short): the location is where the TCP is now."""
        self.goal = None
        if self.tcp is None:
            return []
        region = self.regions.region(self.tcp)
        before, self.region = self.region, region
        if before is None or region == before:
            return []
        events = [(before, False)] if before != Region.IN_CELL else []
        return events + ([(region, True)] if region != Region.IN_CELL else [])
