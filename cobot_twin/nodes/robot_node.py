"""The robot twin node: converts messages to the robot core's inputs and its outputs to messages.

Publishes what a UR driver publishes (joint_states, speed scaling) and the
robot's side of the controller's interface (activity, location, safety mode
in force, the notification lamps it drives through its digital outputs),
the part-present events of its gripper, and the ground-truth accidents.

With ``--face ur`` the safety side is the UR driver's instead (robot_ur_face):
the ur_adapter maps the safety controller onto it, and publishes the mode in
force, the lamps and the location (from the TCP pose); the robot's activity,
parts and accidents stay.
"""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np
from cobot_msgs.msg import (
    AccidentEvent,
    ActivityStatus,
    DistanceMeasurement,
    OperatorNotification,
    RegionEvent,
    RiskState,
    RobotModeRequest,
    SafetyModeRequest,
    WorkpieceEvent,
)
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64
from trajectory_msgs.msg import JointTrajectory

from cobot_safety.encodings import (
    AccidentKind,
    Activity,
    NotificationChannel,
    SafetyMode,
    event_class,
)
from cobot_safety.interface.topics import Channel, Device
from cobot_safety.node_common import SAFETY_CONTROLLER, add_common, fill
from cobot_safety.qos import DEVICE_QOS, STATUS_QOS
from cobot_safety.sim.core import LiveTiming, NodeCore, StepInfo
from cobot_safety.sim.hosting import hosted_process
from cobot_safety.sim.protocol import Phase
from cobot_safety.sim.seeding import node_rng
from cobot_safety.sim.wire import from_time_msg, sender_key
from cobot_safety.ur_adapter.wiring import load_ur_config
from cobot_twin.core.config.folder import TwinFolder
from cobot_twin.core.robot import RobotInputs, RobotOutputs, RobotTwin
from cobot_twin.core.scene import Scene
from cobot_twin.nodes.robot_ur_face import FACES, UrFaceEndpoints

NOTIFY = {Channel.CELL_NOTIFICATION_REQUEST: NotificationChannel.CELL,
          Channel.WORKBENCH_NOTIFICATION_REQUEST: NotificationChannel.WORKBENCH}


