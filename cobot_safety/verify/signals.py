"""Named boolean signals over a trace, as change points: what the properties are written over.

Every factor f of the risk model gives, from the model itself:

* ``f_detected``: the controller's detection condition CE_f (the detector's
  guard, the factors it requires, none that prevents it), over what the
  controller observed and its own phases;
* ``f_inactive``, ``f_active`` (act, mit1 or mit2), ``f_mitigated`` (mit),
  ``f_resuming`` (res), ``f_mishap`` (mis): the controller's phase of f;
* ``f_true``: the ground truth RCE_f, with each person's true region as the
  operator's location (true if it holds for anyone).

Besides: ``no_accident`` (no RC or WS so far), ``no_active_contact`` (no RT so
far: an incident, see ``cobot_safety.encodings.event_class``), ``cycle_completed``; for every controlled variable
v ``<v>_requested`` (true for an instant at every new request of the safety
controller) and ``<v>_complied`` (the device reports what the safety
controller last asked for), ``<v>_held`` (a value the device took up under a
mitigation is kept until the safety controller asks for another:
``cobot_safety.verify.held``); and ``<s>_alive`` for every sensor (it reported
within the liveness bound) and ``controller_alive`` (the safety controller's
risk state was heard within the bound, from its first on).  A properties file may add signals of its own, written as
PRISM expressions over the trace's variables.  All names are in lower case
(``hrw_detected``, ``notif_leavewrkb_complied``, ``rngdet_alive``): see
``signal_name``.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from cobot_safety.encodings import SafetyMode
from cobot_safety.model import expr as ex
from cobot_safety.model.cell import Cell
from cobot_safety.model.names import SAFETY_MODE
from cobot_safety.verify.held import taken
from cobot_safety.verify.trace import (
    ACCIDENTS,
    CONTROLLER,
    CYCLE,
    INCIDENTS,
    MICRO,
    REGION,
    Trace,
    requested,
)

PHASE_SIGNALS = {"inactive": ("inact",), "active": ("act", "mit1", "mit2"), "mitigated": ("mit",),
                 "resuming": ("res",), "mishap": ("mis",)}
HLOC = REGION
ALIVE = "alive"
PULSE = MICRO / 2  # how long an instantaneous event is true: shorter than the gap between two values


def signal_name(*parts: str) -> str:
    """The one spelling of a built-in signal: its parts joined by '_', in lower case.

    mtl's grammar reads only lower-case names as atomic propositions (an upper
    case G, F or X starts an operator), so ``HRW`` + ``detected`` is
    ``hrw_detected`` and the sensor ``rngDet`` is alive as ``rngdet_alive``.
    """
    return "_".join(parts).lower()


@dataclass(frozen=True)
class Definition:
    name: str
    tree: ex.Expr
    per_person: bool = False  # evaluated once per person (with hloc), true if true for anyone


def definitions(cell: Cell, extra: Mapping[str, ex.Expr]) -> dict[str, Definition]:
    """The built-in signals of the model, and the properties file's own."""
    out: dict[str, Definition] = {}

    def add(name: str, text: str | ex.Expr, per_person: bool = False) -> None:
        if name in out:
            raise ValueError(f"two signals are named {name}: the model's names differ only in case")
        out[name] = Definition(name, ex.parse(text) if isinstance(text, str) else text, per_person)

    for f in cell.factors:
        add(signal_name(f.name, "detected"), " & ".join(cell.detection_terms(f)))
        add(signal_name(f.name, "true"), " & ".join(cell.truth_terms(f)), per_person=True)
        for suffix, phases in PHASE_SIGNALS.items():
            add(signal_name(f.name, suffix), " | ".join(f"{f.phase}={p}" for p in phases))
    add(signal_name("no", "accident"), f"{ACCIDENTS}=0")
    add(signal_name("no", "active", "contact"), f"{INCIDENTS}=0")
    add(signal_name("cycle", "completed"), f"{CYCLE}=1")
    for v in cell.risk.interface.controlled:
        add(signal_name(v, "complied"), f"{v}={requested(v)}")
        add(signal_name(v, "held"), _held(cell, v))
    for name, tree in extra.items():
        add(name, tree, per_person=HLOC in ex.names(tree))
    return out


def _held(cell: Cell, v: str) -> str:
    """A request taken up under a mitigation is kept (cobot_safety.verify.held).  The robot's own
    protective stop is no departure from a safety mode: a robot may always stop (its watchdog does
    when the safety controller falls silent)."""
    text = f"{taken(v)}=0 | {v}={requested(v)}"
    stop = SafetyMode.STOPPED.name.lower()
    if v == SAFETY_MODE and stop in cell.risk.safety_modes:
        text += f" | {v}={stop}"
    return text


def alive_names(cell: Cell) -> dict[str, str]:
    """Liveness signal -> the sensor variable (or CONTROLLER, the safety controller) it watches."""
    names = {signal_name(s, ALIVE): s for s in sorted({f.detector.sensor for f in cell.factors})}
    names[signal_name(CONTROLLER, ALIVE)] = CONTROLLER
    return names


def judged_from_first_report(watched: str) -> bool:
    """The safety controller's liveness counts from its first risk state: how long it takes to start
    (loading its table) is not its liveness, and on a real cell it starts before or after the recorder.
    A sensor has the bound from the start."""
    return watched == CONTROLLER


def request_names(cell: Cell) -> dict[str, str]:
    """Request event signal -> the trace variable of the requests."""
    return {signal_name(v, "requested"): requested(v) for v in cell.risk.interface.controlled}


