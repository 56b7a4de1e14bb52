"""One property, decided as the rows of its signals arrive: FAIL when decided, PASS when decided, else open.

A row is the value of every signal of the property at one of their change
points (the verifier's key times).  Each kind keeps only what is still open:

* BOUNDED: the rows of the last window.  A key is decided once rows up to
  ``key + horizon + 2 dt`` are closed (mtl's pivots reach ``dt`` past a
  window); then the window before it no longer matters.  The window is
  evaluated at each new row and when an open obligation comes due, never
  over the prefix: a message that changes none of its signals costs nothing.
* UNTIL: the earliest obligation still waiting (all later ones end with it).
* EVENTUALLY: nothing but whether p was seen.

At the end the verifier's finite-trace rule (cobot_safety.verify.check) is
applied to the open tail: the continuations in which every signal takes a
constant value after the end.
"""

from __future__ import annotations

import bisect
import itertools
from dataclasses import dataclass

from cobot_safety.monitor.fragment import Kind, OnlineProperty
from cobot_safety.monitor.semantics import Row, Signal, evaluate, state_value
from cobot_safety.verify.check import CONTEXT, DT, Verdict


@dataclass
class Status:
    """What the monitor knows of a property now."""

    state: str  # PASS, FAIL, HOLDING (nothing open), OPEN (an obligation waits)
    first_violation: float | None = None
    known_at: float | None = None  # the stream time at which the verdict was decided
    open_since: float | None = None
    due: float | None = None  # OPEN: by when the obligation is decided (None: by an event, unbounded)
    what: str = ""


def _held(signal: Signal, t: float) -> bool:
    """As the verifier's _at: the value at ``t``, a picosecond of tolerance."""
    i = bisect.bisect_right(signal.times, t + 1e-12) - 1
    return signal.values[max(i, 0)] > 0


