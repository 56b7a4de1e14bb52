"""A bag as the trace of a run: every variable as its change points over sim time (rosbags, no ROS).

What is read where comes from config/interface.yaml and the model's
bindings, never from topic names in code, so a bag recorded on a real cell
with other topic names is read with that cell's interface file.  Variables:

* the controller's monitored variables (``ract``, ``rngDet``, ...), from
  their status channels;
* the controller's risk phases (``HCp``, ...), from its RiskState;
* the safety controller's last request for each controlled variable
  (``req_safmod``, ...), from the command channels;
* the ground truth: each person's region (``hloc`` per person), and the
  accidents, incidents and passive contacts so far (``accidents``, ``incidents``,
  ``passive_contacts``: ``cobot_safety.encodings.event_class`` says which is which);
* ``taken_<v>`` per controlled variable, 1 while the device keeps a request it took
  up under a mitigation (``cobot_safety.verify.held``);
* ``cycle``, 1 once the process controller reports a completed cycle;
* the times at which each sensor, and the safety controller (its risk state,
  ``controller``), reported: their liveness.

Times are log times (the recorder's clock) relative to the bag's start, so a live bag
(ROS time) verifies as a lockstep one (sim time from 0); header stamps are not read.

Several values of one variable at one sim time (a controller turn passes
through several phases in one step) are kept, a microsecond apart, so that
no phase is lost to the zero-order hold.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cobot_safety.encodings import AccidentKind, EventClass, FactorPhase, SafetyMode, event_class
from cobot_safety.interface.bindings import Binding
from cobot_safety.interface.topics import Device, InterfaceMap
from cobot_safety.model.cell import Cell
from cobot_safety.verify.held import Holds, taken

MICRO = 1e-6  # separates values of one variable within one sim time
ACCIDENTS = "accidents"  # the accidents so far (RC, WS)
INCIDENTS = "incidents"  # the incidents so far (RT: an active touch within the mode's limits)
PASSIVE = "passive_contacts"  # the passive contacts so far (a robot standing still in a stop mode)
COUNTERS = {EventClass.ACCIDENT: ACCIDENTS, EventClass.INCIDENT: INCIDENTS, EventClass.PASSIVE: PASSIVE}
CYCLE = "cycle"  # 1 once a cycle completed
CONTROLLER = "controller"  # 1 once the safety controller's risk state was heard; its reports are its liveness
REGION = "hloc"  # a person's true region (the process model's name for the operator's location)


def requested(var: str) -> str:
    """The trace variable of the safety controller's last request for a controlled variable."""
    return f"req_{var}"


def ground_truth_event(t: float, msg: Any) -> dict[str, Any]:
    """An AccidentEvent logged at ``t`` as every reader reports it: its class (accident, incident, passive)
    beside its kind, so that a bag recorded before PC existed reads its passive contacts as such."""
    kind, speed, mode = int(msg.kind), float(msg.relative_speed), int(msg.safety_mode)
    return {"time": round(t, 3), "kind": AccidentKind(kind).name, "class": event_class(kind, speed, mode).value,
            "factor": msg.factor, "bodies": list(msg.bodies), "speed": round(speed, 3),
            "mode": SafetyMode(mode).name.lower(), "description": msg.description}


class BadBag(ValueError):
    """A bag that cannot be read, or lacks what the properties need."""


@dataclass
class Trace:
    bag: str
    end: float
    values: dict[str, list[tuple[float, int]]]  # variable -> change points (time, value), from time 0
    persons: dict[str, list[tuple[float, int]]]  # person -> true region over time
    sensor_reports: dict[str, list[float]]  # sensor variable -> times it reported
    events: list[dict[str, Any]] = field(default_factory=list)  # the ground truth's events: ground_truth_event
    topics: dict[str, int] = field(default_factory=dict)  # topic -> messages in the bag
    absent: dict[str, str] = field(default_factory=dict)  # variable -> the topic it comes from, which the bag lacks
    reported: dict[str, float] = field(default_factory=dict)  # variable -> its first message (before: the model's initial value)


