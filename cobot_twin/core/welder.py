"""The spot welder's twin as a step function: (state, inputs, dt, rng) -> (state, outputs).

It welds while its activity is WELDING and the robot holds an unwelded part
at the weld spot; the sparks fly then, and a person inside the spark zone is
a WS accident (ground truth, one event per exposure).  A weld that has had
its weld time marks the part welded.  Like the robot it obeys the safety
controller over the process controller, and stops welding on its own when
the safety controller falls silent.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from cobot_safety.encodings import Activity, Region, WorkpieceAction, WorkpiecePlace
from cobot_twin.core.config.cell import CellConfig
from cobot_twin.core.config.timing import TwinConfig
from cobot_twin.core.human import JOINTS as HUMAN_JOINTS
from cobot_twin.core.scene import Scene


@dataclass(frozen=True)
class WelderState:
    activity: Activity = Activity.IDLE
    robot_at_spot: bool = False
    part_in_gripper: bool = False
    part_welded: bool = False
    progress: float = 0.0  # seconds of sparks on the current part
    sparks: bool = False
    time: float = 0.0
    heard_safety_at: float | None = None
    watchdog_tripped: bool = False
    exposed: frozenset[str] = frozenset()  # people in the spark zone while it sparks


@dataclass(frozen=True)
class WelderInputs:
    safety_activity: Activity | None = None
    process_activity: Activity | None = None
    heard_safety: bool = False
    robot_region: tuple[Region, bool] | None = None  # (region, entered), the latest
    workpieces: tuple[tuple[int, int], ...] = ()  # (place, action) of the other actors
    humans: tuple[tuple[str, tuple[float, ...]], ...] = ()


@dataclass
class WelderOutputs:
    activity: Activity | None = None
    sparks: bool | None = None
    welded: bool = False
    exposures: list[str] = field(default_factory=list)  # people newly in the sparks (WS)


class WelderTwin:
    def __init__(self, cell: CellConfig, twin: TwinConfig, scene: Scene) -> None:
        self.cell, self.twin, self.scene = cell, twin, scene

    def step(self, s: WelderState, u: WelderInputs, dt: float, rng: np.random.Generator) -> tuple[WelderState, WelderOutputs]:
        out = WelderOutputs()
        t_end = s.time + dt
        for place, action in u.workpieces:
            if place == WorkpiecePlace.LEFT and action == WorkpieceAction.TAKEN:
                s = replace(s, part_in_gripper=True, part_welded=False, progress=0.0)
            elif place == WorkpiecePlace.RIGHT and action == WorkpieceAction.PLACED:
                s = replace(s, part_in_gripper=False)
        if u.robot_region is not None:
            region, entered = u.robot_region
            if region == Region.AT_WELD_SPOT:
                s = replace(s, robot_at_spot=entered)
        activity = u.safety_activity if u.safety_activity is not None else u.process_activity
        if u.heard_safety:
            s = replace(s, heard_safety_at=t_end)
        if s.heard_safety_at is not None and t_end - s.heard_safety_at > self.twin.welder_watchdog:
            if not s.watchdog_tripped:
                s = replace(s, watchdog_tripped=True)
                activity = Activity.IDLE if s.activity != Activity.OFF else None
        elif u.safety_activity is not None:
            s = replace(s, watchdog_tripped=False)
        if activity is not None and activity != s.activity:
            s = replace(s, activity=activity)
            out.activity = activity
        welding = (s.activity == Activity.WELDING and s.robot_at_spot and s.part_in_gripper and not s.part_welded
                   and not s.watchdog_tripped)
        if welding:
            progress = s.progress + dt
            s = replace(s, progress=progress)
            if progress >= self.twin.weld_time - 1e-9:
                s = replace(s, part_welded=True)
                out.welded = True
        sparks = welding
        if sparks != s.sparks:
            out.sparks = sparks
        exposed = set()
        if sparks:
            for human, pose in sorted(u.humans):
                self.scene.set_human(human, HUMAN_JOINTS, pose)
                if self.scene.human_within(human, self.cell.weld_tip, self.cell.spark_zone_radius):
                    exposed.add(human)
                    if human not in s.exposed:
                        out.exposures.append(human)
        return replace(s, sparks=sparks, time=t_end, exposed=frozenset(exposed)), out
