"""The process model: actors, variables and guarded commands (paper Sec. 4.1, 4.3).

The actors' behaviour, including human error and sensor faults, is a list of
guarded commands with probabilistic branches, written in a YAML file of the
project's own format (see ``config/workcell/process.yaml``).  This module reads
and checks that file on its own; names that only the risk model and the
generator define are checked later, in :mod:`cobot_safety.model.cell`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from cobot_safety.model.code import Code, Origin, origin_of, parse_code
from cobot_safety.model.source import Src, load_yaml

FORMAT = "cobot-process-model"
CONTROLLER_TURN = "sc"


@dataclass(frozen=True)
class Parameter:
    """A continuous design-space parameter (e.g. an alarm intensity)."""

    name: str
    value: float
    low: float
    high: float
    doc: str
    origin: Origin


@dataclass(frozen=True)
class Constant:
    """An uncontrollable model constant; its default may be an expression."""

    name: str
    type: str  # "int" or "double"
    value: Code
    low: float
    high: float
    doc: str
    origin: Origin


@dataclass(frozen=True)
class Variable:
    name: str
    low: int
    high: int
    init: int
    enum: str | None
    doc: str
    origin: Origin


@dataclass(frozen=True)
class Actor:
    name: str
    domain: str
    activity_variable: str
    initial_activity: str
    controllable: bool
    valid_activities: tuple[str, ...]
    origin: Origin


@dataclass(frozen=True)
class Branch:
    """One probabilistic outcome of a command."""

    prob: Code | None
    assign: tuple[tuple[str, Code], ...]
    ends_turn: bool
    origin: Origin


@dataclass(frozen=True)
class Command:
    action: str
    turn: str
    guard: Code
    branches: tuple[Branch, ...]
    doc: str
    origin: Origin


@dataclass(frozen=True)
class ProcessModel:
    name: str
    file: str
    enums: dict[str, tuple[str, ...]]
    parameters: dict[str, Parameter]
    constants: dict[str, Constant]
    domains: tuple[str, ...]
    actors: dict[str, Actor]
    variables: dict[str, Variable]
    commands: tuple[Command, ...]

    @property
    def enum_values(self) -> dict[str, int]:
        return {value: i for values in self.enums.values() for i, value in enumerate(values)}

    @property
    def controllable_actors(self) -> list[Actor]:
        return [a for a in self.actors.values() if a.controllable]

    @property
    def actions(self) -> list[str]:
        seen: dict[str, None] = {}
        for command in self.commands:
            seen.setdefault(command.action, None)
        return list(seen)


def _range(src: Src) -> tuple[float, float]:
    items = src.seq("a range [low, high]")
    if len(items) != 2:
        raise src.fail("a range [low, high]", f"{len(items)} values")
    low, high = items[0].number(), items[1].number()
    if low > high:
        raise src.fail("low <= high", f"[{low}, {high}]")
    return low, high


def _branches(src: Src) -> tuple[Branch, ...]:
    if src.has("branches"):
        if src.has("do"):
            raise src["do"].fail("either 'do' or 'branches'", "both")
        items = src["branches"].seq("a list of branches")
        if not items:
            raise src["branches"].fail("at least one branch", "an empty list")
        if len(items) > 1 and any(not b.has("prob") for b in items):
            raise src["branches"].fail("a 'prob' on every branch of a probabilistic command", "a branch without one")
        return tuple(_branch(b.only("prob", "do", "ends_turn", "doc"), with_prob=len(items) > 1) for b in items)
    if not src.has("do"):
        raise src.fail("a 'do' update or 'branches'", "neither")
    return (_branch(src, with_prob=False),)


def _branch(src: Src, with_prob: bool) -> Branch:
    prob = parse_code(src["prob"], "a probability expression") if with_prob else None
    do = src["do"].mapping("a mapping of variable: new value")
    assign = tuple((name, parse_code(value, "a value expression")) for name, value in do.items())
    ends = src.get("ends_turn", True).flag()
    return Branch(prob, assign, ends, origin_of(src))


def load_process(path: Path) -> ProcessModel:
    """Read and check a process model file."""
    doc = load_yaml(path)
    doc.header(FORMAT, "name", "enums", "parameters", "constants", "domains", "actors", "variables", "commands")

    enums: dict[str, tuple[str, ...]] = {}
    for name, values in doc["enums"].items():
        enums[name] = tuple(values.names())

    parameters: dict[str, Parameter] = {}
    for name, item in doc.get("parameters", {}).items():
        item.only("value", "range", "doc")
        low, high = _range(item["range"])
        value = item["value"].number()
        if not low <= value <= high:
            raise item["value"].fail(f"a value in [{low}, {high}]")
        parameters[name] = Parameter(name, value, low, high, item.get("doc", "").text(), origin_of(item))

    constants: dict[str, Constant] = {}
    for name, item in doc["constants"].items():
        item.only("type", "value", "range", "doc")
        kind = item.get("type", "double").text()
        if kind not in ("int", "double"):
            raise item["type"].fail("'int' or 'double'")
        low, high = _range(item["range"])
        constants[name] = Constant(name, kind, parse_code(item["value"]), low, high, item.get("doc", "").text(), origin_of(item))

    domains = tuple(doc["domains"].names())
    if CONTROLLER_TURN in domains:
        raise doc["domains"].fail(f"domains other than {CONTROLLER_TURN!r} (the controller's turn)")

    actors: dict[str, Actor] = {}
    for name, item in doc["actors"].items():
        item.only("domain", "activity_variable", "initial_activity", "controllable", "valid_activities")
        domain = item["domain"].name()
        if domain not in domains:
            raise item["domain"].fail("one of the domains " + ", ".join(domains), repr(domain))
        controllable = item.get("controllable", False).flag()
        valid = tuple(item["valid_activities"].names()) if controllable else ()
        actors[name] = Actor(
            name, domain, item["activity_variable"].name(), item["initial_activity"].name(),
            controllable, valid, origin_of(item),
        )

    variables: dict[str, Variable] = {}
    for name, item in doc["variables"].items():
        item.only("range", "init", "enum", "doc")
        low, high = _range(item["range"])
        if low != int(low) or high != int(high):
            raise item["range"].fail("an integer range")
        init = item["init"].integer()
        if not low <= init <= high:
            raise item["init"].fail(f"a value in [{int(low)}, {int(high)}]")
        enum = item["enum"].name() if item.has("enum") else None
        if enum is not None:
            if enum not in enums:
                raise item["enum"].fail("one of the enums " + ", ".join(enums), repr(enum))
            if len(enums[enum]) - 1 > high:
                raise item["range"].fail(f"a range covering the {len(enums[enum])} values of {enum}")
        variables[name] = Variable(name, int(low), int(high), init, enum, item.get("doc", "").text(), origin_of(item))

    turns = (*domains, CONTROLLER_TURN)
    commands: list[Command] = []
    for item in doc["commands"].seq("a list of commands"):
        item.only("action", "turn", "guard", "do", "branches", "ends_turn", "doc")
        turn = item["turn"].name()
        if turn not in turns:
            raise item["turn"].fail("one of " + ", ".join(turns), repr(turn))
        commands.append(Command(
            item["action"].name(), turn, parse_code(item["guard"], "a guard expression"),
            _branches(item), item.get("doc", "").text(), origin_of(item),
        ))
    return ProcessModel(
        doc["name"].name(), str(path), enums, parameters, constants, domains, actors, variables, tuple(commands)
    )
