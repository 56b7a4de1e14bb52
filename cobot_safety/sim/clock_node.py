"""The clock node: publishes /clock and drives the lockstep run (cobot_safety.sim.clock_core).

It ends the run when the process controller reports a completed cycle (with
``--until-cycle``) or when the sim-time limit passes.  With ``--live`` it
leads a live run instead: no /clock and no steps, only the start once every
endpoint is matched and the staged end (the limits are then wall seconds).  A member whose node
disappears from the ROS graph, or that stops answering, leaves the run: the
others go on, so that a killed node shows what the cell does without it.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Any

import rclpy
from cobot_msgs.msg import ProcessStatus, SimStep, StepAck
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions
from rclpy.utilities import remove_ros_args
from rosgraph_msgs.msg import Clock

from cobot_safety.encodings import AckKind, StepKind
from cobot_safety.sim.clock_core import ClockCore
from cobot_safety.sim.clock_summary import clock_summary, with_clock
from cobot_safety.sim.clock_terms import (
    GONE,
    ClockSettings,
    ClockState,
    Finished,
    SendHalt,
    SendHold,
    SendMatch,
    SendStart,
    SendStep,
    SendStop,
)
from cobot_safety.sim.protocol import (
    ACK_TOPIC,
    CLOCK_TOPIC,
    CONTROL_TOPIC,
    HOLD_TOPIC,
    Declaration,
    InputGate,
    Phase,
    step_topic,
)
from cobot_safety.sim.spin import STOPPED_CLEANLY, StopFlag, flush, spin, teardown, write_summary
from cobot_safety.sim.wire import LATCHED_QOS, PAYLOAD_QOS, STEP_QOS, to_time_msg

GRAPH_CHECK_AFTER_S = 0.5  # waiting this long for an ack: look whether the member still exists
SILENT_MEMBER_S = 30.0  # no ack for this long although the node exists: it has hung


class ClockNode(Node):
    def __init__(self, args: argparse.Namespace, name: str = "clock") -> None:
        super().__init__(name)
        members = tuple(m for m in args.members.split(",") if m)
        self.core = ClockCore(ClockSettings(members, args.step, args.rate, args.sim_limit, args.linger, live=args.live,
                                                hold_at=tuple(args.hold_at)))
        self.core.inputs_complete = self._inputs_complete
        self._clock = self.create_publisher(Clock, CLOCK_TOPIC, PAYLOAD_QOS)
        self._control = self.create_publisher(SimStep, CONTROL_TOPIC, LATCHED_QOS)
        self._hold = self.create_publisher(SimStep, HOLD_TOPIC, LATCHED_QOS) if args.hold_at else None
        self._steps = {p: self.create_publisher(SimStep, step_topic(p), STEP_QOS) for p in Phase}
        self.create_subscription(StepAck, ACK_TOPIC, self._on_ack, LATCHED_QOS)
        self._status_topic = None
        self._gate = InputGate()
        if args.until_cycle:
            sub = self.create_subscription(ProcessStatus, args.process_status, self._on_status, PAYLOAD_QOS)
            self._status_topic = sub.topic_name
        self.finished: Finished | None = None
        self._waiting_since = time.monotonic()
        self._last_graph_check = 0.0
        self._logged = 0
        self.clocks_published = 0
        self.phase_walls: dict[str, list[float]] = {}
        self._phase_started = 0.0
        self._current: SendStep | None = None
        self.wall_started = time.monotonic()
        self.run_wall_started: float | None = None
        self.run_wall_ended: float | None = None

    # ------------------------------------------------------------ inputs
    def _on_ack(self, ack: StepAck) -> None:
        counts = dict(zip(ack.topics, ack.counts, strict=False))
        if ack.kind == AckKind.DECLARE:
            self.core.declare(Declaration(ack.member, Phase(ack.phase), dict(zip(ack.topics, ack.types, strict=True)),
                                          tuple(ack.subscriptions)))
        elif ack.kind == AckKind.MATCHED:
            self.core.matched(ack.member)
        elif ack.kind == AckKind.DONE:
            self.core.done(ack.member, int(ack.step), int(ack.phase), counts)
        elif ack.kind == AckKind.STOPPED:
            self.core.stopped(ack.member, counts)
        elif ack.kind == AckKind.KILLED:
            self.core.killed(ack.member)
        elif ack.kind == AckKind.RESUME:
            self.core.resume(int(ack.step))
        self.poll()

    def _on_status(self, msg: ProcessStatus) -> None:
        self._gate.arrived(self._status_topic)
        if msg.cycle_completed:
            self.core.request_stop(f"production cycle {msg.cycles_completed} completed at {self.core.sim_time_s:.2f} s")
        self.poll()

    def _inputs_complete(self, totals: dict[str, int]) -> bool:
        if self._status_topic is None:
            return True
        self._gate.expect(totals, [self._status_topic])
        return not self._gate.missing()

    # ------------------------------------------------------------ the run
    def poll(self) -> None:
        if self.finished is not None:
            return
        now = time.monotonic()
        before = (self.core.state, self.core.step, self.core.phase_index, len(self.core.waiting_for))
        for action in self.core.poll(now):
            self._act(action, now)
        after = (self.core.state, self.core.step, self.core.phase_index, len(self.core.waiting_for))
        if after != before:
            self._waiting_since = now
        elif self.core.waiting_for and self.core.state in (ClockState.RUN, ClockState.HALT, ClockState.STOP):
            self._check_members(now)
        elif self.core.settings.live and self.core.state is ClockState.RUN:
            self._check_live_members(now)

    def _act(self, action: Any, now: float) -> None:
        if isinstance(action, SendMatch):
            types = action.plan.topic_types()
            msg = SimStep(kind=int(StepKind.MATCH))
            msg.topics = list(types)
            msg.types = list(types.values())
            msg.counts = [action.plan.subscribers(t) for t in types]
            msg.publishers = [action.plan.publishers(t) for t in types]
            self._control.publish(msg)
            self.get_logger().info(f"{len(action.plan.declarations)} members declared; matching {len(types)} topics")
        elif isinstance(action, SendStep):
            if self._current is not None:
                self.phase_walls.setdefault(self._current.phase.name, []).append(now - self._phase_started)
            if self.run_wall_started is None:
                self.run_wall_started = now
            stamp = to_time_msg(action.stamp_s)
            if action.first_phase:
                self._clock.publish(Clock(clock=stamp))
                self.clocks_published += 1
            totals = with_clock(action.totals, self.clocks_published)
            msg = SimStep(kind=int(StepKind.STEP), step=action.step, phase=int(action.phase))
            msg.header.stamp = stamp
            msg.topics = list(totals)
            msg.counts = list(totals.values())
            self._steps[action.phase].publish(msg)
            self._current, self._phase_started = action, now
        elif isinstance(action, SendStart):
            self.run_wall_started = now
            self._control.publish(SimStep(kind=int(StepKind.START)))
            self.get_logger().info("every endpoint matched: the live run starts")
        elif isinstance(action, SendHalt):
            self._control.publish(SimStep(kind=int(StepKind.HALT)))
            self.get_logger().info(f"halting at {self.core.sim_time_s:.2f} s: {self.core.stop_reason}")
        elif isinstance(action, SendStop):
            self.run_wall_ended = now
            msg = SimStep(kind=int(StepKind.STOP), step=self.core.step)
            msg.header.stamp = to_time_msg(self.core.sim_time_s)
            totals = with_clock(action.totals, self.clocks_published)
            msg.topics = list(totals)
            msg.counts = list(totals.values())
            self._control.publish(msg)
            self.get_logger().info(f"stopping at {self.core.sim_time_s:.2f} s sim: {self.core.stop_reason}")
        elif isinstance(action, SendHold):
            assert self._hold is not None
            msg = SimStep(kind=int(StepKind.HOLD), step=action.step)
            msg.header.stamp = to_time_msg(action.stamp_s)
            self._hold.publish(msg)
            self.get_logger().info(f"holding before {action.stamp_s:.2f} s sim: a kill fault is due")
        elif isinstance(action, Finished):
            self.finished = action

    def _check_members(self, now: float) -> None:
        waited = now - self._waiting_since
        if waited < GRAPH_CHECK_AFTER_S or now - self._last_graph_check < GRAPH_CHECK_AFTER_S:
            return
        self._last_graph_check = now
        alive = {name for name, _ns in self.get_node_names_and_namespaces()}
        for member in sorted(self.core.waiting_for):
            if member not in alive:
                self.core.drop(member, GONE)
            elif waited > SILENT_MEMBER_S:
                self.core.drop(member, f"no acknowledgement for {waited:.0f} s")
        for line in self.core.log[self._logged:]:
            self.get_logger().warning(line)
        self._logged = len(self.core.log)
        self.poll()

    def _check_live_members(self, now: float) -> None:
        """Live, nobody waits for acknowledgements while the run goes on: a member whose node is
        gone from the graph is dropped when it goes, not at the end."""
        if now - self._last_graph_check < GRAPH_CHECK_AFTER_S:
            return
        self._last_graph_check = now
        alive = {name for name, _ns in self.get_node_names_and_namespaces()}
        for member in sorted(self.core.live_members() - alive):
            self.core.drop(member, GONE)
        for line in self.core.log[self._logged:]:
            self.get_logger().warning(line)
        self._logged = len(self.core.log)

    def summary(self) -> dict[str, Any]:
        return clock_summary(self.get_name(), self.core, self.finished, self.clocks_published, self.run_wall_started,
                             self.run_wall_ended, self.phase_walls)


NODE = ClockNode


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--members", required=True, help="comma-separated node names that take part")
    parser.add_argument("--step", type=float, default=0.1, help="simulated seconds per step")
    parser.add_argument("--rate", type=float, default=0.0, help="simulated seconds per wall second (0: as fast as possible)")
    parser.add_argument("--sim-limit", type=float, default=120.0, help="end the run after this much simulated time")
    parser.add_argument("--linger", type=float, default=0.5, help="simulated seconds to run on after the cycle completes")
    parser.add_argument("--until-cycle", action="store_true", help="end the run when the production cycle completes")
    parser.add_argument("--process-status", default="process/status", help="topic of the process controller's status")
    parser.add_argument("--live", action="store_true",
                        help="lead a live run: no /clock, no steps; the limits are wall seconds")
    parser.add_argument("--hold-at", type=_seconds, default=[], metavar="T[,T...]",
                        help="separate processes: hold before the step at which a kill fault is due (sim s), "
                             "until the runner says RESUME, so that the kill lands where it lands in one process")
    return parser


def _seconds(text: str) -> list[float]:
    try:
        return [float(t) for t in text.split(",") if t]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected sim seconds separated by commas, found {text!r}") from None


def main(argv: list[str] | None = None) -> int:
    full = list(sys.argv if argv is None else [sys.argv[0], *argv])
    parser = build_parser()
    parser.add_argument("--summary", type=Path, default=None)
    args = parser.parse_args(remove_ros_args(full)[1:])
    stop = StopFlag()
    stop.install()
    rclpy.init(args=full, signal_handler_options=SignalHandlerOptions.NO)
    node = ClockNode(args)
    clean = False
    try:
        run_clock(node, stop)
        flush([node._control])
        clean = node.finished is not None and node.finished.ok
    finally:
        if args.summary is not None:
            write_summary(args.summary, {**node.summary(), STOPPED_CLEANLY: clean})
        teardown(node, clean)
    if node.finished is None:
        return 130 if stop.signal else 1
    return 0 if node.finished.ok else 3


def run_clock(node: ClockNode, stop: Any, others: list[Any] | None = None, context: Any = None) -> None:
    """Spin the clock (and, composed, the members) until the run is finished."""
    spin([node, *(others or [])], stop, context=context, until=lambda: node.finished is not None,
         pollers=[node.poll])


if __name__ == "__main__":
    raise SystemExit(main())