class _Recorder:
    """Change points of variables; ``keep`` False keeps only the last point of each (an online reader's memory)."""

    def __init__(self, initial: dict[str, int], keep: bool = True,
                 listener: Callable[[str, float, int], None] | None = None) -> None:
        self.values: dict[str, list[tuple[float, int]]] = {k: [(0.0, int(v))] for k, v in initial.items()}
        self.reported: dict[str, float] = {}  # variable -> when a message first said its value
        self.keep, self.listener = keep, listener

    def set(self, var: str, t: float, value: int) -> None:
        points = self.values.setdefault(var, [(0.0, int(value))])
        last_t, last_v = points[-1]
        if last_v == value:
            self.reported.setdefault(var, t)
            return
        if last_t >= t:  # one more value at the same sim time: keep the order, a microsecond later
            t = last_t + MICRO
        if self.keep:
            points.append((t, int(value)))
        else:
            points[-1] = (t, int(value))
        self.reported.setdefault(var, t)
        if self.listener is not None:
            self.listener(var, t, int(value))


def trace_variables(cell: Cell, bindings: dict[str, Binding]) -> set[str]:
    """The names of every variable a trace can have, for checking a properties file's own signals."""
    return ({*bindings, *(requested(v) for v in cell.risk.interface.controlled), *(f.phase for f in cell.factors),
             *(taken(v) for v in cell.risk.interface.controlled), *COUNTERS.values(), CYCLE, REGION, CONTROLLER})


class TraceFeed:
    """What each message of a wanted topic does to the trace's variables: one home for the offline
    reader (every change point kept) and the online monitor (``keep`` False, changes to ``listener``).

    ``expected`` is each wanted topic's message type (from the interface file); ``source`` the topic each
    variable comes from; ``sensors`` the sensor variables whose reports are their liveness."""

    def __init__(self, cell: Cell, topics: InterfaceMap, bindings: dict[str, Binding], controller: str,
                 keep: bool = True, listener: Callable[[str, float, int], None] | None = None,
                 person_listener: Callable[[str, float, int], None] | None = None,
                 report_listener: Callable[[str, float], None] | None = None) -> None:
        from cobot_safety.interface.convert import model_initial

        initial = model_initial(cell)
        self.controller, self.keep = controller, keep
        self.status: dict[str, list[tuple[str, Binding]]] = defaultdict(list)
        self.command: dict[str, list[tuple[str, Binding]]] = defaultdict(list)
        self.expected: dict[str, str] = {}  # topic -> its message type
        self.source: dict[str, str] = {}  # variable -> the topic it comes from (requests and phases may never be sent)
        for var, b in bindings.items():
            topic = topics[b.status.channel]
            self.status[topic.absolute].append((var, b))
            self.expected[topic.absolute], self.source[var] = topic.type, topic.absolute
            if b.command is not None:
                topic = topics[b.command.channel]
                self.command[topic.absolute].append((var, b))
                self.expected[topic.absolute] = topic.type
        self.risk, self.accidents_topic, self.region_topic, self.process_topic = (
            topics[k].absolute for k in (Device.RISK_STATE, Device.ACCIDENTS, Device.OPERATOR_REGION, Device.PROCESS_STATUS))
        for key in (Device.RISK_STATE, Device.ACCIDENTS, Device.OPERATOR_REGION, Device.PROCESS_STATUS):
            self.expected[topics[key].absolute] = topics[key].type
        self.source.update({CYCLE: self.process_topic, REGION: self.region_topic})
        self.source.update({counter: self.accidents_topic for counter in COUNTERS.values()})
        self.sensors = {f.detector.sensor for f in cell.factors}
        self.phase_var = {f.name: f.phase for f in cell.factors}
        # a bag without the controller's risk state at all (no connection) has no phases: refused, not read
        # as "inactive all along", which would pass every mishap property
        self.source.update({phase: self.risk for phase in self.phase_var.values()})
        controlled = cell.risk.interface.controlled
        self.holds = Holds(controlled, self.phase_var.values(), {v: requested(v) for v in controlled})
        self.source.update({var: self.risk for var in self.holds.initial()})  # whether a mitigation is in force
        self.source[CONTROLLER] = self.risk
        self.rec = _Recorder({**{v: initial[v] for v in bindings}, **self.holds.initial(),
                              **{requested(v): initial[v] for v in cell.risk.interface.controlled},
                              **{p: int(FactorPhase.INACT) for p in self.phase_var.values()},
                              **{counter: 0 for counter in COUNTERS.values()}, CYCLE: 0, CONTROLLER: 0},
                             keep, listener)
        self.persons: dict[str, _Recorder] = {}
        self.reports: dict[str, list[float]] = {s: [] for s in (*self.sensors, CONTROLLER)}
        self.events: list[dict[str, Any]] = []
        self.person_listener, self.report_listener = person_listener, report_listener

    def wrong_type(self, topic: str, msgtype: str) -> str | None:
        """Why a topic of this type cannot be read (None if it can)."""
        if topic in self.expected and msgtype != self.expected[topic]:
            return f"topic {topic}: expected messages of type {self.expected[topic]} (the interface file), found {msgtype}"
        return None

    def message(self, topic: str, t: float, msg: Any) -> None:
        """Apply one message of a wanted topic, logged at ``t`` (seconds from the bag's start)."""
        rec = self.rec
        reported = set()
        for var, b in self.status.get(topic, []):
            if b.status.selects(msg):
                rec.set(var, t, b.status.read(msg))
                reported.add(var)
                if var in self.sensors:
                    if self.keep:
                        self.reports[var].append(t)
                    if self.report_listener is not None:
                        self.report_listener(var, t)
        new_requests = set()
        for var, b in self.command.get(topic, []):
            if getattr(msg, "requester", None) == self.controller and b.command is not None and b.command.selects(msg):
                before = rec.values[requested(var)][-1][1]
                rec.set(requested(var), t, b.command.read(msg))
                if rec.values[requested(var)][-1][1] != before:
                    new_requests.add(var)
        if topic == self.risk:
            rec.set(CONTROLLER, t, 1)
            if self.keep:
                self.reports[CONTROLLER].append(t)
            if self.report_listener is not None:
                self.report_listener(CONTROLLER, t)
            for name, phase in zip(msg.factor_names, msg.phases, strict=True):
                if name in self.phase_var:
                    rec.set(self.phase_var[name], t, int(phase))
        if topic == self.risk or topic in self.status or topic in self.command:
            self.holds.update(rec, t, new_requests, topic == self.risk, frozenset(reported))
        if topic == self.accidents_topic:
            event = ground_truth_event(t, msg)
            self.events.append(event)
            counter = COUNTERS[EventClass(event["class"])]
            rec.set(counter, t, sum(e["class"] == event["class"] for e in self.events))
        elif topic == self.region_topic:
            person = self.persons.get(msg.body_id)
            if person is None:
                listen = self.person_listener
                person = self.persons[msg.body_id] = _Recorder(
                    {}, self.keep, None if listen is None else (lambda _v, at, value, who=msg.body_id: listen(who, at, value)))
            if msg.entered:
                first = REGION not in person.values  # a first value starts the person's line, and tells no listener
                person.set(REGION, t, int(msg.region))
                if first and self.person_listener is not None:
                    self.person_listener(msg.body_id, t, int(msg.region))
        elif topic == self.process_topic and msg.cycle_completed:
            rec.set(CYCLE, t, 1)


