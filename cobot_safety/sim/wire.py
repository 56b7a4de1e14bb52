"""What the hosts put on the wire: their QoS profiles, time stamps, and the sender order.

Shared by the lockstep and the live host and by the clock, so that a profile or
a stamp's encoding has one home.
"""

from __future__ import annotations

from typing import Any

from builtin_interfaces.msg import Time as TimeMsg
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

# Payload topics: reliable, and deep enough for any one step's traffic (the steps bound it).
PAYLOAD_QOS = QoSProfile(depth=200, reliability=ReliabilityPolicy.RELIABLE)
# Handshake topics: late joiners still get what was said before they came.
LATCHED_QOS = QoSProfile(depth=200, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL,
                         history=HistoryPolicy.KEEP_LAST)
STEP_QOS = QoSProfile(depth=20, reliability=ReliabilityPolicy.RELIABLE)


def to_time_msg(seconds: float) -> TimeMsg:
    ns = round(seconds * 1e9)
    return TimeMsg(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def from_time_msg(stamp: Any) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


def sender_key(msg: Any) -> tuple[int, int, str]:
    """Sort key for topics with several publishers: the step, then who sent it (within one
    sender the arrival order is kept, the sort being stable).  The sender is the field that
    names it in the cell's messages: actor_id, requester, body_id (a region: each person
    reports their own), the bodies (an accident: the robot's or the welder's), or the
    header's frame_id.  Two senders with one key would be kept in arrival order, which
    between processes is DDS's."""
    who = (getattr(msg, "actor_id", "") or getattr(msg, "requester", "") or getattr(msg, "body_id", "")
           or ",".join(getattr(msg, "bodies", ())) or msg.header.frame_id)
    return (msg.header.stamp.sec, msg.header.stamp.nanosec, who)
