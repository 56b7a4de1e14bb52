"""The deployed safety controller: Algorithm 2 around the policy table, with its fail-safe layer.

Per step the node hands over the monitored changes it received, in a fixed
order, and the time.  The adapter then:

* counts a silent sensor as a detection: after ``sensor_timeout`` without a
  message, the sensor's variable takes its last (most alarming) value;
* takes the controller's turn if what it observes changed (Algorithm 2);
* answers an observation the policy table lacks (``Unknown``), or a lost
  sensor, with a protective stop that holds until the cell is clear and the
  operator presses reset, after which the controller starts afresh.

One refinement keeps the abstract model's grain: the model moves a person
from one sensor value to another in one action (leaving the weld spot goes
from close straight to far), while a real person passes the values in
between.  An unknown observation that differs from the last known one only
in sensor readings, with every sensor predicate (the causal factors as the
controller sees them) unchanged, is no event at the model's level: the
controller waits for the next one and logs it.  Likewise the model's process
actions are atomic, while the cell's devices report an action's effects one
after the other (the welder goes idle before the robot is back from the
weld spot): an unknown observation that differs from the last known one only
in what the devices report, with the sensors as they were, is given
``settle_time`` to become a known one, the decisions in force staying in
force; if it does not, the protective stop follows.

Two baselines use the same interface: ``none`` never intervenes, and
``always-stop`` stops on any sensor trip and needs a reset every time.
Nothing here imports ROS.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

from cobot_safety.controller.core import Controller, Step, Unknown
from cobot_safety.controller.table import PolicyTable
from cobot_safety.encodings import FactorPhase, SafetyMode
from cobot_safety.model.cell import Cell
from cobot_safety.model.expr import evaluate
from cobot_safety.model.names import SAFETY_MODE as SAFETY_MODE_VARIABLE

NONE = "none"
MAX_TURNS = 20  # more turns without reaching a fixpoint: the table loops
ALWAYS_STOP = "always-stop"


@dataclass(frozen=True)
class Decision:
    """What the controller does in one step."""

    commands: list[tuple[str, int]] = field(default_factory=list)  # (controlled variable, value), in order
    actions: list[str] = field(default_factory=list)  # the policy's actions, for the record
    events: list[str] = field(default_factory=list)  # faults, unknown observations, resets
    trail: list[dict[str, int]] = field(default_factory=list)  # the phases after each action of the turn


class SafetyAdapter:
    def __init__(self, cell: Cell, policy: PolicyTable | str, sensor_timeout: float, settle_time: float = 0.0) -> None:
        self.cell = cell
        self.kind = policy if isinstance(policy, str) else "table"
        self.table = policy if isinstance(policy, PolicyTable) else None
        self.sensor_timeout = sensor_timeout
        self.settle_time = settle_time
        self.settling_since: float | None = None
        self.time = 0.0
        self.sensors = sorted({f.detector.sensor for f in cell.factors})
        values = cell.variable_values()
        self.alarm_value = {s: (len(values[s]) - 1 if s in values else cell.process.variables[s].high) for s in self.sensors}
        self.view: dict[str, int] = {}
        self.phases: dict[str, int] = {f.phase: int(FactorPhase.INACT) for f in cell.factors}
        self.heard: dict[str, float] = {}
        self.controller: Controller | None = None
        self.failsafe: str | None = None  # why the cell is held in a protective stop
        self.lost: set[str] = set()
        self.start_time: float | None = None
        self.unknowns = 0
        self.waited = 0
        self.last_known: dict[str, int] | None = None

    # ------------------------------------------------------------ inputs
    def initialise(self, view: Mapping[str, int]) -> None:
        """The first observation (the model's initial state, overridden by what arrived)."""
        monitored = self.cell.risk.interface.monitored
        self.view = {v: int(view[v]) for v in monitored}
        self.last_known = dict(self.view)  # the start is the model's initial state
        if self.table is not None:
            self.controller = Controller(self.table, self.view)
            self.phases = dict(self.controller.risk)

    def step(self, time: float, changes: Sequence[tuple[str, int]], heard: Sequence[str], reset: bool) -> Decision:
        """``changes``: monitored (variable, value) in arrival order; ``heard``: sensor variables that
        reported this step; ``reset``: the operator pressed the reset button."""
        if self.start_time is None:
            self.start_time = time
        self.time = time
        for var in heard:
            self.heard[var] = time
        observed = dict(self.view)
        for var, value in changes:
            observed[var] = int(value)
        decision = Decision()
        lost = {s for s in self.sensors if time - self.heard.get(s, self.start_time) > self.sensor_timeout + 1e-9}
        for s in sorted(lost - self.lost):
            decision.events.append(f"sensor {s} silent for more than {self.sensor_timeout:g} s: counted as a detection")
        for s in sorted(self.lost - lost):
            decision.events.append(f"sensor {s} reports again")
        self.lost = lost
        for s in lost:
            observed[s] = self.alarm_value[s]
        if self.kind == NONE:
            self.view = observed
            return decision
        if self.kind == ALWAYS_STOP:
            return self._always_stop(observed, reset, decision)
        return self._table(observed, reset, decision)

    # ------------------------------------------------------------ the table
    def _table(self, observed: dict[str, int], reset: bool, decision: Decision) -> Decision:
        assert self.controller is not None
        if self.failsafe is not None:
            self.view = observed
            if reset and self._clear(observed) and not self.lost:
                decision.events.append(f"reset: the cell is clear; the controller starts afresh (was: {self.failsafe})")
                self.failsafe = None
                restart = self._restart_commands()
                decision.commands.extend(restart)
                self.controller = Controller(self.controller.table, {**observed, **dict(restart)})
                self.view = dict(self.controller.view)
                self.phases = dict(self.controller.risk)
            return decision
        if self.lost:
            return self._hold(f"lost sensor(s) {', '.join(sorted(self.lost))}", observed, decision)
        if observed == self.view and self.controller.view == observed:
            if self.settling_since is not None and self.time - self.settling_since > self.settle_time + 1e-9:
                return self._hold(f"the devices did not settle on a known observation within {self.settle_time:g} s",
                                  observed, decision)
            return decision
        # Algorithm 2 wakes up on a change of what it observes or of its own risk state, so the
        # controller takes turns until a turn changes neither.  After its own change, though, the
        # model may give the next turn to an actor first: where the table has no entry for the
        # controller's new situation, it waits for the cell's next event instead.
        phases = dict(self.phases)
        start = {**observed, **phases}
        steps = self.controller.on_event(observed)
        for turn in range(MAX_TURNS):
            if turn > 0 and any(isinstance(item, Unknown) for item in steps):
                break
            for item in steps:
                if isinstance(item, Unknown) and turn == 0 and self._same_situation(observed):
                    return self._wait(observed, decision, "waits: " + self._describe(item) + " is not in the table, "
                                      "but no causal factor changed since the last known observation")
                if isinstance(item, Unknown) and turn == 0 and self._devices_moving(observed):
                    if self.settling_since is None:
                        self.settling_since = self.time
                    if self.time - self.settling_since <= self.settle_time + 1e-9:
                        return self._wait(observed, decision, "settles: " + self._describe(item) + " is not in the "
                                          "table; only the devices' reports changed")
                if isinstance(item, Unknown):
                    self.unknowns += 1
                    return self._hold("an observation the policy table lacks: " + self._describe(item), observed, decision)
                assert isinstance(item, Step)
                decision.actions.append(item.action)
                decision.commands.extend(item.commands)
                if item.phases:
                    phases.update(dict(item.phases))
                    decision.trail.append(dict(phases))
            self.last_known = dict(self.controller.view)
            self.settling_since = None
            now = self.controller.observation()
            if now == start:
                break
            start = now
            steps = self.controller.take_turn()
        else:
            return self._hold(f"the policy table takes more than {MAX_TURNS} turns without settling", observed, decision)
        self.view = dict(self.controller.view)
        self.phases = dict(self.controller.risk)
        return decision

    def _wait(self, observed: dict[str, int], decision: Decision, why: str) -> Decision:
        self.waited += 1
        assert self.controller is not None
        self.controller.view = dict(observed)
        self.view = observed
        decision.events.append(why)
        return decision

    def _devices_moving(self, observed: Mapping[str, int]) -> bool:
        """Only the devices' reports differ from the last known observation; the sensors read the same."""
        last = self.last_known
        return last is not None and all(observed[s] == last[s] for s in self.sensors)

    def _same_situation(self, observed: Mapping[str, int]) -> bool:
        """Only sensor readings differ from the last known observation, and no sensor predicate did change."""
        last = self.last_known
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

    def _restart_commands(self) -> list[tuple[str, int]]:
        """After a reset: the controlled variables that are not activities go back to their initial
        values (normal mode, notifications off); the activities are the process's business."""
        from cobot_safety.interface.convert import model_initial

        initial = model_initial(self.cell)
        activities = {a.activity_variable for a in self.cell.process.actors.values()}
        return [(v, int(initial[v])) for v in self.cell.risk.interface.controlled if v not in activities]

    def _hold(self, why: str, observed: dict[str, int], decision: Decision) -> Decision:
        self.failsafe = why
        self.view = observed
        decision.events.append(f"protective stop: {why}")
        decision.commands.append((SAFETY_MODE_VARIABLE, int(SafetyMode.STOPPED)))
        return decision

    def _clear(self, observed: Mapping[str, int]) -> bool:
        """No sensor predicate holds: nobody is where a factor could arise."""
        env = {**self.cell.process.enum_values, **observed}
        return not any(bool(evaluate(code.tree, env)) for code in self.cell.risk.interface.sensor_predicates.values())

    def _name(self, var: str, value: int) -> str:
        names = self.cell.variable_values().get(var)
        return names[value] if names and 0 <= value < len(names) else str(value)

    # ------------------------------------------------------------ the baseline
    def _always_stop(self, observed: dict[str, int], reset: bool, decision: Decision) -> Decision:
        """Stop on any trip; only the operator's reset, with the cell clear, resumes (paper Sec. 7.1, RQ2)."""
        env = {**self.cell.process.enum_values, **observed}
        tripped = {f.phase for f in self.cell.factors if bool(evaluate(self.cell.risk.interface.sensor_predicates[f.causal_factor].tree, env))}
        stopped = observed.get(SAFETY_MODE_VARIABLE) == SafetyMode.STOPPED
        if tripped and self.failsafe is None:
            self.failsafe = "a sensor tripped"
            decision.events.append("protective stop: a sensor tripped")
            decision.commands.append((SAFETY_MODE_VARIABLE, int(SafetyMode.STOPPED)))
            for phase in tripped:
                self.phases[phase] = int(FactorPhase.ACT)
        elif self.failsafe is not None and stopped:
            for phase, value in self.phases.items():
                if value == FactorPhase.ACT:
                    self.phases[phase] = int(FactorPhase.MIT)
        if self.failsafe is not None and reset and not tripped and not self.lost:
            self.failsafe = None
            decision.events.append("reset: the cell is clear")
            decision.commands.append((SAFETY_MODE_VARIABLE, int(SafetyMode.NORMAL)))
            self.phases = {p: int(FactorPhase.INACT) for p in self.phases}
        self.view = observed
        return decision

    @property
    def safety_mode(self) -> int:
        return int(self.view.get(SAFETY_MODE_VARIABLE, 0))