def read_trace(bag: Path, cell: Cell, topics: InterfaceMap, bindings: dict[str, Binding], controller: str) -> Trace:
    """Read ``bag``; raises BadBag with the file and what was expected."""
    from rosbags.rosbag2 import Reader

    from cobot_safety.record.bags import log_origin, typestore

    if not Path(bag).is_dir():
        raise BadBag(f"{bag}: expected a rosbag2 folder, found " + ("a file" if Path(bag).exists() else "nothing there"))
    if not (Path(bag) / "metadata.yaml").is_file():
        raise BadBag(f"{bag}: expected a rosbag2 folder with metadata.yaml, found none (a bag still being written?)")
    feed = TraceFeed(cell, topics, bindings, controller)
    counts: dict[str, int] = defaultdict(int)
    store = typestore()
    end = 0.0
    try:
        with Reader(Path(bag)) as reader:
            for c in reader.connections:
                counts[c.topic] += 0
                why = feed.wrong_type(c.topic, c.msgtype)
                if why:
                    raise BadBag(f"{bag}: {why}")
            origin = log_origin(reader)
            for connection, stamp, raw in reader.messages():
                counts[connection.topic] += 1
                t = (stamp - origin) * 1e-9
                end = max(end, t)
                if connection.topic in feed.expected:
                    feed.message(connection.topic, t, store.deserialize_cdr(raw, connection.msgtype))
    except BadBag:
        raise
    except Exception as exc:  # noqa: BLE001 - rosbags and its storage plugins raise many kinds
        raise BadBag(f"{bag}: expected a complete rosbag2 (mcap or sqlite3), found one that cannot be read: "
                     f"{type(exc).__name__}: {exc}") from None
    if not any(counts.values()):
        raise BadBag(f"{bag}: expected a bag with messages, found none")
    absent = {var: topic for var, topic in feed.source.items() if topic not in counts}
    values = {var: points for var, points in feed.rec.values.items() if var not in absent}
    return Trace(str(bag), end, values, {p: r.values.get(REGION, []) for p, r in feed.persons.items()}, feed.reports,
                 feed.events, dict(counts), absent, feed.rec.reported)
