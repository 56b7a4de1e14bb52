"""Small hand-made bags of the cell, written with rosbags: a nominal HRW episode and its planted faults.

The story: the robot exchanges workpieces at the shared table.  At 3.0 s the
operator's arm breaks the light barrier, at 3.3 s it is truly at the table;
the safety controller activates HRW at ``detect_at`` (3.4 s: act, mit1 and
mit2 in one turn), asks for a safety-rated monitored stop and shows "leave
the workbench"; the robot and the lamp comply a step later.  At 5.0 s the
operator withdraws; HRW is mitigated at 5.1 s and resumed at 5.2 s, with the
normal mode and the lamp off requested again.  The cycle completes at 8.0 s
and the bag ends at 8.5 s.  Every parameter of ``Story`` plants one fault.

Topic names come from config/interface.yaml and every value from the
model's bindings, as in the twin.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cobot_safety.config.location import config_dir
from cobot_safety.encodings import AccidentKind, FactorPhase, Region, SafetyMode
from cobot_safety.interface.bindings import bind
from cobot_safety.interface.topics import Device, load_interface
from cobot_safety.model.cell import load_cell
from cobot_safety.node_common import SAFETY_CONTROLLER
from cobot_safety.record.bags import typestore

SENSOR_PERIOD = 0.1


@dataclass
class Story:
    detect_at: float | None = 3.4  # None: HRW is never activated
    mitigate_at: float | None = 5.1  # None: never mitigated (and never resumed)
    resume_at: float | None = 5.2  # None: never inactive again
    mishap_at: float | None = None  # HRW passes through its mishap phase here
    accident_at: float | None = None  # the twin reports a contact here: by default a harsh collision (an accident)
    accident_kind: AccidentKind = AccidentKind.RC
    accident_speed: float = 0.8  # m/s at the contact
    accident_mode: SafetyMode = SafetyMode.NORMAL
    mode_complies: bool = True  # the robot takes up the requested safety mode
    lamp_complies: bool = True  # the workbench lamp shows what is asked
    light_barrier_until: float | None = None  # the light barrier stops reporting after this
    stop_at: float | None = None  # the safety controller asks for the protective stop here
    robot_idle: bool = False  # the mitigation also asks the robot to idle, and the robot does
    controller_until: float | None = None  # the safety controller's risk state stops after this (it dies)
    controller_from: float = 0.0  # its first risk state comes here (a slow start-up)
    robot_works_at: float | None = None  # the robot reports working again here (with robot_idle: a departure)
    cycle_at: float | None = 8.0
    end: float = 8.5
    skip_topics: set[str] = field(default_factory=set)  # interface keys left out of the bag


def _message(store: Any, msgtype: str, t: float, **values: Any) -> Any:
    """A message with every field at its default but ``values``, stamped ``t``."""
    import numpy as np

    def default(kind: Any) -> Any:
        node, detail = kind
        if node.name == "NAME":
            return build(detail, {})
        if node.name == "BASE":
            base = detail[0]
            return "" if base == "string" else False if base == "bool" else 0.0 if base.startswith("float") else 0
        inner_node, inner = detail[0]
        return np.array([], dtype=np.uint8) if inner_node.name == "BASE" and inner[0] == "uint8" else []

    def build(name: str, given: dict[str, Any]) -> Any:
        _, fields = store.fielddefs[name]
        args = {f: given[f] if f in given else default(kind) for f, kind in fields}
        return store.types[name](**args)

    stamp = build("builtin_interfaces/msg/Time", {"sec": int(t), "nanosec": round((t - int(t)) * 1e9)})
    values.setdefault("header", build("std_msgs/msg/Header", {"stamp": stamp}))
    if "phases" in values:
        values["phases"] = np.array(values["phases"], dtype=np.uint8)
    return build(msgtype, values)


class _Events:
    def __init__(self, interface: Path | None) -> None:
        folder = config_dir()
        self.cell = load_cell(folder / "workcell" / "risk-model.yaml")
        self.topics = load_interface(interface or folder / "interface.yaml", self.cell)
        self.bindings = bind(self.cell)
        self.store = typestore()
        self.events: list[tuple[float, str, Any]] = []  # (time, interface key, message)

    def add(self, t: float, key: str, **values: Any) -> None:
        self.events.append((round(t, 6), key, _message(self.store, self.topics[key].type, t, **values)))

    def code(self, var: str, value: str | int) -> int:
        """A model value name (or a 0/1 of a plain variable) as the model's number."""
        names = self.bindings[var].names
        return names.index(value) if isinstance(value, str) and names else int(value)

    def status(self, t: float, var: str, value: str | int) -> None:
        b = self.bindings[var]
        code = self.code(var, value)
        self.add(t, b.status.channel, **b.status.fields(code), **({"entered": True} if b.status.message == "RegionEvent" else {}))

    def request(self, t: float, var: str, value: str | int) -> None:
        b = self.bindings[var]
        assert b.command is not None
        self.add(t, b.command.channel, **b.command.fields(self.code(var, value)), requester=SAFETY_CONTROLLER)

    def phases(self, t: float, *phases: FactorPhase) -> None:
        names = [f.name for f in self.cell.factors]
        for phase in phases:  # one controller turn may pass through several phases at one time
            self.add(t, Device.RISK_STATE, factor_names=names,
                     phases=[int(phase) if n == "HRW" else int(FactorPhase.INACT) for n in names])

    def region(self, t: float, region: Region) -> None:
        self.add(t, Device.OPERATOR_REGION, body_id="operator", region=int(region), entered=True)


