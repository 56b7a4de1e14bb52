"""The process controller: the nominal cycle of the process model, run on what the cell reports.

It keeps a valuation of the process variables it can observe (activities,
safety mode, the robot's location, the parts from the part-present events),
and in every step runs the first action of the process model's robot and
welder (domain wc) whose guard holds: a motion along named poses and the
activity requests of config/skills.yaml.  It never decides anything about
safety: the guards of the model already keep the process from moving in a
mode or activity that forbids it, and the safety controller's requests win
at the devices.  The cycle is complete when the model's final predicate holds.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from cobot_safety.config.fields import positive
from cobot_safety.encodings import Activity, Region, WorkpieceAction, WorkpiecePlace
from cobot_safety.interface.topics import Channel
from cobot_safety.model.cell import Cell
from cobot_safety.model.expr import evaluate
from cobot_safety.model.names import SAFETY_MODE
from cobot_safety.model.process import Command
from cobot_safety.model.source import load_yaml
from cobot_twin.core.config.cell import CellConfig

PARTS = "wps"  # the process model's workpiece-support variable, and its values
PART_VALUES = ("empty", "left", "right", "both")
HOLDING, WELDED = "reffocc", "wpfin"


@dataclass(frozen=True)
class Skill:
    path: tuple[str, ...]
    robot: Activity | None
    welder: Activity | None


@dataclass(frozen=True)
class Skills:
    file: str
    actions: dict[str, Skill]
    idle_action: str
    assume: dict[str, int]
    resend_after: float
    switch_on: Activity | None = None  # the welder's activity once the cycle starts (the model's h_start)
    switch_on_after: float = 0.0  # seconds after power-up: the sensors come up first


def load_skills(cell: Cell, geometry: CellConfig, path: Path) -> Skills:
    doc = load_yaml(path)
    doc.header("cobot-skills", "actions", "idle_action", "assume", "resend_after", "switch_on")
    activities = cell.risk.activity_names
    actions: dict[str, Skill] = {}
    wc = {c.action for c in cell.process.commands if c.turn == "wc"}
    for name, item in doc["actions"].items():
        item.only("path", "robot", "welder")
        if name not in wc:
            raise item.fail("an action of the robot or welder in the process model (" + ", ".join(sorted(wc)) + ")", repr(name))
        path_names = tuple(item["path"].names()) if item.has("path") else ()
        for i, pose in enumerate(path_names):
            if pose not in geometry.robot.poses:
                raise item["path"].seq()[i].fail("a robot pose of config/cell.yaml (" + ", ".join(geometry.robot.poses) + ")", repr(pose))
        acts = {}
        for actor in ("robot", "welder"):
            if item.has(actor):
                value = item[actor].name()
                if value not in activities:
                    raise item[actor].fail("an activity (" + ", ".join(activities) + ")", repr(value))
                acts[actor] = Activity(activities.index(value))
        actions[name] = Skill(path_names, acts.get("robot"), acts.get("welder"))
    idle = doc["idle_action"].name()
    missing = sorted(wc - set(actions) - {idle})
    if missing:
        raise doc["actions"].fail("a skill for every action of the robot and welder", "none for " + ", ".join(missing))
    assume = {k: v.integer() for k, v in doc["assume"].items()} if doc.has("assume") else {}
    for var in (PARTS, HOLDING, WELDED, *assume):
        if var not in cell.process.variables:
            raise doc.fail(f"the process model to have the variable {var}", "none")
    if cell.process.enums.get(cell.process.variables[PARTS].enum or "") != PART_VALUES:
        raise doc.fail(f"{PARTS} to take the values {', '.join(PART_VALUES)}", "other values")
    switch_on = None
    if doc.has("switch_on"):
        item = doc["switch_on"].only("welder", "after")
        value = item["welder"].name()
        if value not in activities:
            raise item["welder"].fail("an activity (" + ", ".join(activities) + ")", repr(value))
        switch_on = Activity(activities.index(value))
        after = item["after"].number() if item.has("after") else 0.0
        if after < 0:
            raise item["after"].fail("seconds >= 0", repr(after))
    return Skills(str(path), actions, idle, assume, positive(doc["resend_after"]), switch_on,
                  after if switch_on is not None else 0.0)


@dataclass(frozen=True)
class ProcessState:
    values: tuple[tuple[str, int], ...]
    action: str | None = None  # the action being carried out
    standstill: float = 0.0
    cycles: int = 0
    final_seen: bool = False
    switched_on: bool = False
    time: float = 0.0


@dataclass(frozen=True)
class ProcessInputs:
    robot_activity: Activity | None = None
    welder_activity: Activity | None = None
    safety_mode: int | None = None
    robot_region: list[tuple[Region, bool]] = field(default_factory=list)
    workpieces: list[tuple[int, int]] = field(default_factory=list)
    robot_q: tuple[float, ...] | None = None
    robot_moving: bool = True


@dataclass
class ProcessOutputs:
    goal: tuple[tuple[tuple[float, ...], ...], tuple[float, ...]] | None = None
    robot: Activity | None = None
    welder: Activity | None = None
    status_changed: bool = False
    cycle_completed: bool = False


class ProcessController:
    def __init__(self, cell: Cell, geometry: CellConfig, skills: Skills, joint_speed: float) -> None:
        self.cell, self.geometry, self.skills, self.joint_speed = cell, geometry, skills, joint_speed
        self.commands: list[Command] = [c for c in cell.process.commands if c.turn == "wc" and c.action != skills.idle_action]
        self.env_constants: dict[str, object] = {**cell.process.enum_values}
        self.env_constants.update({a: i for i, a in enumerate(cell.risk.activity_names)})
        self.env_constants.update({m: i for i, m in enumerate(cell.risk.safety_modes)})
        self.final = cell.risk.predicates.get(cell.risk.final)
        self.robot_var, self.welder_var = (a.activity_variable for a in cell.controllable)
        self.location_var = next(v for v, c in cell.risk.interface.channels.items() if c.channel == Channel.ROBOT_REGION)
        self._enabled: dict[tuple[tuple[str, int], ...], str | None] = {}

    def initial(self, values: dict[str, int]) -> ProcessState:
        return ProcessState(tuple(sorted({**values, **self.skills.assume}.items())))

    def _env(self, values: dict[str, int]) -> dict[str, object]:
        env: dict[str, object] = {**self.env_constants, **values}
        env.update({name: code.tree for name, code in self.cell.risk.predicates.items()})
        return env

    def enabled(self, values: dict[str, int]) -> str | None:
        """The first command whose guard holds; a function of the values alone, so each
        combination the run meets is evaluated once."""
        key = tuple(sorted(values.items()))
        if key not in self._enabled:
            self._enabled[key] = self._first_enabled(values)
        return self._enabled[key]

    def _first_enabled(self, values: dict[str, int]) -> str | None:
        env = self._env(values)
        for command in self.commands:
            try:
                if evaluate(command.guard.tree, env):
                    return command.action
            except KeyError:
                continue  # the guard reads something the process controller cannot know
        return None

    def step(self, s: ProcessState, u: ProcessInputs, dt: float, rng: np.random.Generator) -> tuple[ProcessState, ProcessOutputs]:
        out = ProcessOutputs()
        values = dict(s.values)
        before = dict(values)
        if u.robot_activity is not None:
            values[self.robot_var] = int(u.robot_activity)
        if u.welder_activity is not None:
            values[self.welder_var] = int(u.welder_activity)
        if u.safety_mode is not None:
            values[SAFETY_MODE] = int(u.safety_mode)
        for region, entered in u.robot_region:
            values[self.location_var] = int(region) if entered else int(Region.IN_CELL)
        for place, action in u.workpieces:
            values = _parts(values, place, action)
        robot_changed = any(values.get(k) != before.get(k) for k in (self.robot_var, SAFETY_MODE))
        standstill = 0.0 if u.robot_moving else s.standstill + dt
        switched_on, now = s.switched_on, s.time + dt
        if (not switched_on and self.skills.switch_on is not None and values.get(self.welder_var) == int(Activity.OFF)
                and now >= self.skills.switch_on_after - 1e-9):
            out.welder, switched_on = self.skills.switch_on, True
        action = self.enabled(values)
        resend = action is not None and (action != s.action or robot_changed or standstill >= self.skills.resend_after)
        if resend:
            skill = self.skills.actions[action]
            if action != s.action:
                out.robot, out.welder = skill.robot, skill.welder or out.welder
            if skill.path and u.robot_q is not None:
                out.goal = self._path(u.robot_q, skill.path)
            standstill = 0.0
        final = self.final is not None and bool(evaluate(self.final.tree, self._env(values)))
        cycles = s.cycles
        if final and not s.final_seen:
            cycles += 1
            out.cycle_completed = True
        out.status_changed = action != s.action or out.cycle_completed
        return replace(s, values=tuple(sorted(values.items())), action=action, standstill=standstill, cycles=cycles,
                       final_seen=final, switched_on=switched_on, time=now), out

    def _path(self, q: tuple[float, ...], poses: tuple[str, ...]) -> tuple[tuple[tuple[float, ...], ...], tuple[float, ...]]:
        """A trajectory through the poses, each segment timed by its largest joint motion at full speed."""
        points, times, t, prev = [], [], 0.0, np.array(q)
        for name in poses:
            target = np.array(self.geometry.robot.poses[name])
            t += max(0.3, float(np.max(np.abs(target - prev))) / self.joint_speed)
            points.append(tuple(float(x) for x in target))
            times.append(round(t, 4))
            prev = target
        return tuple(points), tuple(times)

    def waiting_for(self, s: ProcessState) -> str:
        values = dict(s.values)
        if s.final_seen:
            return "the cycle is complete"
        if values.get(PARTS) == 0 and values.get(HOLDING) == 0 and values.get(WELDED) == 0:
            return "a workpiece in the left receptacle"
        if values.get(PARTS) == PART_VALUES.index("right"):
            return "the operator to take the welded workpiece"
        return "the cell: no action of the process is enabled"


def _parts(values: dict[str, int], place: int, action: int) -> dict[str, int]:
    """The process model's updates of the part variables, from a part-present event."""
    wps = PART_VALUES[values[PARTS]]
    left, right = wps in ("left", "both"), wps in ("right", "both")
    values = dict(values)
    if place == WorkpiecePlace.LEFT:
        left = action == WorkpieceAction.PLACED
        if action == WorkpieceAction.TAKEN:
            values[HOLDING], values[WELDED] = 1, 0
    elif place == WorkpiecePlace.RIGHT:
        right = action == WorkpieceAction.PLACED
        if action == WorkpieceAction.PLACED:
            values[HOLDING] = 0
    elif action == WorkpieceAction.WELDED:
        values[WELDED] = 1
    values[PARTS] = PART_VALUES.index({(False, False): "empty", (True, False): "left", (False, True): "right",
                                       (True, True): "both"}[(left, right)])
    return values
