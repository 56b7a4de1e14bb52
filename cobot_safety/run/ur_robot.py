"""``--robot ur``: the robot twin behind the UR driver's interface, with the ur_adapter between it
and the safety controller, so that a run exercises what a real cell with a UR runs.

The robot node gets ``--face ur`` (it serves the driver's topics and services, config/ur.yaml),
the adapter and ur_location (the robot's location from the driver's TCP pose) join the graph, and the process controller's trajectory topic is remapped onto the
driver's scaled joint trajectory controller (for every node: the bag records it under that name).
The light curtain stays on its own channel (the twin's light barrier publishes it), so the adapter
runs ``--without-light-curtain``.  The UR face serves ROS services, so a run in memory
(--engine direct) cannot have it.
"""

from __future__ import annotations

from cobot_safety.config.folder import ConfigFolder
from cobot_safety.interface.topics import Device
from cobot_safety.ur_adapter.wiring import load_ur_config

ROBOTS = ("direct", "ur")  # run_graph --robot
UR_FACE_ARGS = ("--face", "ur")
# name -> (module, arguments), started after the robot.  The adapter waits for the face's services
# as long as run_graph waits for discovery: the robot twin's process builds its scene (pybullet)
# while the adapter's waits.
UR_NODES: dict[str, tuple[str, tuple[str, ...]]] = {
    "ur_adapter": ("cobot_safety.ur_adapter.node", ("--without-light-curtain", "--startup-wait", "30")),
    "ur_location": ("cobot_safety.ur_adapter.location", ()),
}


def ur_remaps(folder: ConfigFolder) -> list[str]:
    """The remaps that put the process controller's trajectories on the driver's topic."""
    ur = load_ur_config(folder.ur_file, folder.safety_modes_file)
    return [f"{folder.topics[Device.JOINT_TRAJECTORY].name}:={ur.driver.joint_trajectory}"]
