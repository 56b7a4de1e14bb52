"""The twin's files load, and a mistake names the file, the line and the field."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from cobot_safety.model.source import ModelError
from cobot_twin.core.config.cell import load_cell_config
from cobot_twin.core.config.safety_modes import load_safety_modes
from cobot_twin.core.config.timing import load_twin_config
from cobot_twin.core.scenario import load_scenario

from .conftest import CONFIG

CONSTANTS = {"pf_opWithDrawArm", "pf_opExitPlant"}


def edited(tmp_path: Path, name: str, old: str, new: str) -> Path:
    target = tmp_path / name
    target.parent.mkdir(parents=True, exist_ok=True)
    shutil.copy(CONFIG / name, target)
    text = target.read_text()
    assert old in text, f"test setup: {old!r} not in {name}"
    target.write_text(text.replace(old, new, 1))
    return target


def test_the_shipped_scenarios_load(cell_config) -> None:
    u = load_scenario(CONFIG / "scenarios" / "U.yaml", cell_config, CONSTANTS)
    mu = load_scenario(CONFIG / "scenarios" / "MU.yaml", cell_config, CONSTANTS)
    assert list(u.waits) == ["enter_workbench", "at_workbench", "enter_cell", "at_welder"]
    assert [o.id for o in mu.operators] == ["operator", "operator_2"]
    assert u.with_waits([1, 2, 3, 4]).waits["at_welder"] == 4
    with pytest.raises(ValueError, match="expected 4 values"):
        u.with_waits([1.0])


@pytest.mark.parametrize(("old", "new", "message"), [
    ("walk: [weld_spot]", "walk: [weld_spott]", r"U.yaml:\d+: operators\[0\].steps\[\d+\].walk\[0\]: expected a place of config/cell.yaml"),
    ("wait: enter_cell\n", "wait: enter_the_cell\n", r"steps\[\d+\].wait: expected a named wait of this scenario"),
    ("ignore_probability: pf_opExitPlant", "ignore_probability: pf_nothing", r"obey.ignore_probability: expected a constant of the process model"),
    ("{until: welder_sparks, timeout: 30, wait: 0.0}", "{timeout: 30, wait: 0.0}", r"timeout: expected a timeout only with until"),
    ("{reach: take_right, take: right}", "{reach: take_right, take: middle}", r"take: expected left or right, found 'middle'"),
    ("start: bench_left", "start: nowhere", r"operators\[0\].start: expected a place of config/cell.yaml"),
])
def test_a_bad_scenario_is_refused_with_its_location(tmp_path, cell_config, old, new, message) -> None:
    path = edited(tmp_path, "scenarios/U.yaml", old, new)
    with pytest.raises(ModelError, match=message):
        load_scenario(path, cell_config, CONSTANTS)


@pytest.mark.parametrize(("name", "old", "new", "message"), [
    ("cell.yaml", "sharedTbl: {min", "sharedTable: {min", r"robot.regions.sharedTable: expected a location of the process model"),
    ("cell.yaml", "start_pose: home", "start_pose: homes", r"robot.start_pose: expected one of the poses"),
    ("cell.yaml", "atWeldSpot: {min: [0.75,", "atWeldSpot: {min: [1.75,", r"robot.regions.atWeldSpot: expected min < max"),
    ("twin.yaml", "  substeps: 5 ", "  substeps: 0 ", r"robot.substeps: expected an integer >= 1"),
    ("safety-modes.yaml", "  pflim:   {speed_limit: 0.3,", "  pflim:   {speed_limit: 1.3,", r"modes.pflim.speed_limit: expected a speed scaling in \[0, 1\]"),
    ("safety-modes.yaml", "  hguid:   {speed_limit: 0.0, contact_speed: 0.25, autonomous: false, powered: true, reset: false}\n", "",
     r"modes: expected limits for every safety mode, found none for hguid"),
])
def test_a_bad_twin_file_is_refused_with_its_location(tmp_path, name, old, new, message) -> None:
    path = edited(tmp_path, name, old, new)
    loader = {"cell.yaml": load_cell_config, "twin.yaml": load_twin_config, "safety-modes.yaml": load_safety_modes}[name]
    with pytest.raises(ModelError, match=rf"{name}:\d+: {message}"):
        loader(path)
