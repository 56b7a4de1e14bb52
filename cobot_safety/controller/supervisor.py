"""The fail-safe supervisor: the verified policy table, with what the model leaves out.

The verified model ends where the real cell goes on: a sensor may fall
silent, the cell may show an observation the model never reaches, and the
devices may take time to report an atomic action.  The supervisor runs the
controller core (Algorithm 2) and answers these with a protective stop that
holds until the cell is clear and the operator presses reset, after which the
controller starts afresh:

* a lost sensor (the watchdog has already counted it as a detection);
* an observation the policy table lacks;
* devices that do not settle on a known observation within ``settle_time``.

Two refinements keep the abstract model's grain.  The model moves a person
from one sensor value to another in one action (leaving the weld spot goes
from close straight to far), while a real person passes the values in
between: an unknown observation that differs from the last known one only in
sensor readings, with every sensor predicate (the causal factors as the
controller sees them) unchanged, is no event at the model's level, so the
supervisor waits for the next one and logs it.  Likewise the model's process
actions are atomic, while the cell's devices report an action's effects one
after the other (the welder goes idle before the robot is back from the weld
spot): an unknown observation that differs from the last known one only in
what the devices report, with the sensors as they were, is given
``settle_time`` to become a known one, the decisions in force staying in
force.  Nothing here imports ROS or knows about steps; time is passed in.
"""

from __future__ import annotations

from collections.abc import Mapping

from cobot_safety.controller.core import MAX_TURNS, Controller, Outcome, Unknown
from cobot_safety.controller.policy import Response
from cobot_safety.controller.table import PolicyTable
from cobot_safety.encodings import FactorPhase, SafetyMode
from cobot_safety.interface.convert import model_initial
from cobot_safety.model.cell import Cell
from cobot_safety.model.expr import evaluate
from cobot_safety.model.names import SAFETY_MODE

TOLERANCE_S = 1e-9  # settling for exactly settle_time is still settling


def sensor_variables(cell: Cell) -> list[str]:
    """The monitored variables that sensors report, which the watchdog guards."""
    return sorted({f.detector.sensor for f in cell.factors})


def cell_is_clear(cell: Cell, observed: Mapping[str, int]) -> bool:
    """No sensor predicate holds: nobody is where a factor could arise, so a reset may resume."""
    env = {**cell.process.enum_values, **observed}
    return not any(bool(evaluate(code.tree, env)) for code in cell.risk.interface.sensor_predicates.values())


