"""config/twin.yaml, the twin's timing: the step, the run's limits, how fast the robot,
the welder, the light barrier and the operators act, and each twin's rate in a live run.

The deployed nodes' settings (range classifier, safety controller) are not here but in
nodes.yaml (cobot_safety.config.nodes): a real cell has them and no twin.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from cobot_safety.config.fields import positive
from cobot_safety.model.source import load_yaml

LIVE_NODES = ("robot", "welder", "laser_scanner", "light_barrier", "operator", "process_controller")


@dataclass(frozen=True, kw_only=True)
class TwinConfig:
    file: str
    step: float
    sim_limit: float
    linger: float
    robot_substeps: int
    joint_speed: float
    scaling_rate: float
    restart_time: float
    robot_watchdog: float
    weld_time: float
    welder_watchdog: float
    barrier_heartbeat: float
    walk_speed: float
    speed_jitter: float
    reach_time: float
    reset_delay: float
    live_rates: dict[str, float]  # node kind -> Hz of its timer in a live run


def load_twin_config(path: Path) -> TwinConfig:
    doc = load_yaml(path)
    doc.header("cobot-twin", "step", "sim_limit", "linger", "robot", "welder", "light_barrier", "operator", "live")
    r = doc["robot"].only("substeps", "joint_speed", "scaling_rate", "restart_time", "watchdog")
    w = doc["welder"].only("weld_time", "watchdog")
    op = doc["operator"].only("walk_speed", "speed_jitter", "reach_time", "reset_delay")
    live = doc["live"].only(*LIVE_NODES)
    substeps = r["substeps"].integer()
    if substeps < 1:
        raise r["substeps"].fail("an integer >= 1", repr(substeps))
    return TwinConfig(
        file=str(path), step=positive(doc["step"]), sim_limit=positive(doc["sim_limit"]), linger=doc["linger"].number(),
        robot_substeps=substeps, joint_speed=positive(r["joint_speed"]), scaling_rate=positive(r["scaling_rate"]),
        restart_time=r["restart_time"].number(), robot_watchdog=positive(r["watchdog"]),
        weld_time=positive(w["weld_time"]), welder_watchdog=positive(w["watchdog"]),
        barrier_heartbeat=positive(doc["light_barrier"].only("heartbeat")["heartbeat"]),
        walk_speed=positive(op["walk_speed"]), speed_jitter=op["speed_jitter"].number(),
        reach_time=positive(op["reach_time"]), reset_delay=op["reset_delay"].number(),
        live_rates={kind: positive(live[kind]) for kind in LIVE_NODES})
