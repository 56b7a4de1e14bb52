"""A node's core: its endpoints, what it does with what arrived, and the time; no host.

Every node of the cell is written once, as a :class:`NodeCore`.  A host runs it:
the lockstep host (cobot_safety.sim.member) once per phase of every step, with
the step's messages in canonical order and the step's sim time; the live host
(cobot_safety.sim.live) on its own timer and, for event-driven nodes, on every
arriving message, with the ROS clock's time.  The core asks its host for
publishers and subscriptions and for the stamp of the current turn, and never
learns which host it has, so the twin's deterministic run and a real cell run
the same code.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol

from rclpy.qos import QoSProfile

from cobot_safety.sim.parameters import POSITIVE, Check, Mirrored, declare
from cobot_safety.sim.protocol import Phase
from cobot_safety.sim.wire import PAYLOAD_QOS


@dataclass(frozen=True)
class StepInfo:
    """One turn of a core: a lockstep phase, a live timer tick, or one live arrival."""

    step: int
    stamp_s: float  # the turn's time: sim time (lockstep) or ROS time (live)
    dt_s: float  # time since the core's previous turn (0 for the first)
    heartbeat: bool = True  # a regular turn (every lockstep step, every live timer tick), not an arrival


@dataclass(frozen=True)
class LiveTiming:
    """How a live host runs a core: on a timer, on every arrival, or both.

    ``rate_hz`` is the timer's rate on the node's clock (it fires on wall time
    whether or not anything arrived), ``on_arrival`` makes the core event-driven."""

    rate_hz: float | None = None
    on_arrival: bool = False

    def __post_init__(self) -> None:
        if self.rate_hz is None and not self.on_arrival:
            raise ValueError("a live node needs a rate, on-arrival turns, or both")
        if self.rate_hz is not None and not self.rate_hz > 0:
            raise ValueError(f"expected a rate > 0 Hz, found {self.rate_hz}")


class Inbox:
    """The messages that arrived since the core's last turn, in canonical order."""

    def __init__(self, order: list[str], items: dict[str, list[Any]]) -> None:
        self._order = order
        self._items = items

    @classmethod
    def canonical(cls, order: list[str], buffered: dict[str, list[Any]],
                  sort_keys: dict[str, Callable[[Any], Any] | None]) -> Inbox:
        """What a host buffered, each topic in the order of its sort key (then arrival), the
        topics in the order of the subscriptions: every host hands a core the same inbox."""
        items: dict[str, list[Any]] = {}
        for topic, messages in buffered.items():
            if messages:
                key = sort_keys.get(topic)
                items[topic] = sorted(messages, key=key) if key is not None else list(messages)
        return cls(order, items)

    def all(self, topic: str) -> list[Any]:
        return self._items.get(topic, [])

    def latest(self, topic: str) -> Any | None:
        items = self._items.get(topic)
        return items[-1] if items else None

    def everything(self) -> list[tuple[str, Any]]:
        return [(t, m) for t in self._order for m in self._items.get(t, [])]


class Publisher(Protocol):
    topic: str
    count: int

    def publish(self, msg: Any) -> None: ...


class Host(Protocol):
    """What a core may ask of the node that hosts it."""

    def publisher(self, msg_type: Any, topic: str, qos: QoSProfile = PAYLOAD_QOS) -> Publisher: ...

    def subscription(self, msg_type: Any, topic: str, sort_key: Callable[[Any], Any] | None = None,
                     raw: bool = False, qos: QoSProfile = PAYLOAD_QOS) -> str: ...

    def stamp(self) -> Any: ...

    def unmatched(self) -> list[str]: ...

    def get_name(self) -> str: ...

    def get_logger(self) -> Any: ...

    def declare_parameter(self, name: str, value: Any, descriptor: Any) -> Any: ...


class NodeCore:
    """Base of every node of the cell.  Subclasses create endpoints through the host in their
    constructor and implement ``on_step``; the class attributes say where the lockstep host
    runs them (``phase``) and how the live host does (``live_timing``)."""

    phase: Phase = Phase.CONTROL
    records_everything = False  # the recorder: subscribes to every topic of the run

    def __init__(self, host: Any) -> None:
        self.host = host

    # ------------------------------------------------------------ asked of the host
    def publisher(self, msg_type: Any, topic: str, qos: QoSProfile = PAYLOAD_QOS) -> Publisher:
        """A publisher on ``topic``; ``qos``: STATUS_QOS for a status published only on change."""
        return self.host.publisher(msg_type, topic, qos=qos)

    def subscription(self, msg_type: Any, topic: str, sort_key: Callable[[Any], Any] | None = None,
                     raw: bool = False, qos: QoSProfile = PAYLOAD_QOS) -> str:
        """Messages of ``topic`` for ``on_step``; returns the resolved topic name.  ``qos``:
        DEVICE_QOS for a device's topic, which a driver may publish best-effort."""
        return self.host.subscription(msg_type, topic, sort_key=sort_key, raw=raw, qos=qos)

    def stamp(self) -> Any:
        """The current turn's time, for message headers."""
        return self.host.stamp()

    def unmatched(self) -> list[str]:
        """The core's subscriptions not yet matched with every publisher the host's graph shows: live,
        a node that joins a running cell misses what those publishers send until they are.  Lockstep,
        the MATCH handshake has seen to it before the first step; in memory nothing is ever unmatched."""
        return self.host.unmatched()

    def get_name(self) -> str:
        return self.host.get_name()

    def get_logger(self) -> Any:
        return self.host.get_logger()

    def parameter(self, name: str, default: Any, check: Check, description: str,
                  mirrors: Mirrored | None = None) -> Any:
        """A setting as a ROS parameter of the host: ``default`` (the config file's value) unless
        set with ``-p``/``--params-file``; a value ``check`` refuses raises ParameterError."""
        return declare(self.host, name, default, check, description, mirrors)

    def live_rate(self, default_hz: float) -> float:
        """A live timer's rate: the ROS parameter ``live_rate`` (default: the config file's)."""
        return self.parameter("live_rate", default_hz, POSITIVE, "live: the node's turns per second of wall time (Hz)")

    # ------------------------------------------------------------ for subclasses
    def live_timing(self) -> LiveTiming:
        raise NotImplementedError(f"{type(self).__name__} does not say how it runs live")

    def on_step(self, step: StepInfo, inbox: Inbox) -> None:
        raise NotImplementedError

    def on_match(self, topics: list[tuple[str, str, int]]) -> None:
        """The run's topics (name, type, publishers), once known (the recorder subscribes to them)."""

    def on_start(self, stamp_s: float) -> None:
        """Live: the lead said START (or, without a lead, the node began) at ROS time ``stamp_s``; the
        recorder begins the bag (the monitor counts its times from its first message after it)."""

    def on_poll(self) -> None:
        """Called often from the spin loop (the recorder looks for new topics in the graph)."""

    def on_stop(self, inbox: Inbox, expected: dict[str, int]) -> None:
        """The run is over (``inbox``: what arrived after the last turn; ``expected``: what members
        published on the topics this core reads): write what must be written."""

    def on_destroy(self) -> None:
        """The node goes away, stopped or not."""

    def summary(self) -> dict[str, Any]:
        """The core's own figures for the node's summary."""
        return {}
