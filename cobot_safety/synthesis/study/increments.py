"""The seven risk-model increments of the paper's Table 4, as the project's own model files.

``config/workcell/increments/NN/`` holds increment NN: its risk model (each
extending the one before and saying what it adds) and its process.  They
are generated in the multi-event-concurrent design, the paper's MDP
setting, where the controller's options are left to the scheduler.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from cobot_safety.config.folder import ConfigFolder
from cobot_safety.model.concurrent.loader import load_concurrent_risk
from cobot_safety.model.concurrent.types import ConcurrentRiskModel
from cobot_safety.synthesis.concurrent.generator import generate as generate_model

NUMBERS = (1, 2, 3, 4, 5, 6, 7)


@dataclass(frozen=True)
class Description:
    """What an increment contains, for a table (the columns of Table 4)."""

    number: int
    factors: tuple[str, ...]  # in the order of the generated declarations
    mitigations: int  # distinct mitigation options
    resumptions: int  # distinct resumption options
    constraints: int  # dependencies between factors: one per named target, one per requires_n_of
    risk_states: int  # |R(F)| summed over the factors: the risk states resumptions are generated for


def path(number: int) -> Path:
    """The risk model file of increment ``number``."""
    if number not in NUMBERS:
        raise ValueError(f"expected an increment number among {', '.join(map(str, NUMBERS))}, found {number!r}")
    return ConfigFolder.installed().increment_model(number)


def load(number: int) -> ConcurrentRiskModel:
    return load_concurrent_risk(path(number))


def generate(number: int) -> str:
    """The PRISM MDP of increment ``number`` (1..7)."""
    return generate_model(load(number))


def describe(number: int) -> Description:
    model = load(number)
    constraints = 0
    for f in model.factors:
        d = f.dependencies
        constraints += len(d.requires) + len(d.prevents) + len(d.prevents_mit) + len(d.mit_prevents_mit)
        constraints += len(d.excludes) + (1 if d.requires_n_of else 0)
    return Description(
        number,
        tuple(f.name for f in model.factors),
        len({o.name for f in model.factors for o in f.mitigations}),
        len({o.name for f in model.factors for o in f.resumptions}),
        constraints,
        sum(len(f.resumption_risk_states) for f in model.factors),
    )
