"""The direct host and its clock, in memory: real cores (written here), real CDR, the real lockstep clock.

The cores below are shaped like the cell's: they create their endpoints
through the host in the constructor, publish stamped messages in ``on_step``
and read their inbox; nothing is mocked.
"""

from __future__ import annotations

import argparse

import pytest
import rclpy
from rclpy.serialization import deserialize_message
from sensor_msgs.msg import JointState
from std_msgs.msg import String

from cobot_safety.sim.clock_terms import GONE
from cobot_safety.sim.core import NodeCore
from cobot_safety.sim.direct import DirectHost, ParameterAlreadyDeclared
from cobot_safety.sim.direct_bus import MemoryBus, RemapError
from cobot_safety.sim.direct_clock import DirectClock
from cobot_safety.sim.parameters import POSITIVE
from cobot_safety.sim.protocol import Phase
from cobot_safety.sim.wire import sender_key


class Talker(NodeCore):
    """Publishes one JointState per step, stamped, named after itself (frame_id: the sort key's sender)."""

    phase = Phase.HUMANS

    def __init__(self, host, phase: Phase = Phase.HUMANS, crash_at: int | None = None, sender: str = "") -> None:
        super().__init__(host)
        self.phase = phase
        self.crash_at = crash_at
        self.sender = sender or self.get_name()
        self.pub = self.publisher(JointState, "joints")

    def on_step(self, step, inbox) -> None:
        if step.step == self.crash_at:
            raise ValueError("bad joint count")
        msg = JointState(name=[self.get_name()], position=[float(step.step)])
        msg.header.stamp = self.stamp()
        msg.header.frame_id = self.sender
        self.pub.publish(msg)


class Noter(NodeCore):
    def __init__(self, host, phase: Phase) -> None:
        super().__init__(host)
        self.phase = phase
        self.pub = self.publisher(String, "notes")

    def on_step(self, step, inbox) -> None:
        self.pub.publish(String(data="n"))


class Listener(NodeCore):
    """Keeps what every turn saw: (step, [(topic, message)])."""

    def __init__(self, host, phase: Phase = Phase.CONTROL, raw: bool = False) -> None:
        super().__init__(host)
        self.phase = phase
        self.seen: list[tuple[int, list]] = []
        self.t_joints = self.subscription(JointState, "joints", sort_key=None if raw else sender_key, raw=raw)
        self.t_notes = self.subscription(String, "notes")

    def on_step(self, step, inbox) -> None:
        self.seen.append((step.step, inbox.everything()))


def hosted(bus: MemoryBus, name: str, make, phase: Phase, **kwargs) -> DirectHost:
    host = DirectHost(name, phase, bus)
    host.attach(make(host, phase=phase, **kwargs))
    return host


def clock_args(members: list[str], sim_limit: float = 0.3, **changes) -> argparse.Namespace:
    args = dict(members=",".join(members), step=0.1, rate=0.0, sim_limit=sim_limit, linger=0.0, until_cycle=False,
                process_status="process/status", live=False)
    return argparse.Namespace(**{**args, **changes})


def run(hosts: list[DirectHost], bus: MemoryBus, **changes) -> DirectClock:
    clock = DirectClock(clock_args([h.name for h in hosts], **changes), bus, {h.name: h for h in hosts})
    clock.run(lambda: False)
    return clock


def test_the_inbox_is_in_canonical_order_whoever_published_first() -> None:
    bus = MemoryBus()
    # the members run in name order, so "zed" arrives first; the sort key (stamp, sender) puts "amy" first
    talkers = [hosted(bus, name, Talker, Phase.HUMANS, sender=sender) for name, sender in (("a", "zed"), ("b", "amy"))]
    listener = hosted(bus, "listener", Listener, Phase.CONTROL)
    unsorted = hosted(bus, "unsorted", Listener, Phase.CONTROL, raw=True)
    notes = hosted(bus, "notes", Noter, Phase.HUMANS)
    run([*talkers, notes, listener, unsorted], bus)
    for step, seen in listener.core.seen:
        # the topics in the order of the subscriptions, each in its canonical order
        assert [(t, getattr(m, "header", m).frame_id if t == "/joints" else m.data) for t, m in seen] == \
            [("/joints", "amy"), ("/joints", "zed"), ("/notes", "n")]
        assert all(m.position[0] == step for t, m in seen if t == "/joints")
    assert [s for s, _ in listener.core.seen] == [0, 1, 2, 3]
    senders = [deserialize_message(m, JointState).header.frame_id for _, seen in unsorted.core.seen for t, m in seen
               if t == "/joints"]
    assert senders[:2] == ["zed", "amy"]  # no sort key: arrival order


