"""The recorder's choice of QoS for a topic it finds in the graph: what its publishers offer."""

from __future__ import annotations

from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.topic_endpoint_info import TopicEndpointInfo

from cobot_safety.qos import DEVICE_QOS, offered_qos
from cobot_safety.sim.wire import LATCHED_QOS, PAYLOAD_QOS

BEST_EFFORT_DRIVER = QoSProfile(depth=1, reliability=ReliabilityPolicy.BEST_EFFORT)
RELIABLE_DRIVER = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE)  # sick_safetyscanners2's scan


def publishers(*profiles: QoSProfile) -> list[TopicEndpointInfo]:
    return [TopicEndpointInfo(qos_profile=p) for p in profiles]


def test_reliable_publishers_are_recorded_as_the_members_topics_are() -> None:
    assert offered_qos(publishers(RELIABLE_DRIVER, PAYLOAD_QOS), PAYLOAD_QOS.depth) == PAYLOAD_QOS


def test_one_best_effort_publisher_makes_the_recording_best_effort() -> None:
    chosen = offered_qos(publishers(RELIABLE_DRIVER, BEST_EFFORT_DRIVER), PAYLOAD_QOS.depth)
    assert chosen.reliability == ReliabilityPolicy.BEST_EFFORT
    assert chosen.durability == DurabilityPolicy.VOLATILE
    assert chosen.depth == PAYLOAD_QOS.depth


def test_latched_only_when_every_publisher_is_latched() -> None:
    assert offered_qos(publishers(LATCHED_QOS), 10).durability == DurabilityPolicy.TRANSIENT_LOCAL
    assert offered_qos(publishers(LATCHED_QOS, RELIABLE_DRIVER), 10).durability == DurabilityPolicy.VOLATILE


def test_the_device_profile_matches_both_kinds_of_driver() -> None:
    assert DEVICE_QOS.reliability == ReliabilityPolicy.BEST_EFFORT
    assert DEVICE_QOS.durability == DurabilityPolicy.VOLATILE
