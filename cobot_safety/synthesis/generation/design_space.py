"""The controller design space: configurations, their names, and constants.

A configuration picks one option per decision parameter (or no controller at
all).  Users name options by factor, e.g. ``HC=HCSrmstIdleVis,HCres=HCres2,
HRW=HRWmit2,HS=ssmon``; this module turns such text into configurations and
back, enumerates the whole space, and checks ``--const`` assignments against
the model's constants.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

from cobot_safety.model import names
from cobot_safety.model.cell import Cell
from cobot_safety.synthesis.generation.generator import Configuration


class UsageError(ValueError):
    """A bad command-line value; the message says what was expected and what was found."""


@dataclass(frozen=True)
class Slot:
    """One user-facing choice: its key (e.g. ``HC`` or ``HCres``), decision parameter and options."""

    key: str
    decision: str
    options: tuple[str, ...]


def slots(cell: Cell) -> list[Slot]:
    """The choices of the design space.  A factor's resumption is a choice only if it has alternatives."""
    result: list[Slot] = []
    for f in cell.factors:
        mit, res = names.MITIGATION, names.RESUMPTION
        result.append(Slot(names.choice_key(f, mit), names.decision(f, mit), tuple(o.name for o in f.mitigations)))
        if len(f.resumptions) > 1:
            result.append(Slot(names.choice_key(f, res), names.decision(f, res), tuple(o.name for o in f.resumptions)))
    return result


def all_configurations(cell: Cell, include_none: bool = True) -> list[Configuration]:
    """``none`` (if asked) and every combination of options."""
    space = slots(cell)
    configs = [Configuration(False)] if include_none else []
    for combo in itertools.product(*(range(len(s.options)) for s in space)):
        configs.append(Configuration(True, tuple((s.decision, v) for s, v in zip(space, combo, strict=True))))
    return configs


def describe(cell: Cell, config: Configuration) -> dict[str, str] | None:
    """The JSON form of a configuration: None for no controller, else slot key -> option name."""
    if not config.enabled:
        return None
    return {s.key: s.options[config.value(s.decision)] for s in slots(cell)}


def label(cell: Cell, config: Configuration) -> str:
    described = describe(cell, config)
    return "none" if described is None else ",".join(f"{k}={v}" for k, v in described.items())


def parse_controller(cell: Cell, text: str) -> Configuration:
    """``none`` or ``KEY=OPTION,...`` naming every slot (option names or their indices)."""
    text = text.strip()
    if text == "none":
        return Configuration(False)
    space = {s.key: s for s in slots(cell)}
    chosen: dict[str, int] = {}
    for part in filter(None, (p.strip() for p in text.split(","))):
        key, sep, value = part.partition("=")
        key, value = key.strip(), value.strip()
        if not sep or key not in space:
            raise UsageError(f"--controller: expected KEY=OPTION with KEY one of {', '.join(space)}, found {part!r}")
        if key in chosen:
            raise UsageError(f"--controller: {key} given twice")
        slot = space[key]
        if value in slot.options:
            chosen[key] = slot.options.index(value)
        elif value.isdigit() and int(value) < len(slot.options):
            chosen[key] = int(value)
        else:
            raise UsageError(f"--controller: {key} expected one of {', '.join(slot.options)}, found {value!r}")
    missing = [k for k in space if k not in chosen]
    if missing:
        raise UsageError(f"--controller: expected an option for every one of {', '.join(space)}, missing {', '.join(missing)}")
    return Configuration(True, tuple((space[k].decision, chosen[k]) for k in space))


def parse_constants(cell: Cell, text: str | None) -> dict[str, float | int]:
    """``NAME=VALUE,...`` for the model's constants and parameters, type- and range-checked."""
    result: dict[str, float | int] = {}
    if not text:
        return result
    constants, parameters = cell.process.constants, cell.process.parameters
    known = [*parameters, *constants]
    for part in filter(None, (p.strip() for p in text.split(","))):
        name, sep, value = part.partition("=")
        name, value = name.strip(), value.strip()
        if not sep:
            raise UsageError(f"--const: expected NAME=VALUE, found {part!r}")
        if name not in known:
            raise UsageError(f"--const: unknown constant {name!r}; known constants: {', '.join(known)}")
        if name in result:
            raise UsageError(f"--const: {name} given twice")
        try:
            number = float(value)
        except ValueError:
            raise UsageError(f"--const {name}: expected a number, found {value!r}") from None
        if name in constants:
            const = constants[name]
            low, high, kind = const.low, const.high, const.type
        else:
            param = parameters[name]
            low, high, kind = param.low, param.high, "double"
        if kind == "int":
            if not number.is_integer():
                raise UsageError(f"--const {name}: expected an integer, found {value!r}")
            number = int(number)
        if not low <= number <= high:
            raise UsageError(f"--const {name}: expected a value in [{low:g}, {high:g}], found {value}")
        result[name] = number
    return result


__all__ = ["Slot", "UsageError", "all_configurations", "describe", "label", "parse_constants", "parse_controller", "slots"]
