"""The operator twin node: one person of a scenario; publishes the pose, the true region, parts and resets.

The probabilities with which the person obeys a notification are the process
model's (for example pf_opExitPlant), evaluated with the design parameters
the controller was synthesised for (``--const``), so the twin's person is
the model's person.
"""

from __future__ import annotations

import argparse
from typing import Any

from cobot_msgs.msg import OperatorNotification, RegionEvent, SafetyModeRequest, WorkpieceEvent
from sensor_msgs.msg import JointState
from std_msgs.msg import Bool

from cobot_safety.encodings import NotificationChannel, NotificationSignal, Region, SafetyMode
from cobot_safety.interface.topics import Channel, Device
from cobot_safety.model.expr import evaluate
from cobot_safety.node_common import add_common, fill
from cobot_safety.qos import STATUS_QOS
from cobot_safety.sim.core import LiveTiming, NodeCore, StepInfo
from cobot_safety.sim.hosting import hosted_process
from cobot_safety.sim.protocol import Phase
from cobot_safety.sim.seeding import node_rng
from cobot_safety.sim.wire import sender_key
from cobot_twin.core.config.folder import TwinFolder
from cobot_twin.core.human import JOINTS
from cobot_twin.core.operator import OperatorInputs, OperatorTwin
from cobot_twin.core.scenario import load_scenario, scenario_path


def model_probabilities(setup: TwinFolder, constants: dict[str, float]) -> dict[str, float]:
    """Every constant of the process model, evaluated with the given design parameters."""
    process = setup.cell.process
    env: dict[str, Any] = {n: p.value for n, p in process.parameters.items()}
    env.update(constants)
    values: dict[str, float] = {}
    for name, const in process.constants.items():
        values[name] = float(evaluate(const.value.tree, {**env, **values}))
    return values


def parse_constants(text: str | None) -> dict[str, float]:
    out = {}
    for item in (text or "").split(","):
        if item.strip():
            key, _, value = item.partition("=")
            out[key.strip()] = float(value)
    return out


class OperatorNode(NodeCore):
    phase = Phase.HUMANS

    default_name = "operator"

    def __init__(self, args: argparse.Namespace, host: Any) -> None:
        super().__init__(host)
        self.setup = setup = TwinFolder.shared(args.config)
        scenario = load_scenario(scenario_path(args.scenario, setup.scenarios), setup.geometry,
                                 set(setup.cell.process.constants))
        if args.waits:
            scenario = scenario.with_waits([float(w) for w in args.waits.split(",")])
        script = next((o for o in scenario.operators if o.id == args.operator_id), None)
        if script is None:
            raise ValueError(f"{scenario.file}: operators: expected an operator {args.operator_id!r}, found "
                             + ", ".join(o.id for o in scenario.operators))
        self.person = script.id
        self.core = OperatorTwin(setup.geometry, setup.twin, scenario, script,
                                 model_probabilities(setup, parse_constants(args.const)))
        self.rng = node_rng(args.seed, self.get_name())
        self.state = self.core.initial(self.rng)
        t = setup.topic
        self.pose = self.publisher(JointState, t(Device.HUMANS))
        self.region = self.publisher(RegionEvent, t(Device.OPERATOR_REGION))
        self.parts = self.publisher(WorkpieceEvent, t(Device.WORKPIECES))
        self.reset = self.publisher(OperatorNotification, t(Device.RESET))
        self.t_robot = self.subscription(RegionEvent, t(Channel.ROBOT_REGION))
        self.t_sparks = self.subscription(Bool, t(Device.SPARKS))
        self.t_parts = self.subscription(WorkpieceEvent, t(Device.WORKPIECES), sort_key=sender_key)
        self.t_cell = self.subscription(OperatorNotification, t(Channel.CELL_NOTIFICATION_STATUS))
        self.t_bench = self.subscription(OperatorNotification, t(Channel.WORKBENCH_NOTIFICATION_STATUS))
        self.t_mode = self.subscription(SafetyModeRequest, t(Channel.MODE_STATUS), qos=STATUS_QOS)
        self.first = True
        self.log: list[str] = []

    def live_timing(self) -> LiveTiming:
        return LiveTiming(rate_hz=self.live_rate(self.setup.twin.live_rates["operator"]))

    def on_step(self, step: StepInfo, inbox: Any) -> None:
        robot = inbox.latest(self.t_robot)
        sparks = inbox.latest(self.t_sparks)
        mode = inbox.latest(self.t_mode)
        lamps = [(int(NotificationChannel.CELL), int(m.signal)) for m in inbox.all(self.t_cell)]
        lamps += [(int(NotificationChannel.WORKBENCH), int(m.signal)) for m in inbox.all(self.t_bench)]
        inputs = OperatorInputs(
            robot_region=(Region(robot.region) if robot.entered else Region.IN_CELL) if robot is not None else None,
            sparks=bool(sparks.data) if sparks is not None else None,
            workpieces=tuple((m.place, m.action) for m in inbox.all(self.t_parts) if m.actor_id != self.person),
            lamps=tuple(lamps), mode=SafetyMode(mode.mode) if mode is not None else None)
        previous = self.state.region
        self.state, out = self.core.step(self.state, inputs, step.dt_s, self.rng)
        stamp = self.stamp()
        msg = fill(JointState(), stamp, name=list(JOINTS), position=self.state.pose.joints())
        msg.header.frame_id = self.person
        self.pose.publish(msg)
        if self.first or out.region is not None:
            if not self.first and previous != Region.AT_TABLE:
                self.region.publish(fill(RegionEvent(), stamp, body_id=self.person, region=int(previous), entered=False))
            self.region.publish(fill(RegionEvent(), stamp, body_id=self.person, region=int(self.state.region), entered=True))
        for place, action in out.workpieces:
            self.parts.publish(fill(WorkpieceEvent(), stamp, actor_id=self.person, place=int(place), action=int(action)))
        if out.reset:
            self.reset.publish(fill(OperatorNotification(), stamp, channel=int(NotificationChannel.CELL),
                                    signal=int(NotificationSignal.RESET_CTR), requester=self.person, text="reset pressed"))
        for line in out.decisions:
            self.log.append(f"{step.stamp_s:.2f} s: {line}")
            self.get_logger().info(line)
        self.first = False

    def summary(self) -> dict[str, Any]:
        return {"person": self.person, "done": self.state.done, "step": self.state.step,
                "region": self.state.region.name, "decisions": self.log}


NODE = OperatorNode


def build_parser() -> argparse.ArgumentParser:
    parser = add_common(argparse.ArgumentParser(description=__doc__.splitlines()[0]))
    parser.add_argument("--scenario", default="U", help="U, MU or a scenario file")
    parser.add_argument("--operator-id", default="operator", help="which operator of the scenario this node is")
    parser.add_argument("--waits", default=None, help="w1,w2,... overriding the scenario's named waits")
    parser.add_argument("--const", default=None, help="design parameters NAME=VALUE,... (the controller's)")
    return parser


def main(argv: list[str] | None = None) -> int:
    return hosted_process(build_parser(), OperatorNode, argv)


if __name__ == "__main__":
    raise SystemExit(main())
