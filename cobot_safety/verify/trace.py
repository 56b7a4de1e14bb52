"""A bag as the trace of a run: every variable as its change points over sim time (rosbags, no ROS).

What is read where comes from config/interface.yaml and the model's
bindings, never from topic names in code, so a bag recorded on a real cell
with other topic names is read with that cell's interface file.  Variables:

* the controller's monitored variables (``ract``, ``rngDet``, ...), from
  their status channels;
* the controller's risk phases (``HCp``, ...), from its RiskState;
* the safety controller's last request for each controlled variable
  (``req_safmod``, ...), from the command channels;
* the ground truth: each person's region (``hloc`` per person) and the
  accidents so far (``accidents``);
* ``cycle``, 1 once the process controller reports a completed cycle;
* the times at which each sensor reported (for its liveness).

Times are log times (the recorder's clock) relative to the bag's start, so a live bag
(ROS time) verifies as a lockstep one (sim time from 0); header stamps are not read.

Several values of one variable at one sim time (a controller turn passes
through several phases in one step) are kept, a microsecond apart, so that
no phase is lost to the zero-order hold.
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cobot_safety.encodings import AccidentKind, FactorPhase
from cobot_safety.interface.bindings import Binding
from cobot_safety.interface.topics import Device, InterfaceMap
from cobot_safety.model.cell import Cell

MICRO = 1e-6  # separates values of one variable within one sim time
ACCIDENTS = "accidents"  # the accidents so far
CYCLE = "cycle"  # 1 once a cycle completed
REGION = "hloc"  # a person's true region (the process model's name for the operator's location)


def requested(var: str) -> str:
    """The trace variable of the safety controller's last request for a controlled variable."""
    return f"req_{var}"


class BadBag(ValueError):
    """A bag that cannot be read, or lacks what the properties need."""


@dataclass
class Trace:
    bag: str
    end: float
    values: dict[str, list[tuple[float, int]]]  # variable -> change points (time, value), from time 0
    persons: dict[str, list[tuple[float, int]]]  # person -> true region over time
    sensor_reports: dict[str, list[float]]  # sensor variable -> times it reported
    accidents: list[dict[str, Any]] = field(default_factory=list)
    topics: dict[str, int] = field(default_factory=dict)  # topic -> messages in the bag
    absent: dict[str, str] = field(default_factory=dict)  # variable -> the topic it comes from, which the bag lacks
    reported: dict[str, float] = field(default_factory=dict)  # variable -> its first message (before: the model's initial value)


class _Recorder:
    def __init__(self, initial: dict[str, int]) -> None:
        self.values: dict[str, list[tuple[float, int]]] = {k: [(0.0, int(v))] for k, v in initial.items()}
        self.reported: dict[str, float] = {}  # variable -> when a message first said its value

    def set(self, var: str, t: float, value: int) -> None:
        points = self.values.setdefault(var, [(0.0, int(value))])
        last_t, last_v = points[-1]
        if last_v == value:
            self.reported.setdefault(var, t)
            return
        if last_t >= t:  # one more value at the same sim time: keep the order, a microsecond later
            t = last_t + MICRO
        points.append((t, int(value)))
        self.reported.setdefault(var, t)


def trace_variables(cell: Cell, bindings: dict[str, Binding]) -> set[str]:
    """The names of every variable a trace can have, for checking a properties file's own signals."""
    return ({*bindings, *(requested(v) for v in cell.risk.interface.controlled), *(f.phase for f in cell.factors),
             ACCIDENTS, CYCLE, REGION})


