"""The direct engine's payloads are the wire's: exactly as long as the CDR, so a bag reader that checks the size reads them."""

from __future__ import annotations

import pytest
from rosbags.serde import SerdeError
from sensor_msgs.msg import JointState, LaserScan

from cobot_safety.record.bags import typestore
from cobot_safety.run.direct import ExactCdr
from cobot_safety.sim.direct_bus import BusSubscription, MemoryBus, MemoryPublisher


def sent(bus: MemoryBus, msg) -> bytes:
    got: list[bytes] = []
    bus.subscribe(BusSubscription("reader", "/topic", got.append))
    MemoryPublisher(bus, "writer", type(msg), "/topic").publish(msg)
    bus.deliver()
    return got[0]


MESSAGES = [JointState(name=["base_x", "r_elbow"], position=[0.1, -1.2], velocity=[0.0, 0.5]),
            JointState(), LaserScan(ranges=[1.5, 2.0, 0.25], angle_increment=0.01)]


@pytest.mark.parametrize("msg", MESSAGES, ids=["joints", "empty", "scan"])
def test_a_payload_is_read_back_by_rosbags(msg) -> None:
    kind = f"sensor_msgs/msg/{type(msg).__name__}"
    data = sent(MemoryBus(cdr_size=ExactCdr()), msg)
    back = typestore().deserialize_cdr(data, kind)
    assert list(back.name if hasattr(back, "name") else back.ranges) == list(msg.name if hasattr(msg, "name") else msg.ranges)


def test_rclpy_alone_pads_past_the_message() -> None:
    """Why the bus cuts: rclpy's serialize_message gives Fast-CDR's estimated length, which rosbags refuses."""
    with pytest.raises(SerdeError, match="size mismatch"):
        typestore().deserialize_cdr(sent(MemoryBus(), MESSAGES[0]), "sensor_msgs/msg/JointState")