def test_raw_subscribers_get_the_cdr_and_the_others_a_message() -> None:
    bus = MemoryBus()
    talker = hosted(bus, "talker", Talker, Phase.HUMANS)
    raw = hosted(bus, "raw", Listener, Phase.RECORD, raw=True)
    cooked = hosted(bus, "cooked", Listener, Phase.CONTROL)
    run([talker, raw, cooked], bus, sim_limit=0.0001)
    [(_, [(topic, data)])] = raw.core.seen
    [(_, [(_, msg)])] = cooked.core.seen
    assert topic == "/joints" and isinstance(data, bytes)
    assert deserialize_message(data, JointState) == msg and msg.name == ["talker"]
    # (not compared byte for byte: rclpy's serialisation leaves padding bytes undefined; test_direct_cdr pins the size)


def test_a_phase_sees_what_was_published_before_it_and_its_own_phase_only_next_step() -> None:
    bus = MemoryBus()
    talker = hosted(bus, "talker", Talker, Phase.SENSORS)
    before = hosted(bus, "before", Listener, Phase.HUMANS)
    same = hosted(bus, "watcher", Listener, Phase.SENSORS)  # runs after the talker (name order)
    after = hosted(bus, "after", Listener, Phase.CONTROL)
    run([talker, before, same, after], bus)
    published_in = {name: [[m.position[0] for _, m in seen] for _, seen in h.core.seen]
                    for name, h in (("before", before), ("same", same), ("after", after))}
    assert published_in["after"] == [[0.0], [1.0], [2.0], [3.0]]  # the same step
    assert published_in["before"] == [[], [0.0], [1.0], [2.0]]  # the step before
    assert published_in["same"] == [[], [0.0], [1.0], [2.0]]  # same phase: the step before, never racing


def test_counts_go_to_the_clock_and_into_both_summaries() -> None:
    bus = MemoryBus()
    talker = hosted(bus, "talker", Talker, Phase.HUMANS)
    listener = hosted(bus, "listener", Listener, Phase.CONTROL)
    clock = run([talker, listener], bus)
    assert clock.finished is not None and clock.finished.ok
    s = clock.summary()
    assert s["published"] == {"/clock": 4, "/joints": 4} and s["steps"] == 4 and s["sim_seconds"] == pytest.approx(0.3)
    assert s["members"] == ["listener", "talker"] and s["phases"] == ["HUMANS", "CONTROL"] and s["dropped"] == {}
    assert talker.summary()["published"] == {"/joints": 4} and listener.summary()["received"] == {"/joints": 4}
    assert listener.summary()["stopped_cleanly"] and listener.summary()["steps"] == 4


def test_a_core_that_raises_leaves_the_run_and_the_others_go_on() -> None:
    bus = MemoryBus()
    crashing = hosted(bus, "crashing", Talker, Phase.HUMANS, crash_at=2)
    steady = hosted(bus, "steady", Talker, Phase.HUMANS)
    listener = hosted(bus, "listener", Listener, Phase.CONTROL)
    clock = DirectClock(clock_args(["crashing", "steady", "listener"]), bus,
                        {h.name: h for h in (crashing, steady, listener)})
    told = []
    clock.on_crash = lambda name, host: told.append((name, str(host.crash)))
    clock.run(lambda: False)
    assert told == [("crashing", "bad joint count")]
    assert clock.core.dropped == {"crashing": GONE} and clock.core.dropped_at == {"crashing": pytest.approx(0.2)}
    assert clock.finished is not None and clock.finished.ok  # the clock ran on; the host decides the run failed
    senders = [[m.header.frame_id for _, m in seen] for _, seen in listener.core.seen]
    assert senders == [["crashing", "steady"], ["crashing", "steady"], ["steady"], ["steady"]]
    assert "crashing" not in clock.hosts and bus.subscription_count("/joints") == 1


def test_no_rclpy_context_is_created() -> None:
    bus = MemoryBus()
    run([hosted(bus, "talker", Talker, Phase.HUMANS), hosted(bus, "listener", Listener, Phase.CONTROL)], bus)
    assert not rclpy.ok()


def test_parameters_are_their_defaults_and_declared_once() -> None:
    bus = MemoryBus()
    host = hosted(bus, "talker", Talker, Phase.HUMANS)
    assert host.core.parameter("rate", 2.5, POSITIVE, "a rate") == 2.5
    with pytest.raises(ParameterAlreadyDeclared):
        host.core.parameter("rate", 2.5, POSITIVE, "a rate")


def test_remaps_apply_to_every_node_and_odd_rules_are_refused() -> None:
    bus = MemoryBus(("joints:=arm/joints", "/notes:=/log"))
    talker = hosted(bus, "talker", Talker, Phase.HUMANS)
    listener = hosted(bus, "listener", Listener, Phase.CONTROL)
    assert talker.core.pub.topic == "/arm/joints" and listener.core.t_notes == "/log"
    assert bus.topic_names_and_types() == [("/arm/joints", ["sensor_msgs/msg/JointState"])]
    for rule in ("robot:scan:=x", "__node:=other", "scan"):
        with pytest.raises(RemapError):
            MemoryBus((rule,))
