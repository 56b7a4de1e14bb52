"""safety_controller: the rclpy adapter around the policy table (Algorithm 2).

It reads the monitored channels of the risk model's interface and nothing
else (never the ground truth), turns them into the controller's observation
with the bindings, lets cobot_safety.controller.layer respond (the sensor
watchdog and the chosen policy), and publishes the response on the command
channels and its risk state (every step: the devices' watchdogs listen to
it).  Live, it decides on every arriving message that changes the
observation, publishes the risk state when it changes, and beats at
``heartbeat_rate`` (the timer also notices a silent sensor on wall time).

``--controller FILE`` loads a policy table (default: the one shipped in
config/controllers/default.json); ``none`` runs without a controller;
``always-stop`` is the baseline that stops on any sensor trip.  A table synthesised from
other model files than the loaded ones is refused at start (exit 2) unless
``--allow-model-mismatch``; at start the node logs the table's verified figures.

Its settings are ROS parameters (cobot_safety.sim.parameters): ``sensor_timeout``,
``settle_time`` and ``heartbeat_rate`` (defaults from config/nodes.yaml), and
``controller`` and ``allow_model_mismatch``, whose defaults are the command-line
options: an option and a ``-p`` that disagree are refused, not silently ranked.
"""

from __future__ import annotations

import argparse
import importlib
import sys
import time
from typing import Any

from cobot_msgs.msg import OperatorNotification, RiskState

from cobot_safety.config.folder import ConfigFolder
from cobot_safety.controller.layer import Arrivals, SafetyLayer, load_policy
from cobot_safety.controller.provenance import (
    ALLOW_FLAG,
    ModelMismatch,
    check_model,
    model_files,
    recorded_cell,
    refusal,
    verified_figures,
)
from cobot_safety.interface.bindings import bind, check_table_encodings
from cobot_safety.interface.convert import (
    commands_to_messages,
    model_initial,
    observation_changes,
    risk_state_fields,
)
from cobot_safety.interface.topics import Device
from cobot_safety.node_common import add_common, fill
from cobot_safety.sim.core import LiveTiming, NodeCore, StepInfo
from cobot_safety.sim.hosting import hosted_process
from cobot_safety.sim.parameters import NON_NEGATIVE, POSITIVE, SWITCH, Mirrored, text
from cobot_safety.sim.protocol import Phase


def message_class(type_name: str) -> Any:
    """The rclpy class of 'pkg/msg/Name'."""
    package, _, name = type_name.split("/")
    return getattr(importlib.import_module(f"{package}.msg"), name)


