"""What `make setup` installed is usable: console scripts resolve, the ament
index knows both packages."""

from __future__ import annotations

import importlib.metadata
import importlib.util
import os
import sys
from pathlib import Path

import pytest

ENTRY_POINTS = sorted(
    (
        ep
        for ep in importlib.metadata.entry_points(group="console_scripts")
        if ep.value.startswith(("cobot_safety.", "cobot_twin."))
    ),
    key=lambda ep: ep.name,
)


def test_expected_console_scripts_are_declared() -> None:
    names = {ep.name for ep in ENTRY_POINTS}
    assert {
        "cobot-launch",
        "cobot-run-graph",
        "cobot-deploy",
        "cobot-synthesis",
        "cobot-clock",
        "cobot-robot-twin",
        "cobot-welder-twin",
        "cobot-operator-twin",
        "cobot-laser-scanner-twin",
        "cobot-light-barrier-twin",
        "cobot-range-classifier",
        "cobot-safety-controller",
        "cobot-process-controller",
        "cobot-snooper",
        "cobot-monitor",
        "cobot-monitor-node",
    } <= names


@pytest.mark.parametrize("ep", ENTRY_POINTS, ids=lambda ep: ep.name)
def test_console_script_resolves_to_a_callable(ep: importlib.metadata.EntryPoint) -> None:
    assert callable(ep.load())
    assert Path(sys.prefix, "bin", ep.name).exists()


@pytest.mark.parametrize("package", ["cobot_safety", "cobot_msgs"])
def test_ament_index_finds_the_package(package: str, monkeypatch: pytest.MonkeyPatch) -> None:
    from ament_index_python.packages import get_package_share_directory

    monkeypatch.setenv("AMENT_PREFIX_PATH", sys.prefix)
    share = Path(get_package_share_directory(package))
    assert (share / "package.xml").is_file()
    assert os.path.commonpath([share, sys.prefix]) == sys.prefix
