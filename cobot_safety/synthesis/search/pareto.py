"""Design-space search: Formula (6) with NSGA-II over the continuous parameters.

The discrete options are enumerated exhaustively.  Every configuration must
first meet the well-formedness constraints of Table 3 (phi_wf): the cycle can
finish, nothing deadlocks before its end (the hard constraint of Formula 6),
no initial state is final, and every factor can occur and is not inevitable.
The paper's synthesis only considers policies that fulfil phi_wf; a
configuration under which a factor can no longer occur (HS=stopped makes HC
undetectable, since HC is only detected in a permissive safety mode) has
handlers that nothing could ever exercise, in the model or in the twin.  The
constraints are qualitative, so they are checked once, at the centre of the
parameter ranges: inside the open ranges no branch probability reaches 0 or 1,
and the graph of the model does not change.  A configuration that violates
one is out, whatever its other figures.  EvoChecker relaxes constraints when
nothing satisfies them; this tool never does: if no configuration is
feasible, it says so.

For each feasible configuration, NSGA-II (pymoo) searches the open design
parameters (the alarm intensities) for the three objectives

* efficiency: R_prod / (R_disruption + R_effort), maximised (the outputs
  call it "productivity", as the paper's Formula 6 does; it is not R_prod),
* nuisance: R_nuisance, minimised,
* risk: sum of s_f * R_risk_f, minimised,

all accumulated over [0, T].  The model is built once per configuration with
the parameters left symbolic; each candidate is then an instantiation, not a
rebuild.  The union of all candidates gives the Pareto front.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Callable, Mapping, Sequence

import numpy as np
from pymoo.core.problem import Problem

from cobot_safety.model import names
from cobot_safety.model.cell import Cell
from cobot_safety.synthesis.generation.design_space import all_configurations, describe, label
from cobot_safety.synthesis.generation.generator import Configuration, Generator, Setting
from cobot_safety.synthesis.storm.check import Checker
from cobot_safety.synthesis.storm.engine import Instantiator, build, check_all, parse_properties
from cobot_safety.synthesis.storm.evaluate import property_suite


@dataclass(frozen=True)
class SearchSettings:
    population: int = 24
    generations: int = 12
    seed: int = 1
    max_risk: float | None = None
    max_nuisance: float | None = None


@dataclass
class Candidate:
    controller: dict[str, str]
    label: str
    parameters: dict[str, float]
    efficiency: float  # R_prod / (R_disruption + R_effort), the first objective of Formula (6)
    nuisance: float
    risk: float
    prod: float
    disruption: float
    effort: float
    risk_factors: dict[str, float]

    def objectives(self) -> np.ndarray:
        """As minimisation objectives."""
        return np.array([-self.efficiency, self.nuisance, self.risk])

    def to_json(self) -> dict[str, object]:
        """The candidate as the outputs write it: the efficiency under its documented key, "productivity"."""
        return {("productivity" if k == "efficiency" else k): v for k, v in asdict(self).items()}


@dataclass
class Infeasible:
    controller: dict[str, str]
    label: str
    reason: str


@dataclass
class SearchResult:
    setting: Setting
    constants: dict[str, float | int]
    settings: SearchSettings
    parameters: dict[str, tuple[float, float]]
    front: list[Candidate]
    candidates: int
    infeasible: list[Infeasible]
    chosen: Candidate | None
    choice_rule: str


class _ConfigurationModel:
    """One configuration's parametric model, evaluated at many parameter points."""

    def __init__(self, cell: Cell, generator: Generator, setting: Setting, constants: Mapping[str, float | int],
                 config: Configuration) -> None:
        self.cell, self.config = cell, config
        model = generator.generate(setting, constants, configuration=config, open_parameters=True)
        self.built = build(model, parametric=True)
        suite = property_suite(cell, setting)
        self.names = ["productivity", "disruption", "effort", "nuisance", "early_deadlock", *(names.risk(f.name) for f in cell.factors)]
        self.properties = parse_properties(self.built, [suite[n] for n in self.names])
        self.instantiator = Instantiator(self.built) if self.built.model.collect_all_parameters() else None  # type: ignore[attr-defined]
        self.initial = int(self.built.model.initial_states[0])  # type: ignore[attr-defined]

    def values(self, point: Mapping[str, float]) -> dict[str, float]:
        model = self.instantiator.instantiate(point) if self.instantiator else None
        if model is None:
            raise ValueError("the model has no open parameters to search")
        vectors = check_all(self.built, self.properties, model=model)
        return {n: float(v[self.initial]) for n, v in zip(self.names, vectors, strict=True)}


def _candidate(cell: Cell, config: Configuration, point: Mapping[str, float], v: Mapping[str, float]) -> Candidate:
    scaling = cell.risk.rewards.risk_scaling
    factors = {f.name: v[names.risk(f.name)] for f in cell.factors}
    cost = v["disruption"] + v["effort"]
    ratio = v["productivity"] / cost if cost > 0 else math.inf
    return Candidate(
        controller=describe(cell, config) or {}, label=label(cell, config), parameters=dict(point),
        efficiency=ratio, nuisance=v["nuisance"], risk=sum(scaling[k] * x for k, x in factors.items()),
        prod=v["productivity"], disruption=v["disruption"], effort=v["effort"], risk_factors=factors,
    )


def non_dominated(candidates: Sequence[Candidate]) -> list[Candidate]:
    """The Pareto-optimal candidates (minimising the objectives, efficiency negated)."""
    if not candidates:
        return []
    from pymoo.util.nds.non_dominated_sorting import NonDominatedSorting

    front = NonDominatedSorting().do(np.array([c.objectives() for c in candidates]), only_non_dominated_front=True)
    return [candidates[i] for i in sorted(front)]


