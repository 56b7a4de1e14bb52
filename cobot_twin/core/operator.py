"""A human operator's twin as a step function: (state, inputs, dt, rng) -> (state, outputs).

The operator works through the steps of a scenario (cobot_twin.core.scenario)
and sees only what a person in the cell sees: the robot at the table, the
sparks, the parts in the receptacles, the lamps, whether the cell is in a
protective stop.  A person outside the cell presses the reset button some
time after the cell stopped.  The operator reports its pose and, as ground
truth, its region.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from cobot_safety.encodings import (
    NotificationChannel,
    NotificationSignal,
    Region,
    SafetyMode,
    WorkpieceAction,
    WorkpiecePlace,
)
from cobot_twin.core.config.cell import CellConfig
from cobot_twin.core.config.timing import TwinConfig
from cobot_twin.core.human import Pose, reach
from cobot_twin.core.scenario import OperatorScript, Scenario, Step

REST = (0.0, 0.0, 0.0)
CHANNEL = {"cell": NotificationChannel.CELL, "workbench": NotificationChannel.WORKBENCH}
PART = {"left": WorkpiecePlace.LEFT, "right": WorkpiecePlace.RIGHT}


@dataclass(frozen=True)
class Seen:
    """What the operator has seen so far."""

    robot_region: Region = Region.IN_CELL
    sparks: bool = False
    part_right: bool = False
    lamps: tuple[tuple[int, int], ...] = ()
    mode: SafetyMode = SafetyMode.NORMAL


@dataclass(frozen=True)
class OperatorState:
    pose: Pose
    speed: float
    seen: Seen = Seen()
    step: int = 0
    segment: int = 0
    elapsed: float = 0.0
    started: bool = False  # the wait's conditions held (latched)
    arm_from: tuple[float, float, float] = REST
    decisions: tuple[tuple[int, bool], ...] = ()  # channel -> obey? for the current notification
    region: Region = Region.AT_TABLE
    stop_seen_for: float = 0.0
    time: float = 0.0

    @property
    def done(self) -> bool:
        return self.step < 0


@dataclass(frozen=True)
class OperatorInputs:
    robot_region: Region | None = None
    sparks: bool | None = None
    workpieces: tuple[tuple[int, int], ...] = ()
    lamps: tuple[tuple[int, int], ...] = ()
    mode: SafetyMode | None = None


@dataclass
class OperatorOutputs:
    region: Region | None = None  # set when it changed
    workpieces: list[tuple[int, int]] = field(default_factory=list)
    reset: bool = False
    decisions: list[str] = field(default_factory=list)  # for the log: what was decided and why


class OperatorTwin:
    def __init__(self, cell: CellConfig, twin: TwinConfig, scenario: Scenario, script: OperatorScript,
                 ignore_probabilities: dict[str, float]) -> None:
        self.cell, self.twin, self.scenario, self.script = cell, twin, scenario, script
        self.p_ignore = ignore_probabilities

    def initial(self, rng: np.random.Generator) -> OperatorState:
        x, y, yaw = self.cell.human.places[self.script.start]
        speed = self.twin.walk_speed * (1.0 + self.twin.speed_jitter * (2.0 * rng.random() - 1.0))
        pose = Pose(x, y, yaw)
        return OperatorState(pose, speed, region=self.region_of(pose))

    # ------------------------------------------------------------ perception
    def _see(self, s: OperatorState, u: OperatorInputs) -> OperatorState:
        seen = s.seen
        if u.robot_region is not None:
            seen = replace(seen, robot_region=u.robot_region)
        if u.sparks is not None:
            seen = replace(seen, sparks=u.sparks)
        for place, action in u.workpieces:
            if place == WorkpiecePlace.RIGHT:
                seen = replace(seen, part_right=action == WorkpieceAction.PLACED)
        lamps = dict(seen.lamps)
        lamps.update(dict(u.lamps))
        seen = replace(seen, lamps=tuple(sorted(lamps.items())))
        if u.mode is not None:
            seen = replace(seen, mode=u.mode)
        decisions = tuple((c, d) for c, d in s.decisions if lamps.get(c) == NotificationSignal.LEAVE_AREA)
        return replace(s, seen=seen, decisions=decisions)

    def holds(self, condition: str, seen: Seen) -> bool:
        return {
            "robot_at_table": seen.robot_region == Region.SHARED_TBL,
            "robot_away_from_table": seen.robot_region != Region.SHARED_TBL,
            "welder_sparks": seen.sparks,
            "part_at_right": seen.part_right,
        }[condition]

    # ------------------------------------------------------------ the step
    def step(self, s: OperatorState, u: OperatorInputs, dt: float, rng: np.random.Generator) -> tuple[OperatorState, OperatorOutputs]:
        out = OperatorOutputs()
        s = self._see(s, u)
        remaining = dt
        guard = 0
        while remaining > 1e-12 and not s.done and guard < 100:
            guard += 1
            s, remaining = self._advance(s, remaining, rng, out)
        s = self._reset_button(s, dt, out)
        region = self.region_of(s.pose)
        if region != s.region:
            out.region = region
        return replace(s, region=region, time=s.time + dt), out

    def _advance(self, s: OperatorState, dt: float, rng: np.random.Generator, out: OperatorOutputs) -> tuple[OperatorState, float]:
        step = self.script.steps[s.step]
        if step.kind == "walk":
            return self._walk(s, step, dt)
        if step.kind in ("reach", "withdraw"):
            return self._reach(s, step, dt, out)
        return self._wait(s, step, dt, rng, out)

    def _next(self, s: OperatorState) -> OperatorState:
        nxt = s.step + 1
        return replace(s, step=nxt if nxt < len(self.script.steps) else -1, segment=0, elapsed=0.0, started=False,
                       arm_from=s.pose.right_arm)

    def _walk(self, s: OperatorState, step: Step, dt: float) -> tuple[OperatorState, float]:
        name = step.places[s.segment]
        gx, gy, gyaw = self.cell.human.places[name]
        dx, dy = gx - s.pose.x, gy - s.pose.y
        dist = math.hypot(dx, dy)
        reach_in = dist / s.speed
        if reach_in > dt:
            f = s.speed * dt / dist
            pose = replace(s.pose, x=s.pose.x + f * dx, y=s.pose.y + f * dy, yaw=math.atan2(dy, dx))
            return replace(s, pose=pose), 0.0
        pose = replace(s.pose, x=gx, y=gy, yaw=gyaw)
        s = replace(s, pose=pose, segment=s.segment + 1)
        if s.segment >= len(step.places):
            s = self._next(s)
        return s, dt - reach_in

    def _reach(self, s: OperatorState, step: Step, dt: float, out: OperatorOutputs) -> tuple[OperatorState, float]:
        if step.kind == "reach":
            assert step.target is not None
            goal = reach(self.cell.human.body, s.pose, np.array(self.cell.human.reach_targets[step.target]))
            if goal is None:
                raise ValueError(f"{self.scenario.file}:{step.line}: operator {self.script.id} cannot reach "
                                 f"{step.target} from ({s.pose.x:.2f}, {s.pose.y:.2f})")
        else:
            goal = REST
        total = self.twin.reach_time
        used = min(dt, total - s.elapsed)
        elapsed = s.elapsed + used
        f = elapsed / total
        arm = tuple(a + f * (b - a) for a, b in zip(s.arm_from, goal, strict=True))
        s = replace(s, pose=replace(s.pose, right_arm=arm), elapsed=elapsed)  # type: ignore[arg-type]
        if elapsed < total - 1e-12:
            return s, 0.0
        if step.place_part:
            out.workpieces.append((PART[step.place_part], WorkpieceAction.PLACED))
        if step.take_part:
            out.workpieces.append((PART[step.take_part], WorkpieceAction.TAKEN))
            s = replace(s, seen=replace(s.seen, part_right=False) if step.take_part == "right" else s.seen)
        return self._next(s), dt - used

    def _wait(self, s: OperatorState, step: Step, dt: float, rng: np.random.Generator,
              out: OperatorOutputs) -> tuple[OperatorState, float]:
        if not s.started:
            if not all(self.holds(c, s.seen) for c in step.until):
                waited = s.elapsed + dt
                if step.timeout is None or waited < step.timeout - 1e-12:
                    return replace(s, elapsed=waited), 0.0
                out.decisions.append(f"gives up waiting for {' and '.join(step.until)} after {step.timeout:g} s")
            s = replace(s, started=True, elapsed=0.0)
        if step.obey is not None:
            channel = CHANNEL[step.obey.channel]
            if dict(s.seen.lamps).get(channel) == NotificationSignal.LEAVE_AREA:
                decided = dict(s.decisions)
                if channel not in decided:
                    p = self.p_ignore[step.obey.ignore_probability]
                    obey = bool(rng.random() >= p)
                    decided[channel] = obey
                    s = replace(s, decisions=tuple(sorted(decided.items())))
                    out.decisions.append(f"{step.obey.channel} notification: {'obeys' if obey else 'ignores'} "
                                         f"(P[ignore] = {step.obey.ignore_probability} = {p:.3f})")
                if decided[channel]:
                    return self._next(s), dt
        need = self.scenario.wait_seconds(step)
        elapsed = s.elapsed + dt
        if elapsed < need - 1e-12:
            return replace(s, elapsed=elapsed), 0.0
        return self._next(s), elapsed - need

    def _reset_button(self, s: OperatorState, dt: float, out: OperatorOutputs) -> OperatorState:
        """Outside the cell, hands down, the cell in a protective stop: press reset after a while,
        and again after as long if the cell stays stopped."""
        if s.seen.mode != SafetyMode.STOPPED or s.region != Region.AT_TABLE or any(abs(a) > 1e-6 for a in s.pose.right_arm):
            return replace(s, stop_seen_for=0.0)
        waited = s.stop_seen_for + dt
        if waited >= self.twin.reset_delay - 1e-9:
            out.reset = True
            return replace(s, stop_seen_for=0.0)
        return replace(s, stop_seen_for=waited)

    # ------------------------------------------------------------ ground truth
    def region_of(self, pose: Pose) -> Region:
        h = self.cell.human
        if h.bench.contains(pose.hand(h.body)):
            return Region.SHARED_TBL
        inside = h.cell.contains(np.array([pose.x, pose.y]))
        if inside and math.hypot(pose.x - h.weld_spot_center[0], pose.y - h.weld_spot_center[1]) <= h.weld_spot_radius:
            return Region.AT_WELD_SPOT
        return Region.IN_CELL if inside else Region.AT_TABLE
