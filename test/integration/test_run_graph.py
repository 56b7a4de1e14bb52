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


def _table_of_another_model(tmp_path: Path) -> tuple[Path, str, str]:
    """The shipped table, its recorded risk-model hash altered: (the copy, the recorded hash, the loaded one)."""
    import json

    from cobot_safety.config.folder import ConfigFolder

    folder = ConfigFolder.installed()
    data = json.loads(folder.default_controller.read_text())
    actual = data["model"]["risk_model"]["sha256"]
    recorded = "f" * 64
    data["model"]["risk_model"]["sha256"] = recorded
    table = tmp_path / "other-model.json"
    table.write_text(json.dumps(data))
    return table, recorded, actual


def test_a_table_of_another_model_is_refused_before_the_run(ros_child_env, tmp_path: Path) -> None:
    table, recorded, actual = _table_of_another_model(tmp_path)
    bag = tmp_path / "bag"
    done, summary = run_graph("--compose", "--controller", str(table), "--sim-limit", "2", "--bag", str(bag),
                              env=ros_child_env)
    assert done.returncode == 2 and summary is None, done.stderr[-3000:]
    assert "run_graph: error: the policy table" in done.stderr and str(table) in done.stderr
    assert recorded in done.stderr and actual in done.stderr and "risk-model.yaml" in done.stderr
    assert "--allow-model-mismatch" in done.stderr and "[launch]" not in done.stderr  # no domain, no node
    assert not bag.exists() and not bag.with_name("bag.partial").exists()


def test_a_table_of_another_model_runs_when_allowed_and_the_bag_says_so(ros_child_env, ros_domain, tmp_path: Path) -> None:
    from cobot_safety.record import bags

    table, recorded, actual = _table_of_another_model(tmp_path)
    bag = tmp_path / "bag"
    done, summary = run_graph("--compose", "--controller", str(table), "--allow-model-mismatch", "--sim-limit", "2",
                              "--bag", str(bag), "--domain-id", str(ros_domain), env=ros_child_env)
    assert summary is not None and summary["sim_seconds"] >= 2, done.stderr[-3000:]
    assert "run_graph: warning: --allow-model-mismatch" in done.stderr
    mismatch = bags.custom_data(bag)[bags.META_MODEL_MISMATCH]
    assert recorded in mismatch and actual in mismatch and str(table) in mismatch
    # the controller node ran the table too (it checks on its own), and said what was verified
    assert "verified mishap freedom" in done.stderr


def test_the_controller_node_started_alone_refuses_a_table_of_another_model(ros_child_env, tmp_path: Path) -> None:
    import subprocess
    import sys

    table, recorded, actual = _table_of_another_model(tmp_path)
    done = subprocess.run([sys.executable, "-m", "cobot_safety.controller.node", "--controller", str(table)],
                          env=ros_child_env, capture_output=True, text=True, timeout=60)
    assert done.returncode == 2, done.stderr[-3000:]
    assert "safety_controller: error: the policy table" in done.stderr and str(table) in done.stderr
    assert recorded in done.stderr and actual in done.stderr and "Traceback" not in done.stderr
