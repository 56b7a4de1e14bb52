"""The configuration folder: every file it names is shipped, the deployed nodes' settings load
and a mistake names the file, the line and the field, and the twin's folder extends it."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

import cobot_safety.config.folder as folder_module
from cobot_safety.config.folder import ConfigFolder
from cobot_safety.config.nodes import load_node_settings
from cobot_safety.model.source import ModelError
from cobot_twin.core.config.folder import TwinFolder

CONFIG = Path(__file__).resolve().parents[2] / "config"


def test_every_file_the_folder_names_is_in_the_checkout() -> None:
    folder = TwinFolder(CONFIG)
    files = [folder.risk_model, folder.increment_model(1), folder.interface_file, folder.nodes_file,
             folder.default_controller, folder.runtime_properties, folder.cell_properties, folder.dds_profile, folder.geometry_file,
             folder.timing_file, folder.safety_modes_file, folder.skills_file]
    assert [f for f in files if not f.is_file()] == []
    assert folder.scenarios.is_dir() and folder.campaigns.is_dir()


def test_the_deployed_nodes_settings_load() -> None:
    settings = ConfigFolder(CONFIG).nodes
    assert (settings.range_classifier.near, settings.range_classifier.close) == (2.0, 0.5)
    assert settings.range_classifier.reference_scans == 3
    assert (settings.safety_controller.sensor_timeout, settings.safety_controller.settle_time) == (0.6, 3.0)
    assert settings.recording.stamp_skew_limit == 1.0


@pytest.mark.parametrize(("old", "new", "message"), [
    ("  close: 0.5 ", "  close: 2.5 ", r"range_classifier.close: expected a close distance below the near distance"),
    ("  reference_scans: 3 ", "  reference_scans: 0 ", r"range_classifier.reference_scans: expected an integer >= 1"),
    ("  stamp_skew_limit: 1.0 ", "  stamp_skew_limit: -1 ", r"recording.stamp_skew_limit: expected a number > 0"),
    ("  stamp_skew_limit: 1.0 ", "  stamp_skew_limit: 1.0\n  stamp_skew: 2 ", r"recording.stamp_skew: expected one of"),
])
def test_a_bad_nodes_file_is_refused_with_its_location(tmp_path, old, new, message) -> None:
    target = tmp_path / "nodes.yaml"
    shutil.copy(CONFIG / "nodes.yaml", target)
    text = target.read_text()
    assert old in text, f"test setup: {old!r} not in nodes.yaml"
    target.write_text(text.replace(old, new, 1))
    with pytest.raises(ModelError, match=rf"nodes.yaml:\d+: {message}"):
        load_node_settings(target)


def edit(file: Path, folder: Path) -> None:
    """Give ``file`` a modification time 1 s after the newest of ``folder`` (a checkout's files
    have many), as an edit does."""
    newest = max(p.stat().st_mtime_ns for p in folder.rglob("*") if p.is_file())
    os.utime(file, ns=(file.stat().st_atime_ns, newest + 10**9))


def test_one_shared_folder_per_folder_and_kind() -> None:
    assert ConfigFolder.shared(CONFIG) is ConfigFolder.shared(CONFIG)
    twin = TwinFolder.shared(CONFIG)
    assert isinstance(twin, ConfigFolder) and twin is not ConfigFolder.shared(CONFIG)
    assert twin.cell is ConfigFolder.shared(CONFIG).cell  # parsed once for the twin's and the deployed nodes
    assert ConfigFolder(CONFIG).cell is not twin.cell  # a folder of its own reads afresh
    assert twin.geometry.file == str(CONFIG / "cell.yaml")


def test_a_shared_folder_is_read_afresh_once_a_file_is_edited(tmp_path, monkeypatch) -> None:
    folder = tmp_path / "config"
    shutil.copytree(CONFIG, folder)
    monkeypatch.setenv("COBOT_SAFETY_CONFIG", str(folder))
    settings = ConfigFolder.shared().nodes
    assert ConfigFolder.installed().nodes is settings  # the plan and the nodes of a run parse once
    assert ConfigFolder.installed() is not ConfigFolder.installed()
    edit(folder / "nodes.yaml", folder)
    assert ConfigFolder.shared().nodes is not settings
    assert ConfigFolder.installed().nodes is not settings


def test_the_installed_folder_and_a_folder_named_otherwise_keep_their_own_file_names(tmp_path, monkeypatch) -> None:
    link = tmp_path / "installed"
    link.symlink_to(CONFIG)
    monkeypatch.setenv("COBOT_SAFETY_CONFIG", str(link))
    assert TwinFolder.installed().geometry.file == str(link / "cell.yaml")
    assert TwinFolder.shared(link).geometry.file == str(CONFIG / "cell.yaml")


def test_an_edited_folder_replaces_what_was_kept_of_it(tmp_path, monkeypatch) -> None:
    folder = tmp_path / "config"
    shutil.copytree(CONFIG, folder)
    nodes = folder / "nodes.yaml"
    kept = []
    for _ in range(3):  # each edit replaces the folder's one entry instead of adding one
        edit(nodes, folder)
        kept.append(ConfigFolder.shared(folder))
    assert len({id(f) for f in kept}) == 3
    assert sum(1 for _kind, root in folder_module._FOLDERS if root == folder.resolve()) == 1
    assert sum(1 for root in folder_module._CONTENTS if root == folder.resolve()) == 1