class PropertyMonitor:
    def __init__(self, online: OnlineProperty, initial: dict[str, bool]) -> None:
        self.online = online
        self.values = {a: initial[a] for a in online.atoms}
        self.rows: list[Row] = []
        self.first_rows: list[Row] = []  # the first rows: the context of an F(p) that never held
        self.frontier = 0.0  # BOUNDED: every key before is decided
        self.margin = online.horizon + 2 * DT if online.horizon > 0 else 0.0
        self.status = Status("HOLDING")
        self.pending: float | None = None  # UNTIL: the earliest waiting obligation
        self.after_context = 0  # rows kept after a decided FAIL's violation, for its context

    # -- rows ----------------------------------------------------------------------------------------------
    def points(self, points: list[tuple[float, str, bool]], settled: float) -> None:
        """Closed change points of this property's signals, in time order; then decide what ``settled`` allows."""
        i = 0
        while i < len(points):
            t = points[i][0]
            while i < len(points) and points[i][0] == t:
                self.values[points[i][1]] = points[i][2]
                i += 1
            self._row((t, dict(self.values)))
        self._decide(settled, fresh=True)

    def tick(self, settled: float) -> None:
        """The stream went on without a change of this property's signals: decide what came due."""
        if self.online.kind is Kind.BOUNDED and self.margin and self.status.state == "OPEN":
            self._decide(settled, fresh=False)

    def _row(self, row: Row) -> None:
        if self.status.state == "FAIL" and self.after_context >= CONTEXT:
            return  # decided, and its context complete: nothing more to keep
        if self.status.state == "FAIL" and row[0] > (self.status.first_violation or 0.0):
            self.after_context += 1
        self.rows.append(row)
        if len(self.first_rows) <= CONTEXT:
            self.first_rows.append(row)
        if self.status.state in ("PASS", "FAIL"):
            return
        kind = self.online.kind
        if kind is Kind.EVENTUALLY and state_value(self.online.body, row[1]):
            self.status = Status("PASS", known_at=row[0])
        elif kind is Kind.BOUNDED and self.margin == 0 and not state_value(self.online.body, row[1]):
            self._fail(row[0], row[0])
        elif kind is Kind.UNTIL:
            self._until(row)

    def _until(self, row: Row) -> None:
        o, (t, values) = self.online, row
        goal, keep = state_value(o.goal, values), state_value(o.keep, values)
        if self.pending is not None:
            if goal:
                self.pending = None
            elif not keep:
                self._fail(self.pending, t)
                return
        if state_value(o.trigger, values) and not goal:
            if not keep:
                self._fail(t, t)
                return
            if self.pending is None:
                self.pending = t
        self._set(Status("OPEN", open_since=self.pending, what=f"{_text(o.goal)} before {_text(o.keep, True)}")
                  if self.pending is not None else Status("HOLDING"))

    def _set(self, status: Status) -> None:
        """A new status object only when it differs: the monitor reports a change by identity."""
        if status != self.status:
            self.status = status

    def _fail(self, at: float, known: float) -> None:
        self.status = Status("FAIL", first_violation=round(at, 7), known_at=known)
        self.after_context = sum(1 for t, _ in self.rows if t > at)

    # -- bounded windows -------------------------------------------------------------------------------------
    def _start(self, before: float) -> int:
        """The index of the last row at or before ``before`` (0 if none)."""
        return max(bisect.bisect_right(self.rows, before, key=lambda r: r[0]) - 1, 0)

    def _decide(self, settled: float, fresh: bool) -> None:
        """Decide the keys ``settled`` closes: at new rows (so the status is fresh) and when an open
        obligation comes due; without either nothing can change."""
        if self.status.state == "FAIL":
            self._trim()
            return
        if self.online.kind is not Kind.BOUNDED or self.margin == 0 or not self.rows:
            self._trim()
            return
        upto = settled - self.margin
        if not fresh and (self.status.open_since is None or upto <= self.status.open_since):
            return  # nothing new, and nothing open came due  # a batch of at least one window: each row is evaluated a bounded number of times
        start = self._start(self.frontier - self.margin)
        signal = evaluate(self.online.body, self.rows[start:])
        first_open = None
        for t, v in zip(signal.times, signal.values, strict=True):
            if t < self.frontier or v > 0:
                continue
            if t < upto:
                self._fail(t, settled)
                return
            first_open = t if first_open is None else first_open
            break
        self.frontier = max(self.frontier, upto)
        self._set(Status("OPEN", open_since=first_open, due=first_open + self.online.horizon,
                         what=f"within {self.online.horizon:g} s") if first_open is not None else Status("HOLDING"))
        self._trim()

    def _trim(self) -> None:
        """Forget rows no decision or context needs any more."""
        if self.status.state == "FAIL":
            return  # the rows around the violation are its context; _row stops adding once it is complete
        if self.online.kind is Kind.BOUNDED and self.margin:
            keep_from = self._start(self.frontier - self.margin)
        elif self.online.kind is Kind.UNTIL and self.pending is not None:
            keep_from = self._start(self.pending)
        else:
            keep_from = len(self.rows) - 1
        cut = max(0, keep_from - CONTEXT)
        if cut > 256:  # in chunks: deleting a list's head is linear
            del self.rows[:cut]

    def context(self, when: float, rows: list[Row] | None = None) -> list[dict]:
        rows = self.rows if rows is None else rows
        times = [r[0] for r in rows]
        at = max(bisect.bisect_right(times, when + 1e-12) - 1, 0)
        return [{"t": round(t, 7), "signals": {n: int(v[n]) for n in self.online.atoms}}
                for t, v in rows[max(0, at - CONTEXT): at + CONTEXT + 1]]

    # -- the end ---------------------------------------------------------------------------------------------
    def finish(self, end: float) -> Verdict:
        """The verdict on the whole stream, by the verifier's finite-trace rule."""
        o = self.online
        if self.status.state == "FAIL":
            t = self.status.first_violation
            return Verdict(o.prop.name, o.prop.factor, "FAIL", t, self.context(t))
        if self.status.state == "PASS" or (o.kind is Kind.BOUNDED and self.margin == 0):
            return Verdict(o.prop.name, o.prop.factor, "PASS")
        if o.kind is Kind.EVENTUALLY:
            tail, node, since = self.rows[-1:], o.prop.formula, 0.0
        elif o.kind is Kind.UNTIL:
            if self.pending is None:
                return Verdict(o.prop.name, o.prop.factor, "PASS")
            tail, node, since = self.rows[self._start(self.pending):], o.body, self.pending
        else:
            tail, node, since = self.rows[self._start(self.frontier - self.margin):], o.body, self.frontier
        return self._finite(tail, node, since, end)

    def _finite(self, tail: list[Row], node: object, since: float, end: float) -> Verdict:
        o = self.online
        after = max(end, tail[-1][0]) + DT
        hold = evaluate(node, tail)
        if o.kind is Kind.EVENTUALLY:
            violated = [0.0]
        else:
            violated = [t for t, v in zip(hold.times, hold.values, strict=True) if v < 0 and since <= t < after]
        if not violated:
            return Verdict(o.prop.name, o.prop.factor, "PASS")
        outcomes = []
        for values in itertools.product((False, True), repeat=len(o.atoms)):
            continuation = dict(zip(o.atoms, values, strict=True))
            signal = evaluate(node, [*tail, (after, continuation)])
            if o.kind is Kind.EVENTUALLY:
                signal = Signal([0.0], [signal.values[0]])
            outcomes.append((continuation, signal))
        for t in violated:
            if not any(_held(signal, t) for _, signal in outcomes):
                return Verdict(o.prop.name, o.prop.factor, "FAIL", round(t, 7), self.context(t))
        t = violated[0]
        last = tail[-1][1]
        continuation = min((c for c, signal in outcomes if _held(signal, t)), key=lambda c: sum(c[n] != last[n] for n in c))
        changes = [f"{n} became {int(v)}" for n, v in continuation.items() if v != last[n]] or ["the run went on"]
        obligation = f"open since {t:.2f} s: it would hold if, after the end at {end:.2f} s, {' and '.join(changes)}"
        rows = self.first_rows if o.kind is Kind.EVENTUALLY else None
        return Verdict(o.prop.name, o.prop.factor, "INCONCLUSIVE", None, self.context(t, rows), obligation, round(t, 7))


def _text(node: object, negate: bool = False) -> str:
    """A state formula as the properties file would write it."""
    import mtl.ast as m

    if negate and isinstance(node, m.Neg):
        return str(node.arg)
    return f"~{node}" if negate else str(node)
