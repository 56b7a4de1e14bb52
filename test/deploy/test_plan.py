"""deploy's plan, without starting anything: what --verify and --monitor check and hand on."""

from __future__ import annotations

from pathlib import Path

import pytest

from cobot_safety.config.folder import ConfigFolder
from cobot_safety.deploy.plan import monitor_command, parser, plan
from cobot_safety.interface.topics import Channel
from cobot_safety.model.source import ModelError


def _plan(tmp_path: Path, *extra: str):
    table = ConfigFolder.installed().default_controller
    command = ["--controller", str(table), "--bag", str(tmp_path / "bag"), *extra]
    return plan(parser().parse_args(command), command)


def test_verify_checks_the_bag_under_the_deployments_own_topic_names(tmp_path: Path) -> None:
    deployment = _plan(tmp_path, "--verify", "--remap", "cell/light_barrier:=plc/curtain")
    assert deployment.checker is not None and deployment.props == ConfigFolder.installed().cell_properties
    assert deployment.checker.topics[Channel.LIGHT_BARRIER].absolute == "/plc/curtain"
    assert not deployment.monitor and not (tmp_path / "bag").exists()
    assert _plan(tmp_path, "--props", str(deployment.props)).checker is not None  # --props alone implies --verify
    assert _plan(tmp_path, "--monitor", "--props", str(deployment.props)).checker is None  # ...not with --monitor


def test_the_monitor_process_gets_the_same_properties_topic_map_and_remaps(tmp_path: Path) -> None:
    interface = tmp_path / "interface.yaml"
    interface.write_text(ConfigFolder.installed().interface_file.read_text())
    deployment = _plan(tmp_path, "--monitor", "--interface", str(interface), "--remap", "scan:=sick/scan")
    assert deployment.monitor and deployment.checker is None  # online only: no --verify
    command = monitor_command(deployment, ["--ros-args", "--log-level", "warn"])
    assert command[command.index("--props") + 1] == str(ConfigFolder.installed().cell_properties)
    assert command[command.index("--interface") + 1] == str(interface) and "--live" in command
    assert command[-6:] == ["--ros-args", "--log-level", "warn", "--ros-args", "-r", "scan:=sick/scan"]


def test_a_properties_file_the_monitor_cannot_run_online_is_refused_before_anything_starts(tmp_path: Path) -> None:
    props = tmp_path / "props.yaml"
    props.write_text("format: cobot-runtime-properties\nversion: 1\nproperties:\n  - name: late\n"
                     "    description: a past-time window\n    formula: \"G(F[1,2](hrw_inactive))\"\n")
    _plan(tmp_path, "--verify", "--props", str(props))  # offline it is fine
    with pytest.raises(ModelError, match="late"):
        _plan(tmp_path, "--monitor", "--props", str(props))
