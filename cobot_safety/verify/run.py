"""Verify whole bags: read, derive the signals, decide every property, report."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

from cobot_safety.config.folder import ConfigFolder
from cobot_safety.interface.bindings import bind
from cobot_safety.interface.topics import Device, InterfaceMap, load_interface
from cobot_safety.model.cell import Cell
from cobot_safety.node_common import SAFETY_CONTROLLER
from cobot_safety.verify.check import Verdict, check, incidents, overall, with_severity
from cobot_safety.verify.properties import PropertyFile, load_properties
from cobot_safety.verify.signals import HLOC, Signals, atoms, constants, definitions, event_names
from cobot_safety.verify.trace import BadBag, Trace, read_trace, trace_variables


@dataclass(frozen=True)
class VerifyPlan:
    """What verifying a bag needs, made once for many bags: the model, the topic names, the properties."""

    cell: Cell
    topics: InterfaceMap
    bindings: dict
    properties: PropertyFile
    controller: str


def _cell() -> Cell:
    return ConfigFolder.installed().cell


def verify_plan(props: Path | None, topics: InterfaceMap, controller: str = SAFETY_CONTROLLER) -> VerifyPlan:
    """The model, a topic map (a run's own, remapped) and the properties (ModelError on a bad file)."""
    cell = _cell()
    bindings = bind(cell)
    known = set(definitions(cell, {})) | event_names(cell)
    names = trace_variables(cell, bindings) | set(constants(cell))
    properties = load_properties(props or ConfigFolder.installed().runtime_properties, known, names)
    return VerifyPlan(cell, topics, bindings, properties, controller)


@lru_cache(maxsize=8)
def shipped_plan(props: str | None = None, interface: str | None = None,
                 controller: str = SAFETY_CONTROLLER, remaps: tuple[str, ...] = ()) -> VerifyPlan:
    """As verify_plan, with the topic map read from an interface file (default config/interface.yaml),
    under the run's topic remaps ``FROM:=TO`` (ValueError on a bad one)."""
    topics = load_interface(Path(interface) if interface else ConfigFolder.installed().interface_file, _cell())
    return verify_plan(Path(props) if props else None, topics.remapped(list(remaps)), controller)


@dataclass
class BagResult:
    bag: str
    verdict: str
    verdicts: list[Verdict]
    signals: int
    change_points: int
    seconds: float
    events: list[dict[str, Any]] = field(default_factory=list)  # the ground truth's (trace.ground_truth_event)
    trace: Trace | None = field(default=None, repr=False, compare=False)  # what was read: for a caller in this process

    def to_json(self) -> dict[str, Any]:
        return {"bag": self.bag, "verdict": self.verdict, "properties": [v.to_json() for v in self.verdicts],
                "signals": self.signals, "change_points": self.change_points, "seconds": round(self.seconds, 4)}


def load(bag: Path, s: VerifyPlan) -> tuple[Trace, Signals]:
    """Read a bag and check that it has every variable the properties need (BadBag if not)."""
    trace = read_trace(bag, s.cell, s.topics, s.bindings, s.controller)
    signals = Signals(s.cell, trace, s.properties.signals, s.properties.alive_within)
    for prop in s.properties.properties:
        for name in sorted(atoms(prop.formula)):
            missing = signals.missing(name)
            if missing:
                raise BadBag(f"{bag}: property {prop.name}: expected the bag to give signal {name}, "
                             f"but it lacks {', '.join(missing.values())}")
            if HLOC in signals.needs(name) and not trace.persons:
                raise BadBag(f"{bag}: property {prop.name}: expected the true regions of people for signal {name}, "
                             f"found no messages on {s.topics[Device.OPERATOR_REGION].absolute}")
    return trace, signals


def verify(bag: Path, s: VerifyPlan, started: float | None = None) -> BagResult:
    started = time.perf_counter() if started is None else started
    trace, signals = load(bag, s)
    used = {n for p in s.properties.properties for n in atoms(p.formula)}
    data = {n: signals.get(n) for n in used}
    verdicts = [with_severity(check(p, data, trace.end), p) for p in s.properties.properties]
    points = sum(len(v) for v in data.values())
    return BagResult(str(bag), overall(verdicts), verdicts, len(used), points, time.perf_counter() - started,
                     trace.events, trace)


def _time(t: float) -> str:
    """A sim time to the millisecond, with the microseconds that order values of one instant."""
    ms = round(t, 3)
    extra = round((t - ms) * 1e6, 1)
    return f"{ms:9.3f} s" + (f" +{extra:g} us" if extra else "        ")


def lines(result: BagResult, title: str | None = None, passes: bool = True) -> list[str]:
    """The report of one bag: a title line (the bag's path unless given), then every property (or every non-PASS)."""
    counts = {v: sum(1 for x in result.verdicts if x.verdict == v) for v in ("PASS", "FAIL", "INCONCLUSIVE")}
    out = [f"{title or result.bag}: {result.verdict} ({len(result.verdicts)} properties: {counts['PASS']} pass, "
           f"{counts['FAIL']} fail, {counts['INCONCLUSIVE']} inconclusive; {result.change_points} change points of "
           f"{result.signals} signals; {result.seconds:.2f} s)"]
    flagged = incidents(result.verdicts)
    if flagged:
        out[0] += f"; incident: {', '.join(v.name for v in flagged)} failed, which counts and does not fail the bag"
    for v in result.verdicts:
        label = (f"  {v.verdict:12s} {v.name}" + (f" [{v.factor}]" if v.factor else "")
                 + (f" ({v.severity})" if v.severity != "required" else ""))
        if v.verdict == "PASS":
            if passes:
                out.append(label)
            continue
        out.append(label + (f": first violation at {v.first_violation:.2f} s" if v.verdict == "FAIL"
                            else f": {v.obligation}"))
        for row in v.context:
            at = v.first_violation if v.verdict == "FAIL" else v.open_since
            mark = "->" if at is not None and abs(row["t"] - at) < 1e-9 else "  "
            values = ", ".join(f"{k}={val}" for k, val in row["signals"].items())
            out.append(f"      {mark} {_time(row['t'])}  {values}")
    return out
