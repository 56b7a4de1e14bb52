"""The direct host: runs a node's core in memory, a member of a lockstep run without DDS.

The same :class:`~cobot_safety.sim.core.NodeCore` as the lockstep host
(cobot_safety.sim.member) and the live host, in a plain object instead of an
rclpy node: publishers count and serialise onto the in-memory bus
(cobot_safety.sim.direct_bus), subscriptions buffer what the bus delivers
(deserialised, or the raw CDR for ``raw=True``), and the core's turn gets its
inbox in the canonical order every host uses (``Inbox.canonical``: the
subscriptions' order, then the sort key, then arrival).  The clock
(cobot_safety.sim.direct_clock) calls ``match``, ``run`` and ``stop`` where the
lockstep host would get MATCH, a step and STOP; every call into the core is
guarded (sim.crash), so a core that raises leaves the run as it does composed.

No rclpy context exists: parameters are their defaults (there are no ROS
arguments; an option a parameter mirrors gives its default), the logger is
rclpy's named logger, and the ROS graph a core asks about is the bus's.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from builtin_interfaces.msg import Time as TimeMsg
from rclpy.logging import get_logger
from rclpy.qos import QoSProfile

from cobot_safety.sim.core import Inbox, NodeCore, StepInfo
from cobot_safety.sim.crash import CrashGuard
from cobot_safety.sim.direct_bus import BusSubscription, MemoryBus, MemoryEndpoint, MemoryPublisher
from cobot_safety.sim.host_base import CountingPublisher, type_name
from cobot_safety.sim.protocol import EVERYTHING, Declaration, InputGate, Phase
from cobot_safety.sim.wire import PAYLOAD_QOS, from_time_msg, to_time_msg


class LostMessages(RuntimeError):
    """The bus did not deliver what the clock counted: a fault of the direct host, never of a core."""


class ParameterAlreadyDeclared(ValueError):
    """As rclpy refuses a parameter declared twice on one node."""


@dataclass(frozen=True)
class DirectParameter:
    """What Node.declare_parameter returns, as far as a core reads it."""

    name: str
    value: Any


class DirectHost(CrashGuard):
    """Hosts one core on the in-memory bus.  ``attach`` the core once it has created its endpoints."""

    def __init__(self, name: str, phase: Phase, bus: MemoryBus) -> None:
        self.name = name
        self.phase = phase
        self.bus = bus
        self.core: NodeCore | None = None
        self._counted: dict[str, CountingPublisher] = {}
        self._subs: dict[str, Any] = {}  # topic -> message class: the subscriptions' order
        self._sort_keys: dict[str, Callable[[Any], Any] | None] = {}
        self._buffers: dict[str, list[Any]] = {}
        self._gate = InputGate()
        self._parameters: dict[str, DirectParameter] = {}
        self._last_stamp: float | None = None
        self._logger = get_logger(name)
        self.finished = False
        self.stopped_cleanly = False
        self.steps_run = 0
        self.timeline: list[tuple[int, float, float]] = []  # (step, monotonic start, end) of each phase run

    # ------------------------------------------------------------ the Host protocol
    def publisher(self, msg_type: Any, topic: str, qos: QoSProfile = PAYLOAD_QOS) -> CountingPublisher:
        """In memory every message reaches every subscriber; ``qos`` is what the graph shows (the recorder's offer)."""
        pub = CountingPublisher(MemoryPublisher(self.bus, self.name, msg_type, self.bus.resolve(topic, self.name), qos))
        self._counted[pub.topic] = pub
        return pub

    def subscription(self, msg_type: Any, topic: str, sort_key: Callable[[Any], Any] | None = None,
                     raw: bool = False, qos: QoSProfile = PAYLOAD_QOS) -> str:
        """Messages of ``topic`` for the core; returns the resolved name.  In memory every
        publisher is reliable, so ``qos`` changes nothing."""
        name = self.bus.resolve(topic, self.name)

        def arrived(data: bytes) -> None:
            self._buffers.setdefault(name, []).append(data if raw else self.bus.decode(data, msg_type))
            self._gate.arrived(name)

        self.bus.subscribe(BusSubscription(self.name, name, arrived))
        self._subs[name] = msg_type
        self._sort_keys[name] = sort_key
        return name

    def unmatched(self) -> list[str]:
        """In memory every subscription reaches every publisher from the start."""
        return []

    def stamp(self) -> TimeMsg:
        """The current step's sim time, for message headers."""
        return to_time_msg(self._last_stamp or 0.0)

    def get_name(self) -> str:
        return self.name

    def get_logger(self) -> Any:
        return self._logger

    def declare_parameter(self, name: str, value: Any, descriptor: Any = None) -> DirectParameter:
        if name in self._parameters:
            raise ParameterAlreadyDeclared(f"parameter {name!r} has already been declared")
        self._parameters[name] = DirectParameter(name, value)
        return self._parameters[name]

    def get_topic_names_and_types(self) -> list[tuple[str, list[str]]]:
        return self.bus.topic_names_and_types()

    def get_publishers_info_by_topic(self, topic: str) -> list[MemoryEndpoint]:
        return self.bus.publishers_info(topic)

    # ------------------------------------------------------------ the lockstep run
    def attach(self, core: NodeCore) -> None:
        self.core = core

    def declaration(self) -> Declaration:
        assert self.core is not None
        subscribes = (EVERYTHING,) if self.core.records_everything else tuple(self._subs)
        return Declaration(self.name, self.phase, {t: type_name(p.msg_type) for t, p in self._counted.items()},
                           subscribes)

    def match(self, topics: list[tuple[str, str, int]]) -> None:
        """MATCH: the run's topics (the recorder subscribes to them), then the graph poll."""
        assert self.core is not None
        self.core.on_match(topics)
        self.core.on_poll()

    def expect(self, totals: dict[str, int]) -> None:
        """A phase begins: ``totals`` is what members published before it, and all of it that
        this core reads has been delivered (the lockstep host waits for it; the bus has it)."""
        self._gate.expect(totals, self._subs)
        if missing := self._gate.missing():
            raise LostMessages(f"{self.name}: a phase would run without {missing} messages")

    def run(self, step: int, stamp_s: float) -> dict[str, int]:
        """The core's phase of ``step``; returns its cumulative counts (the DONE acknowledgement)."""
        stamp = from_time_msg(to_time_msg(stamp_s))  # the stamp as the lockstep host reads it off the wire
        info = StepInfo(step, stamp, 0.0 if self._last_stamp is None else stamp - self._last_stamp)
        self._last_stamp = stamp
        inbox = self._take_inbox()
        started = time.monotonic()
        assert self.core is not None
        self.core.on_step(info, inbox)
        self.timeline.append((step, started, time.monotonic()))
        self.steps_run += 1
        return self.published()

    def stop(self, totals: dict[str, int]) -> dict[str, int]:
        """STOP: what arrived after the last turn, with the totals of the topics this core reads."""
        self._gate.expect(totals, self._subs)
        assert self.core is not None
        self.core.on_stop(self._take_inbox(), dict(self._gate.expected))
        self.stopped_cleanly = self.finished = True
        return self.published()

    def _take_inbox(self) -> Inbox:
        buffered, self._buffers = self._buffers, {}
        return Inbox.canonical(list(self._subs), buffered, self._sort_keys)

    def published(self) -> dict[str, int]:
        return {t: p.count for t, p in self._counted.items()}

    def summary(self) -> dict[str, Any]:
        """The lockstep host's summary, key for key."""
        mine = {"node": self.name, "steps": self.steps_run, "stopped_cleanly": self.stopped_cleanly,
                "published": self.published(), "received": dict(self._gate.received), "timeline": self.timeline}
        return {**mine, **(self.core.summary() if self.core is not None else {})}

    def destroy_node(self) -> None:
        """The node goes away: its core's last word, and the bus forgets its endpoints."""
        self.bus.leave(self.name)
        if self.core is not None:
            self.core.on_destroy()
