"""The verifier's signals, built message by message: the change points of every signal a property names.

The trace's variables come from the verifier's own TraceFeed (one home for what
a message means); the signals follow the rules of cobot_safety.verify.signals:
a definition is re-evaluated where a variable it reads changes, a request is a
pulse, a sensor is alive while it reported within the bound.  Values of one
instant may still change while the stream is at that instant (a later message
of the same log time), so recent points stay open until ``settle`` closes
them; only then do properties see them.
"""

from __future__ import annotations

from typing import Any

from cobot_safety.model import expr as ex
from cobot_safety.model.cell import Cell
from cobot_safety.verify.signals import (
    HLOC,
    PULSE,
    Definition,
    alive_names,
    constants,
    definitions,
    judged_from_first_report,
    request_names,
)
from cobot_safety.verify.trace import TraceFeed, trace_variables

Point = tuple[float, bool]
OPEN = 2e-9  # a point this close below the stream's time may still come (a sensor's silence, found late)


class AtomLine:
    """One signal's change points: closed ones are handed on, open ones may still be rewritten."""

    def __init__(self, value: bool) -> None:
        self.closed_value = value
        self.open: list[Point] = [(0.0, value)]
        self.count = 1  # change points so far (the verifier's change point count)

    def value(self) -> bool:
        return self.open[-1][1] if self.open else self.closed_value

    def rewrite(self, points: list[Point]) -> None:
        """Replace the open points from the first of ``points`` on."""
        if not points:
            return
        if points[0][0] == 0.0 and self.open and self.open[0][0] == 0.0 and self.count == 1:
            self.open = [(0.0, points[0][1])]  # a value at the start replaces the initial one
            self.closed_value = points[0][1]
            points = points[1:]
            if not points:
                return
        first = points[0][0]
        kept = [p for p in self.open if p[0] < first]
        self.count -= len(self.open) - len(kept)
        self.open = kept
        for t, v in points:
            if v != self.value():
                self.open.append((t, v))
                self.count += 1

    def close(self, before: float) -> list[Point]:
        i = 0
        while i < len(self.open) and self.open[i][0] < before:
            i += 1
        done, self.open = self.open[:i], self.open[i:]
        if done:
            self.closed_value = done[-1][1]
        return done


