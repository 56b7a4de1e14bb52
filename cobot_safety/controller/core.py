"""Algorithm 2: the event-driven safety controller, as a pure Python core.

The controller is woken by every change of a monitored variable.  It then
takes its turn as in the model: it looks up what it observes (the monitored
variables, with its own commands applied, and its risk state) in the policy
table, carries out the decision, and repeats until a decision ends its turn.
The ROS node wraps this class; nothing here knows about ROS.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

from cobot_safety.controller.table import Decision, PolicyTable


@dataclass(frozen=True)
class Step:
    """One controller action: what it did and the commands it issued."""

    action: str
    commands: tuple[tuple[str, int], ...]  # controlled variable -> value to request
    phases: tuple[tuple[str, int], ...]


@dataclass(frozen=True)
class Unknown:
    """The controller observed something the verified model never reaches."""

    observation: tuple[tuple[str, int], ...]


class Controller:
    """Runs a policy table (Algorithm 2).  ``view`` holds the monitored state, ``risk`` the phases."""

    def __init__(self, table: PolicyTable, initial: Mapping[str, int]) -> None:
        self.table = table
        missing = [n for n in table.variables if n not in initial]
        if missing:
            raise KeyError(f"initial observation lacks {', '.join(missing)}")
        self.view: dict[str, int] = {n: int(initial[n]) for n in table.variables}
        self.risk: dict[str, int] = {p: 0 for p in table.phases}

    def observation(self) -> dict[str, int]:
        return {**self.view, **self.risk}

    def on_event(self, changes: Mapping[str, int]) -> list[Step | Unknown]:
        """Capture the monitored changes, then take the controller's turn."""
        for name, value in changes.items():
            if name in self.view:
                self.view[name] = int(value)
        return self.take_turn()

    def take_turn(self) -> list[Step | Unknown]:
        steps: list[Step | Unknown] = []
        for _ in range(len(self.table.entries) + 1):
            decision = self.table.lookup(self.observation())
            if decision is None:
                steps.append(Unknown(tuple(sorted(self.observation().items()))))
                return steps
            steps.append(self._apply(decision))
            if decision.ends_turn:
                return steps
        raise RuntimeError("the policy table loops without ending the controller's turn")

    def _apply(self, decision: Decision) -> Step:
        for name, value in decision.set:
            self.view[name] = value
        for name, value in decision.phases:
            self.risk[name] = value
        return Step(decision.action, decision.set, decision.phases)