def read_trace(bag: Path, cell: Cell, topics: InterfaceMap, bindings: dict[str, Binding], controller: str) -> Trace:
    """Read ``bag``; raises BadBag with the file and what was expected."""
    from rosbags.rosbag2 import Reader

    from cobot_safety.interface.convert import model_initial
    from cobot_safety.record.bags import log_origin, typestore

    if not Path(bag).is_dir():
        raise BadBag(f"{bag}: expected a rosbag2 folder, found " + ("a file" if Path(bag).exists() else "nothing there"))
    if not (Path(bag) / "metadata.yaml").is_file():
        raise BadBag(f"{bag}: expected a rosbag2 folder with metadata.yaml, found none (a bag still being written?)")
    initial = model_initial(cell)
    status: dict[str, list[tuple[str, Binding]]] = defaultdict(list)
    command: dict[str, list[tuple[str, Binding]]] = defaultdict(list)
    expected: dict[str, str] = {}  # topic -> its message type
    source: dict[str, str] = {}  # variable -> the topic it comes from (requests and phases may never be sent)
    for var, b in bindings.items():
        topic = topics[b.status.channel]
        status[topic.absolute].append((var, b))
        expected[topic.absolute], source[var] = topic.type, topic.absolute
        if b.command is not None:
            topic = topics[b.command.channel]
            command[topic.absolute].append((var, b))
            expected[topic.absolute] = topic.type
    risk, accidents_topic, region_topic, process_topic = (
        topics[k].absolute for k in (Device.RISK_STATE, Device.ACCIDENTS, Device.OPERATOR_REGION, Device.PROCESS_STATUS))
    for key in (Device.RISK_STATE, Device.ACCIDENTS, Device.OPERATOR_REGION, Device.PROCESS_STATUS):
        expected[topics[key].absolute] = topics[key].type
    source.update({ACCIDENTS: accidents_topic, CYCLE: process_topic, REGION: region_topic})
    sensors = {f.detector.sensor for f in cell.factors}
    phase_var = {f.name: f.phase for f in cell.factors}
    rec = _Recorder({**{v: initial[v] for v in bindings}, **{requested(v): initial[v] for v in cell.risk.interface.controlled},
                     **{p: int(FactorPhase.INACT) for p in phase_var.values()}, ACCIDENTS: 0, CYCLE: 0})
    persons: dict[str, _Recorder] = {}
    reports: dict[str, list[float]] = {s: [] for s in sensors}
    accidents: list[dict[str, Any]] = []
    counts: dict[str, int] = defaultdict(int)
    wanted = set(expected)
    store = typestore()
    end = 0.0
    try:
        with Reader(Path(bag)) as reader:
            for c in reader.connections:
                counts[c.topic] += 0
                if c.topic in wanted and c.msgtype != expected[c.topic]:
                    raise BadBag(f"{bag}: topic {c.topic}: expected messages of type {expected[c.topic]} "
                                 f"(the interface file), found {c.msgtype}")
            origin = log_origin(reader)
            for connection, stamp, raw in reader.messages():
                counts[connection.topic] += 1
                t = (stamp - origin) * 1e-9
                end = max(end, t)
                topic = connection.topic
                if topic not in wanted:
                    continue
                msg = store.deserialize_cdr(raw, connection.msgtype)
                for var, b in status.get(topic, []):
                    if b.status.selects(msg):
                        rec.set(var, t, b.status.read(msg))
                        if var in sensors:
                            reports[var].append(t)
                for var, b in command.get(topic, []):
                    if getattr(msg, "requester", None) == controller and b.command is not None and b.command.selects(msg):
                        rec.set(requested(var), t, b.command.read(msg))
                if topic == risk:
                    for name, phase in zip(msg.factor_names, msg.phases, strict=True):
                        if name in phase_var:
                            rec.set(phase_var[name], t, int(phase))
                elif topic == accidents_topic:
                    accidents.append({"time": round(t, 3), "kind": AccidentKind(msg.kind).name, "factor": msg.factor,
                                      "bodies": list(msg.bodies), "description": msg.description})
                    rec.set(ACCIDENTS, t, len(accidents))
                elif topic == region_topic:
                    person = persons.setdefault(msg.body_id, _Recorder({}))
                    region = int(msg.region) if msg.entered else None
                    if region is not None:
                        person.set(REGION, t, region)
                elif topic == process_topic and msg.cycle_completed:
                    rec.set(CYCLE, t, 1)
    except BadBag:
        raise
    except Exception as exc:  # noqa: BLE001 - rosbags and its storage plugins raise many kinds
        raise BadBag(f"{bag}: expected a complete rosbag2 (mcap or sqlite3), found one that cannot be read: "
                     f"{type(exc).__name__}: {exc}") from None
    if not any(counts.values()):
        raise BadBag(f"{bag}: expected a bag with messages, found none")
    absent = {var: topic for var, topic in source.items() if topic not in counts}
    values = {var: points for var, points in rec.values.items() if var not in absent}
    return Trace(str(bag), end, values, {p: r.values.get(REGION, []) for p, r in persons.items()}, reports,
                 accidents, dict(counts), absent, rec.reported)