class SafetyControllerNode(NodeCore):
    phase = Phase.CONTROL

    default_name = "safety_controller"

    def __init__(self, args: argparse.Namespace, host: Any) -> None:
        super().__init__(host)
        self.setup = setup = ConfigFolder.shared(args.config)
        self.cell = setup.cell
        self.bindings = bind(self.cell)
        settings = setup.nodes.safety_controller
        sensor_timeout = self.parameter("sensor_timeout", settings.sensor_timeout, POSITIVE,
                                        "seconds a sensor may be silent before it counts as a detection (and a fault)")
        settle_time = self.parameter("settle_time", settings.settle_time, NON_NEGATIVE,
                                     "seconds the devices may take to report all effects of one process action")
        self.heartbeat_rate = self.parameter("heartbeat_rate", settings.heartbeat_rate, POSITIVE,
                                             "live: the risk state is published at least this often (Hz)")
        controller = self.parameter("controller", str(setup.default_controller),
                                    text("a policy table file, 'none' or 'always-stop'"),
                                    "the policy table (or a baseline) to run", Mirrored("--controller", args.controller))
        allow_mismatch = self.parameter("allow_model_mismatch", False, SWITCH,
                                        "run a policy table whose recorded model hashes differ from the loaded model's",
                                        Mirrored(ALLOW_FLAG, True if args.allow_model_mismatch else None))
        chosen = load_policy(controller, setup.default_controller, self.cell, settle_time)
        self.description, self.sha256 = chosen.description, chosen.sha256
        if chosen.table is not None:
            check_table_encodings(self.bindings, chosen.table.encodings, self.description)
            self._check_model(chosen.table.meta, allow_mismatch)
        self.layer = SafetyLayer(self.cell, chosen.policy, sensor_timeout)
        monitored = self.cell.risk.interface.monitored
        self.status_topics: dict[str, str] = {}  # channel -> resolved topic, in the order of the monitored variables
        for var in monitored:
            channel = self.bindings[var].status.channel
            if channel not in self.status_topics:
                topic = setup.topics[channel]
                self.status_topics[channel] = self.subscription(message_class(topic.type), topic.name)
        self.t_reset = self.subscription(OperatorNotification, setup.topic(Device.RESET))
        self.commands: dict[str, Any] = {}
        for var in self.cell.risk.interface.controlled:
            command = self.bindings[var].command
            assert command is not None
            if command.channel not in self.commands:
                topic = setup.topics[command.channel]
                self.commands[command.channel] = (self.publisher(message_class(topic.type), topic.name),
                                                  message_class(topic.type))
        self.risk = self.publisher(RiskState, setup.topic(Device.RISK_STATE))
        self.sensor_channels = {self.bindings[s].status.channel: s for s in self.layer.sensors}
        self.last_risk: dict[str, Any] | None = None
        self.started = False
        self.log: list[str] = []
        self.decision_wall_s: list[float] = []  # the decision itself: inputs to published requests
        self.command_steps: list[tuple[int, float]] = []  # (step, monotonic time the requests were out)

    def _check_model(self, meta: dict[str, Any], allowed: bool) -> None:
        """Refuse a table synthesised from other model files (ModelMismatch), unless allowed; log what was verified."""
        mismatches = check_model(meta, model_files(recorded_cell(self.setup, meta)))
        if mismatches and not allowed:
            raise ModelMismatch(refusal(self.description, mismatches))
        if mismatches:
            self.get_logger().warning(f"{ALLOW_FLAG}: {refusal(self.description, mismatches)}")
        self.get_logger().info(f"policy table {self.description}: {verified_figures(meta)}")

    def live_timing(self) -> LiveTiming:
        """Algorithm 2 on every arriving update; the timer is the risk state's heartbeat and
        checks the sensors' silence on wall time."""
        return LiveTiming(rate_hz=self.heartbeat_rate, on_arrival=True)

    def on_step(self, step: StepInfo, inbox: Any) -> None:
        began = time.perf_counter()
        changes: list[tuple[str, int]] = []
        heard: list[str] = []
        for channel, topic in self.status_topics.items():
            messages = inbox.all(topic)
            if messages and channel in self.sensor_channels:
                heard.append(self.sensor_channels[channel])
            for msg in messages:
                changes.extend(observation_changes(self.bindings, channel, msg).items())
        if not self.started:
            view = {**model_initial(self.cell), **dict(changes)}
            self.layer.start(view)
            self.started = True
        reset = bool(inbox.all(self.t_reset))
        if not step.heartbeat and not reset and all(self.layer.policy.view.get(v) == x for v, x in changes):
            self.layer.watchdog.heard(heard, step.stamp_s)  # live: the sensors spoke, the observation is the same
            return
        response = self.layer.respond(Arrivals(changes, heard, reset), step.stamp_s)
        stamp = self.stamp()
        reason = ",".join(response.actions) or ("; ".join(response.events) if response.events else "")
        for out in commands_to_messages(self.bindings, response.commands, self.get_name(), reason[:200]):
            publisher, cls = self.commands[out.channel]
            publisher.publish(fill(cls(), stamp, **out.fields))
        # every phase the turn went through (a trace shows detection as well as mitigation), the last
        # one also being the heartbeat that the devices' watchdogs wait for; a live arrival
        # publishes only what changed, the live timer is the heartbeat
        for phases in [*response.trail[:-1], self.layer.phases]:
            fields = risk_state_fields(self.cell, phases, self.layer.safety_mode)
            if step.heartbeat or fields != self.last_risk:
                self.risk.publish(fill(RiskState(), stamp, **fields))
            self.last_risk = fields
        if response.commands:
            self.decision_wall_s.append(time.perf_counter() - began)
            self.command_steps.append((step.step, time.monotonic()))
        for line in response.events + ([f"{', '.join(response.actions)}"] if response.actions else []):
            self.log.append(f"{step.stamp_s:.2f} s: {line}")
            if response.events:
                self.get_logger().info(line)

    def summary(self) -> dict[str, Any]:
        return {"controller": self.description, "sha256": self.sha256,
                "unknown_observations": self.layer.policy.unknowns, "failsafe": self.layer.policy.failsafe, "log": self.log,
                "decision_wall_s": self.decision_wall_s, "command_steps": self.command_steps}


NODE = SafetyControllerNode
EXIT_MODEL_MISMATCH = 2  # as run_graph's bad input


def build_parser() -> argparse.ArgumentParser:
    parser = add_common(argparse.ArgumentParser(description=__doc__.splitlines()[0]))
    parser.add_argument("--controller", default=None,
                        help="a policy table file, 'none' or 'always-stop' (default: config/controllers/default.json)")
    parser.add_argument(ALLOW_FLAG, action="store_true",
                        help="run a policy table whose recorded model hashes differ from the loaded model's (experiments)")
    return parser


def main(argv: list[str] | None = None) -> int:
    try:
        return hosted_process(build_parser(), SafetyControllerNode, argv)
    except ModelMismatch as exc:
        print(f"safety_controller: error: {exc}", file=sys.stderr)
        return EXIT_MODEL_MISMATCH


if __name__ == "__main__":
    raise SystemExit(main())
