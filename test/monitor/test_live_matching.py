"""A live monitor that joins a running cell judges only once it hears every publisher it sees.

The monitor node's core under a host written here (no ROS): the host says which subscriptions
are not yet matched, as rclpy's publisher counts would.  Before they are, what arrives is
counted and not judged; a publisher that never matches (incompatible QoS) delays the judging
by MATCH_WAIT_S at most, and is named.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from cobot_msgs.msg import SafetyModeRequest

from cobot_safety.encodings import SafetyMode
from cobot_safety.monitor.node import MATCH_WAIT_S, MonitorNode, build_parser
from cobot_safety.qos import STATUS_QOS
from cobot_safety.sim.core import Inbox, StepInfo
from cobot_safety.sim.wire import to_time_msg

START = 1_800_000_000.0  # ROS time of the cell, as on a real one


@dataclass
class Logger:
    lines: list[tuple[str, str]] = field(default_factory=list)

    def info(self, text: str) -> None:
        self.lines.append(("info", text))

    def warning(self, text: str) -> None:
        self.lines.append(("warning", text))


@dataclass
class Sent:
    messages: list[Any] = field(default_factory=list)

    def publish(self, msg: Any) -> None:
        self.messages.append(msg)


@dataclass
class Host:
    waiting: list[str]  # the subscriptions not yet matched
    logger: Logger = field(default_factory=Logger)
    sent: dict[str, Sent] = field(default_factory=dict)
    qos: dict[str, Any] = field(default_factory=dict)
    now: float = START

    def publisher(self, msg_type: Any, topic: str, qos: Any = None) -> Sent:
        return self.sent.setdefault(topic, Sent())

    def subscription(self, msg_type: Any, topic: str, sort_key: Any = None, raw: bool = False, qos: Any = None) -> str:
        self.qos["/" + topic] = qos
        return "/" + topic

    def stamp(self) -> Any:
        return to_time_msg(self.now)

    def unmatched(self) -> list[str]:
        return list(self.waiting)

    def get_name(self) -> str:
        return "monitor"

    def get_logger(self) -> Logger:
        return self.logger


def monitor(waiting: list[str]) -> tuple[MonitorNode, Host]:
    host = Host(waiting)
    node = MonitorNode(build_parser().parse_args([]), host)
    node.on_start(START)
    return node, host


def turn(node: MonitorNode, host: Host, t: float, *messages: tuple[str, Any]) -> None:
    host.now = START + t
    topics = sorted({topic for topic, _ in messages})
    node.on_step(StepInfo(0, START + t, 0.1), Inbox(topics, {topic: [m for tp, m in messages if tp == topic]
                                                             for topic in topics}))


def mode(value: SafetyMode) -> tuple[str, SafetyModeRequest]:
    return "/safety/mode_status", SafetyModeRequest(mode=int(value), requester="robot")


def test_what_arrives_before_every_publisher_is_matched_is_counted_not_judged() -> None:
    node, host = monitor(["/robot/status"])
    assert host.qos["/safety/mode_status"] == STATUS_QOS  # latched: the mode in force reaches a late monitor
    turn(node, host, 0.1, mode(SafetyMode.NORMAL))
    turn(node, host, 0.2, mode(SafetyMode.PFLIM))
    assert (node.origin, node.unjudged, node.monitor.messages) == (None, 2, 0)
    assert not any(s.messages for s in host.sent.values())  # no verdicts, no diagnostics: it does not judge yet
    host.waiting = []
    turn(node, host, 0.3, mode(SafetyMode.NORMAL))
    assert node.origin == START + 0.3 and node.monitor.messages == 1 and node.unjudged == 2
    assert host.logger.lines[-1][0] == "info" and "matched every publisher after 0.30 s" in host.logger.lines[-1][1]


def test_a_publisher_that_never_matches_delays_the_judging_a_bounded_time_and_is_named() -> None:
    node, host = monitor(["/welder/status"])
    turn(node, host, MATCH_WAIT_S / 2, mode(SafetyMode.NORMAL))
    assert node.origin is None and node.unjudged == 1
    turn(node, host, MATCH_WAIT_S + 0.1, mode(SafetyMode.NORMAL))
    assert node.origin == START + MATCH_WAIT_S + 0.1 and node.monitor.messages == 1
    level, text = host.logger.lines[-1]
    assert level == "warning" and "not matched with every publisher of: /welder/status" in text
    assert node.summary()["unjudged"] == 1
