"""The process controller node: runs the process model's nominal cycle as motion goals and requests."""

from __future__ import annotations

import argparse
from typing import Any

from builtin_interfaces.msg import Duration
from cobot_msgs.msg import (
    ActivityStatus,
    ProcessStatus,
    RegionEvent,
    RobotModeRequest,
    SafetyModeRequest,
    WelderModeRequest,
    WorkpieceEvent,
)
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from cobot_safety.encodings import Activity, Region
from cobot_safety.interface.convert import model_initial
from cobot_safety.interface.topics import Channel, Device
from cobot_safety.node_common import add_common, fill
from cobot_safety.qos import DEVICE_QOS, STATUS_QOS
from cobot_safety.sim.core import LiveTiming, NodeCore, StepInfo
from cobot_safety.sim.hosting import hosted_process
from cobot_safety.sim.protocol import Phase
from cobot_safety.sim.seeding import node_rng
from cobot_safety.sim.wire import sender_key
from cobot_twin.core.config.folder import TwinFolder
from cobot_twin.core.process import ProcessController, ProcessInputs, load_skills

STANDSTILL = 1e-3  # rad/s


class ProcessControllerNode(NodeCore):
    phase = Phase.CONTROL

    default_name = "process_controller"

    def __init__(self, args: argparse.Namespace, host: Any) -> None:
        super().__init__(host)
        self.setup = setup = TwinFolder.shared(args.config)
        self.core = ProcessController(setup.cell, setup.geometry, load_skills(setup.cell, setup.geometry,
                                                                              setup.skills_file),
                                      setup.twin.joint_speed)
        self.state = self.core.initial(model_initial(setup.cell))
        self.rng = node_rng(args.seed, self.get_name())
        t = setup.topic
        self.goal = self.publisher(JointTrajectory, t(Device.JOINT_TRAJECTORY))
        self.robot = self.publisher(RobotModeRequest, t(Channel.ROBOT_REQUEST))
        self.welder = self.publisher(WelderModeRequest, t(Channel.WELDER_REQUEST))
        self.status = self.publisher(ProcessStatus, t(Device.PROCESS_STATUS))
        self.t_robot = self.subscription(ActivityStatus, t(Channel.ROBOT_STATUS))
        self.t_welder = self.subscription(ActivityStatus, t(Channel.WELDER_STATUS))
        self.t_mode = self.subscription(SafetyModeRequest, t(Channel.MODE_STATUS), qos=STATUS_QOS)
        self.t_region = self.subscription(RegionEvent, t(Channel.ROBOT_REGION))
        self.t_parts = self.subscription(WorkpieceEvent, t(Device.WORKPIECES), sort_key=sender_key)
        self.t_joints = self.subscription(JointState, t(Device.JOINT_STATES), qos=DEVICE_QOS)
        self.joint_names = list(setup.geometry.robot.joints)
        self.first = True
        self.log: list[str] = []

    def live_timing(self) -> LiveTiming:
        return LiveTiming(rate_hz=self.live_rate(self.setup.twin.live_rates["process_controller"]))

    def on_step(self, step: StepInfo, inbox: Any) -> None:
        robot, welder, mode = inbox.latest(self.t_robot), inbox.latest(self.t_welder), inbox.latest(self.t_mode)
        joints = inbox.latest(self.t_joints)
        q, moving = None, True
        if joints is not None:
            index = {n: i for i, n in enumerate(joints.name)}
            q = tuple(float(joints.position[index[n]]) for n in self.joint_names)
            moving = any(abs(v) > STANDSTILL for v in joints.velocity)
        inputs = ProcessInputs(
            robot_activity=Activity(robot.activity) if robot is not None else None,
            welder_activity=Activity(welder.activity) if welder is not None else None,
            safety_mode=int(mode.mode) if mode is not None else None,
            robot_region=[(Region(m.region), bool(m.entered)) for m in inbox.all(self.t_region)],
            workpieces=[(m.place, m.action) for m in inbox.all(self.t_parts)],
            robot_q=q, robot_moving=moving)
        self.state, out = self.core.step(self.state, inputs, step.dt_s, self.rng)
        stamp, name = self.stamp(), self.get_name()
        if out.robot is not None:
            self.robot.publish(fill(RobotModeRequest(), stamp, requested_activity=int(out.robot), requester=name,
                                    reason=self.state.action or ""))
        if out.welder is not None:
            self.welder.publish(fill(WelderModeRequest(), stamp, requested_activity=int(out.welder), requester=name,
                                     reason=self.state.action or ""))
        if out.goal is not None:
            points, times = out.goal
            msg = fill(JointTrajectory(), stamp, joint_names=self.joint_names)
            for p, t in zip(points, times, strict=True):
                ns = round(t * 1e9)
                msg.points.append(JointTrajectoryPoint(positions=list(p),
                                                       time_from_start=Duration(sec=ns // 10**9, nanosec=ns % 10**9)))
            self.goal.publish(msg)
        if self.first or out.status_changed:
            self.status.publish(fill(ProcessStatus(), stamp, action=self.state.action or "",
                                     waiting_for="" if self.state.action else self.core.waiting_for(self.state),
                                     cycles_completed=self.state.cycles, cycle_completed=out.cycle_completed))
            self.log.append(f"{step.stamp_s:.2f} s: {self.state.action or 'waiting for ' + self.core.waiting_for(self.state)}")
        self.first = False

    def summary(self) -> dict[str, Any]:
        return {"cycles": self.state.cycles, "action": self.state.action, "log": self.log,
                "values": dict(self.state.values)}


NODE = ProcessControllerNode


def build_parser() -> argparse.ArgumentParser:
    return add_common(argparse.ArgumentParser(description=__doc__.splitlines()[0]))


def main(argv: list[str] | None = None) -> int:
    return hosted_process(build_parser(), ProcessControllerNode, argv)


if __name__ == "__main__":
    raise SystemExit(main())