def event_names(cell: Cell) -> set[str]:
    """The built-in signals computed from event times rather than from a condition."""
    return set(alive_names(cell)) | set(request_names(cell))


def constants(cell: Cell) -> dict[str, object]:
    env: dict[str, object] = {**cell.process.enum_values}
    env.update({a: i for i, a in enumerate(cell.risk.activity_names)})
    env.update({m: i for i, m in enumerate(cell.risk.safety_modes)})
    from cobot_safety.model.risk import PHASES

    env.update({p: i for i, p in enumerate(PHASES)})
    env.update({name: code.tree for name, code in cell.risk.predicates.items()})
    return env


def _changes(points: list[tuple[float, bool]]) -> list[tuple[float, bool]]:
    out: list[tuple[float, bool]] = []
    for t, v in points:
        if not out or out[-1][1] != v:
            out.append((t, v))
    return out


class Signals:
    """Evaluates signals on one trace, on demand."""

    def __init__(self, cell: Cell, trace: Trace, extra: Mapping[str, ex.Expr], alive_within: float) -> None:
        self.cell, self.trace, self.alive_within = cell, trace, alive_within
        self.defs = definitions(cell, extra)
        self.env = constants(cell)
        self.alive = alive_names(cell)
        self.requests = request_names(cell)
        self._cache: dict[str, list[tuple[float, bool]]] = {}

    def names(self) -> list[str]:
        return sorted([*self.defs, *self.alive, *self.requests])

    def needs(self, name: str) -> set[str]:
        """The trace variables a signal reads (its names, the risk model's predicates expanded)."""
        if name in self.alive:
            return {self.alive[name]}
        if name in self.requests:
            return {self.requests[name]}
        seen, todo, out = set(), list(ex.names(self.defs[name].tree)), set()
        while todo:
            n = todo.pop()
            if n in seen:
                continue
            seen.add(n)
            predicate = self.cell.risk.predicates.get(n)
            if predicate is not None:
                todo.extend(predicate.names)
            elif n not in self.env or n in self.trace.values or n == HLOC:
                out.add(n)
        return out

    def missing(self, name: str) -> dict[str, str]:
        """Variables the signal needs that the trace lacks, each with why."""
        out = {}
        for n in sorted(self.needs(name)):
            if n in self.trace.absent:
                out[n] = f"{n} (the bag has no topic {self.trace.absent[n]})"
            elif n not in self.trace.values and n != HLOC:
                out[n] = f"{n} (not a variable of the trace)"
        return out

    def get(self, name: str) -> list[tuple[float, bool]]:
        if name not in self._cache:
            if name in self.alive:
                self._cache[name] = self._alive(name)
            elif name in self.requests:
                self._cache[name] = self._requested(name)
            else:
                self._cache[name] = self._eval(name)
        return self._cache[name]

    def _requested(self, name: str) -> list[tuple[float, bool]]:
        """True for PULSE at every change of the request (the first value is the model's, not a request)."""
        points = [(0.0, False)]
        for t, _ in self.trace.values[self.requests[name]][1:]:
            points += [(t, True), (t + PULSE, False)]
        return points

    def _alive(self, name: str) -> list[tuple[float, bool]]:
        """Reported within the bound, the start included (a sensor has that long to begin)."""
        reports = self.trace.sensor_reports.get(self.alive[name], [])
        points, last = [(0.0, True)], 0.0
        if judged_from_first_report(self.alive[name]):
            if not reports:
                return points
            last = reports[0]
        for t in reports:
            if t - last > self.alive_within + 1e-9:
                points.append((last + self.alive_within, False))
                points.append((t, True))
            last = t
        if self.trace.end - last > self.alive_within + 1e-9:
            points.append((last + self.alive_within, False))
        return _changes(points)

    def _eval(self, name: str) -> list[tuple[float, bool]]:
        d = self.defs[name]
        variables = sorted(self.needs(name) - {HLOC})
        timelines = {v: self.trace.values[v] for v in variables}
        persons = self.trace.persons if d.per_person else {"": [(0.0, -1)]}
        times = sorted({t for v in variables for t, _ in timelines[v]} | {0.0}
                       | ({t for p in persons.values() for t, _ in p} if d.per_person else set()))
        index = {v: 0 for v in variables}
        person_index = {p: 0 for p in persons}
        points = []
        for t in times:
            env = dict(self.env)
            for v in variables:
                line = timelines[v]
                while index[v] + 1 < len(line) and line[index[v] + 1][0] <= t:
                    index[v] += 1
                env[v] = line[index[v]][1]
            value = False
            for person, line in persons.items():
                while person_index[person] + 1 < len(line) and line[person_index[person] + 1][0] <= t:
                    person_index[person] += 1
                if d.per_person:
                    if not line or line[0][0] > t:
                        continue  # nobody there yet
                    env[HLOC] = line[person_index[person]][1]
                value = value or bool(ex.evaluate(d.tree, env))
            points.append((t, value))
        return _changes(points)


def atoms(formula: object) -> set[str]:
    """The signal names an mtl formula uses."""
    import mtl.ast

    found: set[str] = set()

    def walk(node: object) -> None:
        if isinstance(node, mtl.ast.AtomicPred):
            found.add(node.id)
        for child in _children(node):
            walk(child)

    walk(formula)
    return found


def _children(node: object) -> Iterable[object]:
    for attr in ("arg", "arg1", "arg2"):
        if hasattr(node, attr):
            yield getattr(node, attr)
    yield from getattr(node, "args", ())
