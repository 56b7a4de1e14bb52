"""Verdicts of properties on a finite trace: PASS, FAIL, or INCONCLUSIVE with the open obligation.

mtl evaluates a formula on the change points of the signals it names and
holds the last value forever.  Holding is one way the run could have gone on,
so a property that is false under it is decided only if it is false however
the run had gone on.  That is tested against the continuations in which every
signal takes a constant value after the end, true or false (2^k of them for
k signals; only computed when a property does not hold):

* false under every continuation: FAIL, at the first time the body of
  ``G(...)`` is violated under all of them (time 0 for other formulas);
* true under some continuation: INCONCLUSIVE, and the obligation names the
  signals that would have had to change after the end for it to hold.
"""

from __future__ import annotations

import bisect
import itertools
from collections.abc import Iterable
from dataclasses import dataclass, field, replace
from typing import Any

from cobot_safety.verify.properties import Property, Severity
from cobot_safety.verify.signals import atoms

DT = 1e-3  # mtl's time step for Next and interval pivots: well below a step of the twin
CONTEXT = 3  # change points shown on either side of a violation

Points = list[tuple[float, bool]]


@dataclass
class Verdict:
    name: str
    factor: str | None
    verdict: str  # PASS, FAIL, INCONCLUSIVE
    first_violation: float | None = None  # FAIL: the sim time of the first violation
    context: list[dict[str, Any]] = field(default_factory=list)
    obligation: str | None = None  # INCONCLUSIVE: what was still open at the end
    open_since: float | None = None  # INCONCLUSIVE: since when
    severity: str = Severity.REQUIRED.value  # the property's (properties.Severity)

    def to_json(self) -> dict[str, Any]:
        return {"name": self.name, "factor": self.factor, "verdict": self.verdict, "severity": self.severity,
                "first_violation": self.first_violation, "open_since": self.open_since,
                "context": self.context, "obligation": self.obligation}


ORDER = ("FAIL", "INCONCLUSIVE", "PASS")


def with_severity(verdict: Verdict, prop: Property) -> Verdict:
    """The verdict as every reader gets it: with its property's severity."""
    return replace(verdict, severity=prop.severity.value)


def required(v: Verdict | dict[str, Any]) -> bool:
    """Whether a verdict (an object, or its JSON) is of a required property: an older one has no severity."""
    severity = v.get("severity") if isinstance(v, dict) else v.severity
    return (severity or Severity.REQUIRED.value) == Severity.REQUIRED.value


def overall(verdicts: Iterable[Verdict | dict[str, Any]]) -> str:
    """A bag's (or a stream's) verdict: the worst of its required properties' (a FAIL of an incident
    property is counted, not failed).  Verdicts come as objects or as their JSON."""
    found = {v["verdict"] if isinstance(v, dict) else v.verdict for v in verdicts if required(v)}
    return next((v for v in ORDER if v in found), "PASS")


def incidents(verdicts: Iterable[Verdict]) -> list[Verdict]:
    """The incident properties that failed."""
    return [v for v in verdicts if v.severity == Severity.INCIDENT.value and v.verdict == "FAIL"]


def _always_body(formula: Any) -> Any | None:
    """The body of a top-level G over the whole trace, if the formula is one."""
    import mtl.ast

    if isinstance(formula, mtl.ast.G) and formula.interval[0] == 0 and formula.interval[1] == float("inf"):
        return formula.arg
    return None


class _Pointwise:
    """Where a formula holds, at every change point (the body of G) or at time 0 (anything else)."""

    def __init__(self, formula: Any) -> None:
        self.body = _always_body(formula)
        self.formula = formula

    def __call__(self, data: dict[str, Points]) -> Points:
        if self.body is None:
            return [(0.0, bool(self.formula(data, time=False, quantitative=False, dt=DT)))]
        return [(t, bool(ok)) for t, ok in self.body(data, time=None, quantitative=False, dt=DT)]


def _at(points: Points, t: float) -> bool:
    """The zero-order hold of ``points`` at ``t``."""
    i = bisect.bisect_right([p for p, _ in points], t + 1e-12) - 1
    return points[max(i, 0)][1]


def check(prop: Property, signals: dict[str, Points], end: float) -> Verdict:
    """Decide ``prop`` on a trace that ends at ``end``, given the change points of the signals it names."""
    data = {n: signals[n] for n in sorted(atoms(prop.formula))} or {"_": [(0.0, True)]}
    if prop.formula(data, time=False, quantitative=False, dt=DT):
        return Verdict(prop.name, prop.factor, "PASS")
    after = max(end, *(t for points in data.values() for t, _ in points)) + DT
    pointwise = _Pointwise(prop.formula)
    violated = [t for t, ok in pointwise(data) if not ok and t < after]
    outcomes: list[tuple[dict[str, bool], Points]] = []
    for values in itertools.product((False, True), repeat=len(data)):
        continuation = dict(zip(data, values, strict=True))
        extended = {n: [*points, (after, continuation[n])] for n, points in data.items()}
        outcomes.append((continuation, pointwise(extended)))
    for t in violated:
        if not any(_at(points, t) for _, points in outcomes):
            return Verdict(prop.name, prop.factor, "FAIL", round(t, 7), _context(data, t))
    t = violated[0] if violated else 0.0
    last = {n: points[-1][1] for n, points in data.items()}
    # the continuation that asks least: the fewest signals changed after the end
    continuation = min((c for c, points in outcomes if _at(points, t)),
                       key=lambda c: sum(c[n] != last[n] for n in c))
    changes = [f"{n} became {int(v)}" for n, v in continuation.items() if v != last[n]] or ["the run went on"]
    obligation = f"open since {t:.2f} s: it would hold if, after the end at {end:.2f} s, {' and '.join(changes)}"
    return Verdict(prop.name, prop.factor, "INCONCLUSIVE", None, _context(data, t), obligation, round(t, 7))


def _context(data: dict[str, Points], when: float) -> list[dict[str, Any]]:
    """The signals at the change points around ``when``."""
    times = sorted({t for points in data.values() for t, _ in points})
    at = max((i for i, t in enumerate(times) if t <= when + 1e-12), default=0)
    return [{"t": round(t, 7), "signals": {n: int(_at(points, t)) for n, points in data.items()}}
            for t in times[max(0, at - CONTEXT): at + CONTEXT + 1]]
