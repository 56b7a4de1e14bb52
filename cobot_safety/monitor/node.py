"""monitor: the runtime properties checked while the cell runs, with the offline verifier's verdicts.

It subscribes to exactly the topics the verifier reads (the interface file,
so a remapped or real cell works), feeds the monitor core in the order the
recorder writes the bag (topic by topic, each in its canonical order), and
publishes a MonitorVerdict on ``monitor/verdicts`` at every change and a
DiagnosticArray on ``/diagnostics`` at every change and once a second.
Lockstep it runs in the recorder's phase, when every message of the step has
arrived, so a verdict is known within the step of its deciding message;
live it turns on every arrival and on a 1 Hz timer.  Times are seconds from
its first turn (a lockstep run's sim time) or, live, from its first message after the
lead's START: the bag's start, which the verifier counts from, is the recorder's receive time of
the run's first message.  Live, it judges only once its subscriptions have matched every publisher
it sees (at most MATCH_WAIT_S after its start); what arrived before is counted, not judged.
At the end (STOP, Ctrl-C) the verifier's finite-trace rule gives the final
verdicts, which go into the node's summary (run_graph --monitor puts them
into the run's).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any

from cobot_safety.config.folder import ConfigFolder
from cobot_safety.interface.topics import Channel, Device
from cobot_safety.monitor.core import Monitor
from cobot_safety.monitor.decide import Status
from cobot_safety.monitor.outputs import diagnostic_array, final_status, verdict_message
from cobot_safety.node_common import SAFETY_CONTROLLER, add_common
from cobot_safety.qos import STATUS_QOS
from cobot_safety.sim.core import Inbox, LiveTiming, NodeCore, StepInfo
from cobot_safety.sim.hosting import hosted_process
from cobot_safety.sim.protocol import Phase
from cobot_safety.sim.wire import PAYLOAD_QOS, sender_key

DIAGNOSTICS_PERIOD_S = 1.0
# live: the longest the monitor waits, from its start, for its subscriptions to match every publisher its
# graph shows; then it judges anyway and names the topics (a publisher of incompatible QoS never matches)
MATCH_WAIT_S = 5.0


def _message_class(kind: str) -> Any:
    module, _, name = kind.split("/")
    return getattr(__import__(f"{module}.msg", fromlist=[name]), name)


class MonitorNode(NodeCore):
    phase = Phase.RECORD  # after every other phase of the step: its inbox is the step's whole stream
    default_name = "monitor"

    def __init__(self, args: argparse.Namespace, host: Any) -> None:
        super().__init__(host)
        from cobot_safety.verify.run import verify_plan

        setup = ConfigFolder.shared(args.config)
        if args.interface is not None:  # a cell's own topic names (deploy --monitor passes its --interface)
            setup.use_interface(args.interface)
        self.monitor = Monitor(verify_plan(args.props, setup.topics, args.controller_name))
        self.names: dict[str, str] = {}  # the subscription's resolved name -> the interface file's
        self.several: set[str] = set()  # topics with several publishers: sorted by sender, as the recorder does
        # the safety mode in force is latched (qos.STATUS_QOS): a monitor that starts after the cell, as deploy's
        # does, gets it too, not only the changes after it joined
        latched = setup.topic(Channel.MODE_STATUS).lstrip("/")
        for topic, kind in sorted(self.monitor.topics.items()):
            resolved = self.subscription(_message_class(kind), topic.lstrip("/"),
                                         sort_key=lambda msg, name=topic: self._order(name, msg),
                                         qos=STATUS_QOS if topic.lstrip("/") == latched else PAYLOAD_QOS)
            self.names[resolved] = topic
        self.verdicts = self.publisher(_message_class("cobot_msgs/msg/MonitorVerdict"), setup.topic(Device.MONITOR_VERDICTS))
        self.diagnostics = self.publisher(_message_class("diagnostic_msgs/msg/DiagnosticArray"), setup.topic(Device.DIAGNOSTICS))
        self.factors = {o.prop.name: o.prop.factor for o in self.monitor.online}
        self.origin: float | None = None
        self.live_start: float | None = None  # live: the lead's START (ROS time)
        self.matched = False  # live: every publisher it sees is matched (or MATCH_WAIT_S passed)
        self.unjudged = 0  # live: messages that arrived before that, and were not judged
        self.last_diagnostics: float | None = None
        self.latencies: list[float] = []  # s: per turn with a change, its start to the diagnostics' publish
        self.final: list[Any] = []

    def _order(self, topic: str, msg: Any) -> Any:
        return sender_key(msg) if topic in self.several and hasattr(msg, "header") else 0

    def live_timing(self) -> LiveTiming:
        return LiveTiming(rate_hz=1.0 / DIAGNOSTICS_PERIOD_S, on_arrival=True)

    def on_match(self, topics: list[tuple[str, str, int]]) -> None:
        self.several = {self.names.get(t, t) for t, _, publishers in topics if publishers > 1}

    def on_start(self, stamp_s: float) -> None:
        self.live_start = stamp_s

    def _origin(self, step: StepInfo, inbox: Inbox) -> float | None:
        """Where the times count from.  Lockstep: the first step (sim time, the bag's).  Live: the bag's start
        is the log time of its first message, the recorder's receive time; the nearest this node has is its own
        receive time of the first message after START (not START itself, some 10-20 ms earlier, nor a timer
        turn before any message).  The bag's first message may be of a topic the monitor does not read (the
        robot's /joint_states, a millisecond or two earlier in the same turn of the robot)."""
        if self.live_start is None:
            return step.stamp_s
        if not self._all_matched(step.stamp_s):
            return None
        return step.stamp_s if inbox.everything() else None

    def _all_matched(self, now: float) -> bool:
        """Live, the monitor judges from the first turn at which its subscriptions have matched every
        publisher it sees.  Started beside a running cell (deploy --monitor), it may have matched the
        controller's requests but not yet the robot's status: judged then, a request whose answer it
        could not hear would fail a compliance property the bag passes."""
        if self.matched:
            return True
        unmatched = self.unmatched()
        waited = now - (self.live_start or now)
        if unmatched and waited < MATCH_WAIT_S:
            return False
        self.matched = True
        if unmatched:
            self.host.get_logger().warning(f"judging after {waited:.1f} s although not matched with every publisher of: "
                                           + ", ".join(unmatched))
        else:
            self.host.get_logger().info(f"matched every publisher after {waited:.2f} s: judging from now")
        return True

    def _feed(self, inbox: Inbox, now: float) -> None:
        for topic, msg in sorted(inbox.everything(), key=lambda item: self.names.get(item[0], item[0])):
            self.monitor.message(self.names.get(topic, topic), now, msg)

    def on_step(self, step: StepInfo, inbox: Inbox) -> None:
        started = time.perf_counter()
        if self.origin is None:
            self.origin = self._origin(step, inbox)
        if self.origin is None:  # live, before the first message it may judge
            self.unjudged += len(inbox.everything())
            return
        now = step.stamp_s - self.origin
        self._feed(inbox, now)
        # every message up to now has been fed: lockstep, the step's whole inbox; live, what arrived (a later
        # arrival has a later stamp), so what this turn's messages decide is known in this turn
        self.monitor.advance(now, complete=True)
        changes = self.monitor.take_changes()
        stamp = self.stamp()
        for change in changes:
            self.verdicts.publish(verdict_message(change.name, self.factors[change.name], change.status, stamp))
        due = self.last_diagnostics is None or now - self.last_diagnostics >= DIAGNOSTICS_PERIOD_S - 1e-9
        if changes or (due and step.heartbeat):
            self.diagnostics.publish(diagnostic_array(self._statuses(), stamp))
            self.last_diagnostics = now
        if changes:  # from the turn of the deciding message to the diagnostics that show it
            self.latencies.append(time.perf_counter() - started)

    def _statuses(self) -> list[tuple[str, str | None, Status]]:
        return [(n, self.factors[n], s) for n, s in self.monitor.statuses().items()]

    def on_stop(self, inbox: Inbox, expected: dict[str, int]) -> None:
        if self.origin is None:
            self.unjudged += len(inbox.everything())
        else:
            self._feed(inbox, self.monitor.now)
        self._finish()

    def _finish(self) -> list[Any]:
        """The final verdicts, once: at STOP, or when the run ends without one (a live HALT, Ctrl-C)."""
        if not self.final:
            self.final = self.monitor.finish(self.monitor.now)
        return self.final

    def summary(self) -> dict[str, Any]:
        verdicts = self._finish()
        statuses = self.monitor.statuses()
        return {**super().summary(), "origin_s": self.origin, "messages": self.monitor.messages, "unjudged": self.unjudged,
                "latencies_s": self.latencies,
                "verdicts": [v.to_json() for v in verdicts],
                "known_at": {n: s.known_at for n, s in statuses.items() if s.state == "FAIL"},
                "statuses": {v.name: final_status(v, statuses[v.name]).state for v in verdicts}}


NODE = MonitorNode


def build_parser() -> argparse.ArgumentParser:
    parser = add_common(argparse.ArgumentParser(description=__doc__.splitlines()[0]))
    parser.add_argument("--props", type=Path, default=None, help="the properties file (default: config/properties/runtime.yaml)")
    parser.add_argument("--controller-name", default=SAFETY_CONTROLLER, help="the node name of the safety controller")
    parser.add_argument("--interface", type=Path, default=None,
                        help="the cell's topic map (default: the configuration's interface.yaml)")
    return parser


def main(argv: list[str] | None = None) -> int:
    return hosted_process(build_parser(), MonitorNode, argv)


if __name__ == "__main__":
    raise SystemExit(main())
