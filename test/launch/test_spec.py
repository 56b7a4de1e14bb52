"""Launch specifications and child environments, without starting anything."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from cobot_safety.launch.child_env import BOOTSTRAP_MARKER, child_environment
from cobot_safety.launch.cli import parse_node
from cobot_safety.launch.spec import NodeSpec, SpecError, check_unique, module_node
from cobot_safety.launch.supervisor import LaunchOptions


def test_module_node_runs_this_interpreter_and_remaps_the_node_name() -> None:
    spec = module_node("sensor_2", "cobot_twin.nodes.robot_node", "--rate", "5")
    assert spec.argv[0] == sys.executable
    assert spec.argv[-3:] == ("--ros-args", "-r", "__node:=sensor_2")
    assert spec.fully_qualified_ros_name == "/sensor_2"


def test_parse_node_splits_shell_words() -> None:
    spec = parse_node("s=cobot_twin.nodes.robot_node --sensor-id 'left finder'")
    assert spec.argv[1:5] == (
        "-m",
        "cobot_twin.nodes.robot_node",
        "--sensor-id",
        "left finder",
    )


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("nonsense", "expected a node as 'NAME=MODULE [ARG ...]'"),
        ("a=", "expected a node as 'NAME=MODULE [ARG ...]'"),
        ("a=mod 'unclosed", "expected shell-quoted arguments for node 'a'"),
        ("a-b=mod", "expected a node label of letters"),
    ],
)
def test_parse_node_errors_say_what_was_expected(text: str, message: str) -> None:
    with pytest.raises(SpecError, match=message.replace("[", r"\[").replace("]", r"\]")):
        parse_node(text)


def test_empty_and_duplicate_specs_are_refused() -> None:
    with pytest.raises(SpecError, match="found none"):
        check_unique([])
    a = NodeSpec("a", ("x",), ros_name="n")
    b = NodeSpec("b", ("x",), ros_name="/n")
    with pytest.raises(SpecError, match="expected unique ROS node names, found '/n' twice"):
        check_unique([a, b])


def test_children_of_another_interpreter_lose_the_bootstrap_marker() -> None:
    base = {BOOTSTRAP_MARKER: "1", "LD_LIBRARY_PATH": "/venv/lib", "PATH": "/bin"}
    foreign = child_environment("/usr/bin/python3", 42, base=base)
    assert BOOTSTRAP_MARKER not in foreign and "LD_LIBRARY_PATH" not in foreign
    ours = child_environment(sys.executable, 42, base=base)
    assert ours[BOOTSTRAP_MARKER] == "1" and ours["LD_LIBRARY_PATH"] == "/venv/lib"
    for env in (foreign, ours):
        assert env["ROS_DOMAIN_ID"] == "42"
        assert env["ROS_AUTOMATIC_DISCOVERY_RANGE"] == "LOCALHOST"


def test_user_discovery_range_is_kept() -> None:
    env = child_environment(sys.executable, 3, base={"ROS_AUTOMATIC_DISCOVERY_RANGE": "SUBNET"})
    assert env["ROS_AUTOMATIC_DISCOVERY_RANGE"] == "SUBNET"


def test_children_get_the_short_dds_lease_unless_the_user_has_a_profile() -> None:
    import xml.etree.ElementTree as ET

    profile = Path(child_environment(sys.executable, 3, base={})["FASTRTPS_DEFAULT_PROFILES_FILE"])
    lease = next(e for e in ET.parse(profile).iter() if e.tag.endswith("leaseDuration"))
    assert [c.text for c in lease] == ["2", "0"]
    mine = child_environment(sys.executable, 3, base={"FASTRTPS_DEFAULT_PROFILES_FILE": "/etc/my.xml"})
    assert mine["FASTRTPS_DEFAULT_PROFILES_FILE"] == "/etc/my.xml"


@pytest.mark.parametrize("field", ["discovery_timeout_s", "sigint_timeout_s", "sigterm_timeout_s"])
def test_launch_options_refuse_non_positive_bounds(field: str) -> None:
    with pytest.raises(ValueError, match=f"expected {field} > 0, found 0"):
        LaunchOptions(**{field: 0})
