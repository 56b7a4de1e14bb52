"""`deploy --robot ur` against the UR driver stand-in (ur_standin.py): the adapter starts beside the
deployed nodes, drives the stand-in, and its status is in the deployment's bag."""

from __future__ import annotations

import signal
import subprocess
import sys

from cobot_safety.config.folder import ConfigFolder

from .test_against_standin import Lines, standin, wait_until  # noqa: F401 (standin: the fixture)

DEPLOY = [sys.executable, "-m", "cobot_safety.deploy"]


def test_deploy_with_the_ur_adapter_drives_the_driver_on_the_domain(tmp_path, ros_child_env, standin) -> None:  # noqa: F811
    bag = tmp_path / "bag"
    table = ConfigFolder.installed().default_controller
    deploy = subprocess.Popen([*DEPLOY, "--controller", str(table), "--robot", "ur", "--bag", str(bag)], env=ros_child_env,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        errors = Lines(deploy, stream="stderr")
        started = wait_until(lambda: [line for line in errors.lines if "[deploy] started" in line]
                             or deploy.poll() is not None, "the deployment started")
        assert deploy.poll() is None and "ur_adapter" in started[0], "\n".join(errors.lines)
        # the controller starts in normal; the adapter's first turn brings the robot there, and the
        # stand-in hears it (the laser is silent: the controller soon stops the robot, by the safeguard)
        wait_until(lambda: [c for c in standin.calls("set_io") if c["pin"] == 0], "the safeguard output set")
        deploy.send_signal(signal.SIGINT)
        deploy.wait(timeout=30)
        out = deploy.stdout.read()
    finally:
        if deploy.poll() is None:
            deploy.kill()
            deploy.wait()
    assert deploy.returncode == 0, "\n".join(errors.lines[-40:])
    assert "complete" in out and (bag / "metadata.yaml").is_file(), out
    statuses = _messages(bag, "/safety/mode_status")
    assert statuses and all(m.requester == "ur_adapter" for m in statuses)


def _messages(bag, topic: str) -> list:
    from rosbags.rosbag2 import Reader

    from cobot_safety.record.bags import typestore

    store = typestore()
    with Reader(bag) as reader:
        return [store.deserialize_cdr(raw, c.msgtype) for c, _t, raw in reader.messages() if c.topic == topic]
