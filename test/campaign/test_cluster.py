"""Campaigns on warm workers: the local pool and a real Dask cluster (composed runs, to stay fast)."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest

TIMEOUT = 600
# What two campaigns of the same seed must share, whatever ran them (not the wall times, nor the folder).
SAME = ("use_case", "tests", "passed", "failed_tests", "failed", "coverage")


def campaign(*args: object, env: dict[str, str]) -> tuple[subprocess.CompletedProcess[str], dict[str, Any] | None]:
    done = subprocess.run([sys.executable, "-m", "cobot_safety.campaign", *map(str, args), "--json"], capture_output=True,
                          text=True, timeout=TIMEOUT, env=env)
    lines = done.stdout.strip().splitlines()
    return done, json.loads(lines[-1]) if lines and lines[-1].startswith("{") else None


def results(out: Path) -> list[dict[str, Any]]:
    return [json.loads(p.read_text()) for p in sorted((out / "tests").glob("*/result.json"))]


@pytest.fixture(scope="module")
def local_pool(tmp_path_factory, ros_child_env_module) -> tuple[Path, dict[str, Any], str]:
    """Two tests of seed 11 on one warm local worker: (folder, summary, stderr)."""
    out = tmp_path_factory.mktemp("pool") / "c"
    done, summary = campaign("--use-case", "U", "--tests", 2, "--seed", 11, "--out", out, "--compose", "--jobs", 1,
                             env=ros_child_env_module)
    assert done.returncode == 0 and summary is not None, done.stderr[-3000:]
    return out, summary, done.stderr


def test_a_warm_local_worker_runs_test_after_test_each_on_its_own_leased_domain(local_pool, ros_domain_module) -> None:
    out, summary, _ = local_pool
    first, second = results(out)
    assert first["worker"] == second["worker"] and first["worker"]["pid"] != os.getpid()
    assert first["status"] == second["status"] == "passed" and first["attempts"] == second["attempts"] == 1
    for r in (first, second):
        log = (out / "tests" / f"{r['test']:03d}" / "log.txt").read_text()
        leases = re.findall(r"\[launch\] ROS_DOMAIN_ID=(\d+) \(free, leased", log)
        assert len(leases) == 1, log[-2000:]  # its own lease, not the first test's
        # the environment the worker started with, not the domain the first test put there
        assert f"ignoring ROS_DOMAIN_ID={ros_domain_module} from the environment" in log
        assert r["verification"]["verdict"] == "PASS" and r["shown"]
    with pytest.raises(ProcessLookupError):
        os.kill(first["worker"]["pid"], 0)  # the campaign left no worker behind
    assert summary["retried"] == []


def test_a_local_dask_cluster_gives_the_summary_of_the_local_pool(local_pool, tmp_path, ros_child_env_module) -> None:
    pool_out, pool, _ = local_pool
    done, s = campaign("--use-case", "U", "--tests", 2, "--seed", 11, "--out", tmp_path / "c", "--compose",
                       "--cluster", "local:2", env=ros_child_env_module)
    assert done.returncode == 0 and s is not None, done.stderr[-3000:]
    assert "on a local Dask cluster of 2 workers" in done.stderr
    assert {k: s[k] for k in SAME} == {k: pool[k] for k in SAME}
    assert s["retried"] == []
    ours, theirs = results(tmp_path / "c"), results(pool_out)
    assert [r["verification"]["properties"] for r in ours] == [r["verification"]["properties"] for r in theirs]
    twin = ("sim_seconds", "cycle_time", "accidents", "hard_stops", "safety_modes")
    assert [{k: r["summary"][k] for k in twin} for r in ours] == [{k: r["summary"][k] for k in twin} for r in theirs]
    assert [r["shown"] for r in ours] == [r["shown"] for r in theirs]
    assert len({r["worker"]["pid"] for r in ours}) == 2  # both workers ran one


def test_a_worker_killed_mid_test_loses_and_duplicates_nothing(tmp_path, ros_child_env_module) -> None:
    from distributed import Client, LocalCluster

    out = tmp_path / "c"
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        run = subprocess.Popen([sys.executable, "-m", "cobot_safety.campaign", "--use-case", "U", "--tests", "2",
                                "--seed", "12", "--out", str(out), "--compose", "--cluster", cluster.scheduler_address,
                                "--json"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               env=ros_child_env_module)
        killed = _kill_a_worker_mid_test(client, out, run)
        stdout, stderr = run.communicate(timeout=TIMEOUT)
    assert run.returncode == 0, stderr[-3000:]
    summary = json.loads(stdout.strip().splitlines()[-1])
    done = results(out)
    assert [r["test"] for r in done] == [1, 2] and summary["tests"] == 2 and summary["passed"] == 2
    assert summary["retried"] == [killed["test"]]
    assert {r["test"]: r["attempts"] for r in done} == {t: 2 if t == killed["test"] else 1 for t in (1, 2)}
    assert next(r for r in done if r["test"] == killed["test"])["worker"]["pid"] != killed["pid"]
    assert all(len(re.findall(rf"test {t} (passed|failed|error)", stderr)) == 1 for t in (1, 2)), stderr[-3000:]


def _kill_a_worker_mid_test(client: Any, out: Path, run: subprocess.Popen[str]) -> dict[str, Any]:
    """SIGKILL the worker process of the first test that has started its run (its log has the domain lease)
    and has no result yet; the test's start event (on the scheduler) says which process runs it."""
    deadline = time.monotonic() + TIMEOUT
    while time.monotonic() < deadline and run.poll() is None:
        for _, start in client.get_events("cobot-campaign-start"):
            folder = out / "tests" / f"{start['test']:03d}"
            log = folder / "log.txt"
            if log.exists() and "[launch] ROS_DOMAIN_ID" in log.read_text() and not (folder / "result.json").exists():
                os.kill(start["pid"], signal.SIGKILL)
                return start
        time.sleep(0.2)
    raise AssertionError("no test was seen running: " + (run.stderr.read() if run.poll() is not None and run.stderr else ""))


def test_a_bad_cluster_address_is_named(tmp_path, ros_child_env_module) -> None:
    done, _ = campaign("--use-case", "U", "--tests", 1, "--seed", 1, "--out", tmp_path / "c", "--cluster", "local:0",
                       env=ros_child_env_module)
    assert done.returncode == 2 and "--cluster: expected local:N with N at least 1, found 'local:0'" in done.stderr
    done, _ = campaign("--use-case", "U", "--tests", 1, "--seed", 1, "--out", tmp_path / "d", "--cluster", "somewhere",
                       env=ros_child_env_module)
    assert done.returncode == 2 and "a scheduler's address (tcp://HOST:PORT), found 'somewhere'" in done.stderr
