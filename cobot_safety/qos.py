"""The QoS with which the project meets devices it did not write, and the log of a QoS mismatch.

A subscriber that requests reliable delivery matches only reliable publishers:
a best-effort publisher (many LiDAR drivers, simulator bridges) is never
connected, and the subscriber receives nothing at all.  A best-effort
subscriber matches both kinds, so where a node that a real cell deploys reads
a device's topic (the range classifier's ``scan``, the process controller's
``joint_states``) it subscribes best-effort and volatile: whatever a driver
offers, its messages arrive.  From a lockstep member on the same host the
link is then best-effort too; the lockstep counts every message, so a loss
would stall the step rather than pass unseen, and the determinism tests
compare every message of a run.

The recorder does what ``ros2 bag record`` does for topics it finds in the
graph: it asks for what the publishers offer (best-effort if any of them is,
transient-local only if all of them are), so that it records every publisher
it finds and a latched status topic's last message too.

A mismatch that remains (a publisher offering less than a subscription
requests) is logged once per subscription, naming the topic and the policy:
it is never silent.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from rclpy.event_handler import QoSRequestedIncompatibleQoSInfo, SubscriptionEventCallbacks
from rclpy.qos import (
    DurabilityPolicy,
    HistoryPolicy,
    QoSProfile,
    ReliabilityPolicy,
    qos_policy_name_from_kind,
)

# Deep enough for any one lockstep step's traffic (the member drains it every step), as the
# lockstep's reliable payload topics are; a live reader that is busy for a while loses nothing
# to its own history either.
DEVICE_DEPTH = 200

DEVICE_QOS = QoSProfile(depth=DEVICE_DEPTH, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.BEST_EFFORT,
                        durability=DurabilityPolicy.VOLATILE)

# The UR driver's status topics (safety_mode, robot_mode, robot_program_running): reliable and
# transient-local, published only on change.  A subscription asks for the same to get the mode in
# force when it joins; the robot twin's UR face offers the same.
UR_LATCHED_QOS = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)

# The safety mode in force (safety/mode_status) is published only when it changes, by the robot
# twin and by the ur_adapter alike, so it is latched: a subscriber that matches after the last
# change (discovery is not symmetric: a reader can see the writer before the writer sees the
# reader) still gets the mode in force.  Publishers and subscribers of the topic use this one
# profile; it is as deep as the lockstep's payload topics, so a slow reader loses no status.
STATUS_QOS = QoSProfile(depth=DEVICE_DEPTH, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE,
                        durability=DurabilityPolicy.TRANSIENT_LOCAL)


def offered_qos(publishers: Iterable[Any], depth: int) -> QoSProfile:
    """The profile that matches every publisher in ``publishers`` (rclpy TopicEndpointInfo), as
    ``ros2 bag record`` chooses it: reliable unless one of them is best-effort, transient-local
    only if all of them are."""
    offers = [p.qos_profile for p in publishers]
    best_effort = any(q.reliability == ReliabilityPolicy.BEST_EFFORT for q in offers)
    latched = bool(offers) and all(q.durability == DurabilityPolicy.TRANSIENT_LOCAL for q in offers)
    return QoSProfile(depth=depth, history=HistoryPolicy.KEEP_LAST,
                      reliability=ReliabilityPolicy.BEST_EFFORT if best_effort else ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE)


def incompatible_qos_logged(logger: Any, topic: str) -> SubscriptionEventCallbacks:
    """Event callbacks for one subscription: the first incompatible publisher is logged as a
    warning with the topic and the policy that does not match; later ones stay quiet."""
    told = False

    def incompatible(info: QoSRequestedIncompatibleQoSInfo) -> None:
        nonlocal told
        if told:
            return
        told = True
        policy = qos_policy_name_from_kind(info.last_policy_kind)
        logger.warning(f"{topic}: a publisher offers a QoS incompatible with this subscription "
                       f"(policy {policy}); its messages are not received")

    return SubscriptionEventCallbacks(incompatible_qos=incompatible)