class RobotNode(NodeCore):
    phase = Phase.MACHINES

    default_name = "robot"

    def __init__(self, args: argparse.Namespace, host: Any) -> None:
        super().__init__(host)
        self.setup = setup = TwinFolder.shared(args.config)
        self.safety_requester = args.safety_requester
        self.scene = Scene(setup.geometry)
        self.core = RobotTwin(setup.geometry, setup.twin, setup.modes, self.scene)
        self.state = self.core.initial()
        self.rng = node_rng(args.seed, self.get_name())
        self.joint_names = list(setup.geometry.robot.joints)
        t = setup.topic
        ur = load_ur_config(setup.ur_file, setup.safety_modes_file) if args.face == "ur" else None
        self.ur = UrFaceEndpoints(self, ur) if ur is not None else None
        self.pub = {
            "joints": self.publisher(JointState, t(Device.JOINT_STATES) if ur is None else ur.driver.joint_states),
            "status": self.publisher(ActivityStatus, t(Channel.ROBOT_STATUS)),
            # the direct face's mode in force, location, speed scaling and lamps; the UR face's are the adapter's
            **({"mode": self.publisher(SafetyModeRequest, t(Channel.MODE_STATUS), qos=STATUS_QOS),
                "region": self.publisher(RegionEvent, t(Channel.ROBOT_REGION)),
                "scaling": self.publisher(Float64, t(Device.SPEED_SCALING)),
                "cell_lamp": self.publisher(OperatorNotification, t(Channel.CELL_NOTIFICATION_STATUS)),
                "bench_lamp": self.publisher(OperatorNotification, t(Channel.WORKBENCH_NOTIFICATION_STATUS))}
               if ur is None else {}),
            "parts": self.publisher(WorkpieceEvent, t(Device.WORKPIECES)),
            "accidents": self.publisher(AccidentEvent, t(Device.ACCIDENTS)),
        }
        self.topic_of = {
            "goal": self.subscription(JointTrajectory, t(Device.JOINT_TRAJECTORY) if ur is None else ur.driver.joint_trajectory),
            "activity": self.subscription(RobotModeRequest, t(Channel.ROBOT_REQUEST), sort_key=sender_key),
        }
        if ur is None:  # the direct face: the safety controller's channels reach the robot itself
            self.topic_of.update({
                "mode": self.subscription(SafetyModeRequest, t(Channel.MODE_REQUEST), sort_key=sender_key),
                Channel.CELL_NOTIFICATION_REQUEST: self.subscription(OperatorNotification,
                                                                     t(Channel.CELL_NOTIFICATION_REQUEST)),
                Channel.WORKBENCH_NOTIFICATION_REQUEST: self.subscription(OperatorNotification,
                                                                          t(Channel.WORKBENCH_NOTIFICATION_REQUEST)),
                "distance": self.subscription(DistanceMeasurement, t(Channel.DISTANCE)),
                "risk": self.subscription(RiskState, t(Device.RISK_STATE)),
            })
        self.topic_of.update({
            "humans": self.subscription(JointState, t(Device.HUMANS), sort_key=sender_key, qos=DEVICE_QOS),
            "parts": self.subscription(WorkpieceEvent, t(Device.WORKPIECES), sort_key=sender_key),
        })
        self.first = True

    def live_timing(self) -> LiveTiming:
        # the UR face at the driver's controller cycle (io_states every cycle), the direct face at the twin's rate
        default = self.ur.rate_hz if self.ur is not None else self.setup.twin.live_rates["robot"]
        return LiveTiming(rate_hz=self.live_rate(default))

    def on_destroy(self) -> None:
        """Its pybullet connection goes with the node: a campaign's warm worker builds graph after graph."""
        self.scene.close()

    def on_step(self, step: StepInfo, inbox: Any) -> None:
        topic = self.topic_of
        goal = None
        trajectory = inbox.latest(topic["goal"])
        if trajectory is not None:
            index = {n: i for i, n in enumerate(trajectory.joint_names)}
            if all(n in index for n in self.joint_names):
                points = tuple(tuple(float(p.positions[index[n]]) for n in self.joint_names) for p in trajectory.points)
                times = tuple(from_time_msg(p.time_from_start) for p in trajectory.points)
                if points:
                    goal = (points, times)
            else:
                self.get_logger().warning(f"ignoring a trajectory without the joints {self.joint_names}")
        safety = [m for m in inbox.all(topic["activity"]) if m.requester == self.safety_requester]
        process = [m for m in inbox.all(topic["activity"]) if m.requester != self.safety_requester]
        if self.ur is None:
            modes = inbox.all(topic["mode"])
            mode, slider = (SafetyMode(modes[-1].mode) if modes else None), None
            notes = [(int(channel), int(m.signal)) for key, channel in NOTIFY.items() for m in inbox.all(topic[key])]
            distance, heard = inbox.latest(topic["distance"]), bool(inbox.all(topic["risk"]))
        else:  # the UR face: what the driver's calls made of the robot's safety inputs
            mode, slider = self.ur.motion()
            notes, distance, heard = [], None, False
        humans = {m.header.frame_id: tuple(m.position) for m in inbox.all(topic["humans"])}
        parts = tuple((m.place, m.action) for m in inbox.all(topic["parts"]) if m.actor_id != self.get_name())
        inputs = RobotInputs(
            goal=goal,
            safety_activity=Activity(safety[-1].requested_activity) if safety else None,
            process_activity=Activity(process[-1].requested_activity) if process else None,
            mode=mode,
            notifications=tuple(notes),
            separation=float(distance.distance) if distance is not None else None,
            slider=slider,
            heard_safety=heard,
            humans=tuple(sorted(humans.items())),
            workpieces=parts,
        )
        self.state, out = self.core.step(self.state, inputs, step.dt_s, self.rng)
        self._publish(out)
        if self.ur is not None:
            self.ur.publish(self.scene.tcp() - np.array(self.setup.geometry.robot.base), self.scene.tcp_orientation())

    def _publish(self, out: RobotOutputs) -> None:
        stamp, s, name = self.stamp(), self.state, self.get_name()
        self.pub["joints"].publish(fill(JointState(), stamp, name=self.joint_names, position=list(out.q),
                                        velocity=list(out.velocity)))
        if self.first or out.activity is not None:
            self.pub["status"].publish(fill(ActivityStatus(), stamp, actor_id=name, activity=int(s.activity)))
        direct = self.ur is None  # the direct face's mode in force, location, scaling and lamps (the UR face's: the adapter's)
        if direct and (self.first or out.mode is not None):
            self.pub["mode"].publish(fill(SafetyModeRequest(), stamp, mode=int(s.mode), requester=name,
                                          reason="watchdog: the safety controller is silent" if s.watchdog_tripped else ""))
        if direct and out.region_left is not None:
            self.pub["region"].publish(fill(RegionEvent(), stamp, body_id=name, region=int(out.region_left), entered=False))
        if direct and out.region is not None:
            self.pub["region"].publish(fill(RegionEvent(), stamp, body_id=name, region=int(out.region[0]), entered=True))
        if direct:
            self._publish_scaling_and_lamps(out, stamp)
        for place, action in out.workpieces:
            self.pub["parts"].publish(fill(WorkpieceEvent(), stamp, actor_id=name, place=int(place), action=int(action)))
        for a in out.accidents:
            self.pub["accidents"].publish(fill(
                AccidentEvent(), stamp, kind=int(a.kind), factor=self.factor_of(a), bodies=[f"{name}/{a.robot_link}", f"{a.human}/{a.human_link}"],
                relative_speed=float(a.speed), force=float(a.force), safety_mode=int(a.mode),
                description=_describe(a, name)))
        self.first = False

    def _publish_scaling_and_lamps(self, out: RobotOutputs, stamp: Any) -> None:
        s, name = self.state, self.get_name()
        if self.first or out.scaling is not None:
            self.pub["scaling"].publish(Float64(data=float(round(s.scaling, 3))))
        lamps = dict(s.lamps)
        for channel, key in ((NotificationChannel.CELL, "cell_lamp"), (NotificationChannel.WORKBENCH, "bench_lamp")):
            if self.first or any(c == channel for c, _ in out.lamps):
                self.pub[key].publish(fill(OperatorNotification(), stamp, channel=int(channel), signal=int(lamps[channel]),
                                           requester=name))

    def factor_of(self, accident: Any) -> str:
        """The factor a contact belongs to: at the bench HRW, elsewhere in the cell HS (config/cell.yaml)."""
        factors = self.setup.geometry.accident_factors
        hand = self.scene.human_link_position(accident.human, accident.human_link)
        return factors["contact_at_bench"] if self.setup.geometry.human.bench.contains(hand) else factors["contact_in_cell"]

    def summary(self) -> dict[str, Any]:
        return {"mode": self.state.mode.name, "scaling": self.state.scaling,
                "watchdog_tripped": self.state.watchdog_tripped, "q": list(self.state.q),
                **(self.ur.summary() if self.ur is not None else {})}


