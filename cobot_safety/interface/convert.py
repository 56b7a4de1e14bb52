"""Messages to the controller's observation, and the controller's steps to messages.

Pure functions over the bindings: messages are read by attribute and written
as field dictionaries, so nothing here needs ROS.  The safety controller node
calls these and nothing else to cross between the wire and the policy table.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from cobot_safety.interface.bindings import Binding
from cobot_safety.model.cell import Cell
from cobot_safety.model.names import SAFETY_MODE


@dataclass(frozen=True)
class Outgoing:
    """A message to publish: on which channel, of which type, with which fields."""

    channel: str
    message: str
    fields: dict[str, object]


def observation_changes(bindings: Mapping[str, Binding], channel: str, message: object) -> dict[str, int]:
    """The monitored variables a status message on ``channel`` sets, with their values."""
    return {
        var: b.status.read(message)
        for var, b in bindings.items()
        if b.status.channel == channel and b.status.selects(message)
    }


def commands_to_messages(bindings: Mapping[str, Binding], commands: Iterable[tuple[str, int]],
                         requester: str, reason: str) -> list[Outgoing]:
    """One request per controlled variable the controller sets."""
    out = []
    for var, value in commands:
        command = bindings[var].command
        if command is None:
            raise KeyError(f"{var} has no command channel in the risk model's interface")
        fields: dict[str, object] = {**command.fields(value), "requester": requester}
        fields["text" if command.message == "OperatorNotification" else "reason"] = reason
        out.append(Outgoing(command.channel, command.message, fields))
    return out


def model_initial(cell: Cell) -> dict[str, int]:
    """The initial value of every state variable the model declares (the controller's start view)."""
    values = cell.variable_values()
    initial: dict[str, int] = {SAFETY_MODE: 0}
    for actor in cell.process.actors.values():
        initial[actor.activity_variable] = values[actor.activity_variable].index(actor.initial_activity)
    for var in cell.process.variables.values():
        initial[var.name] = var.init
    return initial


def risk_state_fields(cell: Cell, phases: Mapping[str, int], safety_mode: int) -> dict[str, object]:
    """A RiskState: every factor's phase (from the controller's phase variables) and the mode."""
    return {
        "factor_names": [f.name for f in cell.factors],
        "phases": [int(phases.get(f.phase, 0)) for f in cell.factors],
        "safety_mode": int(safety_mode),
    }
