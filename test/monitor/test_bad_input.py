"""What the monitor refuses at start, and the bags its replay refuses, in the verifier's words."""

from __future__ import annotations

from pathlib import Path

import pytest

from cobot_safety.monitor.__main__ import main
from cobot_safety.monitor.core import BadType, Monitor
from cobot_safety.monitor.fragment import NotOnline
from cobot_safety.verify.run import verify_plan

HEADER = "format: cobot-runtime-properties\nversion: 1\nparameters: {d: 0.5}\nproperties:\n"


def _props(tmp_path: Path, *formulas: str) -> Path:
    path = tmp_path / "props.yaml"
    items = "".join(f"  - name: p{i}\n    formula: \"{f}\"\n" for i, f in enumerate(formulas))
    path.write_text(HEADER + items)
    return path


@pytest.mark.parametrize(("formula", "why"), [
    ("G(F[0,1](G[0,{d}](no_accident)))", "a boolean combination of signals and of G[0,b]/F[0,b]"),
    ("G(F[1,2](no_accident))", "a boolean combination of signals and of G[0,b]/F[0,b]"),
    ("no_accident", "G(...) or F(p) at the top"),
    ("F(G(no_accident))", "G(...) or F(p) at the top"),
])
def test_a_formula_the_monitor_cannot_evaluate_online_is_refused_with_file_line_and_why(
        tmp_path, shipped, formula, why) -> None:
    path = _props(tmp_path, "G(no_accident)", formula)
    with pytest.raises(NotOnline) as err:
        Monitor(verify_plan(path, shipped.topics))
    assert str(err.value).startswith(f"{path}:8: properties.p1.formula: expected a formula the monitor can evaluate")
    assert why in str(err.value)


def test_the_command_refuses_such_a_file_before_any_bag(tmp_path, capsys) -> None:
    path = _props(tmp_path, "G(X(no_accident))")
    assert main(["--replay", str(tmp_path / "no-such-bag"), "--props", str(path)]) == 2
    out, err = capsys.readouterr()
    assert out == "" and err.startswith(f"monitor: error: {path}:6: properties.p0.formula") and "no-such-bag" not in err


def test_every_shipped_property_is_online(shipped) -> None:
    assert len(Monitor(shipped).online) == len(shipped.properties.properties) == 27


def test_a_topic_of_another_type_is_refused_as_the_verifier_refuses_it(tmp_path, shipped, capsys) -> None:
    from rosbags.rosbag2 import Writer
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    with Writer(tmp_path / "bag", version=9) as writer:
        conn = writer.add_connection("/robot/status", "std_msgs/msg/String", typestore=store)
        writer.write(conn, 0, store.serialize_cdr(store.types["std_msgs/msg/String"](data="welding"), "std_msgs/msg/String"))
    assert main(["--replay", str(tmp_path / "bag")]) == 2
    said = "topic /robot/status: expected messages of type cobot_msgs/msg/ActivityStatus (the interface file), found std_msgs/msg/String"
    assert said in capsys.readouterr().err
    with pytest.raises(BadType, match="expected messages of type cobot_msgs/msg/ActivityStatus"):
        Monitor(shipped).check_type("/robot/status", "std_msgs/msg/String")


def test_the_command_prints_the_verifiers_report(story_bag, capsys) -> None:
    from cobot_safety.verify.__main__ import main as verify_main

    bag = str(story_bag(mitigate_at=None))
    assert main(["--replay", bag]) == verify_main([bag]) == 1
    replayed, verified = capsys.readouterr().out.split(f"{bag}: ")[1:]
    strip = [line.split("; ")[0] if i == 0 else line for i, line in enumerate(replayed.splitlines())]
    assert strip == [line.split("; ")[0] if i == 0 else line for i, line in enumerate(verified.splitlines())]
    assert "FAIL         hrw_mitigated [HRW]: first violation at 3.40 s" in replayed


def test_run_graph_with_the_monitor_refuses_such_a_file_before_any_node_starts(tmp_path, capsys) -> None:
    from cobot_safety.run_graph import main as run_graph

    path = _props(tmp_path, "G(X(no_accident))")
    assert run_graph(["--engine", "direct", "--monitor", "--props", str(path), "--bag", str(tmp_path / "bag")]) == 2
    assert f"{path}:6: properties.p0.formula: expected a formula the monitor can evaluate online" in capsys.readouterr().err
    assert not (tmp_path / "bag").exists()
