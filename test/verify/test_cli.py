"""`python -m cobot_safety.verify`: the report, --json, --jobs, and exit 2 with one line per bad input."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from cobot_safety.interface.topics import Channel
from cobot_safety.verify.__main__ import main

from .story import Story, write


def run(capsys, *args: object) -> tuple[int, str, str]:
    code = main([str(a) for a in args])
    out, err = capsys.readouterr()
    return code, out, err


def test_a_passing_bag_exits_0_and_lists_every_property(story_bag, capsys, shipped) -> None:
    code, out, err = run(capsys, story_bag())
    assert code == 0 and err == ""
    assert out.splitlines()[0].endswith("s)") and ": PASS (" in out.splitlines()[0]
    assert sum(line.lstrip().startswith("PASS") for line in out.splitlines()) == len(shipped.properties.properties)


def test_a_failing_bag_exits_1_naming_property_factor_and_time(story_bag, capsys) -> None:
    code, out, _ = run(capsys, story_bag(detect_at=3.6))
    assert code == 1
    line = next(line for line in out.splitlines() if line.lstrip().startswith("FAIL"))
    assert "hrw_detected [HRW]: first violation at 3.00 s" in line
    assert any(line.lstrip().startswith("->") and "3.000 s" in line for line in out.splitlines())


def test_an_inconclusive_bag_exits_1_with_the_open_obligation(story_bag, capsys) -> None:
    code, out, _ = run(capsys, story_bag(cycle_at=None))
    assert code == 1 and "INCONCLUSIVE cycle: open since 0.00 s" in out and "cycle_completed became 1" in out


def test_json_gives_one_object_per_bag(story_bag, capsys) -> None:
    good, bad = story_bag("good"), story_bag("bad", accident_at=4.0)
    code, out, _ = run(capsys, "--json", good, bad)
    assert code == 1
    first, second = (json.loads(line) for line in out.splitlines())
    for d in (first, second):
        assert set(d) == {"bag", "verdict", "properties", "signals", "change_points", "seconds"}
        assert d["signals"] > 0 and d["change_points"] >= d["signals"] and d["seconds"] >= 0
    assert (first["bag"], first["verdict"], second["bag"], second["verdict"]) == (str(good), "PASS", str(bad), "FAIL")
    failed = next(p for p in second["properties"] if p["verdict"] != "PASS")
    assert {"name", "factor", "verdict", "first_violation", "context"} <= set(failed)
    assert (failed["name"], failed["factor"], failed["first_violation"]) == ("no_accident", None, 4.0)
    assert failed["context"][1] == {"t": 4.0, "signals": {"no_accident": 0}}


def test_jobs_give_the_same_answers_in_the_same_order(story_bag, capsys) -> None:
    bags = [story_bag("a"), story_bag("b", resume_at=None), story_bag("c", mode_complies=False)]
    _, serial, _ = run(capsys, "--json", *bags)
    code, parallel, _ = run(capsys, "--json", "--jobs", "2", *bags)
    strip = [{k: v for k, v in json.loads(line).items() if k != "seconds"} for line in serial.splitlines()]
    assert code == 1 and strip == [{k: v for k, v in json.loads(line).items() if k != "seconds"}
                                   for line in parallel.splitlines()]


def _cut(bag: Path, pattern: str) -> None:
    storage = next(bag.glob(pattern))
    data = storage.read_bytes()
    storage.write_bytes(data[: len(data) // 2])


@pytest.mark.parametrize(("storage", "pattern"), [("mcap", "*.mcap"), ("sqlite3", "*.db3")])
def test_a_bag_cut_in_the_middle_is_bad_input(story_bag, capsys, storage, pattern) -> None:
    bag = story_bag(storage=storage)
    _cut(bag, pattern)
    code, out, err = run(capsys, bag)
    assert code == 2 and out == ""
    assert len(err.splitlines()) == 1 and err.startswith(f"verify: error: {bag}: expected a complete rosbag2")


def test_a_truncated_bag_gives_one_line_not_a_traceback(tmp_path) -> None:
    bag = write(tmp_path / "bag", Story())
    _cut(bag, "*.mcap")
    done = subprocess.run([sys.executable, "-m", "cobot_safety.verify", str(bag)], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.count("\n") == 1 and "Traceback" not in done.stderr and str(bag) in done.stderr


def test_bad_inputs_each_get_a_line_and_nothing_else_is_written(tmp_path, story_bag, capsys) -> None:
    no_barrier = story_bag("no_barrier", skip_topics={Channel.LIGHT_BARRIER})
    (tmp_path / "not_a_bag").mkdir()
    good = story_bag("good")
    code, out, err = run(capsys, good, no_barrier, tmp_path / "not_a_bag", tmp_path / "nothing")
    assert code == 2 and out == ""
    lines = err.splitlines()
    assert len(lines) == 3
    assert f"{no_barrier}: property hrw_detected: expected the bag to give signal hrw_detected" in lines[0]
    assert "lgtBar (the bag has no topic /cell/light_barrier)" in lines[0]
    assert f"{tmp_path / 'not_a_bag'}: expected a rosbag2 folder with metadata.yaml" in lines[1]
    assert f"{tmp_path / 'nothing'}: expected a rosbag2 folder, found nothing there" in lines[2]


def test_a_bag_without_messages_is_bad_input(tmp_path, capsys) -> None:
    from rosbags.rosbag2 import Writer

    bag = tmp_path / "empty"
    with Writer(bag, version=9):
        pass
    code, out, err = run(capsys, bag)
    assert (code, out) == (2, "") and "expected a bag with messages, found none" in err


def test_a_topic_of_another_type_is_bad_input(tmp_path, capsys) -> None:
    from rosbags.rosbag2 import Writer
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    bag = tmp_path / "wrong"
    with Writer(bag, version=9) as writer:
        conn = writer.add_connection("/robot/status", "std_msgs/msg/String", typestore=store)
        writer.write(conn, 0, store.serialize_cdr(store.types["std_msgs/msg/String"](data="welding"), "std_msgs/msg/String"))
    code, out, err = run(capsys, bag)
    assert (code, out) == (2, "")
    assert "topic /robot/status: expected messages of type cobot_msgs/msg/ActivityStatus" in err
    assert "found std_msgs/msg/String" in err


def test_a_bad_properties_file_is_one_error_before_any_bag(tmp_path, story_bag, capsys) -> None:
    props = tmp_path / "props.yaml"
    props.write_text("format: cobot-runtime-properties\nversion: 1\nproperties:\n  - name: p\n    formula: \"G((a)\"\n")
    code, out, err = run(capsys, "--props", props, story_bag(), story_bag("second"))
    assert (code, out) == (2, "") and len(err.splitlines()) == 1
    assert f"{props}:5: properties[0].formula: expected an mtl formula in p" in err and "mtl says" in err


def test_jobs_must_be_positive(story_bag, capsys) -> None:
    code, _, err = run(capsys, "--jobs", "0", story_bag())
    assert code == 2 and "--jobs: expected at least 1, found 0" in err


def test_a_bag_of_another_cell_is_read_with_its_interface_file(tmp_path, capsys) -> None:
    from cobot_safety.config.folder import ConfigFolder

    interface = tmp_path / "interface.yaml"
    interface.write_text(ConfigFolder.installed().interface_file.read_text().replace("{topic: robot/status,", "{topic: ur/status,"))
    bag = write(tmp_path / "bag", Story(), interface=interface)
    code, _, err = run(capsys, bag)
    assert code == 2 and "lacks ract (the bag has no topic /robot/status)" in err
    code, out, _ = run(capsys, "--interface", interface, bag)
    assert code == 0 and ": PASS (" in out


def test_a_bag_recorded_under_a_remap_is_read_with_the_same_remap(tmp_path, capsys) -> None:
    from cobot_safety.config.folder import ConfigFolder

    interface = tmp_path / "interface.yaml"
    interface.write_text(ConfigFolder.installed().interface_file.read_text().replace("{topic: robot/status,", "{topic: ur/status,"))
    bag = write(tmp_path / "bag", Story(), interface=interface)  # as a run with --remap robot/status:=ur/status records it
    code, out, _ = run(capsys, "--remap", "robot/status:=ur/status", bag)
    assert code == 0 and ": PASS (" in out
    code, _, err = run(capsys, "--remap", "robot/status=ur/status", bag)
    assert code == 2 and "--remap: expected FROM:=TO, found 'robot/status=ur/status'" in err
