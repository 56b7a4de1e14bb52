"""Scenarios (config/scenarios/*.yaml): what each operator does, step by step.

A scenario lists operators; each starts at a place of config/cell.yaml and
goes through steps: walk through places, reach for a target (placing or
taking a part), withdraw the hand, wait a named or fixed time, wait until
something it can see happens.  Named waits are the test vector of the
paper's campaigns (entering the workbench, at the workbench, entering the
cell, at the welder); ``run_graph --waits`` overrides them.  A wait may obey
a notification: when the lamp of that channel says "leave", the operator
draws once whether to obey, with the probability of the process model's
constant the step names, and leaves early if so.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from cobot_safety.model.source import Src, load_yaml, shipped_or_file
from cobot_twin.core.config.cell import CellConfig

CONDITIONS = ("robot_at_table", "robot_away_from_table", "welder_sparks", "part_at_right")
CHANNELS = ("cell", "workbench")
PARTS = ("left", "right")


@dataclass(frozen=True)
class Obey:
    channel: str  # "cell" or "workbench"
    ignore_probability: str  # a constant of the process model: the probability of ignoring it


@dataclass(frozen=True)
class Step:
    kind: str  # walk, reach, withdraw, wait
    places: tuple[str, ...] = ()
    target: str | None = None
    place_part: str | None = None  # "left": the part is put down when the hand arrives
    take_part: str | None = None
    wait: str | float | None = None  # a named wait or seconds
    until: tuple[str, ...] = ()  # conditions that must all hold before the wait starts
    timeout: float | None = None  # a person waits this long for the conditions, then goes on anyway
    obey: Obey | None = None
    line: int | None = None


@dataclass(frozen=True)
class OperatorScript:
    id: str
    start: str
    steps: tuple[Step, ...]


@dataclass(frozen=True)
class Scenario:
    file: str
    name: str
    description: str
    waits: dict[str, float]
    sim_limit: float | None
    operators: tuple[OperatorScript, ...]

    def with_waits(self, values: list[float]) -> "Scenario":
        if len(values) != len(self.waits):
            raise ValueError(f"--waits: expected {len(self.waits)} values ({', '.join(self.waits)}), found {len(values)}")
        if any(v < 0 for v in values):
            raise ValueError(f"--waits: expected seconds >= 0, found {values}")
        return Scenario(self.file, self.name, self.description, dict(zip(self.waits, values, strict=True)),
                        self.sim_limit, self.operators)

    def wait_seconds(self, step: Step) -> float:
        if step.wait is None:
            return 0.0
        return self.waits[step.wait] if isinstance(step.wait, str) else float(step.wait)


def _step(src: Src, cell: CellConfig, waits: dict[str, float], constants: set[str]) -> Step:
    src.only("walk", "reach", "place", "take", "withdraw", "wait", "until", "timeout", "obey")
    kinds = [k for k in ("walk", "reach", "withdraw", "wait", "until") if src.has(k)]
    if not kinds or (len(kinds) > 1 and set(kinds) != {"wait", "until"}):
        raise src.fail("one of walk, reach, withdraw, or wait/until", ", ".join(kinds) or "none of them")
    if src.has("walk"):
        places = tuple(src["walk"].names())
        for i, name in enumerate(places):
            if name not in cell.human.places:
                raise src["walk"].seq()[i].fail("a place of config/cell.yaml (" + ", ".join(cell.human.places) + ")", repr(name))
        return Step("walk", places=places, line=src.line)
    if src.has("reach"):
        target = src["reach"].name()
        if target not in cell.human.reach_targets:
            raise src["reach"].fail("a reach target of config/cell.yaml (" + ", ".join(cell.human.reach_targets) + ")", repr(target))
        place = src["place"].name() if src.has("place") else None
        take = src["take"].name() if src.has("take") else None
        for field_name, value in (("place", place), ("take", take)):
            if value is not None and value not in PARTS:
                raise src[field_name].fail("left or right", repr(value))
        return Step("reach", target=target, place_part=place, take_part=take, line=src.line)
    if src.has("withdraw"):
        return Step("withdraw", line=src.line)
    wait: str | float | None = None
    if src.has("wait"):
        value = src["wait"].value
        if isinstance(value, str):
            if value not in waits:
                raise src["wait"].fail("a named wait of this scenario (" + ", ".join(waits) + ") or seconds", repr(value))
            wait = value
        else:
            wait = src["wait"].number()
            if wait < 0:
                raise src["wait"].fail("seconds >= 0", repr(value))
    until = ()
    if src.has("until"):
        items = src["until"].seq() if isinstance(src["until"].value, list) else [src["until"]]
        until = tuple(i.name() for i in items)
        for i, name in zip(items, until, strict=True):
            if name not in CONDITIONS:
                raise i.fail("a condition the operator can see (" + ", ".join(CONDITIONS) + ")", repr(name))
    timeout = None
    if src.has("timeout"):
        if not until:
            raise src["timeout"].fail("a timeout only with until", "a timeout without conditions")
        timeout = src["timeout"].number()
        if timeout <= 0:
            raise src["timeout"].fail("seconds > 0", repr(src["timeout"].value))
    obey = None
    if src.has("obey"):
        o = src["obey"].only("channel", "ignore_probability")
        channel = o["channel"].name()
        if channel not in CHANNELS:
            raise o["channel"].fail("cell or workbench", repr(channel))
        constant = o["ignore_probability"].name()
        if constant not in constants:
            raise o["ignore_probability"].fail("a constant of the process model", repr(constant))
        obey = Obey(channel, constant)
    return Step("wait", wait=wait, until=until, timeout=timeout, obey=obey, line=src.line)


def load_scenario(path: Path, cell: CellConfig, constants: set[str]) -> Scenario:
    """Load and check a scenario; ``constants`` are the process model's constant names."""
    doc = load_yaml(path)
    doc.header("cobot-scenario", "name", "description", "waits", "sim_limit", "operators")
    waits = {name: item.number() for name, item in doc["waits"].items()} if doc.has("waits") else {}
    for name, value in waits.items():
        if value < 0:
            raise doc["waits"][name].fail("seconds >= 0", repr(value))
    operators = []
    seen: set[str] = set()
    for item in doc["operators"].seq("a list of operators"):
        item.only("id", "start", "steps")
        oid = item["id"].name()
        if oid in seen:
            raise item["id"].fail("a unique operator id", repr(oid))
        seen.add(oid)
        start = item["start"].name()
        if start not in cell.human.places:
            raise item["start"].fail("a place of config/cell.yaml (" + ", ".join(cell.human.places) + ")", repr(start))
        steps = tuple(_step(s, cell, waits, constants) for s in item["steps"].seq("a list of steps"))
        operators.append(OperatorScript(oid, start, steps))
    if not operators:
        raise doc["operators"].fail("at least one operator", "none")
    limit = doc["sim_limit"].number() if doc.has("sim_limit") else None
    return Scenario(str(path), doc["name"].name(), doc.get("description", "").text() if doc.has("description") else "",
                    waits, limit, tuple(operators))


def scenario_path(name_or_file: str, folder: Path) -> Path:
    """'U' and 'MU' are the shipped scenarios; anything else is a file."""
    return shipped_or_file(name_or_file, folder, "--scenario", "scenario", "scenario")
