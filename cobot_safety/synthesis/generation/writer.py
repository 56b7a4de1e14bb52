"""Writing PRISM-language text: the few helpers the model and its reward sections share.

The writer records every action it writes a command for, in order, so that
the reward sections can refuse an item for an action the model does not
have (Storm would reject it, and leaving it out would lose a reward without
a word) and policy extraction can break ties by the order of the model.
"""

from __future__ import annotations

from typing import Iterable


def fmt(value: float | int) -> str:
    """A number as PRISM text: integral values without a fraction, others exactly."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int) or float(value).is_integer():
        return str(int(value))
    return repr(float(value))


def conj(*parts: str) -> str:
    """A conjunction of the non-empty ``parts``."""
    return " & ".join(p for p in parts if p)


def assign(pairs: Iterable[tuple[str, str]]) -> str:
    """A PRISM update from (variable, value) pairs."""
    return "&".join(f"({var}'={value})" for var, value in pairs)


class Writer:
    """The lines of a model, and the actions of its commands in the order they were first written."""

    def __init__(self) -> None:
        self.lines: list[str] = []
        self.commands = 0
        self.actions: dict[str, None] = {}  # ordered: the rank of an action is that of its first command
        self.controller_actions: set[str] = set()

    def line(self, text: str = "") -> None:
        self.lines.append(text)

    def comment(self, text: str) -> None:
        self.lines.append(f"// {text}")

    def command(self, action: str, guard: str, updates: str, controller: bool = False) -> None:
        self.lines.append(f"[{action}] {guard} -> {updates};")
        self.commands += 1
        self.actions.setdefault(action, None)
        if controller:
            self.controller_actions.add(action)

    def written(self, actions: Iterable[str]) -> list[str]:
        """Those of ``actions`` the model has commands for, for rewards of steps a cell may lack."""
        return [a for a in actions if a in self.actions]

    def reward(self, action: str, guard: str, value: str) -> None:
        """A transition reward for an action the model has; any other is a generator bug, not a quiet loss."""
        if action not in self.actions:
            raise ValueError(f"a reward item for the action {action!r}, which the generated model has no command for")
        self.lines.append(f"[{action}] {guard} : {value};")
