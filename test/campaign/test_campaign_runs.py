"""Whole campaigns of real twin runs (in memory, --engine direct, to stay fast; test_cluster runs DDS engines): report, restart, misuse case, compare."""

from __future__ import annotations

import base64
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

TIMEOUT = 600


def campaign(*args: object, env: dict[str, str]) -> tuple[subprocess.CompletedProcess[str], dict | None]:
    done = subprocess.run([sys.executable, "-m", "cobot_safety.campaign", *map(str, args)], capture_output=True, text=True,
                          timeout=TIMEOUT, env=env)
    lines = done.stdout.strip().splitlines()
    return done, json.loads(lines[-1]) if lines and lines[-1].startswith("{") else None


@pytest.fixture
def env(ros_child_env) -> dict[str, str]:
    return ros_child_env


def test_a_campaign_of_u_passes_and_writes_a_self_contained_report(tmp_path, env) -> None:
    done, s = campaign("--use-case", "U", "--tests", 2, "--seed", 11, "--out", tmp_path / "c", "--engine", "direct", "--jobs", 2,
                       env=env)
    assert done.returncode == 0, done.stdout + done.stderr[-3000:]
    assert s is not None and s["tests"] == 2 and s["passed"] == 2 and s["failed"] == []
    assert set(s) >= {"tests", "passed", "failed", "coverage", "wall_seconds", "report"}
    covered, reachable = s["coverage"]["situations"]
    assert 0 < covered <= reachable and s["coverage"]["phases"][0] > 0
    html = Path(s["report"]).read_text()
    assert "Coverage" in html and "Test 1" in html and "data:image/png;base64," in html
    assert "http://" not in html and "https://" not in html and "src='data:" in html  # opens offline
    results = [json.loads(p.read_text()) for p in sorted((tmp_path / "c" / "tests").glob("*/result.json"))]
    assert [r["test"] for r in results] == [1, 2] and results[0]["seed"] != results[1]["seed"]
    assert all((tmp_path / "c" / "tests" / f"{r['test']:03d}" / "bag" / "metadata.yaml").exists() for r in results)
    assert all(abs(sum(r["waits"].values()) - 19.0) < 1e-6 for r in results)
    # the timelines were drawn by the workers, and the report embeds those very files
    pictures = [tmp_path / "c" / "tests" / f"{r['test']:03d}" / "timeline.png" for r in results]
    assert all(p.read_bytes().startswith(b"\x89PNG") for p in pictures)
    assert all(base64.b64encode(p.read_bytes()).decode("ascii") in html for p in pictures)
    # a test whose picture is not to be had (a worker elsewhere, no shared folder) is drawn by the report
    pictures[1].unlink()
    again, s = campaign("--use-case", "U", "--tests", 2, "--seed", 11, "--out", tmp_path / "c", "--engine", "direct",
                        env=env)
    assert again.returncode == 0 and "2 of 2 tests done already" in again.stderr, again.stderr[-3000:]
    assert Path(s["report"]).read_text().count("alt='timeline of test") == 2
    # a campaign of more than EMBED_ALL_UP_TO tests links a passing test's timeline instead, drawn when missing
    from cobot_safety.campaign.report import test_section
    from cobot_safety.config.folder import ConfigFolder

    pictures[0].unlink()
    linked = test_section(results[0], ConfigFolder.installed().cell, pictures[0].parent, tmp_path / "c", embed=False)
    assert "src='tests/001/timeline.png'" in linked and "data:" not in linked, linked
    assert pictures[0].read_bytes().startswith(b"\x89PNG")


def test_a_killed_campaign_finishes_on_the_same_command_without_redoing_tests(tmp_path, env) -> None:
    out = tmp_path / "c"
    args = [sys.executable, "-m", "cobot_safety.campaign", "--use-case", "U", "--tests", "3", "--seed", "12", "--out",
            str(out), "--engine", "direct", "--jobs", "1"]
    first = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    result = out / "tests" / "001" / "result.json"
    deadline = time.monotonic() + TIMEOUT
    while not result.exists() and time.monotonic() < deadline and first.poll() is None:
        time.sleep(0.2)
    assert result.exists(), "the first test did not finish"
    os.kill(first.pid, signal.SIGKILL)  # halfway: test 2 is running
    first.communicate(timeout=60)
    before = (result.stat().st_ino, result.stat().st_mtime_ns)
    done = subprocess.run(args + ["--json"], capture_output=True, text=True, timeout=TIMEOUT, env=env)
    assert done.returncode == 0, done.stderr[-3000:]
    assert "1 of 3 tests done already, 2 to run" in done.stderr
    assert (result.stat().st_ino, result.stat().st_mtime_ns) == before
    assert json.loads(done.stdout.splitlines()[-1])["tests"] == 3


def test_the_misuse_case_fails_and_names_the_second_operator_and_the_welder(tmp_path, env) -> None:
    done, s = campaign("--use-case", "MU", "--tests", 1, "--seed", 1, "--out", tmp_path / "c", "--engine", "direct", env=env)
    assert done.returncode == 1 and s is not None, done.stderr[-3000:]
    assert s["passed"] == 0 and s["failed"]
    named = [f for f in s["failed"] if "operator_2" in f["situation"] and "from the welder" in f["situation"]]
    assert named and all(f["time"] is not None for f in named)
    assert "hs_detected" in {f["property"] for f in s["failed"]}
    assert "operator_2" in Path(s["report"]).read_text()


def test_compare_puts_the_controllers_side_by_side(tmp_path, env) -> None:
    # seed 26's first vector (variant U) keeps the operator at the bench for 10 s before placing the part, so without a
    # controller the robot welds just as the operator walks up: most vectors have none finish before that
    done, s = campaign("compare", "--tests", 1, "--seed", 26, "--out", tmp_path / "cmp", "--engine", "direct", env=env)
    assert done.returncode == 0, done.stdout + done.stderr[-3000:]
    assert s is not None and s["ok"] and all(s["checks"].values())
    c = s["controllers"]
    assert c["default"]["accidents"] == 0 and c["none"]["accidents"] > 0
    assert c["default"]["cycle_time"] < c["always-stop"]["cycle_time"]
    assert c["default"]["model"]["productivity"] > 0 and c["always-stop"]["model"] is None
    html = Path(s["report"]).read_text()
    assert "model: productivity (Table 6)" in html and "mean time to complete the cycle" in html


def test_bad_input_is_named(tmp_path, env) -> None:
    done, _ = campaign("--use-case", "V", "--tests", 1, "--seed", 1, "--out", tmp_path / "c", env=env)
    assert done.returncode == 2 and "a shipped use case (MU, U, U_timed) or a campaign file" in done.stderr
    (tmp_path / "c").mkdir()
    (tmp_path / "c" / "campaign.json").write_text(json.dumps({"use_case": "MU"}))
    done, _ = campaign("--use-case", "U", "--tests", 1, "--seed", 1, "--out", tmp_path / "c", env=env)
    assert done.returncode == 2 and "expected the campaign it holds (use_case = 'MU')" in done.stderr
    done, _ = campaign("--use-case", "U", "--tests", 0, "--seed", 1, "--out", tmp_path / "d", env=env)
    assert done.returncode == 2 and "--tests: expected at least 1, found 0" in done.stderr
