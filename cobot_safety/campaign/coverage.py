"""Situation coverage: which value combinations the recorded signals show, against what the model reaches.

A combination counts when a trace shows it at some time, however briefly:
the twin passes through mit1 and mit2 within one controller turn, and the
robot through "in the cell" between two regions, as the model does.  Values
count only from a variable's first message on (before it, the trace holds
the model's initial value, which nobody reported).  The operator's location
``hloc`` is each person's true region, one person at a time: a pair with
``hloc`` is shown when anyone is there.

Phase coverage is every phase of every factor but the mishap phase: a
mishap is a failure, not a situation to cover.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

from cobot_safety.campaign.spec import PERSON_REGION, Campaign
from cobot_safety.model.cell import Cell
from cobot_safety.model.risk import PHASES
from cobot_safety.verify.trace import Trace

Combo = tuple[str, ...]  # variable names
Values = tuple[int, ...]
MISHAP = "mis"


def phase_combos(cell: Cell) -> list[Combo]:
    return [(f.phase,) for f in cell.factors]


def shown(trace: Trace, combo: Combo) -> set[Values]:
    """The value tuples of ``combo`` the trace shows."""
    persons = trace.persons if PERSON_REGION in combo else {"": []}
    out: set[Values] = set()
    for line in persons.values():
        timelines = [line if v == PERSON_REGION else _reported(trace, v) for v in combo]
        if any(not t for t in timelines):
            continue
        times = sorted({t for points in timelines for t, _ in points})
        start = max(points[0][0] for points in timelines)
        index = [0] * len(timelines)
        for t in times:
            for k, points in enumerate(timelines):
                while index[k] + 1 < len(points) and points[index[k] + 1][0] <= t:
                    index[k] += 1
            if t >= start:
                out.add(tuple(points[index[k]][1] for k, points in enumerate(timelines)))
    return out


def _reported(trace: Trace, var: str) -> list[tuple[float, int]]:
    """A variable's change points from its first message on."""
    if var not in trace.values or var not in trace.reported:
        return []
    first = trace.reported[var]
    points = trace.values[var]
    held = [p for p in points if p[0] <= first][-1]
    return [(first, held[1]), *[p for p in points if p[0] > first]]


@dataclass
class Cover:
    """One combination's reachable tuples and the tests that showed each."""

    combo: Combo
    reachable: set[Values]
    hits: dict[Values, list[int]] = field(default_factory=dict)  # value tuple -> tests that showed it

    @property
    def covered(self) -> set[Values]:
        return {v for v in self.hits if v in self.reachable}

    @property
    def missing(self) -> set[Values]:
        return self.reachable - self.covered

    @property
    def unexpected(self) -> set[Values]:
        """Shown by a test but not reachable in the model: the twin and the model disagree."""
        return set(self.hits) - self.reachable


@dataclass
class Coverage:
    situations: list[tuple[str, list[Cover]]]  # per group
    phases: list[Cover]

    @staticmethod
    def totals(covers: Iterable[Cover]) -> tuple[int, int]:
        covers = list(covers)
        return sum(len(c.covered) for c in covers), sum(len(c.reachable) for c in covers)

    def situation_totals(self) -> tuple[int, int]:
        unique = {c.combo: c for _, covers in self.situations for c in covers}
        return self.totals(unique.values())

    def phase_totals(self) -> tuple[int, int]:
        return self.totals(self.phases)


def measure(campaign: Campaign, cell: Cell, reachable: Mapping[Combo, set[Values]],
            shown_by_test: Mapping[int, Mapping[Combo, set[Values]]]) -> Coverage:
    """Combine what each test showed with what the model reaches."""
    mishap = PHASES.index(MISHAP)

    def cover(combo: Combo, drop_mishap: bool = False) -> Cover:
        reach = set(reachable[combo])
        if drop_mishap:
            reach = {v for v in reach if v[0] != mishap}
        c = Cover(combo, reach)
        for test in sorted(shown_by_test):
            for values in shown_by_test[test].get(combo, set()):
                c.hits.setdefault(values, []).append(test)
        return c

    groups = [(g.name, [cover(combo) for combo in g.combos]) for g in campaign.groups]
    return Coverage(groups, [cover(combo, drop_mishap=True) for combo in phase_combos(cell)])


def all_combos(campaign: Campaign, cell: Cell) -> list[Combo]:
    return list(dict.fromkeys([*campaign.combos(), *phase_combos(cell)]))


def names(cell: Cell, combo: Sequence[str], values: Values) -> tuple[str, ...]:
    """A value tuple in the model's value names (0/1 for plain variables)."""
    table = cell.variable_values()
    return tuple(table[v][x] if v in table else str(x) for v, x in zip(combo, values, strict=True))
