"""Evaluate controller configurations with Storm (paper Sec. 5.2, Table 6, Formula 3).

For each configuration: the rewards accumulated over [0, T] (productivity,
nuisance, disruption, effort, the risk of each factor and the scaled total
risk), the probability of finishing the cycle, mishap freedom over the
non-accident unsafe region, and the model's size.  In the MDP setting rewards
and probabilities are maxima over the environment's choices and mishap
freedom is a minimum, as in the paper; in the DTMC setting all are plain.

All requested configurations are evaluated on one model build: the decision
parameters become constant state variables and every configuration gets its
own initial state.  Their reachable parts are disjoint, so every figure equals
that of the configuration's own model.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Mapping, Sequence

import numpy as np

from cobot_safety.model import names
from cobot_safety.model.cell import Cell
from cobot_safety.synthesis.generation.design_space import describe
from cobot_safety.synthesis.generation.generator import Configuration, Generator, Setting
from cobot_safety.synthesis.storm.family import FamilyModel, map_chunks

_REWARD_MODEL = {"productivity": names.PROD, "nuisance": names.NUISANCE, "disruption": names.DISRUPTION, "effort": names.EFFORT}


def property_suite(cell: Cell, setting: Setting) -> dict[str, str]:
    """Name -> PCTL formula of every figure, in the setting's quantification."""
    q = "max" if setting == "mdp" else ""  # the environment's choices resolved to the maximum
    suite = {name: f'R{{"{model}"}}{q}=? [C<=T]' for name, model in _REWARD_MODEL.items()}
    for f in cell.factors:
        risk = names.risk(f.name)
        suite[risk] = f'R{{"{risk}"}}{q}=? [C<=T]'
    suite["p_finish"] = f'P{q}=? [F "{names.TASKS_DONE}"]'
    # Formula (3): P_min [ !MISHAP W SAFE ] = 1 - P_max [ !SAFE U MISHAP ] (MISHAP implies !SAFE).
    suite["mishap_before_safe"] = f'P{q}=? [ !"{names.SAFE}" U "{names.MISHAP}" ]'
    suite["early_deadlock"] = f'P{q}=? [ F ("deadlock" & !"{names.CYCLE_OVER}") ]'
    return suite


@dataclass
class Figures:
    controller: dict[str, str] | None
    productivity: float
    risk: float
    risk_factors: dict[str, float]
    nuisance: float
    disruption: float
    effort: float
    p_finish: float
    mishap_freedom: dict[str, float | None]
    p_early_deadlock: float
    hazard_states: int
    states: int
    transitions: int

    def to_json(self) -> dict[str, object]:
        data = asdict(self)
        factors = data.pop("risk_factors")
        out: dict[str, object] = {"controller": data.pop("controller"), "productivity": data.pop("productivity"), "risk": data.pop("risk")}
        out.update({names.risk(name): value for name, value in factors.items()})
        out.update(data)
        return out


def _aggregate(values: np.ndarray) -> dict[str, float | None]:
    if values.size == 0:
        return {"min": None, "mean": None, "max": None}
    return {"min": float(values.min()), "mean": float(values.mean()), "max": float(values.max())}


class Evaluator:
    """Evaluates configurations of one cell under one setting and one set of constants."""

    def __init__(self, cell: Cell, setting: Setting, constants: Mapping[str, float | int] | None = None,
                 jobs: int = 1) -> None:
        self.cell = cell
        self.setting = setting
        self.constants = dict(constants or {})
        self.generator = Generator(cell)
        self.jobs = jobs

    def evaluate(self, configurations: Sequence[Configuration]) -> list[Figures]:
        """Figures of each configuration; with ``jobs`` > 1 the configurations are split over processes."""
        return map_chunks(self._evaluate_family, configurations, self.jobs)

    def _evaluate_family(self, configurations: list[Configuration]) -> list[Figures]:
        family = FamilyModel(self.cell, self.setting, self.constants, configurations, generator=self.generator)
        values = family.check(property_suite(self.cell, self.setting))
        rows = family.built.row_counts()
        hazard = family.label(names.HAZARD)
        return [self._figures(family, config, hazard, values, rows) for config in configurations]

    def _figures(
        self, family: FamilyModel, config: Configuration, hazard: np.ndarray,
        values: dict[str, np.ndarray], rows: np.ndarray,
    ) -> Figures:
        part = family.part(config)
        s0 = family.initial(config)
        risk_factors = {f.name: float(values[names.risk(f.name)][s0]) for f in self.cell.factors}
        scaling = self.cell.risk.rewards.risk_scaling
        region = part & hazard
        freedom = 1.0 - values["mishap_before_safe"][region]
        return Figures(
            controller=describe(self.cell, config),
            productivity=float(values["productivity"][s0]),
            risk=float(sum(scaling[name] * value for name, value in risk_factors.items())),
            risk_factors=risk_factors,
            nuisance=float(values["nuisance"][s0]),
            disruption=float(values["disruption"][s0]),
            effort=float(values["effort"][s0]),
            p_finish=float(values["p_finish"][s0]),
            mishap_freedom=_aggregate(freedom),
            p_early_deadlock=float(values["early_deadlock"][s0]),
            hazard_states=int(region.sum()),
            states=int(part.sum()),
            transitions=int(rows[part].sum()),
        )
