"""The sensor twin nodes: the laser scanner (a LaserScan, like a SICK driver's) and the light barrier.

Both build the cell in their own pybullet world and pose the robot and the
people from joint_states and the humans' joint states: they see only what a
real sensor would.  ``--silence-at T`` makes a sensor stop publishing at
sim time T while its node runs on, as a failed device does.
"""

from __future__ import annotations

import argparse
from typing import Any

from cobot_msgs.msg import LightGateTrigger
from sensor_msgs.msg import JointState, LaserScan

from cobot_safety.interface.topics import Channel, Device
from cobot_safety.node_common import add_common, fill
from cobot_safety.qos import DEVICE_QOS
from cobot_safety.sim.core import LiveTiming, NodeCore, StepInfo
from cobot_safety.sim.hosting import hosted_process
from cobot_safety.sim.protocol import Phase
from cobot_safety.sim.seeding import node_rng
from cobot_safety.sim.wire import sender_key
from cobot_twin.core.config.folder import TwinFolder
from cobot_twin.core.human import JOINTS as HUMAN_JOINTS
from cobot_twin.core.scene import Scene
from cobot_twin.core.sensors import LaserScanner, LightBarrier


class _SensorNode(NodeCore):
    phase = Phase.SENSORS

    def __init__(self, args: argparse.Namespace, host: Any) -> None:
        super().__init__(host)
        self.setup = TwinFolder.shared(args.config)
        self.scene = Scene(self.setup.geometry)
        self.silence_at = args.silence_at
        self.rng = node_rng(args.seed, self.get_name())
        self.t_joints = self.subscription(JointState, self.setup.topic(Device.JOINT_STATES))
        self.t_humans = self.subscription(JointState, self.setup.topic(Device.HUMANS), sort_key=sender_key, qos=DEVICE_QOS)

    def live_timing(self) -> LiveTiming:
        return LiveTiming(rate_hz=self.live_rate(self.setup.twin.live_rates[self.default_name]))

    def on_destroy(self) -> None:
        """Its pybullet connection goes with the node: a campaign's warm worker builds graph after graph."""
        self.scene.close()

    def _pose_scene(self, inbox: Any) -> None:
        joints = inbox.latest(self.t_joints)
        if joints is not None:
            index = {n: i for i, n in enumerate(joints.name)}
            self.scene.set_robot([joints.position[index[n]] for n in self.setup.geometry.robot.joints])
        for m in inbox.all(self.t_humans):
            self.scene.set_human(m.header.frame_id, HUMAN_JOINTS if not m.name else list(m.name), list(m.position))

    def silent(self, step: StepInfo) -> bool:
        return self.silence_at is not None and step.stamp_s >= self.silence_at - 1e-9


class LaserScannerNode(_SensorNode):
    default_name = "laser_scanner"

    def __init__(self, args: argparse.Namespace, host: Any) -> None:
        super().__init__(args, host)
        self.scanner = LaserScanner(self.setup.geometry, self.scene)
        self.scan = self.publisher(LaserScan, self.setup.topic(Device.SCAN))

    def on_step(self, step: StepInfo, inbox: Any) -> None:
        self._pose_scene(inbox)
        if self.silent(step):
            return
        s = self.scanner.scan(step.dt_s if step.dt_s > 0 else self.setup.twin.step, self.rng)
        msg = fill(LaserScan(), self.stamp(), angle_min=s.angle_min, angle_max=s.angle_max, angle_increment=s.angle_increment,
                   time_increment=s.scan_time / len(s.ranges), scan_time=s.scan_time, range_min=s.range_min,
                   range_max=s.range_max, ranges=s.ranges.tolist())
        msg.header.frame_id = self.setup.geometry.laser.frame_id
        self.scan.publish(msg)


class LightBarrierNode(_SensorNode):
    default_name = "light_barrier"

    def __init__(self, args: argparse.Namespace, host: Any) -> None:
        super().__init__(args, host)
        self.barrier = LightBarrier(self.setup.geometry, self.scene)
        self.gate = self.publisher(LightGateTrigger, self.setup.topic(Channel.LIGHT_BARRIER))
        self.last: tuple[int, int] | None = None
        self.last_sent = -1e9
        self.changed_steps: list[int] = []

    def on_step(self, step: StepInfo, inbox: Any) -> None:
        self._pose_scene(inbox)
        if self.silent(step):
            return
        beams = self.barrier.beams()
        state = (beams.broken > 0, beams.broken)
        if state != self.last or step.stamp_s - self.last_sent >= self.setup.twin.barrier_heartbeat - 1e-9:
            self.gate.publish(fill(LightGateTrigger(), self.stamp(), gate_id=self.setup.geometry.barrier_id,
                                   broken=beams.broken > 0, beams_broken=beams.broken, beam_count=beams.count))
            if self.last is None or state[0] != self.last[0]:
                self.changed_steps.append(step.step)
            self.last, self.last_sent = state, step.stamp_s

    def summary(self) -> dict[str, Any]:
        return {"changed_steps": self.changed_steps}


def build_parser() -> argparse.ArgumentParser:
    parser = add_common(argparse.ArgumentParser(description=__doc__.splitlines()[0]))
    parser.add_argument("--silence-at", type=float, default=None, help="stop publishing at this sim time (a failure)")
    return parser


def laser_main(argv: list[str] | None = None) -> int:
    return hosted_process(build_parser(), LaserScannerNode, argv)


def barrier_main(argv: list[str] | None = None) -> int:
    return hosted_process(build_parser(), LightBarrierNode, argv)
