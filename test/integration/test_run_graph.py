"""`python -m cobot_safety.run_graph`, as `make run` calls it."""

from __future__ import annotations

import subprocess
import sys

HANG_GUARD_S = 120.0


def _run(*args: str, env: dict[str, str]) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "cobot_safety.run_graph", *args],
        env=env,
        capture_output=True,
        text=True,
        timeout=HANG_GUARD_S,
    )


def test_demo_graph_exchanges_messages_and_summarises(ros_domain, ros_child_env) -> None:
    done = _run("--duration", "2", "--domain-id", str(ros_domain), env=ros_child_env)
    assert done.returncode == 0, done.stdout + done.stderr
    out = done.stdout.splitlines()
    assert out[0].startswith(
        f"cobot_safety demo graph: 2 node processes on ROS_DOMAIN_ID {ros_domain}"
    )
    assert out[-1] == "result: OK: messages went both ways"
    sensor = next(line for line in out if line.startswith("  distance_sensor: published "))
    published = int(sensor.split("published ")[1].split()[0])
    assert published > 0
    # Node logs and launcher messages stay on stderr, prefixed.
    assert "[launch] all 2 nodes discovered" in done.stderr
    assert not any(line.startswith("[") for line in out)


def test_bad_duration_is_refused(ros_child_env) -> None:
    done = _run("--duration", "0", env=ros_child_env)
    assert done.returncode == 2
    assert "expected --duration > 0 seconds, found 0.0" in done.stderr