def choose(front: Sequence[Candidate]) -> Candidate | None:
    """The knee of the front: the candidate closest to the ideal point after scaling each objective to [0, 1]."""
    if not front:
        return None
    objs = np.array([c.objectives() for c in front])
    low, high = objs.min(axis=0), objs.max(axis=0)
    span = np.where(high > low, high - low, 1.0)
    distance = np.linalg.norm((objs - low) / span, axis=1)
    return front[int(np.argmin(distance))]


# Decimal places of a searched design parameter.  NSGA-II's variation operators call numpy's
# transcendental functions, whose last bits differ between CPUs (SIMD kernels), so the raw points
# differ in the 16th digit from machine to machine; evaluated on a grid of 1e-12, the search and
# the shipped controller it chooses come out the same everywhere.
PARAMETER_DIGITS = 12


class _Formula6Problem(Problem):
    """Formula (6) for one configuration as a pymoo problem; remembers every candidate it evaluates."""

    def __init__(self, cell: Cell, config: Configuration, model: _ConfigurationModel, params: list[str],
                 lows: np.ndarray, highs: np.ndarray, settings: SearchSettings, found: list[Candidate]) -> None:
        self.cell, self.config, self.model, self.names, self.settings, self.found = cell, config, model, params, settings, found
        n_constr = int(settings.max_risk is not None) + int(settings.max_nuisance is not None)
        super().__init__(n_var=len(params), n_obj=3, n_ieq_constr=n_constr, xl=lows, xu=highs)

    def _evaluate(self, x: np.ndarray, out: dict, *args: object, **kwargs: object) -> None:
        objs, constr = [], []
        for row in x:
            point = {n: round(float(v), PARAMETER_DIGITS) for n, v in zip(self.names, row, strict=True)}
            cand = _candidate(self.cell, self.config, point, self.model.values(point))
            self.found.append(cand)
            objs.append(cand.objectives())
            g = []
            if self.settings.max_risk is not None:
                g.append(cand.risk - self.settings.max_risk)
            if self.settings.max_nuisance is not None:
                g.append(cand.nuisance - self.settings.max_nuisance)
            constr.append(g)
        out["F"] = np.array(objs)
        if self.n_ieq_constr:
            out["G"] = np.array(constr)


def well_formedness_violations(cell: Cell, setting: Setting, constants: Mapping[str, float | int],
                               configs: Sequence[Configuration]) -> dict[tuple[int, ...], list[str]]:
    """For every configuration, the well-formedness requirements of Table 3 it violates, as
    'text (property = value)'; empty when it meets them all."""
    reports = Checker(cell, setting, constants).check(configs)
    result: dict[tuple[int, ...], list[str]] = {}
    for config, report in zip(configs, reports, strict=True):
        result[config.key()] = [
            f"{r.requirement.text} ({r.requirement.paper}: {r.requirement.formula} = {r.value:.6g})"
            for r in report.results if r.requirement.group == "well-formedness" and not r.holds
        ]
    return result


HARD_CONSTRAINTS = [
    "the well-formedness constraints of Table 3: EF final; not EF(deadlock & !final) (Formula 6); "
    "no initial state is final; for every factor f: EF(f & !final) and not AF f",
]

CHOICE_RULE = "closest to the ideal point, each objective scaled to [0, 1] over the front"


def search(
    cell: Cell, setting: Setting, constants: Mapping[str, float | int], settings: SearchSettings,
    progress: Callable[[str], None] = lambda _: None,
) -> SearchResult:
    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.optimize import minimize

    open_params = {n: (p.low, p.high) for n, p in cell.process.parameters.items() if n not in constants}
    if not open_params:
        raise ValueError("every design parameter is fixed by --const; nothing to search")
    params = list(open_params)
    lows = np.array([open_params[n][0] for n in params])
    highs = np.array([open_params[n][1] for n in params])
    generator = Generator(cell)
    configs = all_configurations(cell, include_none=False)
    centre = {n: float(v) for n, v in zip(params, (lows + highs) / 2, strict=True)}
    progress(f"checking the well-formedness constraints (Table 3) of {len(configs)} configurations")
    violations = well_formedness_violations(cell, setting, {**constants, **centre}, configs)
    candidates: list[Candidate] = []
    infeasible: list[Infeasible] = []
    for index, config in enumerate(configs):
        if violations[config.key()]:
            infeasible.append(Infeasible(describe(cell, config) or {}, label(cell, config),
                                         "violates " + "; ".join(violations[config.key()])))
            continue
        progress(f"[{index + 1}/{len(configs)}] {label(cell, config)}")
        model = _ConfigurationModel(cell, generator, setting, constants, config)
        found: list[Candidate] = []
        problem = _Formula6Problem(cell, config, model, params, lows, highs, settings, found)
        minimize(problem, NSGA2(pop_size=settings.population), ("n_gen", settings.generations),
                 seed=settings.seed + index, verbose=False)
        feasible = [c for c in found if (settings.max_risk is None or c.risk <= settings.max_risk)
                    and (settings.max_nuisance is None or c.nuisance <= settings.max_nuisance)]
        if not feasible:
            infeasible.append(Infeasible(describe(cell, config) or {}, label(cell, config),
                                         "no searched parameter point meets the risk/nuisance bounds"))
        candidates.extend(feasible)
    front = non_dominated(candidates)
    return SearchResult(setting, dict(constants), settings, open_params, front, len(candidates), infeasible,
                        choose(front), CHOICE_RULE)
