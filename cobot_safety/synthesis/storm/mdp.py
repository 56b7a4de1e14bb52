"""Storm on an MDP whose controller is a nondeterministic choice (the paper's MDP setting, Table 4).

The increments of Table 4 leave the mitigation and resumption options to
the MDP's scheduler, so their figures come from Storm's engines rather than
from enumerating decision constants:

* the size and the F-unsafe region Xi (the states labelled ANYREC and not
  MISHAP) of the built model;
* mishap freedom over Xi, ``Pmin [!"ACCIDENT" W "SAFE"]``.  Storm has no W,
  and a disjunction of paths is not PCTL, so it is computed through the
  identity ``Pmin [a W b] = 1 - Pmax [!b U (!a & !b)]``;
* ``Pmin`` and ``Pmax`` of finishing the cycle;
* the Pareto curve of a two-objective query, from Storm's multi-objective
  engine (its under-approximation's vertices, the non-dominated ones);
* a policy for one point of a curve.  Storm produces no scheduler for a
  numerical multi-objective query, so the policy is lexicographic: keep the
  choices that are optimal for the second objective (the probability of
  finishing in queries (a) and (b)), then let Storm maximise the first on
  that sub-MDP with a scheduler.  Its point is the curve's end where the
  second objective is best; the policy's own figures are computed on the
  model it induces, not assumed.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np
import stormpy
from stormpy.developer.storage import BitVector

from cobot_safety.model import names
from cobot_safety.synthesis.storm.engine import StormError, builder_options, model_file, states_with

ACCIDENT_FREE = f'Pmax=? [ !"{names.SAFE}" U ("{names.ACCIDENT}" & !"{names.SAFE}") ]'  # 1 - this = Pmin [!"ACCIDENT" W "SAFE"]
FINISH = '"hFINAL_CUSTOM"'
QUERIES = {  # the three optimisation queries of Table 4 (the authors' run script)
    "a": f'multi(R{{"{names.POTENTIAL}"}}max=? [ C ], Pmax=? [ F {FINISH} ])',
    "b": f'multi(R{{"{names.PROD}"}}max=? [ C ], Pmax=? [ F {FINISH} ])',
    "c": f'multi(R{{"{names.EFFORT}"}}max=? [ C ], R{{"{names.NUISANCE}"}}max=? [ C ])',
}
EPS = 1e-9  # a choice is optimal when its value is within this of the state's
PRECISION = 1e-4  # Storm's default precision of multi-objective queries (relative)


@dataclass(frozen=True)
class Spread:
    min: float
    mean: float
    max: float


@dataclass(frozen=True)
class ModelFigures:
    states: int
    transitions: int
    unsafe_region: int  # |Xi|: reachable states labelled ANYREC and not MISHAP
    mishap_freedom: Spread | None  # over Xi; None when Xi is empty
    finish_min: float
    finish_max: float


@dataclass(frozen=True)
class Synthesised:
    query: str
    pareto: tuple[tuple[float, float], ...]  # non-dominated points, by the first objective
    point: tuple[float, float]  # the point the policy was extracted for
    achieved: tuple[float, float]  # what the policy gives, computed on its induced model
    figures: ModelFigures  # of the model the policy induces


@dataclass
class Mdp:
    """A built MDP with its program, and its transition matrix as arrays (read once: stormpy has no bulk export)."""

    program: object
    model: object
    _entries: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None = None

    @property
    def entries(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Each entry's row, column and probability, and each row's state."""
        if self._entries is None:
            matrix = self.model.transition_matrix  # type: ignore[attr-defined]
            rows, cols, probs = [], [], []
            for row in range(matrix.nr_rows):
                for entry in matrix.get_row(row):
                    rows.append(row)
                    cols.append(entry.column)
                    probs.append(entry.value)
            starts = [matrix.get_row_group_start(s) for s in range(self.model.nr_states)] + [matrix.nr_rows]  # type: ignore[attr-defined]
            state_of_row = np.repeat(np.arange(self.model.nr_states), np.diff(starts))  # type: ignore[attr-defined]
            self._entries = (np.array(rows, dtype=np.int64), np.array(cols, dtype=np.int64), np.array(probs), state_of_row)
        return self._entries


