"""The process of a cell as concurrent PRISM modules with synchronised actions.

The turn-based process model (:mod:`cobot_safety.model.process`) lets the
plant and the controller take turns.  The Table 4 increments instead model
the plant as modules that run concurrently and synchronise on shared actions
(robot arm, welding machine, operator, sensors, workpiece support), with the
controller as one more module.  This format says exactly that: enumerations
(named constants), formulas, and modules with variables and commands; a
command has an action, a guard and a probability distribution over updates.

The generator adds to it what the risk model determines: the actors'
activity variables, the commands through which they take part in the
controller's activity switches, and the controller module itself.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from cobot_safety.model.code import Code, Origin, origin_of, parse_code
from cobot_safety.model.extends import load_extending, named_items
from cobot_safety.model.source import Src

FORMAT = "cobot-concurrent-process-model"


@dataclass(frozen=True)
class Variable:
    """A state variable: ``kind`` is ``bool``, an enumeration's name, or ``int`` with ``low..high``."""

    name: str
    kind: str
    init: str
    low: str | None = None
    high: str | None = None
    origin: Origin | None = None


@dataclass(frozen=True)
class Branch:
    """One outcome of a command: its probability (an expression) and its assignments."""

    probability: Code | None  # None: the only outcome (probability 1)
    assignments: tuple[tuple[str, Code], ...]


@dataclass(frozen=True)
class Command:
    action: str | None  # None: an unsynchronised step
    guard: Code
    branches: tuple[Branch, ...]
    name: str | None  # lets an extending file change this command
    origin: Origin


@dataclass(frozen=True)
class Module:
    name: str
    variables: tuple[Variable, ...]
    commands: tuple[Command, ...]
    origin: Origin


@dataclass(frozen=True)
class ConcurrentProcess:
    file: str
    enums: dict[str, tuple[str, ...]]  # name -> values, encoded 0, 1, ... in this order
    formulas: dict[str, Code]
    modules: tuple[Module, ...]

    @property
    def encodings(self) -> dict[str, int]:
        """Each enumeration value with the integer that encodes it in the generated model."""
        return {v: i for values in self.enums.values() for i, v in enumerate(values)}

    @property
    def variables(self) -> dict[str, Variable]:
        return {v.name: v for m in self.modules for v in m.variables}

    def module(self, name: str) -> Module:
        return next(m for m in self.modules if m.name == name)


def value_code(src: Src, expected: str = "a PRISM expression") -> Code:
    """An expression that YAML may have read as a boolean or a number."""
    if isinstance(src.value, bool):
        src = Src("true" if src.value else "false", src.file, src.path, src.line)
    return parse_code(src, expected)


def variable(src: Src, name: str, enums: dict[str, tuple[str, ...]]) -> Variable:
    """``{type: bool | <enum> | int, init: ..., range: [low, high]}``; shared with the controller's variables."""
    src.only("type", "init", "range")
    kind = src["type"].name()
    init = value_code(src["init"], "an initial value").text
    if kind == "bool":
        if init not in ("true", "false"):
            raise src["init"].fail("true or false for a bool", repr(init))
        return Variable(name, kind, init, origin=origin_of(src))
    if kind in enums:
        if init not in enums[kind]:
            raise src["init"].fail(f"one of the values of {kind}: " + ", ".join(enums[kind]), repr(init))
        return Variable(name, kind, init, enums[kind][0], enums[kind][-1], origin_of(src))
    if kind == "int":
        bounds = src["range"].seq("a list [low, high]")
        if len(bounds) != 2:
            raise src["range"].fail("a list [low, high]", f"{len(bounds)} items")
        return Variable(name, kind, init, value_code(bounds[0]).text, value_code(bounds[1]).text, origin_of(src))
    raise src["type"].fail("bool, int or one of the enumerations " + ", ".join(enums), repr(kind))


def _assignments(src: Src, variables: set[str]) -> tuple[tuple[str, Code], ...]:
    out = []
    for var, value in src.mapping("a mapping of variable: new value").items():
        if var not in variables:
            raise value.fail("a variable of the process: " + ", ".join(sorted(variables)), f"unknown variable {var!r}")
        out.append((var, value_code(value, "a new value")))
    return tuple(out)


def _command(src: Src, variables: set[str]) -> Command:
    src.only("name", "action", "guard", "updates")
    action = src["action"].name() if src.has("action") else None
    updates = src["updates"]
    if isinstance(updates.value, list):
        branches = []
        for item in updates.seq():
            item.only("probability", "set")
            branches.append(Branch(value_code(item["probability"], "a probability expression"),
                                   _assignments(item.get("set", {}), variables)))
        if not branches:
            raise updates.fail("at least one outcome", "none")
    else:
        branches = [Branch(None, _assignments(updates, variables))]
    name = src["name"].name() if src.has("name") else None
    return Command(action, value_code(src["guard"], "a guard"), tuple(branches), name, origin_of(src))


def load_concurrent_process(path: Path, extra_variables: set[str] = frozenset()) -> ConcurrentProcess:
    """Read and check a concurrent process file; ``extra_variables`` are those the generator adds
    (activity variables, the controller's), which the process's commands may assign too."""
    doc = load_extending(path)
    doc.header(FORMAT, "description", "enums", "formulas", "modules")
    enums: dict[str, tuple[str, ...]] = {}
    seen: dict[str, str] = {}
    for name, values in doc["enums"].items():
        enums[name] = tuple(values.names())
        for v in enums[name]:
            if v in seen:
                raise values.fail("values distinct across all enumerations", f"{v!r} in {seen[v]} and {name}")
            seen[v] = name
    formulas = {name: value_code(code, "a formula") for name, code in doc.get("formulas", {}).items()}
    module_srcs = named_items(doc["modules"], "a list of modules")
    variables: dict[str, Variable] = {}
    for m in module_srcs:
        m.only("name", "description", "variables", "commands")
        for var, spec in m.get("variables", {}).items():
            if var in variables or var in extra_variables:
                raise spec.fail("variable names distinct across modules", f"{var!r} declared twice")
            variables[var] = variable(spec, var, enums)
    assignable = set(variables) | set(extra_variables)
    modules = []
    for m in module_srcs:
        own = tuple(variables[v] for v in m.get("variables", {}).value)
        commands = tuple(_command(c, assignable) for c in m["commands"].seq("a list of commands"))
        modules.append(Module(m["name"].name(), own, commands, origin_of(m)))
    names = [m.name for m in modules]
    if len(set(names)) != len(names):
        raise doc["modules"].fail("distinct module names", ", ".join(names))
    return ConcurrentProcess(str(path), enums, formulas, tuple(modules))