class FailSafeSupervisor:
    """The policy table's ``Policy``: Algorithm 2 under the protective stop and its refinements."""

    def __init__(self, cell: Cell, table: PolicyTable, settle_time: float = 0.0) -> None:
        self.cell = cell
        self.table = table
        self.settle_time = settle_time
        self.sensors = sensor_variables(cell)
        self._view: dict[str, int] = {}
        self._idle = {f.phase: int(FactorPhase.INACT) for f in cell.factors}  # the phases before the start
        self._controller: Controller | None = None
        self._failsafe: str | None = None
        self._unknowns = 0
        self._settling_since: float | None = None
        self._last_known: dict[str, int] | None = None

    @property
    def view(self) -> dict[str, int]:
        return self._view

    @property
    def phases(self) -> dict[str, int]:
        return self._controller.phases if self._controller is not None else dict(self._idle)

    @property
    def failsafe(self) -> str | None:
        return self._failsafe

    @property
    def unknowns(self) -> int:
        return self._unknowns

    def start(self, view: Mapping[str, int]) -> None:
        self._view = dict(view)
        self._last_known = dict(view)  # the start is the model's initial state
        self._controller = Controller(self.table, view)

    def respond(self, now: float, observed: dict[str, int], lost: frozenset[str], reset: bool,
                response: Response) -> None:
        controller = self._controller
        assert controller is not None, "start() before respond()"
        if self._failsafe is not None:
            self._view = observed
            if reset and cell_is_clear(self.cell, observed) and not lost:
                response.events.append(f"reset: the cell is clear; the controller starts afresh (was: {self._failsafe})")
                self._failsafe = None
                restart = self._restart_commands()
                response.commands.extend(restart)
                self._controller = Controller(self.table, {**observed, **dict(restart)})
                self._view = self._controller.view
            return
        if lost:
            self._hold(f"lost sensor(s) {', '.join(sorted(lost))}", observed, response)
            return
        if observed == self._view and controller.view == observed:
            if self._settling_since is not None and now - self._settling_since > self.settle_time + TOLERANCE_S:
                self._hold(f"the devices did not settle on a known observation within {self.settle_time:g} s",
                           observed, response)
            return
        reaction = controller.react(observed)
        for move in reaction.moves:
            response.actions.append(move.action)
            response.commands.extend(move.commands)
        response.trail.extend(reaction.trail)
        if reaction.known_view is not None:
            self._last_known = reaction.known_view
            self._settling_since = None
        if reaction.outcome is Outcome.UNKNOWN:
            assert reaction.unknown is not None
            self._answer_unknown(now, reaction.unknown, observed, response)
        elif reaction.outcome is Outcome.LOOPS:
            self._hold(f"the policy table takes more than {MAX_TURNS} turns without settling", observed, response)
        else:
            self._view = controller.view

    def _answer_unknown(self, now: float, unknown: Unknown, observed: dict[str, int], response: Response) -> None:
        """Wait where the refinements say the model would see no event yet; else stop."""
        if self._same_situation(observed):
            self._wait(observed, response, "waits: " + self._describe(unknown) + " is not in the table, "
                       "but no causal factor changed since the last known observation")
            return
        if self._devices_moving(observed):
            if self._settling_since is None:
                self._settling_since = now
            if now - self._settling_since <= self.settle_time + TOLERANCE_S:
                self._wait(observed, response, "settles: " + self._describe(unknown) + " is not in the "
                           "table; only the devices' reports changed")
                return
        self._unknowns += 1
        self._hold("an observation the policy table lacks: " + self._describe(unknown), observed, response)

    def _wait(self, observed: dict[str, int], response: Response, why: str) -> None:
        assert self._controller is not None
        self._controller.overlook(observed)
        self._view = observed
        response.events.append(why)

    def _hold(self, why: str, observed: dict[str, int], response: Response) -> None:
        self._failsafe = why
        self._view = observed
        response.events.append(f"protective stop: {why}")
        response.commands.append((SAFETY_MODE, int(SafetyMode.STOPPED)))

    def _devices_moving(self, observed: Mapping[str, int]) -> bool:
        """Only the devices' reports differ from the last known observation; the sensors read the same."""
        last = self._last_known
        return last is not None and all(observed[s] == last[s] for s in self.sensors)

    def _same_situation(self, observed: Mapping[str, int]) -> bool:
        """Only sensor readings differ from the last known observation, and no sensor predicate did change."""
        last = self._last_known
        if last is None:
            return False
        if any(observed[v] != last[v] for v in observed if v not in self.sensors):
            return False
        return self._predicates(observed) == self._predicates(last)

    def _predicates(self, observation: Mapping[str, int]) -> tuple[bool, ...]:
        """What the controller's situation is made of: the sensor predicates (the causal factors
        as it sees them) and every factor's detector guard."""
        env = self._env(observation)
        codes = [c for _, c in sorted(self.cell.risk.interface.sensor_predicates.items())]
        codes += [f.detector.guard for f in self.cell.factors]
        return tuple(bool(evaluate(c.tree, env)) for c in codes)

    def _env(self, observation: Mapping[str, int]) -> dict[str, object]:
        """Values for evaluating the model's guards over an observation: the names of values, the
        risk model's predicates, and the observation (the guards read only monitored variables)."""
        env: dict[str, object] = {**self.cell.process.enum_values}
        env.update({a: i for i, a in enumerate(self.cell.risk.activity_names)})
        env.update({m: i for i, m in enumerate(self.cell.risk.safety_modes)})
        env.update({name: code.tree for name, code in self.cell.risk.predicates.items()})
        env.update(observation)
        return env

    def _describe(self, unknown: Unknown) -> str:
        return ", ".join(f"{k}={self._name(k, v)}" for k, v in sorted(unknown.observation))

    def _name(self, var: str, value: int) -> str:
        names = self.cell.variable_values().get(var)
        return names[value] if names and 0 <= value < len(names) else str(value)

    def _restart_commands(self) -> list[tuple[str, int]]:
        """After a reset: the controlled variables that are not activities go back to their initial
        values (normal mode, notifications off); the activities are the process's business."""
        initial = model_initial(self.cell)
        activities = {a.activity_variable for a in self.cell.process.actors.values()}
        return [(v, int(initial[v])) for v in self.cell.risk.interface.controlled if v not in activities]
