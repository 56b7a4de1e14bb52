"""PNG snapshots of the cell at every change of risk phase, like the paper's Fig. 20.

The snooper feeds every recorded message in; the snapshots keep the latest
pose of the robot and the people and the latest status of the sensors, the
controller and the machines, and when the controller's risk phases change,
render the cell with pybullet's TinyRenderer and write the state on the
image: the sensors (light barrier, laser scanner), the controller (each
factor's phase, the safety mode), the activities of the cobot and the welder,
and the lamps of the notifications.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from cobot_safety.encodings import (
    Activity,
    DistanceClass,
    FactorPhase,
    NotificationChannel,
    SafetyMode,
)

WIDTH, HEIGHT = 480, 360


class Snapshots:
    def __init__(self, folder: Path, config: Path | None) -> None:
        from cobot_safety.record.bags import typestore
        from cobot_twin.core.config.folder import TwinFolder
        from cobot_twin.core.scene import Scene

        self.folder = Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        self.store = typestore()
        self.cell = TwinFolder.shared(config).geometry
        self.scene = Scene(self.cell)
        self.written: list[str] = []
        self.state: dict[str, Any] = {"phases": None, "mode": 0, "robot": "?", "welder": "?", "barrier": False,
                                      "distance": "?", "lamps": {}, "sparks": False}
        self._last_phases: tuple[int, ...] | None = None
        self._last_time: float | None = None

    def see(self, topic: str, kind: str, raw: bytes, stamp_ns: int) -> None:
        name = kind.rsplit("/", 1)[-1]
        if name not in ("JointState", "RiskState", "ActivityStatus", "LightGateTrigger", "DistanceMeasurement",
                        "OperatorNotification", "Bool"):
            return
        msg = self.store.deserialize_cdr(raw, kind)
        s = self.state
        if name == "JointState":
            if msg.header.frame_id and "base_x" in list(msg.name):
                self.scene.set_human(msg.header.frame_id, list(msg.name), list(msg.position))
            elif list(msg.name) == list(self.cell.robot.joints):
                self.scene.set_robot(list(msg.position))
        elif name == "ActivityStatus":
            s["robot" if msg.actor_id == "robot" else "welder"] = Activity(msg.activity).name.lower()
        elif name == "LightGateTrigger":
            s["barrier"] = bool(msg.broken)
        elif name == "DistanceMeasurement":
            s["distance"] = DistanceClass(msg.classification).name.lower()
        elif name == "OperatorNotification" and topic.endswith("status"):
            s["lamps"][int(msg.channel)] = int(msg.signal)
        elif name == "Bool" and topic.endswith("sparks"):
            s["sparks"] = bool(msg.data)
        elif name == "RiskState":
            phases = tuple(int(p) for p in msg.phases)
            s["phases"] = list(zip(msg.factor_names, phases, strict=True))
            s["mode"] = int(msg.safety_mode)
            if phases != self._last_phases:
                self._last_phases = phases
                self.write(stamp_ns * 1e-9)

    def write(self, t: float) -> None:
        import pybullet as pb
        from PIL import Image, ImageDraw

        view = pb.computeViewMatrix(cameraEyePosition=[0.6, 3.0, 4.6], cameraTargetPosition=[0.6, 0.1, 0.4],
                                    cameraUpVector=[0, 0, 1])
        proj = pb.computeProjectionMatrixFOV(fov=55, aspect=WIDTH / HEIGHT, nearVal=0.1, farVal=20)
        _, _, rgba, _, _ = pb.getCameraImage(WIDTH, HEIGHT, view, proj, renderer=pb.ER_TINY_RENDERER,
                                             physicsClientId=self.scene.client)
        image = Image.fromarray(np.reshape(np.array(rgba, dtype=np.uint8), (HEIGHT, WIDTH, 4))[:, :, :3])
        draw = ImageDraw.Draw(image)
        s = self.state
        lines = [f"t = {t:6.2f} s", f"light barrier: {'broken' if s['barrier'] else 'clear'}",
                 f"laser scanner: {s['distance']}"]
        lines += [f"{name}: {FactorPhase(p).name.lower()}" for name, p in (s["phases"] or [])]
        lines += [f"safety mode: {SafetyMode(s['mode']).name.lower()}", f"cobot: {s['robot']}",
                  f"welder: {s['welder']}{' (sparks)' if s['sparks'] else ''}"]
        box = (WIDTH - 175, 5, WIDTH - 5, 12 + 14 * len(lines))
        draw.rectangle(box, fill=(255, 255, 255), outline=(0, 0, 0))
        for i, line in enumerate(lines):
            draw.text((box[0] + 6, box[1] + 4 + 14 * i), line, fill=(0, 0, 0))
        for i, (channel, colour) in enumerate(((NotificationChannel.WORKBENCH, (40, 90, 230)),
                                               (NotificationChannel.CELL, (220, 30, 30)))):
            if s["lamps"].get(int(channel)):
                draw.ellipse((10 + 30 * i, 10, 32 + 30 * i, 32), fill=colour)
        if self.written and self._last_time == t:
            path = self.folder / self.written[-1]  # one picture per step: the phases the turn ended in
        else:
            path = self.folder / f"{len(self.written):03d}-{t:07.2f}s.png"
            self.written.append(path.name)
        self._last_time = t
        image.save(path)
