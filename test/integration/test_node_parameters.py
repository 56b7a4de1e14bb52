"""The deployable nodes' settings are ROS parameters: real node processes, read back over
their parameter services (as ``ros2 param get`` does).

Defaults come from config/nodes.yaml; ``-p`` and ``--params-file`` override them; a value
the node cannot run with ends the process at start with exit 2 and the parameter's name.
The twins' live rates (config/twin.yaml's ``live:``) are the parameter ``live_rate``.
"""

from __future__ import annotations

import json
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from cobot_safety.config.folder import ConfigFolder

CONTROLLER = "cobot_safety.controller.node"
CLASSIFIER = "cobot_safety.perception.node"
SNOOPER = "cobot_safety.record.snooper"
ROBOT_TWIN = "cobot_twin.nodes.robot_node"
START_TIMEOUT_S = 60


def start(module: str, *args: str, env: dict[str, str]) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", module, "--live", *args], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def read(node: str, names: list[str], env: dict[str, str]) -> dict:
    done = subprocess.run([sys.executable, "-m", "read_parameters", node, *names, "--timeout", str(START_TIMEOUT_S)],
                          env=env, capture_output=True, text=True, timeout=START_TIMEOUT_S + 30)
    assert done.returncode == 0, done.stderr[-3000:]
    return json.loads(done.stdout)


def stop(process: subprocess.Popen) -> str:
    process.send_signal(signal.SIGINT)
    _out, err = process.communicate(timeout=30)
    return err


def test_a_parameter_given_with_p_overrides_the_config_file(tmp_path: Path, ros_child_env) -> None:
    """-p sets sensor_timeout and the controller (the node runs the baseline it names); the
    rest keep config/nodes.yaml's values; all are read-only while the node runs."""
    summary = tmp_path / "controller.json"
    node = start(CONTROLLER, "--summary", str(summary), "--ros-args", "-p", "sensor_timeout:=0.8",
                 "-p", "controller:=always-stop", env=ros_child_env)
    names = ["sensor_timeout", "settle_time", "heartbeat_rate", "controller", "allow_model_mismatch"]
    try:
        got = read("safety_controller", names, ros_child_env)
    finally:
        err = stop(node)
    settings = ConfigFolder.shared(None).nodes.safety_controller
    assert got["values"] == {"sensor_timeout": 0.8, "settle_time": settings.settle_time,
                             "heartbeat_rate": settings.heartbeat_rate, "controller": "always-stop",
                             "allow_model_mismatch": False}, err[-3000:]
    assert got["read_only"] == dict.fromkeys(names, True)
    assert node.returncode == 0, err[-3000:]
    assert json.loads(summary.read_text())["controller"] == "always-stop"


def test_a_params_file_sets_the_range_classifier(tmp_path: Path, ros_child_env) -> None:
    """A params file in the usual form (node name, ros__parameters); an integer for metres is a number."""
    params = tmp_path / "cell.yaml"
    params.write_text("range_classifier:\n  ros__parameters:\n    near: 3\n    close: 0.4\n    reference_scans: 5\n")
    node = start(CLASSIFIER, "--ros-args", "--params-file", str(params), env=ros_child_env)
    try:
        got = read("range_classifier", ["near", "close", "reference_scans", "reference_tolerance"], ros_child_env)
    finally:
        err = stop(node)
    tolerance = ConfigFolder.shared(None).nodes.range_classifier.reference_tolerance
    assert got["values"] == {"near": 3, "close": 0.4, "reference_scans": 5, "reference_tolerance": tolerance}, err
    assert node.returncode == 0, err[-3000:]


@pytest.mark.parametrize(("module", "args", "message"), [
    (CONTROLLER, ["-p", "sensor_timeout:=-1"],
     "safety_controller: error: parameter sensor_timeout: expected a number > 0, found -1"),
    (CONTROLLER, ["-p", "heartbeat_rate:=fast"],
     "safety_controller: error: parameter heartbeat_rate: expected a number > 0, found 'fast'"),
    (CLASSIFIER, ["-p", "reference_scans:=0"],
     "range_classifier: error: parameter reference_scans: expected an integer >= 1, found 0"),
    (CLASSIFIER, ["-p", "close:=2.5"],
     "range_classifier: error: parameter close: expected a number below near (2), found 2.5"),
    (SNOOPER, ["--bag", "unused-bag", "--ros-args", "-p", "storage:=zip"],
     "snooper: error: parameter storage: expected one of mcap, sqlite3, found 'zip'"),
    # an option and the parameter mirroring it must agree: neither is silently preferred
    (CONTROLLER, ["--controller", "none", "--ros-args", "-p", "controller:=always-stop"],
     "safety_controller: error: parameter controller: expected 'none' as --controller says "
     "(or give only one of them), found 'always-stop'"),
    (ROBOT_TWIN, ["-p", "live_rate:=0"], "robot: error: parameter live_rate: expected a number > 0, found 0"),
])
def test_a_bad_value_is_refused_with_the_parameters_name(module: str, args: list[str], message: str,
                                                          tmp_path: Path, ros_child_env) -> None:
    ros_args = args if "--ros-args" in args else ["--ros-args", *args]
    done = subprocess.run([sys.executable, "-m", module, "--live", *ros_args], env=ros_child_env, cwd=tmp_path,
                          capture_output=True, text=True, timeout=START_TIMEOUT_S)
    assert done.returncode == 2, done.stderr[-3000:]
    assert message in done.stderr.splitlines(), done.stderr[-3000:]
    assert not list(tmp_path.iterdir())  # refused before anything was written

