"""The robot arm's twin as a step function: (state, inputs, dt, rng) -> (state, outputs).

It follows joint trajectories with a speed scaling, as the UR driver does,
and the scaling is what the safety mode allows (config/safety-modes.yaml):
full speed in normal, the ISO/TS 15066 separation rule in ssmon, a cap in
pflim, standstill in srmst and hguid, drives off in stopped.  Leaving a
protective stop needs a reset (the safety controller requesting another
mode) and the brakes' restart time.  The scaling ramps, so the robot brakes
over a distance.  If the safety controller falls silent, the robot stops on
its own.

The robot reports its activity and location as the process model sees
them: a move is one action there, so a process request that comes with a
motion (move to the welder, and weld) takes effect when the motion ends, and
the location the robot reports is the region where its last motion ended.
Safety requests act at once.

Contacts with people are checked at every substep, with the people's poses
interpolated over the step; a contact faster than the mode tolerates is a
harsh collision (RC, an accident), a contact with a robot standing still in a
stop mode is passive (PC), and any other an active touch (RT, an incident):
``cobot_safety.encodings.contact_kind``.  This is the ground truth.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from cobot_safety.encodings import (
    AccidentKind,
    Activity,
    NotificationChannel,
    Region,
    SafetyMode,
    WorkpieceAction,
    WorkpiecePlace,
    contact_kind,
)
from cobot_twin.core.config.cell import CellConfig
from cobot_twin.core.config.safety_modes import SafetyModes
from cobot_twin.core.config.timing import TwinConfig
from cobot_twin.core.human import JOINTS as HUMAN_JOINTS
from cobot_twin.core.robot_limits import contact_force, speed_limit
from cobot_twin.core.scene import Scene

MOVING = (Activity.EXCH_WRKP, Activity.WELDING)


@dataclass(frozen=True)
class Trajectory:
    start: tuple[float, ...]
    points: tuple[tuple[float, ...], ...]
    times: tuple[float, ...]  # time_from_start of each point, at full speed
    tau: float = 0.0  # trajectory time reached

    def at(self, tau: float) -> np.ndarray:
        knots = [0.0, *self.times]
        poses = [np.array(self.start), *(np.array(p) for p in self.points)]
        if tau >= knots[-1]:
            return poses[-1]
        i = max(k for k in range(len(knots) - 1) if knots[k] <= tau)
        f = (tau - knots[i]) / max(knots[i + 1] - knots[i], 1e-9)
        return poses[i] + f * (poses[i + 1] - poses[i])

    @property
    def done(self) -> bool:
        return self.tau >= self.times[-1]


@dataclass(frozen=True)
class Accident:
    kind: AccidentKind
    human: str
    robot_link: str
    human_link: str
    speed: float
    force: float
    mode: SafetyMode


@dataclass(frozen=True)
class RobotState:
    q: tuple[float, ...]
    activity: Activity = Activity.EXCH_WRKP
    mode: SafetyMode = SafetyMode.NORMAL
    scaling: float = 0.0
    trajectory: Trajectory | None = None
    pending_activity: Activity | None = None  # adopted when the trajectory ends
    holding: bool = False
    part_left: bool = False
    part_right: bool = False
    region: Region = Region.IN_CELL
    lamps: tuple[tuple[int, int], ...] = ((NotificationChannel.CELL, 0), (NotificationChannel.WORKBENCH, 0))
    time: float = 0.0
    moving_after: float = 0.0  # brakes released from this time on (restart after a reset)
    heard_safety_at: float | None = None
    watchdog_tripped: bool = False
    separation: float | None = None
    slider: float | None = None  # the UR face's speed slider: a cap on the scaling (None: the direct face)
    contacts: frozenset[str] = frozenset()
    humans: tuple[tuple[str, tuple[float, ...]], ...] = ()


@dataclass(frozen=True)
class RobotInputs:
    goal: tuple[tuple[tuple[float, ...], ...], tuple[float, ...]] | None = None  # (points, times)
    safety_activity: Activity | None = None
    process_activity: Activity | None = None
    mode: SafetyMode | None = None
    notifications: tuple[tuple[int, int], ...] = ()  # (channel, signal), in order
    separation: float | None = None  # the latest measured separation, if one came
    slider: float | None = None  # the UR face's speed slider, every step (None: the direct face)
    heard_safety: bool = False
    humans: tuple[tuple[str, tuple[float, ...]], ...] = ()  # human id -> joint positions now
    workpieces: tuple[tuple[int, int], ...] = ()  # (place, action) reported by the other actors


@dataclass
class RobotOutputs:
    q: tuple[float, ...] = ()
    velocity: tuple[float, ...] = ()
    activity: Activity | None = None  # set when it changed
    mode: SafetyMode | None = None
    region: tuple[Region, bool] | None = None  # (region, entered)
    region_left: Region | None = None
    scaling: float | None = None
    lamps: list[tuple[int, int]] = field(default_factory=list)
    workpieces: list[tuple[int, int]] = field(default_factory=list)  # (place, action)
    accidents: list[Accident] = field(default_factory=list)


class RobotTwin:
    def __init__(self, cell: CellConfig, twin: TwinConfig, modes: SafetyModes, scene: Scene) -> None:
        self.cell, self.twin, self.modes, self.scene = cell, twin, modes, scene

    def initial(self) -> RobotState:
        q = tuple(self.cell.robot.poses[self.cell.robot.start_pose])
        self.scene.set_robot(q)
        return RobotState(q=q, region=self._region(self.scene.tcp()))

    # ------------------------------------------------------------ the step
    def step(self, s: RobotState, u: RobotInputs, dt: float, rng: np.random.Generator) -> tuple[RobotState, RobotOutputs]:
        out = RobotOutputs()
        s = self._apply_commands(s, u, out)
        t_end = s.time + dt
        if u.heard_safety:
            s = replace(s, heard_safety_at=t_end)
        if s.heard_safety_at is not None and t_end - s.heard_safety_at > self.twin.robot_watchdog and not s.watchdog_tripped:
            s = replace(s, watchdog_tripped=True, mode=SafetyMode.STOPPED, trajectory=None)
            out.mode = SafetyMode.STOPPED
        before = dict(s.humans)
        now = dict(u.humans) or before
        s = self._move(s, dt, before, now, out)
        s = replace(s, time=t_end, humans=tuple(sorted(now.items())))
        out.q = s.q
        return s, out

    def _apply_commands(self, s: RobotState, u: RobotInputs, out: RobotOutputs) -> RobotState:
        for place, action in u.workpieces:
            s = _track_part(s, place, action)
        if u.separation is not None or s.separation is None:
            s = replace(s, separation=u.separation)
        if u.slider is not None:
            s = replace(s, slider=u.slider)
        if u.mode is not None and u.mode != s.mode:
            leaving_stop = self.modes.modes[s.mode].reset and not self.modes.modes[u.mode].reset
            s = replace(s, mode=u.mode, watchdog_tripped=False,
                        moving_after=s.time + self.twin.restart_time if leaving_stop else s.moving_after)
            if not self.modes.modes[u.mode].powered:
                s = replace(s, trajectory=None)
            out.mode = u.mode
        # the safety controller overrides the process within a step; a process request that
        # comes with a motion waits for the motion's end
        deferred = u.safety_activity is None and u.process_activity is not None and u.goal is not None
        activity = u.safety_activity if u.safety_activity is not None else (None if deferred else u.process_activity)
        if activity is not None and activity != s.activity:
            s = replace(s, activity=activity, pending_activity=None,
                        trajectory=None if activity not in MOVING else s.trajectory)
            out.activity = activity
        if u.goal is not None and s.activity in MOVING and self.modes.modes[s.mode].powered:
            points, times = u.goal
            # a new goal without a request carries on the same action: its pending activity stays
            s = replace(s, trajectory=Trajectory(s.q, tuple(map(tuple, points)), tuple(times)),
                        pending_activity=u.process_activity if deferred else s.pending_activity)
        lamps = dict(s.lamps)
        for channel, signal in u.notifications:
            if lamps.get(channel) != signal:
                lamps[channel] = signal
                out.lamps.append((channel, signal))
        return replace(s, lamps=tuple(sorted(lamps.items())))

    def target_scaling(self, s: RobotState) -> float:
        limits = self.modes.modes[s.mode]
        if not (limits.autonomous and limits.powered) or s.activity not in MOVING or s.time < s.moving_after:
            return 0.0
        limit = speed_limit(self.modes, s.mode, s.separation)
        return limit if s.slider is None else min(limit, s.slider)

    def _move(self, s: RobotState, dt: float, before: dict, now: dict, out: RobotOutputs) -> RobotState:
        if dt <= 0:
            return s
        n = self.twin.robot_substeps
        h = dt / n
        target = self.target_scaling(s)
        q0 = np.array(s.q)
        scaling, traj, q = s.scaling, s.trajectory, q0
        self.scene.set_robot(q)
        links_prev = self.scene.robot_link_positions()
        contacts = set()
        for k in range(1, n + 1):
            step = self.twin.scaling_rate * h
            scaling = min(target, scaling + step) if scaling < target else max(target, scaling - step)
            if traj is not None:
                traj = replace(traj, tau=min(traj.times[-1], traj.tau + scaling * h))
                q = traj.at(traj.tau)
            self.scene.set_robot(q)
            links = self.scene.robot_link_positions()
            speeds = np.linalg.norm(links - links_prev, axis=1) / h
            links_prev = links
            for human in sorted(now):
                pose = _interpolate(before.get(human, now[human]), now[human], k / n)
                self.scene.set_human(human, HUMAN_JOINTS, pose)
                hits = self.scene.robot_contacts(human)
                if not hits:
                    continue
                contacts.add(human)
                if human in s.contacts or any(a.human == human for a in out.accidents):
                    continue
                names = self.scene.robot_link_names()
                worst = max(hits, key=lambda c: speeds[names.index(c.robot_link)] if c.robot_link in names else 0.0)
                speed = float(speeds[names.index(worst.robot_link)]) if worst.robot_link in names else 0.0
                limit = self.modes.modes[s.mode].contact_speed
                kind = contact_kind(speed, limit, s.mode)
                out.accidents.append(Accident(kind, human, worst.robot_link, worst.human_link, speed,
                                              contact_force(self.modes, speed), s.mode))
            s = self._grip(s, out)  # it reads the scene's tcp; the state takes q at the end
        activity, pending = s.activity, s.pending_activity
        if traj is not None and traj.done:
            traj = None
            if pending is not None and pending != activity:
                activity = out.activity = pending
            pending = None
        if traj is None:
            pending = None
        velocity = (q - q0) / dt if dt > 0 else np.zeros_like(q)
        # the location of the model: where the last motion ended (kept while moving)
        region = self._region(self.scene.tcp()) if traj is None else s.region
        if region != s.region:
            if s.region != Region.IN_CELL:
                out.region_left = s.region
            if region != Region.IN_CELL:
                out.region = (region, True)
        if round(scaling, 3) != round(s.scaling, 3):
            out.scaling = round(scaling, 3)
        out.velocity = tuple(float(v) for v in velocity)
        return replace(s, q=tuple(float(x) for x in q), scaling=scaling, trajectory=traj, region=region,
                       contacts=frozenset(contacts), activity=activity, pending_activity=pending)

    def _grip(self, s: RobotState, out: RobotOutputs) -> RobotState:
        """A gripper that takes a part when it reaches the left pick point and releases at the right one."""
        tcp = self.scene.tcp()
        tol = self.cell.pick_tolerance
        if not s.holding and s.part_left and np.linalg.norm(tcp - self.cell.pick["left"]) <= tol:
            out.workpieces.append((WorkpiecePlace.LEFT, WorkpieceAction.TAKEN))
            return replace(s, holding=True, part_left=False)
        if s.holding and not s.part_right and np.linalg.norm(tcp - self.cell.pick["right"]) <= tol:
            out.workpieces.append((WorkpiecePlace.RIGHT, WorkpieceAction.PLACED))
            return replace(s, holding=False, part_right=True)
        return s

    def _region(self, tcp: np.ndarray) -> Region:
        for region, box in self.cell.robot.regions.items():
            if box.contains(tcp):
                return region
        return Region.IN_CELL


def _track_part(s: RobotState, place: int, action: int) -> RobotState:
    """Receptacle occupancy from the part-present events of the other actors."""
    present = action == WorkpieceAction.PLACED
    if place == WorkpiecePlace.LEFT:
        return replace(s, part_left=present)
    if place == WorkpiecePlace.RIGHT:
        return replace(s, part_right=present)
    return s


def _interpolate(a: tuple[float, ...], b: tuple[float, ...], f: float) -> list[float]:
    out = []
    for i, (x, y) in enumerate(zip(a, b, strict=True)):
        if i == 2:  # base yaw: the short way round
            d = (y - x + math.pi) % (2 * math.pi) - math.pi
            out.append(x + f * d)
        else:
            out.append(x + f * (y - x))
    return out
