"""The spot welder twin node: activity, sparks, welded parts, and WS accidents (ground truth)."""

from __future__ import annotations

import argparse
from typing import Any

from cobot_msgs.msg import (
    AccidentEvent,
    ActivityStatus,
    RegionEvent,
    RiskState,
    WelderModeRequest,
    WorkpieceEvent,
)
from sensor_msgs.msg import JointState
from std_msgs.msg import Bool

from cobot_safety.encodings import (
    AccidentKind,
    Activity,
    EventClass,
    Region,
    WorkpieceAction,
    WorkpiecePlace,
)
from cobot_safety.interface.topics import Channel, Device
from cobot_safety.node_common import SAFETY_CONTROLLER, add_common, fill
from cobot_safety.qos import DEVICE_QOS
from cobot_safety.sim.core import LiveTiming, NodeCore, StepInfo
from cobot_safety.sim.hosting import hosted_process
from cobot_safety.sim.protocol import Phase
from cobot_safety.sim.seeding import node_rng
from cobot_safety.sim.wire import sender_key
from cobot_twin.core.config.folder import TwinFolder
from cobot_twin.core.scene import Scene
from cobot_twin.core.welder import WelderInputs, WelderState, WelderTwin


class WelderNode(NodeCore):
    phase = Phase.MACHINES

    default_name = "welder"

    def __init__(self, args: argparse.Namespace, host: Any) -> None:
        super().__init__(host)
        self.setup = setup = TwinFolder.shared(args.config)
        self.safety_requester = args.safety_requester
        self.core = WelderTwin(setup.geometry, setup.twin, Scene(setup.geometry, robot=False))
        # the process model's initial activity of the welder (off: the cycle's start switches it on)
        welder = setup.cell.controllable[1]
        self.state = WelderState(activity=Activity(setup.cell.risk.activity_names.index(welder.initial_activity)))
        self.rng = node_rng(args.seed, self.get_name())
        t = setup.topic
        self.status = self.publisher(ActivityStatus, t(Channel.WELDER_STATUS))
        self.sparks = self.publisher(Bool, t(Device.SPARKS))
        self.parts = self.publisher(WorkpieceEvent, t(Device.WORKPIECES))
        self.accidents = self.publisher(AccidentEvent, t(Device.ACCIDENTS))
        self.t_request = self.subscription(WelderModeRequest, t(Channel.WELDER_REQUEST), sort_key=sender_key)
        self.t_risk = self.subscription(RiskState, t(Device.RISK_STATE))
        self.t_region = self.subscription(RegionEvent, t(Channel.ROBOT_REGION))
        self.t_parts = self.subscription(WorkpieceEvent, t(Device.WORKPIECES), sort_key=sender_key)
        self.t_humans = self.subscription(JointState, t(Device.HUMANS), sort_key=sender_key, qos=DEVICE_QOS)
        self.first = True

    def live_timing(self) -> LiveTiming:
        return LiveTiming(rate_hz=self.live_rate(self.setup.twin.live_rates["welder"]))

    def on_destroy(self) -> None:
        """Its pybullet connection goes with the node: a campaign's warm worker builds graph after graph."""
        self.core.scene.close()

    def on_step(self, step: StepInfo, inbox: Any) -> None:
        requests = inbox.all(self.t_request)
        safety = [m for m in requests if m.requester == self.safety_requester]
        process = [m for m in requests if m.requester != self.safety_requester]
        region = inbox.latest(self.t_region)
        humans = {m.header.frame_id: tuple(m.position) for m in inbox.all(self.t_humans)}
        inputs = WelderInputs(
            safety_activity=Activity(safety[-1].requested_activity) if safety else None,
            process_activity=Activity(process[-1].requested_activity) if process else None,
            heard_safety=bool(inbox.all(self.t_risk)),
            robot_region=(Region(region.region), bool(region.entered)) if region is not None else None,
            workpieces=tuple((m.place, m.action) for m in inbox.all(self.t_parts) if m.actor_id != self.get_name()),
            humans=tuple(sorted(humans.items())),
        )
        self.state, out = self.core.step(self.state, inputs, step.dt_s, self.rng)
        stamp, name = self.stamp(), self.get_name()
        if self.first or out.activity is not None:
            self.status.publish(fill(ActivityStatus(), stamp, actor_id=name, activity=int(self.state.activity)))
        if self.first or out.sparks is not None:
            self.sparks.publish(Bool(data=self.state.sparks))
        if out.welded:
            self.parts.publish(fill(WorkpieceEvent(), stamp, actor_id=name, place=int(WorkpiecePlace.GRIPPER),
                                    action=int(WorkpieceAction.WELDED)))
        for human in out.exposures:
            self.accidents.publish(fill(
                AccidentEvent(), stamp, kind=int(AccidentKind.WS), factor=self.setup.geometry.accident_factors["sparks"],
                bodies=[f"{name}/sparks", human], description=f"{EventClass.ACCIDENT.value} WS: {human} in the spark zone of the active {name}"))
        self.first = False

    def summary(self) -> dict[str, Any]:
        return {"activity": self.state.activity.name, "progress": self.state.progress,
                "welded": self.state.part_welded, "watchdog_tripped": self.state.watchdog_tripped}


NODE = WelderNode


def build_parser() -> argparse.ArgumentParser:
    parser = add_common(argparse.ArgumentParser(description=__doc__.splitlines()[0]))
    parser.add_argument("--safety-requester", default=SAFETY_CONTROLLER)
    return parser


def main(argv: list[str] | None = None) -> int:
    return hosted_process(build_parser(), WelderNode, argv)


if __name__ == "__main__":
    raise SystemExit(main())
