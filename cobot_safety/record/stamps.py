"""Header stamps against log times: which topics carry stamps from another clock than the recorder's.

A bag's log time is the receiver's clock (the snooper's sim time in the lockstep,
ROS time live, as ``ros2 bag record``); a message's ``header.stamp`` is its
sender's.  A driver outside the run may stamp with a clock of its own (wall time
inside a sim-time bag, or a clock an hour ahead).  The verifier and the summary
read only log times, so such stamps change no verdict; but they are counted per
topic and reported, so a wrong clock is seen instead of mixed in silently.  A skew
is reported, not a failure: the run's own times are right, a device's are not.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from pathlib import Path
from typing import Any

HEADER = "std_msgs/msg/Header"
CDR_LITTLE_ENDIAN = 1  # the second byte of the CDR encapsulation header


@dataclass(frozen=True)
class StampSkew:
    """One topic's messages stamped further than the limit from the time they were recorded."""

    messages: int  # messages of the topic with a header stamp
    skewed: int  # of those, stamped further than the limit from their log time
    largest_s: float  # the largest offset seen, stamp minus log time: > 0 ahead of the receiver

    def to_json(self) -> dict[str, Any]:
        return {"messages": self.messages, "skewed": self.skewed, "largest_s": self.largest_s}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> StampSkew:
        return cls(messages=data["messages"], skewed=data["skewed"], largest_s=data["largest_s"])

    def describe(self, topic: str) -> str:
        """'/cell/distance: 412 of 412 messages stamped up to 3600.0 s ahead of the receiver'."""
        side = "ahead of" if self.largest_s > 0 else "behind"
        return (f"{topic}: {self.skewed} of {self.messages} messages stamped up to {abs(self.largest_s):.1f} s "
                f"{side} the receiver")


class StampSkewCounter:
    """Fed every message of a bag in turn (the readers' own loops), it counts the skewed stamps."""

    def __init__(self, limit_s: float, store: Any) -> None:
        self.limit_ns = round(limit_s * 1e9)
        self.store = store
        self._header_first: dict[str, bool | None] = {}  # type -> header is its first field; None: no header
        self._messages: dict[str, int] = {}
        self._skewed: dict[str, int] = {}
        self._largest: dict[str, int] = {}

    def add(self, topic: str, msgtype: str, log_ns: int, raw: bytes) -> None:
        stamp = self._stamp_ns(msgtype, raw)
        if stamp is None:
            return
        offset = stamp - log_ns
        self._messages[topic] = self._messages.get(topic, 0) + 1
        if abs(offset) > abs(self._largest.get(topic, 0)):
            self._largest[topic] = offset
        if abs(offset) > self.limit_ns:
            self._skewed[topic] = self._skewed.get(topic, 0) + 1

    def skewed(self) -> dict[str, StampSkew]:
        """The topics with at least one skewed message, by name."""
        return {t: StampSkew(self._messages[t], n, round(self._largest[t] * 1e-9, 6))
                for t, n in sorted(self._skewed.items())}

    def _stamp_ns(self, msgtype: str, raw: bytes) -> int | None:
        if msgtype not in self._header_first:
            fields = self.store.fielddefs[msgtype][1]
            names = [name for name, (_kind, sub) in fields if sub == HEADER]
            self._header_first[msgtype] = None if "header" not in names else fields[0][0] == "header"
        first = self._header_first[msgtype]
        if first is None:
            return None
        if first:  # CDR: 4 bytes encapsulation, then the stamp's int32 sec and uint32 nanosec
            order = "<" if raw[1] == CDR_LITTLE_ENDIAN else ">"
            sec, nanosec = struct.unpack_from(order + "iI", raw, 4)
        else:
            stamp = self.store.deserialize_cdr(raw, msgtype).header.stamp
            sec, nanosec = stamp.sec, stamp.nanosec
        return sec * 1_000_000_000 + nanosec


def stamp_skew(bag: Path, limit_s: float) -> dict[str, StampSkew]:
    """The topics of ``bag`` with messages stamped more than ``limit_s`` from their log time."""
    from rosbags.rosbag2 import Reader

    from cobot_safety.record.bags import typestore

    counter = StampSkewCounter(limit_s, typestore())
    with Reader(Path(bag)) as reader:
        for connection, log_ns, raw in reader.messages():
            counter.add(connection.topic, connection.msgtype, log_ns, raw)
    return counter.skewed()
