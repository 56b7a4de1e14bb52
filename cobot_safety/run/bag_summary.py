"""What a run did, read back from its bag (rosbags, no ROS): factors, accidents and incidents, modes, the cycle.

The summary comes from the recording, not from the nodes' memory, so a bag
recorded on a real cell is summarised the same way.  Its times are log times relative
to the bag's start (record.bags.log_origin); header stamps from another clock than the
recorder's are counted apart (record.stamps), never mixed in.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cobot_safety.encodings import EventClass, FactorPhase, SafetyMode
from cobot_safety.interface.topics import Channel, Device, InterfaceMap
from cobot_safety.record.bags import custom_data, log_origin, typestore
from cobot_safety.record.stamps import StampSkew, StampSkewCounter
from cobot_safety.verify.trace import ground_truth_event

ACTIVE = (FactorPhase.ACT, FactorPhase.MIT1, FactorPhase.MIT2)  # detected, being mitigated


@dataclass
class FactorOutcome:
    activated: int = 0
    mitigated: int = 0
    resumed: int = 0

    def to_json(self) -> dict[str, int]:
        return {"activated": self.activated, "mitigated": self.mitigated, "resumed": self.resumed}


@dataclass
class BagSummary:
    recorded: dict[str, int]
    sim_seconds: float
    factors: dict[str, FactorOutcome]
    phase_changes: list[tuple[float, str, str]]  # (time, factor, phase)
    events: list[dict[str, Any]]  # the ground truth's, in bag order (verify.trace.ground_truth_event)
    safety_modes: dict[str, float]  # seconds in each mode
    mode_changes: list[tuple[float, str]]
    cycle_completed: bool
    cycle_time: float | None
    hard_stops: int
    metadata: dict[str, str] = field(default_factory=dict)
    stamp_skew: dict[str, StampSkew] = field(default_factory=dict)  # topic -> its messages stamped off the log time

    def of_class(self, which: EventClass) -> list[dict[str, Any]]:
        """The events of one class: accidents, incidents or passive contacts."""
        return [e for e in self.events if e["class"] == which.value]


def read_bag(path: Path, topics: InterfaceMap, stamp_skew_limit: float) -> BagSummary:
    """``stamp_skew_limit``: a header stamp further than this [s] from its log time is counted as skewed."""
    from rosbags.rosbag2 import Reader

    store = typestore()
    risk_topic = topics[Device.RISK_STATE].absolute
    accident_topic = topics[Device.ACCIDENTS].absolute
    mode_topic = topics[Channel.MODE_STATUS].absolute
    process_topic = topics[Device.PROCESS_STATUS].absolute
    wanted = {risk_topic, accident_topic, mode_topic, process_topic, "/clock"}
    recorded: Counter[str] = Counter()
    last_phases: dict[str, int] = {}
    factors: dict[str, FactorOutcome] = {}
    changes: list[tuple[float, str, str]] = []
    events: list[dict[str, Any]] = []
    modes: list[tuple[float, str]] = []
    cycle_time: float | None = None
    end = 0.0
    skew = StampSkewCounter(stamp_skew_limit, store)
    with Reader(path) as reader:
        metadata = custom_data(path)
        recorded.update({c.topic: 0 for c in reader.connections})
        origin = log_origin(reader)
        for connection, stamp, raw in reader.messages():
            recorded[connection.topic] += 1
            skew.add(connection.topic, connection.msgtype, stamp, raw)
            t = (stamp - origin) * 1e-9
            end = max(end, t)
            if connection.topic not in wanted:
                continue
            msg = store.deserialize_cdr(raw, connection.msgtype)
            if connection.topic == risk_topic:
                for name, phase in zip(msg.factor_names, msg.phases, strict=True):
                    outcome = factors.setdefault(name, FactorOutcome())
                    before = last_phases.get(name, int(FactorPhase.INACT))
                    if phase == before:
                        continue
                    last_phases[name] = int(phase)
                    changes.append((round(t, 6), name, FactorPhase(phase).name))
                    if phase in ACTIVE and before not in ACTIVE:
                        outcome.activated += 1
                    if phase == FactorPhase.MIT:
                        outcome.mitigated += 1
                    elif phase == FactorPhase.INACT and before in (FactorPhase.MIT, FactorPhase.RES):
                        outcome.resumed += 1
            elif connection.topic == accident_topic:
                events.append(ground_truth_event(t, msg))
            elif connection.topic == mode_topic:
                name = SafetyMode(msg.mode).name.lower()
                if not modes or modes[-1][1] != name:
                    modes.append((round(t, 6), name))
            elif connection.topic == process_topic and msg.cycle_completed and cycle_time is None:
                cycle_time = round(t, 3)
    in_mode: Counter[str] = Counter()
    for (t0, name), nxt in zip(modes, [*modes[1:], (end, "")], strict=True):
        in_mode[name] += nxt[0] - t0
    stops = sum(1 for _, name in modes if name == SafetyMode.STOPPED.name.lower())
    return BagSummary(dict(sorted(recorded.items())), round(end, 6), factors, changes, events,
                      {k: round(v, 3) for k, v in sorted(in_mode.items())}, modes, cycle_time is not None, cycle_time,
                      stops, metadata, skew.skewed())