def build_file(path: str) -> Mdp:
    """Parse and build a PRISM MDP with every label and reward model."""
    try:
        program = stormpy.parse_prism_program(str(path))
        model = stormpy.build_model(program, options=builder_options(state_valuations=False, choice_labels=True))
    except RuntimeError as exc:
        raise StormError(f"{path}: Storm could not build the model: {exc}") from None
    return Mdp(program, model)


def build_text(text: str) -> Mdp:
    """Build PRISM MDP text, through a temporary file."""
    with model_file(text) as path:
        return build_file(path)


def storm_readable(text: str) -> str:
    """PRISM reads ``!x=v`` as ``!(x=v)``; Storm's parser rejects it.  (YAP writes it.)"""
    return re.sub(r"!(\w+)\s*=\s*(\w+)", r"!(\1=\2)", text)


def _values(mdp: Mdp, model: object, formula: str, scheduler: bool = False) -> tuple[np.ndarray, object]:
    prop = stormpy.parse_properties(formula, mdp.program)[0]
    try:
        result = stormpy.model_checking(model, prop, only_initial_states=False, extract_scheduler=scheduler)
    except RuntimeError as exc:
        raise StormError(f"Storm could not check {formula}: {exc}") from None
    return np.asarray(result.get_value_vector(), dtype=float), (result.get_scheduler() if scheduler else None)


def figures(mdp: Mdp, model: object | None = None) -> ModelFigures:
    """Size, |Xi|, mishap freedom over Xi and the finishing probabilities of ``model`` (default: the MDP)."""
    model = mdp.model if model is None else model
    region = states_with(model, names.ANY_DETECTION) & ~states_with(model, names.MISHAP)
    freedom = 1.0 - _values(mdp, model, ACCIDENT_FREE)[0][region]
    spread = Spread(float(freedom.min()), float(freedom.mean()), float(freedom.max())) if region.any() else None
    init = int(next(iter(model.initial_states)))  # type: ignore[attr-defined]
    lo = _values(mdp, model, f"Pmin=? [ F {FINISH} ]")[0][init]
    hi = _values(mdp, model, f"Pmax=? [ F {FINISH} ]")[0][init]
    return ModelFigures(model.nr_states, model.nr_transitions, int(region.sum()), spread,  # type: ignore[attr-defined]
                        float(lo), float(hi))


def pareto(mdp: Mdp, query: str) -> tuple[tuple[float, float], ...]:
    """The non-dominated vertices of Storm's under-approximation of the achievable points."""
    prop = stormpy.parse_properties(query, mdp.program)[0]
    try:
        result = stormpy.model_checking(mdp.model, prop)
    except RuntimeError as exc:
        raise StormError(f"Storm could not check {query}: {exc}") from None
    if not result.is_pareto_curve_check_result():
        raise ValueError(f"expected a query multi(A, B) with two objectives to optimise, found {query!r}")
    points = sorted({(float(v[0]), float(v[1])) for v in result.get_under_approximation().vertices})
    front: list[tuple[float, float]] = []
    for p in points:  # drop what another point dominates, up to Storm's precision
        if not any(_dominates(q, p) for q in points if q != p) and not any(_close(p, q) for q in front):
            front.append(p)
    return tuple(front)


def _close(p: tuple[float, float], q: tuple[float, float]) -> bool:
    return all(abs(a - b) <= PRECISION * max(1.0, abs(a), abs(b)) for a, b in zip(p, q, strict=True))


def _dominates(q: tuple[float, float], p: tuple[float, float]) -> bool:
    """q is at least p in both objectives (up to the precision) and better in one."""
    tol = [PRECISION * max(1.0, abs(a), abs(b)) for a, b in zip(p, q, strict=True)]
    at_least = all(b >= a - t for a, b, t in zip(p, q, tol, strict=True))
    better = any(b > a + t for a, b, t in zip(p, q, tol, strict=True))
    return at_least and better


def _objectives(query: str) -> tuple[str, str]:
    """The two single-objective formulas of a ``multi(A, B)`` query."""
    inner = query.strip()
    if not (inner.startswith("multi(") and inner.endswith(")")):
        raise ValueError(f"expected a query multi(A, B), found {query!r}")
    body = inner[len("multi("):-1]
    depth = 0
    for i, ch in enumerate(body):
        depth += ch in "[("
        depth -= ch in "])"
        if ch == "," and depth == 0:
            return body[:i].strip(), body[i + 1:].strip()
    raise ValueError(f"expected two objectives in {query!r}")


