"""One home for every encoding: model value names, encodings enums, message constants.

The risk and process models name the values of a variable (``exchWrkp``,
``sharedTbl``, ``leaveArea``) and give them numbers by their order in the
YAML lists.  ``cobot_safety.encodings`` gives the same numbers to the
``cobot_msgs`` constants (a test keeps the .msg files in step with it).  This
module ties the two together: for every variable of the controller's
interface it finds the message field that carries the value and the enum of
that field, and checks that the model's value names are that enum's members,
in order.  A model whose lists drift from the messages fails to bind, with
the file and line of the variable's channel, so a reordered list can never
silently change what a number means on the wire.

The rule that turns a model name into a member name (``exchWrkp`` ->
``EXCH_WRKP``) lives here and nowhere else.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import IntEnum

from cobot_safety import encodings as enc
from cobot_safety.model.cell import Cell
from cobot_safety.model.risk import VariableMessages


class BindingError(ValueError):
    """The model's values and the messages' constants disagree."""


# The field of each message type that carries a variable's value, and its enum
# (None: a bool field, the variable is 0/1).
VALUE_FIELDS: dict[str, tuple[str, type[IntEnum] | None]] = {
    "DistanceMeasurement": ("classification", enc.DistanceClass),
    "LightGateTrigger": ("broken", None),
    "ActivityStatus": ("activity", enc.Activity),
    "RegionEvent": ("region", enc.Region),
    "SafetyModeRequest": ("mode", enc.SafetyMode),
    "OperatorNotification": ("signal", enc.NotificationSignal),
    "RobotModeRequest": ("requested_activity", enc.Activity),
    "WelderModeRequest": ("requested_activity", enc.Activity),
}


def member_name(model_name: str) -> str:
    """The enum member a model value name stands for: camelCase to UPPER_SNAKE."""
    return re.sub(r"(?<=[a-z0-9])(?=[A-Z])", "_", model_name).upper()


@dataclass(frozen=True)
class Field:
    """Where a variable's value travels: message type, value field, the constants that select it."""

    channel: str
    message: str
    field: str
    enum: type[IntEnum] | None
    select: tuple[tuple[str, int], ...]  # (field, value) that mark messages of this variable

    def to_wire(self, value: int) -> int | bool:
        return bool(value) if self.enum is None else int(self.enum(value))

    def from_wire(self, raw: int | bool) -> int:
        return int(bool(raw)) if self.enum is None else int(self.enum(int(raw)))

    def read(self, message: object) -> int:
        """The variable's value in a message of this type.  A RegionEvent that reports
        leaving a region puts the body back in IN_CELL (the original twin's rule)."""
        if self.message == "RegionEvent" and not message.entered:
            return int(enc.Region.IN_CELL)
        return self.from_wire(getattr(message, self.field))

    def fields(self, value: int) -> dict[str, int | bool]:
        """The fields of a message that sets the variable to ``value``."""
        return {**dict(self.select), self.field: self.to_wire(value)}

    def selects(self, message: object) -> bool:
        """True if a message of this type carries this variable (its select fields match)."""
        return all(getattr(message, f) == v for f, v in self.select)


@dataclass(frozen=True)
class Binding:
    """A variable of the controller's interface bound to its status and command messages."""

    variable: str
    names: tuple[str, ...] | None  # model value names (index = value); None for plain 0/1
    status: Field
    command: Field | None

    def name_of(self, value: int) -> str:
        return self.names[value] if self.names else str(value)


def _field(cell: Cell, var: str, item: VariableMessages, channel: str | None, message: str | None) -> Field | None:
    if channel is None or message is None:
        return None
    if message not in VALUE_FIELDS:
        raise item.origin.error(
            "a cobot_msgs message that carries a value: " + ", ".join(sorted(VALUE_FIELDS)), repr(message))
    field, enum = VALUE_FIELDS[message]
    select = []
    for sel_field, constant in item.select:
        enums = enc.MESSAGE_CONSTANTS[message]
        member = next((e[constant] for e in enums if constant in e.__members__), None)
        if member is None:
            known = ", ".join(m for e in enums for m in e.__members__)
            raise item.origin.error(f"a constant of {message} in select.{sel_field} ({known})", repr(constant))
        select.append((sel_field, int(member)))
    return Field(channel, message, field, enum, tuple(select))


def _check_values(cell: Cell, var: str, item: VariableMessages, status: Field) -> tuple[str, ...] | None:
    names = cell.variable_values().get(var)
    enum = status.enum
    if names is not None:
        if enum is None:
            raise item.origin.error(f"{status.message}.{status.field} to carry the values of {var}",
                                    f"a bool field for {len(names)} named values")
        expected = [member_name(n) for n in names]
        found = [m.name for m in enum][: len(names)]
        if expected != found:
            bad = next(i for i, (a, b) in enumerate(zip(expected, found + [""] * len(expected), strict=False)) if a != b)
            raise item.origin.error(
                f"the values of {var} ({', '.join(names)}) to be the {status.message} constants "
                f"{', '.join(expected)} in this order",
                f"{names[bad]!r} = {bad}, but {status.message} has "
                + (f"{found[bad]} = {bad}" if bad < len(found) else f"no constant {bad}"))
        return tuple(names)
    variable = cell.process.variables.get(var)
    if variable is None:
        raise item.origin.error(f"an enumerated or process variable for {var}", "neither")
    top = len(enum) - 1 if enum is not None else 1
    if variable.low < 0 or variable.high > top:
        raise item.origin.error(f"the range of {var} to fit {status.message}.{status.field} (0..{top})",
                                f"[{variable.low}..{variable.high}]")
    return None


def bind(cell: Cell) -> dict[str, Binding]:
    """Bind every variable of the interface's channels; raises ModelError naming file and line."""
    itf = cell.risk.interface
    missing = [v for v in itf.monitored if v not in itf.channels]
    if missing:
        raise itf.origin.error("a channel for every monitored variable", "none for " + ", ".join(missing))
    result: dict[str, Binding] = {}
    for var, item in itf.channels.items():
        status = _field(cell, var, item, item.channel, item.message)
        assert status is not None
        command = _field(cell, var, item, item.command_channel, item.command_message)
        if var in itf.controlled and command is None:
            raise item.origin.error(f"a command_channel and command_message for the controlled variable {var}", "none")
        names = _check_values(cell, var, item, status)
        if command is not None and command.enum is not status.enum:
            raise item.origin.error(f"{item.command_message} to carry the same values as {item.message}",
                                    f"{command.enum} and {status.enum}")
        result[var] = Binding(var, names, status, command)
    return result


def check_table_encodings(bindings: dict[str, Binding], encodings: dict[str, list[str]], where: str) -> None:
    """A policy table made from another model would misread the wire: refuse it."""
    for var, binding in bindings.items():
        if binding.names is None or var not in encodings:
            continue
        if list(binding.names) != list(encodings[var]):
            raise BindingError(
                f"{where}: encodings.{var}: expected the model's values {list(binding.names)}, found {encodings[var]}")
