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
    assert s is not None and s["ok"] and all(s["findings"].values()) and s["under_test"] == ["default"]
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


def _strict_u(tmp_path: Path) -> Path:
    """The shipped campaign U with fail_on: [accident, incident] (the same vectors: they do not depend on the file)."""
    shipped = Path(__file__).resolve().parents[2] / "config" / "campaigns"
    text = (shipped / "U.yaml").read_text().replace("../scenarios/", f"{shipped.parent / 'scenarios'}/")
    text = text.replace("situations: shared/", f"situations: {shipped / 'shared'}/")
    strict = tmp_path / "U-strict.yaml"
    strict.write_text(text + "fail_on: [accident, incident]\n")
    return strict


def test_an_active_touch_is_an_incident_counted_and_failed_only_where_the_campaign_says_so(tmp_path, env) -> None:
    """Test 216 of U's 1,000 (seed 1): the robot in pflim touches the operator at 0.23 m/s, under the 0.25 m/s
    pflim tolerates.  It is an incident: the test passes and the incident rate shows it, unless fail_on says."""
    args = ("--tests", 1000, "--seed", 1, "--engine", "direct", "--rerun", 216)
    done, s = campaign("--use-case", "U", "--out", tmp_path / "c", *args, env=env)
    assert done.returncode == 0 and s is not None, done.stdout + done.stderr[-3000:]
    assert (s["tests"], s["passed"]) == (1, 1)
    assert s["fail_on"] == ["accident"]
    incident = s["events"]["incident"]
    assert (incident["events"], incident["tests_with"], s["events"]["accident"]["events"]) == (1, 1, 0)
    assert incident["per_1000_tests"] == 1000.0 and incident["interval_95"][0] > 100
    result = json.loads((tmp_path / "c" / "tests" / "216" / "result.json").read_text())
    (touch,) = result["summary"]["incidents"]
    assert touch["kind"] == "RT" and touch["mode"] == "pflim" and 0.2 < touch["speed"] < 0.25
    assert result["summary"]["accidents"] == [] and touch["description"].startswith("incident RT: ")
    no_active_contact = next(p for p in result["verification"]["properties"] if p["name"] == "no_active_contact")
    assert no_active_contact["verdict"] == "FAIL" and no_active_contact["severity"] == "incident"
    assert "incidents: 1 in 1 of 1 tests" in done.stdout
    assert "Accidents, incidents and passive contacts" in Path(s["report"]).read_text()

    done, s = campaign("--use-case", _strict_u(tmp_path), "--out", tmp_path / "strict", *args, env=env)
    assert done.returncode == 1 and s is not None, done.stdout + done.stderr[-3000:]
    assert s["passed"] == 0 and [f["property"] for f in s["failed"]] == ["no_active_contact"]
    assert s["failed"][0]["time"] == pytest.approx(touch["time"], abs=0.01)


def test_compare_exits_0_when_the_baseline_happened_to_have_no_accident_and_says_so(tmp_path, env) -> None:
    # seed 3's first vector: without a controller the operator is never hit (6 tests of seed 3: none was)
    done, s = campaign("compare", "--tests", 1, "--seed", 3, "--out", tmp_path / "cmp", "--engine", "direct",
                       "--controllers", "default,none", env=env)
    assert done.returncode == 0 and s is not None, done.stdout + done.stderr[-3000:]
    assert s["ok"] and s["failed"] == [] and s["controllers"]["none"]["accidents"] == 0
    assert s["findings"]["none had an accident in these tests"] is False
    assert "finding: none had an accident in these tests: no" in done.stdout
    assert "none had an accident in these tests: no" in Path(s["report"]).read_text()


def test_compare_exits_1_when_the_controller_under_test_fails_a_required_property(tmp_path, env) -> None:
    # the misuse case: the shipped table knows one operator, and the second walks to the welder (as above)
    done, s = campaign("compare", "--use-case", "MU", "--tests", 1, "--seed", 1, "--out", tmp_path / "cmp",
                       "--engine", "direct", "--controllers", "default", env=env)
    assert done.returncode == 1 and s is not None, done.stdout + done.stderr[-3000:]
    assert not s["ok"] and s["failed"] == ["default"] and s["under_test"] == ["default"]
    assert "compare: FAIL: default failed a test" in done.stdout
