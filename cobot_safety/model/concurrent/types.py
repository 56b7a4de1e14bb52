"""The types of a risk model in the multi-event-concurrent format, as the loader returns them.

The turn-based risk model (:mod:`cobot_safety.model.risk`) describes one
choice per factor, made by decision constants, with the operator interface
of the run-time controller.  The increments of the paper's Table 4 are
studied as MDPs instead: every option is a nondeterministic choice, factors
depend on each other (:mod:`cobot_safety.model.dependencies`), some factors
are accidents in their own right (``mishap: true``), and detectors and
options are shared among factors, so they are declared once and named.
"""

from __future__ import annotations

from dataclasses import dataclass

from cobot_safety.model.code import Code, Origin
from cobot_safety.model.concurrent.process import ConcurrentProcess, Variable
from cobot_safety.model.dependencies import Dependencies, RiskState

ACTOR_KINDS = ("agent", "human")  # agents take part in activity switches, the human only has an activity


@dataclass(frozen=True)
class Ranked:
    """An activity or safety mode with its rank: the risk reduction of switching from it to the
    first (``off``, ``normal``), the first column of the risk gradient."""

    name: str
    rank: float
    groups: tuple[str, ...] = ()
    successors: tuple[str, ...] = ()


@dataclass(frozen=True)
class Option:
    """A mitigation or resumption option ("mode"); factors name it, several may share it."""

    name: str
    description: str
    event: str | None  # the actors switch activity on this event; None: no activity switch
    guard: Code | None  # resumptions: the condition for switching the safety function off
    update: tuple[tuple[str, Code], ...]  # the safety function (switched on, or off for a resumption)
    activity: str | None
    safety_mode: str | None
    rewards: dict[str, float]
    origin: Origin


@dataclass(frozen=True)
class Detector:
    name: str
    guard: Code
    description: str


@dataclass(frozen=True)
class Escalation:
    actions: tuple[str, ...]  # the plant actions on which an unhandled occurrence becomes a mishap
    probability: float


@dataclass(frozen=True)
class Factor:
    name: str
    description: str
    relevant_in: tuple[str, ...]  # activities or activity groups
    guard: Code  # the ground truth
    detector: Detector | None
    mitigations: tuple[Option, ...]
    resumptions: tuple[Option, ...]
    alleviations: tuple[Option, ...]  # options that soften an accident's consequences: only controller time so far
    escalation: Escalation | None
    severity: float
    mishap: bool  # an accident: its activation itself ends the cycle
    dependencies: Dependencies
    resumption_risk_states: tuple[RiskState, ...]  # R(F); empty for accidents and factors without resumptions
    origin: Origin


@dataclass(frozen=True)
class Actor:
    module: str
    kind: str
    activities: tuple[str, ...]  # the activities it can be in ("validActs")


@dataclass(frozen=True)
class ActionWeights:
    guard: Code | None
    prod: Code
    plant_time: Code
    risk: dict[str, Code]  # by factor


@dataclass(frozen=True)
class ConcurrentRiskModel:
    name: str
    file: str
    process: ConcurrentProcess
    start: str
    activities: tuple[Ranked, ...]
    safety_modes: tuple[Ranked, ...]
    predicates: dict[str, Code]
    final: str
    actors: tuple[Actor, ...]
    controller_variables: tuple[Variable, ...]
    reward_constants: dict[str, float]
    actions: dict[str, ActionWeights]
    factors: tuple[Factor, ...]  # in alphabetical order: the order of the generated declarations

    def factor(self, name: str) -> Factor:
        return next(f for f in self.factors if f.name == name)

    def rank(self, value: str) -> float:
        """The rank of an activity or a safety mode."""
        return next(r.rank for r in (*self.activities, *self.safety_modes) if r.name == value)

    @property
    def agents(self) -> tuple[Actor, ...]:
        return tuple(a for a in self.actors if a.kind == "agent")
