"""Extract the controller part of an optimal policy as a policy table (paper Sec. 6.1).

The chosen configuration's model is built in the MDP setting and Storm
computes an optimal memoryless scheduler for a safety objective (by default
the mishap freedom of Formula 3: minimise the probability of a mishap before
the cell is safe again).  In every reachable state where the controller has
its turn, the table records what the scheduler's controller does.  Where
several controller actions are optimal, the one generated first wins, so that
equal situations get equal decisions; of the actions optimal in every state
the controller cannot tell apart, so that a hidden difference between them
(where a second person stands) does not make two optimal choices look like a
conflict.  For a minimised objective an action that is optimal in every state
it is taken in keeps the scheduler optimal.

The table must be a function of what the controller observes: its monitored
variables and its risk state.  Two reachable states that look the same to the
controller but need different decisions make the controller unimplementable
as specified; that is an error naming both states.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np

from cobot_safety import __version__ as tool_version
from cobot_safety.controller.table import PolicyTable, TableEntry
from cobot_safety.model import names
from cobot_safety.model.cell import TOKEN_VARIABLE, TURN_VARIABLE, Cell
from cobot_safety.synthesis.generation.design_space import describe
from cobot_safety.synthesis.generation.generator import Configuration, GeneratedModel, Generator
from cobot_safety.synthesis.storm.engine import Built, build, check_all, parse_properties

OBJECTIVES = {
    "mishap": (f'Pmin=? [ !"{names.SAFE}" U "{names.MISHAP}" ]', "min", "minimise the probability of a mishap before the cell is safe (Formula 3)"),
    "finish": (f'Pmax=? [ F "{names.TASKS_DONE}" ]', "max", "maximise the probability of finishing the cycle"),
}
TOLERANCE = 1e-9
Option = tuple[int, str, list[tuple[int, float]], float]  # row, action, successors, regret (distance to the optimum)


class PolicyConflict(RuntimeError):
    """Two states the controller cannot tell apart need different decisions."""


@dataclass
class Extraction:
    table: PolicyTable
    model: GeneratedModel
    built: Built
    state_of_entry: dict[tuple[int, ...], int]  # table key -> a model state it came from
    choice_of_state: dict[int, int]  # controller state -> chosen choice (row)


def encodings(cell: Cell) -> dict[str, list[str]]:
    """Value names of every variable the controller sees."""
    return {name: list(values) for name, values in cell.variable_values().items()}


def extract(cell: Cell, config: Configuration, constants: Mapping[str, float | int], objective: str = "mishap",
            figures: Mapping[str, object] | None = None) -> Extraction:
    if not config.enabled:
        raise ValueError("there is no controller to extract: the configuration is 'none'")
    formula, direction, meaning = OBJECTIVES[objective]
    model = Generator(cell).generate("mdp", constants, configuration=config)
    built = build(model, choice_labels=True)
    value = check_all(built, parse_properties(built, [formula]))[0]

    monitored = list(cell.risk.interface.monitored)
    phases = [f.phase for f in cell.factors]
    controlled = set(cell.risk.interface.controlled)
    observed = [*monitored, *phases]
    allowed_changes = controlled | set(phases) | {TURN_VARIABLE, TOKEN_VARIABLE}
    all_vars = sorted(cell.state_variables())
    vals = {name: built.variable(name) for name in all_vars}
    turn = vals[TURN_VARIABLE]
    matrix = built.model.transition_matrix  # type: ignore[attr-defined]
    labeling = built.model.choice_labeling  # type: ignore[attr-defined]
    order = {action: rank for rank, action in enumerate(model.actions)}
    at_turn = np.flatnonzero((turn == 0) & ~built.states_with(names.CYCLE_OVER))

    table = PolicyTable(tuple(monitored), tuple(phases), tuple(cell.risk.interface.controlled), encodings(cell), {}, {})
    optimal_of: dict[int, list[Option]] = {}  # per state: its controller options with their regret
    states_of: dict[tuple[int, ...], list[int]] = {}
    for state in at_turn:
        state = int(state)
        options = []
        for row in range(matrix.get_row_group_start(state), matrix.get_row_group_end(state)):
            labels = labeling.get_labels_of_choice(row)
            action = next(iter(labels)) if labels else ""
            if action not in model.controller_actions:
                continue
            entries = [(e.column, e.value) for e in matrix.get_row(row)]
            q = sum(p * value[succ] for succ, p in entries)
            options.append((row, action, entries, q))
        if not options:
            continue  # no controller action here (e.g. a deadlock); nothing to deploy
        best = min(o[3] for o in options) if direction == "min" else max(o[3] for o in options)
        ranked = [(row, action, entries, abs(q - best)) for row, action, entries, q in options]
        optimal_of[state] = sorted(ranked, key=lambda o: order.get(o[1], len(order)))
        states_of.setdefault(tuple(int(vals[n][state]) for n in observed), []).append(state)

    origin: dict[tuple[int, ...], int] = {}
    chosen: dict[int, int] = {}
    worst = 0.0
    for key, states in states_of.items():
        common, regret = _common_action([optimal_of[s] for s in states], order)
        worst = max(worst, regret)
        for state in states:
            row, action, entries, _ = next(o for o in optimal_of[state] if o[1] == common) if common else optimal_of[state][0]
            if len(entries) != 1:
                raise RuntimeError(f"controller action {action} in state {_describe(vals, state)} is not deterministic")
            succ = entries[0][0]
            changed = {n: int(vals[n][succ]) for n in all_vars if vals[n][succ] != vals[n][state]}
            illegal = set(changed) - allowed_changes
            if illegal:
                raise PolicyConflict(
                    f"controller action {action} changes {', '.join(sorted(illegal))}, which the interface does not let it control "
                    f"(state {_describe(vals, state)})"
                )
            decision = TableEntry(
                action,
                tuple((n, changed[n]) for n in cell.risk.interface.controlled if n in changed),
                tuple((n, changed[n]) for n in phases if n in changed),
                ends_turn=int(vals[TURN_VARIABLE][succ]) != 0,
            )
            if key in table.entries and table.entries[key] != decision:
                other = origin[key]
                raise PolicyConflict(
                    "the controller cannot tell two states apart that need different decisions:\n"
                    f"  state {_describe(vals, other)} -> {table.entries[key].action}\n"
                    f"  state {_describe(vals, state)} -> {action}\n"
                    f"  both observe {dict(zip(observed, key, strict=True))}"
                )
            table.entries[key] = decision
            origin.setdefault(key, state)
            chosen[state] = row

    table.meta = {
        "tool": f"cobot_safety {tool_version}",
        "model": {"name": cell.risk.name, "sha256": model.sha256, "setting": "mdp", "states": built.nr_states,
                  "risk_model": _file_record(cell.risk.file), "process_model": _file_record(cell.process.file)},
        "configuration": describe(cell, config),
        "constants": dict(constants),
        "scheduler": {"objective": objective, "property": formula, "meaning": meaning,
                      "value_at_initial_state": float(value[int(built.model.initial_states[0])]),  # type: ignore[attr-defined]
                      **({"max_regret": worst} if worst > 0 else {})},
        "verified": dict(figures or {}),
    }
    return Extraction(table, model, built, origin, chosen)


def _common_action(options: list[list[Option]], order: Mapping[str, int]) -> tuple[str | None, float]:
    """The action to take in states that look alike, and its regret: of the actions every one of
    them offers, the one furthest from optimal by the least (the largest difference to the
    state's optimal value, regrets within the tolerance counting as none), the first generated
    among equals.  Where each state's first optimal action is the same, that is the one, with no
    regret.  (None, 0) when no action is offered in every state: the states then conflict."""
    offered = set.intersection(*({o[1] for o in state} for state in options))
    if not offered:
        return None, 0.0
    regret = {a: max(next(o[3] for o in state if o[1] == a) for state in options) for a in offered}
    rank = {a: (r if r > TOLERANCE else 0.0, order.get(a, len(order))) for a, r in regret.items()}
    best = min(offered, key=lambda a: rank[a])
    return best, rank[best][0]


def _file_record(path: str) -> dict[str, str]:
    """A model file by name and content hash: where it lay on the machine that made the table is no one's business."""
    import hashlib
    from pathlib import Path

    return {"file": Path(path).name, "sha256": hashlib.sha256(Path(path).read_bytes()).hexdigest()}


def _describe(vals: Mapping[str, np.ndarray], state: int) -> str:
    return "{" + ", ".join(f"{n}={int(v[state])}" for n, v in sorted(vals.items())) + "}"
