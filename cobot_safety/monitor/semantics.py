"""The offline verifier's discrete semantics of mtl, on a finite list of rows: the monitor's reference.

mtl (the verifier's evaluator) computes each subformula as a signal over its
own key times, holds values between keys (zero-order hold), evaluates a
bounded ``G[0,b]`` over the window ``[t, t+b)`` of its argument at the
argument's keys and at "pivots" ``k - b + dt`` (``dt`` = the verifier's
step), and ``(l W r)`` by a backward pass.  The monitor must give the same
verdicts to the millisecond, so it evaluates exactly that, not the textbook
semantics: this module re-implements those rules on a window of rows
(the change points of a property's signals), which is what lets the monitor
decide a key once the window after it is complete, without mtl's quadratic
re-evaluation of the whole prefix.

Values are +1 (true) and -1 (false), as in mtl.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass
from typing import Any

from cobot_safety.verify.check import DT

INF = float("inf")
Row = tuple[float, dict[str, bool]]


@dataclass(frozen=True)
class Signal:
    """Key times (increasing) and the value from each key on."""

    times: list[float]
    values: list[int]

    def at(self, t: float) -> int:
        """The held value at ``t`` (the first value before the first key, as mtl's interp)."""
        i = bisect.bisect_right(self.times, t) - 1
        return self.values[max(i, 0)]


def _atom(name: str, rows: list[Row]) -> Signal:
    times, values = [], []
    for t, row in rows:
        v = 1 if row[name] else -1
        if not values or values[-1] != v:
            times.append(t)
            values.append(v)
    return Signal(times, values)


def _compose(parts: list[Signal], combine: Any) -> Signal:
    """A signal at the union of the parts' keys, each part held (mtl's dense_compose)."""
    times = sorted({t for p in parts for t in p.times})
    index = [0] * len(parts)
    values = []
    for t in times:
        held = []
        for i, p in enumerate(parts):
            while index[i] + 1 < len(p.times) and p.times[index[i] + 1] <= t:
                index[i] += 1
            held.append(p.values[index[i]])
        values.append(combine(held))
    return Signal(times, values)


def _bounded_always(arg: Signal, a: float, b: float, start: float) -> Signal:
    """``G[0,b]``: the minimum over ``[t, t+b)`` at the argument's keys and its pivots (start on)."""
    pivots = {k - b - a + DT for k in arg.times}
    times = sorted({*arg.times, *(p for p in pivots if p >= start)})
    values = []
    j = 0  # the first argument key after t
    for t in times:
        while j < len(arg.times) and arg.times[j] <= t:
            j += 1
        low = arg.at(t)
        end = b + t
        k = j
        while k < len(arg.times) and arg.times[k] < end and low > -1:
            low = min(low, arg.values[k])
            k += 1
        values.append(low)
    return Signal(times, values)


def _always(arg: Signal) -> Signal:
    """``G`` over ``[t, inf)``: the minimum of every later key."""
    values, low = [0] * len(arg.values), 1
    for i in range(len(arg.values) - 1, -1, -1):
        low = min(low, arg.values[i])
        values[i] = low
    return Signal(list(arg.times), values)


def _weak_until(left: Signal, right: Signal, start: float) -> Signal:
    """mtl's ``(l W r)``, its backward pass as it is (true after the last true r)."""
    times = sorted({*left.times, *right.times, start})
    values = [0] * len(times)
    prev, max_right = 1, -1
    for i in range(len(times) - 1, -1, -1):
        lv, rv = left.at(times[i]), right.at(times[i])
        max_right = max(max_right, rv)
        prev = max(rv, min(lv, prev), -max_right)
        values[i] = prev
    return Signal(times, values)


def evaluate(node: Any, rows: list[Row]) -> Signal:
    """The signal of an mtl subformula on ``rows`` (the first row is the start; the last holds forever)."""
    import mtl.ast as m

    start = rows[0][0]
    if isinstance(node, m.AtomicPred):
        return _atom(node.id, rows)
    if isinstance(node, m.Neg):
        inner = evaluate(node.arg, rows)
        return Signal(inner.times, [-v for v in inner.values])
    if isinstance(node, m.And):
        return _compose([evaluate(a, rows) for a in node.args], min)
    if isinstance(node, m.G):
        a, b = node.interval
        inner = evaluate(node.arg, rows)
        return _always(inner) if b == INF else _bounded_always(inner, a, b, start)
    if isinstance(node, m.WeakUntil):
        return _weak_until(evaluate(node.arg1, rows), evaluate(node.arg2, rows), start)
    raise TypeError(f"no online semantics for {type(node).__name__}")  # the fragment check refuses these first


def state_value(node: Any, row: dict[str, bool]) -> bool:
    """A formula without temporal operators on one row."""
    import mtl.ast as m

    if isinstance(node, m.AtomicPred):
        return row[node.id]
    if isinstance(node, m.Neg):
        return not state_value(node.arg, row)
    if isinstance(node, m.And):
        return all(state_value(a, row) for a in node.args)
    raise TypeError(f"{type(node).__name__} is not a state formula")
