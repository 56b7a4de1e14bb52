"""On a real DDS domain, our ur_msgs/ur_dashboard_msgs types carry the driver's DDS type
names (pkg::msg::dds_::Type_) and its RIHS01 hashes, and latched status reaches a late
subscriber. The driver side is a stand-in process shaped like io_and_status_controller."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from .ur_types import UPSTREAM_HASHES

HERE = Path(__file__).resolve().parent
MATCH_TIMEOUT_S = 60.0  # generous: a bound against hanging, not a timing claim
NODE = "io_and_status_controller"


def _probe(env: dict[str, str]) -> dict:
    standin = subprocess.Popen([sys.executable, str(HERE / "status_standin.py")], env=env,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        probe = subprocess.run([sys.executable, str(HERE / "graph_probe.py"), str(MATCH_TIMEOUT_S)],
                               env=env, capture_output=True, text=True, timeout=MATCH_TIMEOUT_S + 30)
    finally:
        standin.terminate()
        try:
            standin.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            standin.kill()
            standin.communicate()
    assert probe.returncode == 0, f"probe failed:\n{probe.stdout}\n{probe.stderr}"
    return json.loads(probe.stdout.strip().splitlines()[-1])


def test_the_graph_sees_the_drivers_type_names_hashes_and_latching(ros_child_env: dict[str, str]) -> None:
    seen = _probe(ros_child_env)
    assert seen["dds_types"][f"rt/{NODE}/safety_mode"] == ["ur_dashboard_msgs::msg::dds_::SafetyMode_"]
    assert seen["dds_types"][f"rt/{NODE}/robot_mode"] == ["ur_dashboard_msgs::msg::dds_::RobotMode_"]
    assert seen["dds_types"][f"rt/{NODE}/io_states"] == ["ur_msgs::msg::dds_::IOStates_"]
    assert seen["dds_types"][f"rq/{NODE}/set_speed_sliderRequest"] == [
        "ur_msgs::srv::dds_::SetSpeedSliderFraction_Request_"]
    assert seen["ros_types"][f"/{NODE}/safety_mode"] == ["ur_dashboard_msgs/msg/SafetyMode"]
    assert seen["service_types"][f"/{NODE}/set_speed_slider"] == ["ur_msgs/srv/SetSpeedSliderFraction"]

    for topic, type_name in (("safety_mode", "ur_dashboard_msgs/msg/SafetyMode"),
                             ("robot_mode", "ur_dashboard_msgs/msg/RobotMode"),
                             ("io_states", "ur_msgs/msg/IOStates")):
        assert seen["hashes"][f"/{NODE}/{topic}"] == [UPSTREAM_HASHES[type_name]], topic
    assert seen["durability"][f"/{NODE}/safety_mode"] == ["TRANSIENT_LOCAL"]
    assert seen["durability"][f"/{NODE}/io_states"] == ["VOLATILE"]
    assert seen["latched_safety_mode"] == [1]  # SafetyMode.NORMAL, sent before the probe subscribed
