"""`python -m cobot_safety.run_graph`: bad arguments are refused before anything starts."""

from __future__ import annotations

from pathlib import Path

from twin_run import run_graph


def test_a_negative_rate_is_refused(ros_child_env) -> None:
    done, summary = run_graph("--rate", "-1", env=ros_child_env)
    assert done.returncode == 2 and summary is None
    assert "--rate: expected >= 0, found -1.0" in done.stderr


def test_an_unknown_node_to_leave_out_is_named(ros_child_env, tmp_path: Path) -> None:
    done, _ = run_graph("--without", "laser", "--bag", str(tmp_path / "bag"), env=ros_child_env)
    assert done.returncode == 2
    assert "--without: expected nodes of the graph (operator, robot, welder, laser_scanner" in done.stderr
    assert "found laser" in done.stderr


def test_an_existing_bag_is_never_overwritten(ros_child_env, tmp_path: Path) -> None:
    (tmp_path / "bag").mkdir()
    done, _ = run_graph("--bag", str(tmp_path / "bag"), env=ros_child_env)
    assert done.returncode == 2 and "--bag: expected a path that does not exist yet" in done.stderr


def test_bad_waits_are_refused(ros_child_env, tmp_path: Path) -> None:
    done, _ = run_graph("--waits", "1,2", "--bag", str(tmp_path / "bag"), env=ros_child_env)
    assert done.returncode == 2 and "--waits: expected 4 values (enter_workbench, at_workbench, enter_cell, at_welder)" in done.stderr


def test_a_bad_properties_file_is_refused_before_the_run(ros_child_env, tmp_path: Path) -> None:
    props = tmp_path / "props.yaml"
    props.write_text("format: cobot-runtime-properties\nversion: 1\nproperties:\n  - name: p\n    formula: \"G(nope)\"\n")
    done, summary = run_graph("--props", str(props), "--bag", str(tmp_path / "bag"), env=ros_child_env)
    assert done.returncode == 2 and summary is None and not (tmp_path / "bag").exists()
    assert f"{props}:5: properties[0].formula: expected signals" in done.stderr and "unknown signal nope" in done.stderr


def test_a_bad_remap_is_refused(ros_child_env, tmp_path: Path) -> None:
    done, _ = run_graph("--remap", "scan", "--bag", str(tmp_path / "bag"), env=ros_child_env)
    assert done.returncode == 2 and "--remap: expected FROM:=TO, found 'scan'" in done.stderr