NODE = RobotNode


def build_parser() -> argparse.ArgumentParser:
    parser = add_common(argparse.ArgumentParser(description=__doc__.splitlines()[0]))
    parser.add_argument("--safety-requester", default=SAFETY_CONTROLLER,
                        help="node name of the safety controller, whose requests win over the process controller's")
    parser.add_argument("--face", choices=FACES, default="direct",
                        help="direct: the cell's robot/* and safety channels (default); ur: the UR driver's topics "
                             "and services (config/ur.yaml), for the ur_adapter")
    return parser


def _describe(a: Any, robot: str) -> str:
    """One line that says the event's class and kind, who touched whom, how fast, in which mode."""
    what = f"{event_class(a.kind, a.speed, a.mode).value} {a.kind.name}"
    if a.kind == AccidentKind.PC:
        return f"{what}: {a.human} {a.human_link} touched {robot} {a.robot_link}, standing still in {a.mode.name}"
    verb = "hit" if a.kind == AccidentKind.RC else "touched"
    return f"{what}: {robot} {a.robot_link} {verb} {a.human} {a.human_link} at {a.speed:.2f} m/s in {a.mode.name}"


def main(argv: list[str] | None = None) -> int:
    return hosted_process(build_parser(), RobotNode, argv)


if __name__ == "__main__":
    raise SystemExit(main())