class OnlineSignals:
    """Feeds messages; every signal in ``used`` gets its change points in an AtomLine."""

    def __init__(self, cell: Cell, topics: Any, bindings: dict, controller: str, extra: dict[str, ex.Expr],
                 alive_within: float, used: set[str]) -> None:
        self.feed = TraceFeed(cell, topics, bindings, controller, keep=False, listener=self._variable,
                              person_listener=self._person, report_listener=self._report)
        self.alive_within = alive_within
        self.env: dict[str, Any] = constants(cell)
        self.defs: dict[str, Definition] = {n: d for n, d in definitions(cell, extra).items() if n in used}
        self.alive = {n: s for n, s in alive_names(cell).items() if n in used}
        self.requests = {n: v for n, v in request_names(cell).items() if n in used}
        variables = trace_variables(cell, bindings)
        self.reads: dict[str, set[str]] = {n: self._needs(cell, d, variables) for n, d in self.defs.items()}
        self.readers: dict[str, list[str]] = {}
        for name, needs in self.reads.items():
            for var in needs:
                self.readers.setdefault(var, []).append(name)
        self.recent: dict[str, list[tuple[float, int]]] = {v: [(0.0, vals[-1][1])] for v, vals in self.feed.rec.values.items()}
        self.persons: dict[str, list[tuple[float, int]]] = {}  # person -> recent regions
        # a watched node judged from its first report has none yet (None); a sensor has the bound from 0
        self.last_report: dict[str, float | None] = {
            s: None if judged_from_first_report(s) else 0.0 for s in self.alive.values()}
        self.lines: dict[str, AtomLine] = {}
        for name in self.defs:
            self.lines[name] = AtomLine(self._value(name, 0.0))
        for name in self.alive:
            self.lines[name] = AtomLine(True)
        for name in self.requests:
            self.lines[name] = AtomLine(False)
        self.open_lines = set(self.lines)  # the lines with open points: only these are closed by settle
        self.open_history: set[str] = set()  # the variables with recent points to forget

    def _needs(self, cell: Cell, d: Definition, variables: set[str]) -> set[str]:
        """As Signals.needs: the variables a definition reads, the risk model's predicates expanded."""
        seen, todo, out = set(), list(ex.names(d.tree)), set()
        while todo:
            n = todo.pop()
            if n in seen:
                continue
            seen.add(n)
            predicate = cell.risk.predicates.get(n)
            if predicate is not None:
                todo.extend(predicate.names)
            elif n not in self.env or n in variables or n == HLOC:
                out.add(n)
        return out - {HLOC}

    # -- the feed's listeners ----------------------------------------------------------------------
    def _rewrite(self, name: str, points: list[Point]) -> None:
        self.lines[name].rewrite(points)
        self.open_lines.add(name)

    def _variable(self, var: str, t: float, value: int) -> None:
        self.recent.setdefault(var, []).append((t, value))
        self.open_history.add(var)
        for name, v in self.requests.items():
            if v == var:
                self._rewrite(name, [(t, True), (t + PULSE, False)])
        for name in self.readers.get(var, ()):
            self._reevaluate(name, t)

    def _person(self, who: str, t: float, region: int) -> None:
        self.persons.setdefault(who, []).append((t, region))
        for name, d in self.defs.items():
            if d.per_person:
                self._reevaluate(name, t)

    def _report(self, sensor: str, t: float) -> None:
        for name, s in self.alive.items():
            if s == sensor:
                self._rewrite(name, [(t, True)])
                self.last_report[sensor] = t

    # -- definitions -------------------------------------------------------------------------------
    def _reevaluate(self, name: str, t: float) -> None:
        """Evaluate from ``t`` on at every recent time of what it reads (a value of an earlier instant came late)."""
        d = self.defs[name]
        times = {t} | {p for v in self.reads[name] for p, _ in self.recent.get(v, ()) if p > t}
        if d.per_person:
            times |= {p for line in self.persons.values() for p, _ in line if p > t}
        self._evaluate(name, sorted(times))

    def _evaluate(self, name: str, times: list[float]) -> None:
        self._rewrite(name, [(t, self._value(name, t)) for t in times])

    def _value(self, name: str, t: float) -> bool:
        d = self.defs[name]
        env = dict(self.env)
        for v in self.reads[name]:
            env[v] = _held(self.recent[v], t)
        if not d.per_person:
            return bool(ex.evaluate(d.tree, env))
        for line in self.persons.values():  # everyone seen so far, from their first region on
            env[HLOC] = _held(line, t)
            if ex.evaluate(d.tree, env):
                return True
        return False

    # -- time ----------------------------------------------------------------------------------------
    def advance(self, now: float) -> None:
        """The stream reached ``now``: a sensor silent for longer than the bound is not alive from its bound on."""
        for name, sensor in self.alive.items():
            last = self.last_report[sensor]
            if last is not None and self.lines[name].value() and now - last > self.alive_within + 1e-9:
                self._rewrite(name, [(last + self.alive_within, False)])

    def settle(self, now: float) -> dict[str, list[Point]]:
        """Close every point before ``now`` (minus OPEN) and return them per signal; forget old history."""
        before = now - OPEN
        for var in self.open_history:
            history = self.recent[var]
            while len(history) > 1 and history[1][0] < before:
                del history[0]
        self.open_history = {v for v in self.open_history if len(self.recent[v]) > 1}
        for history in self.persons.values():
            while len(history) > 1 and history[1][0] < before:
                del history[0]
        out = {}
        for name in self.open_lines:
            done = self.lines[name].close(before)
            if done:
                out[name] = done
        self.open_lines = {n for n in self.open_lines if self.lines[n].open}
        return out

    def message(self, topic: str, t: float, msg: Any) -> None:
        self.feed.message(topic, t, msg)


def _held(line: list[tuple[float, int]], t: float) -> int:
    value = line[0][1]
    for p, v in line:
        if p > t:
            break
        value = v
    return value

