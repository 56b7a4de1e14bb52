"""The launcher against real child processes on a real DDS domain: crashes,
discovery timeouts, signals, and nodes that refuse to stop."""

from __future__ import annotations

import re
import signal

import pytest
from launcher_run import LauncherRun, process_alive

from cobot_safety.launch.result import EXIT_DISCOVERY_TIMEOUT, EXIT_NODE_FAILED

LISTENER = "mode_listener=demo_listener"
SENSOR = "distance_sensor=demo_sensor --rate 5"
# Short enough that the escalation test finishes soon, and the bound it implies.
SIGINT_S, SIGTERM_S = 4.0, 2.0
SHUTDOWN_BOUND_S = SIGINT_S + SIGTERM_S + 2.0
SLACK_S = 30.0  # for a loaded CI machine; the launcher's own bound is the claim


def _domain_options(domain: int) -> list[str]:
    return [
        "--domain-id",
        str(domain),
        "--sigint-timeout",
        str(SIGINT_S),
        "--sigterm-timeout",
        str(SIGTERM_S),
    ]


def test_crash_after_discovery_fails_naming_the_node(ros_domain, ros_child_env) -> None:
    run = LauncherRun.start(
        [LISTENER, "crasher=crash_after_peer --peer mode_listener"],
        ros_child_env,
        *_domain_options(ros_domain),
    )
    code = run.wait()
    assert code == EXIT_NODE_FAILED, run.text
    assert "FAILED: node 'crasher' crashed (exit code 1" in run.text
    assert "deliberate crash" in run.text  # its traceback reached us, prefixed
    assert "[crasher]" in run.text


def test_child_that_dies_before_discovery_is_a_crash_not_a_timeout(
    ros_domain, ros_child_env
) -> None:
    run = LauncherRun.start(
        [LISTENER, "quitter=exit_at_once"],
        ros_child_env,
        *_domain_options(ros_domain),
        "--discovery-timeout",
        "60",
    )
    code = run.wait()
    assert code == EXIT_NODE_FAILED, run.text
    assert "node 'quitter' crashed (exit code 7" in run.text
    assert re.search(r"^\[quitter\] +exit_at_once: giving up with code 7$", run.text, re.M)


def test_discovery_timeout_names_the_missing_node(ros_domain, ros_child_env) -> None:
    run = LauncherRun.start(
        [LISTENER, "ghost=sleeper"],
        ros_child_env,
        *_domain_options(ros_domain),
        "--discovery-timeout",
        "3",
    )
    code = run.wait()
    assert code == EXIT_DISCOVERY_TIMEOUT, run.text
    failed = run.wait_for_line(r"FAILED: nodes did not appear")
    assert "expected /ghost (node 'ghost')" in failed
    assert "found /mode_listener" in failed


def test_every_child_line_carries_its_prefix(ros_domain, ros_child_env) -> None:
    run = LauncherRun.start(
        [SENSOR, "ghost=sleeper"],
        ros_child_env,
        *_domain_options(ros_domain),
        "--discovery-timeout",
        "3",
    )
    run.wait()
    assert re.search(r"^\[ghost\] +sleeper: up, but no ROS node$", run.text, re.M)
    assert any(
        line.startswith("[distance_sensor] ") and "waiting for a subscriber" in line
        for line in run.lines
    ), run.text


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_signal_is_passed_on_and_every_child_stops(sig, ros_domain, ros_child_env) -> None:
    run = LauncherRun.start([SENSOR, LISTENER], ros_child_env, *_domain_options(ros_domain))
    run.wait_for_line(r"all 2 nodes discovered")
    pids = run.child_pids()
    assert sorted(pids) == ["distance_sensor", "mode_listener"]
    run.send(sig)
    code = run.wait(SHUTDOWN_BOUND_S + SLACK_S)
    assert code == 128 + sig, run.text
    assert f"stopped by {sig.name}; passed it on to every node" in run.text
    assert [name for name, pid in pids.items() if process_alive(pid)] == []
    for name in pids:
        assert f"{name} (pid {pids[name]}): exit code 0, stopped by {sig.name}" in run.text


def test_child_ignoring_sigint_and_sigterm_is_killed(ros_domain, ros_child_env) -> None:
    run = LauncherRun.start(
        [LISTENER, "stubborn=stubborn_node"], ros_child_env, *_domain_options(ros_domain)
    )
    run.wait_for_line(r"all 2 nodes discovered")
    pids = run.child_pids()
    run.send(signal.SIGTERM)
    code = run.wait(SHUTDOWN_BOUND_S + SLACK_S)
    assert code == 128 + signal.SIGTERM, run.text
    assert "stubborn (pid" in run.text and "killed by SIGKILL, stopped by SIGKILL" in run.text
    assert [name for name, pid in pids.items() if process_alive(pid)] == []
    # before SIGKILL, the stacks of the node that hung, in its own output
    assert "stacks of stubborn (SIGUSR1), then SIGKILL" in run.text
    assert "most recent call first" in run.text and "stubborn_node.py" in run.text


def test_bounded_run_that_ends_cleanly_exits_zero(ros_domain, ros_child_env) -> None:
    run = LauncherRun.start(
        [SENSOR, LISTENER], ros_child_env, *_domain_options(ros_domain), "--duration", "1"
    )
    assert run.wait() == 0, run.text
    assert "ok: ran 1 s and stopped every node" in run.text


def test_duration_run_with_a_stubborn_node_fails(ros_domain, ros_child_env) -> None:
    run = LauncherRun.start(
        [LISTENER, "stubborn=stubborn_node"],
        ros_child_env,
        *_domain_options(ros_domain),
        "--duration",
        "0.5",
    )
    assert run.wait() == EXIT_NODE_FAILED, run.text
    assert "did not stop cleanly: node 'stubborn' killed by SIGKILL after SIGKILL" in run.text


@pytest.mark.parametrize(
    ("node", "message"),
    [
        ("nonsense", "expected a node as 'NAME=MODULE [ARG ...]', found 'nonsense'"),
        ("9lives=demo_listener", "expected a node label of letters"),
        ("x=not/a/module", "expected a dotted Python module name for 'x', found 'not/a/module'"),
    ],
)
def test_bad_node_arguments_are_rejected_clearly(node, message, ros_child_env) -> None:
    run = LauncherRun.start([node], ros_child_env)
    assert run.wait() == 2
    assert message in run.text


def test_duplicate_node_names_are_rejected(ros_child_env) -> None:
    run = LauncherRun.start([LISTENER, LISTENER], ros_child_env)
    assert run.wait() == 2
    assert "expected unique node labels, found 'mode_listener' twice" in run.text
