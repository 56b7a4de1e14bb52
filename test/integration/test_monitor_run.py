"""run_graph --monitor (direct engine: the same cores and streams as lockstep over DDS, no DDS).

One run without a safety controller (accidents, failed properties) and one of
MU serve every test here.  The monitor's final verdicts must equal the
offline verifier's on the bag of the same run, property by property (the
whole verdict: first violation, context, obligation), and the accident's FAIL
must be known within the step of the accident message.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from twin_run import messages, run_graph

from cobot_safety.encodings import MonitorState
from cobot_safety.monitor.replay import replay
from cobot_safety.verify.run import shipped_plan, verify

STEP_S = 0.1  # config/twin.yaml: one lockstep step
RUNS = {"none": ("--controller", "none"), "MU": ("--scenario", "MU")}


@pytest.fixture(scope="module")
def runs(tmp_path_factory, ros_child_env_module) -> dict[str, tuple[dict, dict, Path]]:
    """name -> (the run's summary, the monitor node's own summary, the bag)."""
    out = {}
    for name, args in RUNS.items():
        folder = tmp_path_factory.mktemp(name)
        done, summary = run_graph("--engine", "direct", "--monitor", "--verify", "--bag", str(folder / "bag"),
                                  "--keep-summaries", str(folder / "summaries"), *args, env=ros_child_env_module)
        assert summary is not None, done.stderr[-3000:]
        own = json.loads((folder / "summaries" / "monitor.json").read_text())
        out[name] = (summary, own, folder / "bag")
    return out


@pytest.mark.parametrize("name", RUNS)
def test_the_monitors_final_verdicts_equal_the_verifiers_on_the_runs_bag(runs, name) -> None:
    summary, own, _ = runs[name]
    assert own["verdicts"] == summary["verification"]["properties"]
    assert summary["monitor"]["verdict"] == summary["verification"]["verdict"]
    assert summary["monitor"]["properties"] == {p["name"]: p["verdict"] for p in summary["verification"]["properties"]}
    assert summary["lost"] == {} and summary["ok"]


@pytest.mark.parametrize("name", RUNS)
def test_the_replay_of_the_runs_bag_equals_the_verifier(runs, name) -> None:
    _, _, bag = runs[name]
    plan = shipped_plan()
    online, _ = replay(bag, plan)
    assert [v.to_json() for v in online.verdicts] == [v.to_json() for v in verify(bag, plan).verdicts]


def test_without_a_controller_the_accident_fails_within_its_step(runs) -> None:
    summary, _, _ = runs["none"]
    first = summary["accidents"][0]["time"]
    assert summary["monitor"]["first_violation"]["no_accident"] == pytest.approx(first, abs=1e-3)
    assert 0 <= summary["monitor"]["known_at"]["no_accident"] - first < STEP_S


def test_the_bag_records_the_verdicts_and_the_diagnostics(runs) -> None:
    from diagnostic_msgs.msg import DiagnosticStatus

    summary, _, bag = runs["none"]
    verdicts = [m for _, _, m in messages(bag, "/monitor/verdicts")]
    failed = [m for m in verdicts if m.property == "no_accident" and m.state == MonitorState.FAIL]
    assert len(failed) == 1 and failed[0].first_violation == pytest.approx(summary["accidents"][0]["time"], abs=1e-3)
    arrays = [(t, m) for _, t, m in messages(bag, "/diagnostics")]
    assert len(arrays) >= summary["sim_seconds"] - 1  # at least once a second
    last = {s.name: s for s in arrays[-1][1].status}
    assert len(last) == len(shipped_plan().properties.properties) and last["monitor: no_accident"].level == DiagnosticStatus.ERROR[0]
    assert last["monitor: cycle"].level == DiagnosticStatus.OK[0]
    assert {"state": "FAIL"}.items() <= {kv.key: kv.value for kv in last["monitor: no_accident"].values}.items()
