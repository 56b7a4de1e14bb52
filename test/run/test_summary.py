"""The run summary's JSON: the keys run_graph documents, and a reader that gets back what was written."""

from __future__ import annotations

import json

from cobot_safety.record.stamps import StampSkew
from cobot_safety.run.bag_summary import FactorOutcome
from cobot_safety.run.summary import Death, RunSummary

IDENTITY = dict(bag="runs/b", seed=1, scenario="U", controller="default", nodes=["clock", "robot"], processes=1,
                composed=True, ok=True, reason="production cycle 1 completed at 41.10 s", sim_seconds=41.6,
                wall_seconds=8.0, run_wall_seconds=6.4, real_time_factor=6.48, dropped={}, killed={})


def complete(**changes: object) -> RunSummary:
    fields = dict(IDENTITY, recorded={"/clock": 417}, lost={}, cycle_completed=True, accidents=[],
                  incidents=[], passive_contacts=[], factors={"HC": FactorOutcome(1, 1, 1)}, cycle_time=41.1, safety_modes={"ssmon": 30.0},
                  hard_stops=0, phase_changes=[(1.5, "HC", "ACT")], stamp_skew={})
    return RunSummary(**{**fields, **changes})


def test_a_complete_summary_has_the_documented_keys_and_reads_back() -> None:
    summary = complete(verification={"verdict": "PASS", "properties": []})
    data = json.loads(summary.dumps())
    assert sorted(data) == sorted(["bag", "seed", "scenario", "controller", "nodes", "processes", "composed", "ok",
                                   "reason", "sim_seconds", "wall_seconds", "run_wall_seconds", "real_time_factor",
                                   "dropped", "killed", "recorded", "lost", "cycle_completed", "accidents", "incidents",
                                   "passive_contacts", "factors",
                                   "cycle_time", "safety_modes", "hard_stops", "phase_changes", "verification",
                                   "stamp_skew"])
    assert data["factors"] == {"HC": {"activated": 1, "mitigated": 1, "resumed": 1}}
    assert data["phase_changes"] == [[1.5, "HC", "ACT"]]
    assert RunSummary.from_json(data) == summary and summary.passed


def test_an_incomplete_bag_leaves_out_what_only_the_bag_gives() -> None:
    summary = RunSummary(**IDENTITY, recorded={}, lost={"bag": "incomplete: the snooper did not finish"},
                         cycle_completed=False)
    data = json.loads(summary.dumps())
    assert data["factors"] is None and data["accidents"] is None and data["incidents"] is None
    assert not {"cycle_time", "safety_modes", "hard_stops", "phase_changes", "verification", "stamp_skew"} & set(data)
    assert RunSummary.from_json(data) == summary and not summary.passed


def test_skewed_stamps_are_reported_and_read_back_but_fail_nothing() -> None:
    summary = complete(stamp_skew={"/cell/distance": StampSkew(messages=412, skewed=412, largest_s=3600.0)})
    data = json.loads(summary.dumps())
    assert data["stamp_skew"] == {"/cell/distance": {"messages": 412, "skewed": 412, "largest_s": 3600.0}}
    assert RunSummary.from_json(data) == summary and summary.passed
    assert ("  stamp skew: /cell/distance: 412 of 412 messages stamped up to 3600.0 s ahead of the receiver"
            in summary.lines())
    behind = complete(stamp_skew={"/scan": StampSkew(messages=10, skewed=3, largest_s=-2.5)})
    assert "  stamp skew: /scan: 3 of 10 messages stamped up to 2.5 s behind the receiver" in behind.lines()


def test_a_property_that_does_not_pass_fails_the_run() -> None:
    assert not complete(verification={"verdict": "INCONCLUSIVE", "properties": []}).passed
    assert not complete(lost={"/scan": 2}).passed


def test_the_figures_a_campaign_keeps_are_null_where_the_bag_gave_none() -> None:
    figures = complete(cycle_time=None).figures()
    assert figures["cycle_time"] is None and figures["hard_stops"] == 0 and "bag" not in figures


def test_a_node_that_died_is_named_and_fails_the_run() -> None:
    summary = complete(ok=False, died={"safety_controller": Death("killed by SIGKILL", 3.2)})
    data = json.loads(summary.dumps())
    assert data["died"] == {"safety_controller": {"how": "killed by SIGKILL", "at": 3.2}}
    assert RunSummary.from_json(data) == summary and not summary.passed
    assert "  died: safety_controller (killed by SIGKILL) at 3.2 s sim" in summary.lines()


def test_a_teardown_hang_after_a_complete_run_is_named_and_fails_nothing() -> None:
    summary = complete(verification={"verdict": "PASS", "properties": []}, teardown_hangs=["robot"])
    data = json.loads(summary.dumps())
    assert data["teardown_hangs"] == ["robot"]
    assert RunSummary.from_json(data) == summary and summary.passed
    assert "  teardown hung after a complete run (not a failure): robot" in summary.lines()
