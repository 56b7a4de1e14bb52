"""What the model says can happen under a controller: the reachable value combinations (Storm).

The controller of a policy table is the configuration and the constants it
records.  Its model is built in the MDP setting, and the states reachable
under the table's own scheduler (the controller's chosen decision where it
has its turn, every choice and outcome elsewhere) give, projected onto a few
variables, the combinations a campaign can hope to see.  Paths end at a
mishap, which is left out: what only a mishap leads to is not a situation a
passing test can show, and a test that shows a mishap fails.  They end at
the end of the cycle too (FINAL), which is kept: the twin's run stops there,
so what the model does after it (everything switched off) no run shows.  A
combination the model cannot reach is not counted as missed.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from pathlib import Path

import numpy as np

from cobot_safety.model.cell import Cell
from cobot_safety.model.risk import PHASES

MISHAP = "mis"


def controller_states(cell: Cell, table_file: Path) -> tuple[dict[str, np.ndarray], np.ndarray]:
    """Every state variable's value per model state, and which states the table's controller reaches."""
    import json

    from cobot_safety.synthesis.generation.design_space import parse_controller
    from cobot_safety.synthesis.search.policy import extract

    data = json.loads(Path(table_file).read_text())
    described = data.get("configuration") or {}
    config = parse_controller(cell, ",".join(f"{k}={v}" for k, v in described.items()) or "none")
    extraction = extract(cell, config, data.get("constants", {}))
    built = extraction.built
    values = {name: built.variable(name) for name in sorted(cell.state_variables())}
    mishap = np.zeros(built.nr_states, dtype=bool)
    for f in cell.factors:
        mishap |= values[f.phase] == PHASES.index(MISHAP)
    return values, _reachable(built.model, extraction.choice_of_state, mishap, built.states_with("FINAL"))


def _reachable(model: object, chosen: dict[int, int], mishap: np.ndarray, final: np.ndarray) -> np.ndarray:
    """From the initial states, following only the chosen row where there is one, never into a mishap
    and never on from the end of the cycle."""
    matrix = model.transition_matrix  # type: ignore[attr-defined]
    seen = mishap.copy()  # never entered
    todo = [int(s) for s in model.initial_states]  # type: ignore[attr-defined]
    seen[todo] = True
    while todo:
        state = todo.pop()
        if final[state]:
            continue
        rows = [chosen[state]] if state in chosen else range(matrix.get_row_group_start(state),
                                                             matrix.get_row_group_end(state))
        for row in rows:
            for entry in matrix.get_row(row):
                if entry.value > 0 and not seen[entry.column]:
                    seen[entry.column] = True
                    todo.append(entry.column)
    return seen & ~mishap


def combinations(values: dict[str, np.ndarray], reachable: np.ndarray, variables: Sequence[str]) -> set[tuple[int, ...]]:
    """The value tuples of ``variables`` over the reachable states."""
    columns = [values[v][reachable] for v in variables]
    return {tuple(int(x) for x in row) for row in zip(*columns, strict=True)}


def reachable_sets(cell: Cell, table_file: Path, groups: Iterable[Sequence[str]]) -> dict[tuple[str, ...], set[tuple[int, ...]]]:
    values, reachable = controller_states(cell, table_file)
    return {tuple(g): combinations(values, reachable, g) for g in groups}