def events(story: Story, interface: Path | None = None) -> _Events:
    ev = _Events(interface)
    for var, value in (("ract", "exchWrkp"), ("rloc", "sharedTbl"), ("wact", "idle"), ("safmod", "normal"),
                       ("notif", "ok"), ("notif_leaveWrkb", 0)):
        ev.status(0.0, var, value)
    ev.phases(0.0, FactorPhase.INACT)
    ev.region(0.0, Region.AT_TABLE)
    ev.region(3.3, Region.SHARED_TBL)
    ev.region(5.0, Region.AT_TABLE)
    steps = round(story.end / SENSOR_PERIOD)
    for i in range(steps + 1):
        t = i * SENSOR_PERIOD
        ev.status(t, "rngDet", "far")
        if story.light_barrier_until is None or t <= story.light_barrier_until + 1e-9:
            ev.status(t, "lgtBar", int(3.0 - 1e-9 <= t < 5.0 - 1e-9))
    if story.detect_at is not None:
        ev.phases(story.detect_at, FactorPhase.ACT, FactorPhase.MIT1, FactorPhase.MIT2)
        ev.request(story.detect_at, "safmod", "srmst")
        ev.request(story.detect_at, "notif_leaveWrkb", 1)
        if story.mode_complies:
            ev.status(story.detect_at + 0.1, "safmod", "srmst")
        if story.lamp_complies:
            ev.status(story.detect_at + 0.1, "notif_leaveWrkb", 1)
        if story.robot_idle:
            ev.request(story.detect_at, "ract", "idle")
            ev.status(story.detect_at + 0.1, "ract", "idle")
    if story.robot_works_at is not None:
        ev.status(story.robot_works_at, "ract", "exchWrkp")
    if story.mishap_at is not None:
        ev.phases(story.mishap_at, FactorPhase.MIS)
    if story.detect_at is not None and story.mitigate_at is not None:
        ev.phases(story.mitigate_at, FactorPhase.MIT)
        if story.resume_at is not None:
            ev.phases(story.resume_at, FactorPhase.RES, FactorPhase.INACT)
            ev.request(story.resume_at, "safmod", "normal")
            ev.request(story.resume_at, "notif_leaveWrkb", 0)
            ev.status(story.resume_at + 0.1, "safmod", "normal")
            ev.status(story.resume_at + 0.1, "notif_leaveWrkb", 0)
    if story.stop_at is not None:
        ev.request(story.stop_at, "safmod", "stopped")
        ev.status(story.stop_at + 0.1, "safmod", "stopped")
    if story.accident_at is not None:
        ev.add(story.accident_at, Device.ACCIDENTS, kind=int(story.accident_kind), factor="HRW",
               bodies=["robot", "operator"], relative_speed=story.accident_speed,
               safety_mode=int(story.accident_mode), description="planted")
    _heartbeats(ev, story)
    ev.add(0.0, Device.PROCESS_STATUS, action="start")
    if story.cycle_at is not None:
        ev.add(story.cycle_at, Device.PROCESS_STATUS, action="done", cycles_completed=1, cycle_completed=True)
    return ev


def _heartbeats(ev: _Events, story: Story) -> None:
    """The controller publishes its risk state every step, as the twin's does: each step's carries the
    phases that hold after that time's changes (added after them, so the stable sort keeps them last)."""
    changes = [(t, msg) for t, key, msg in ev.events if key == Device.RISK_STATE]
    until = story.end if story.controller_until is None else story.controller_until
    if story.controller_until is not None:  # it died: nothing of it after its last heartbeat
        ev.events = [e for e in ev.events if e[1] != Device.RISK_STATE or e[0] <= until + 1e-9]
    ev.events = [e for e in ev.events if e[1] != Device.RISK_STATE or e[0] >= story.controller_from - 1e-9]
    for i in range(round(story.controller_from / SENSOR_PERIOD), round(until / SENSOR_PERIOD) + 1):
        t = round(i * SENSOR_PERIOD, 6)
        last = [msg for at, msg in changes if at <= t + 1e-9][-1]
        ev.add(t, Device.RISK_STATE, factor_names=list(last.factor_names), phases=list(last.phases))


def write(path: Path, story: Story, storage: str = "mcap", interface: Path | None = None) -> Path:
    """Write the story's bag at ``path`` with the topics of ``interface`` (default config/interface.yaml);
    every topic gets a connection, as the snooper makes."""
    from rosbags.rosbag2 import StoragePlugin, Writer

    ev = events(story, interface)
    plugin = StoragePlugin.MCAP if storage == "mcap" else StoragePlugin.SQLITE3
    with Writer(path, version=9, storage_plugin=plugin) as writer:
        connections = {key: writer.add_connection(topic.absolute, topic.type, typestore=ev.store)
                       for key, topic in ev.topics.topics.items() if key not in story.skip_topics}
        for t, key, msg in sorted(ev.events, key=lambda e: e[0]):
            if key in connections:
                writer.write(connections[key], round(t * 1e9), ev.store.serialize_cdr(msg, ev.topics[key].type))
    return path
