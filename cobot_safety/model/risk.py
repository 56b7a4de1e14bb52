"""The risk model: factors, detectors, mitigation and resumption options (paper Sec. 4.2-4.5).

A risk factor is the life cycle of a latent cause of an accident (Fig. 7):
inactive, detected (act), safety mode switched (mit1), activity switched
(mit2), mitigated (mit), resumed (res), mishap (mis).  The options of each
factor form the controller design space; the risk gradient resolves which
safety mode and activity an option switches to from where the cell is.

This module holds the types; :mod:`cobot_safety.model.risk_loader` reads
them from a file.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from cobot_safety.model.code import Code, Origin

PHASES = ("inact", "act", "mit1", "mit2", "mit", "res", "mis")


@dataclass(frozen=True)
class Activity:
    name: str
    groups: tuple[str, ...]
    successors: tuple[str, ...]


@dataclass(frozen=True)
class Target:
    activity: str | None
    safety_mode: str | None


@dataclass(frozen=True)
class Option:
    """A mitigation or resumption option of a factor (one value of its decision parameter)."""

    name: str
    description: str
    event: str | None  # name of the activity-switch step; None: no activity switch
    target: Target
    safety_function: tuple[tuple[str, Code], ...]  # assignments that switch the safety function
    rewards: dict[str, Code]
    origin: Origin


@dataclass(frozen=True)
class Detector:
    name: str
    guard: Code
    sensor: str


@dataclass(frozen=True)
class Mishap:
    actions: tuple[str, ...]
    probability: float
    severity: float


@dataclass(frozen=True)
class Factor:
    name: str
    description: str
    relevant_in: tuple[str, ...]
    guard: Code
    detector: Detector
    causal_factor: str
    requires_occ: tuple[str, ...]
    prevents: tuple[str, ...]
    mit_prevents_mit: tuple[str, ...]
    mitigations: tuple[Option, ...]
    resumptions: tuple[Option, ...]
    mishap: Mishap
    origin: Origin

    @property
    def phase(self) -> str:
        """The state variable that holds this factor's phase."""
        return f"{self.name}p"


@dataclass(frozen=True)
class Gradient:
    """A skew-symmetric categorical risk gradient: ``d(a, b)`` is the risk reduction of a -> b."""

    values: tuple[str, ...]
    table: dict[tuple[str, str], float]

    def d(self, origin: str, target: str) -> float:
        return self.table[(origin, target)]


@dataclass(frozen=True)
class ActionWeights:
    prod: str
    prod_guard: Code | None
    risk: dict[str, float]
    origin: Origin


@dataclass(frozen=True)
class Rewards:
    mode_factors: dict[str, dict[str, float]]
    levels: dict[str, float]
    actions: dict[str, ActionWeights]
    risk_scaling: dict[str, float]
    controller_step: float
    origin: Origin


@dataclass(frozen=True)
class VariableMessages:
    """Where a monitored variable is read and, if controlled, commanded.  ``select`` names
    message constants that pick this variable out of a message type that carries several
    (the cell and the workbench notification are both OperatorNotifications)."""

    channel: str
    message: str
    command_channel: str | None
    command_message: str | None
    select: tuple[tuple[str, str], ...]
    origin: Origin


@dataclass(frozen=True)
class Interface:
    monitored: tuple[str, ...]
    controlled: tuple[str, ...]
    sensor_predicates: dict[str, Code]
    channels: dict[str, VariableMessages]
    origin: Origin


@dataclass(frozen=True)
class Escalation:
    turn: str
    guard: Code


@dataclass(frozen=True)
class RiskModel:
    name: str
    file: str
    process_file: Path
    activities: tuple[Activity, ...]
    safety_modes: tuple[str, ...]
    predicates: dict[str, Code]
    final: str
    mishap_escalation: Escalation
    factors: tuple[Factor, ...]
    activity_gradient: Gradient
    mode_gradient: Gradient
    rewards: Rewards
    interface: Interface
    shutdown_activity: str

    @property
    def activity_names(self) -> tuple[str, ...]:
        return tuple(a.name for a in self.activities)

    def factor(self, name: str) -> Factor:
        return next(f for f in self.factors if f.name == name)