def _optimal_rows(mdp: Mdp, current: np.ndarray, values: np.ndarray, rewards: np.ndarray | None) -> BitVector:
    """Of the original rows ``current``, those whose one-step value equals their state's optimum."""
    rows, cols, probs, state_of_row = mdp.entries
    value = np.bincount(rows, weights=probs * values[cols], minlength=len(state_of_row))
    if rewards is not None:
        value = value + rewards
    target = values[state_of_row]
    optimal = value >= target - EPS * np.maximum(1.0, np.abs(target))
    keep = BitVector(len(state_of_row), False)
    for row in current[optimal[current]]:
        keep.set(int(row), True)
    return keep


def _row_rewards(mdp: Mdp, formula: str) -> np.ndarray | None:
    """The reward of every original row for the reward model a formula names (state rewards included)."""
    match = re.match(r'R\{"(\w+)"\}', formula)
    if not match:
        return None
    reward = mdp.model.get_reward_model(match.group(1))  # type: ignore[attr-defined]
    state_of_row = mdp.entries[3]
    out = np.zeros(len(state_of_row))
    if reward.has_state_action_rewards:
        out += np.asarray(reward.state_action_rewards, dtype=float)
    if reward.has_state_rewards:
        out += np.asarray(reward.state_rewards, dtype=float)[state_of_row]
    return out


def _subsystem(model: object, rows: BitVector, reachable_only: bool) -> tuple[object, list[int]]:
    options = stormpy.developer.SubsystemBuilderOptions()
    options.build_action_mapping = True
    options.fix_deadlocks = True
    states = BitVector(model.nr_states, True)  # type: ignore[attr-defined]
    built = stormpy.developer.build_subsystem(model, states, rows, not reachable_only, options)
    return built.model, list(built.new_to_old_action_index_mapping)


def synthesise(mdp: Mdp, query: str) -> Synthesised:
    """The Pareto curve of ``query`` and a lexicographic policy for its end where the second objective is best.

    Storm gives no scheduler for a maximal total reward where the model has
    end components, so the policy is built in three restrictions, each
    computed by Storm: the choices optimal for the second objective; among
    them, the choices whose one-step value keeps the first objective's
    optimum; and among those, Storm's scheduler for reaching, with maximal
    probability, the states where no more of the first objective can be
    earned.  What the policy achieves is then checked on the model it induces.
    """
    first, second = _objectives(query)
    front = pareto(mdp, query)
    model = mdp.model
    rows = np.arange(len(mdp.entries[3]))  # the original row of each row of ``model``
    for formula in (second, first):  # the sub-models keep every state, so state indices stay the same
        values, _ = _values(mdp, model, formula)
        kept = _optimal_rows(mdp, rows, values, _row_rewards(mdp, formula))
        model, to_old = _subsystem(mdp.model, kept, reachable_only=False)
        rows = np.asarray(to_old, dtype=np.int64)
    done = values <= EPS * max(1.0, float(np.abs(values).max(initial=0.0)))
    label = "cobot_no_more_reward"
    model.labeling.add_label(label)  # type: ignore[attr-defined]
    for state in np.flatnonzero(done):
        model.labeling.add_label_to_state(label, int(state))  # type: ignore[attr-defined]
    prop = stormpy.parse_property(f'Pmax=? [ F "{label}" ]')
    result = stormpy.model_checking(model, prop, only_initial_states=False, extract_scheduler=True)
    scheduler = result.get_scheduler()
    matrix = model.transition_matrix  # type: ignore[attr-defined]
    chosen = BitVector(mdp.model.transition_matrix.nr_rows, False)  # type: ignore[attr-defined]
    for state in range(model.nr_states):  # type: ignore[attr-defined]
        row = matrix.get_row_group_start(state) + scheduler.get_choice(state).get_deterministic_choice()
        chosen.set(rows[row], True)
    induced, _ = _subsystem(mdp.model, chosen, reachable_only=True)
    init = int(next(iter(induced.initial_states)))
    achieved = tuple(float(_values(mdp, induced, f)[0][init]) for f in (first, second))
    point = max(front, key=lambda p: (p[1], p[0])) if front else achieved
    return Synthesised(query, front, point, (achieved[0], achieved[1]), figures(mdp, induced))
