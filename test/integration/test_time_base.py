"""A live bag's times are ROS time (some 1.8e9 s), a lockstep bag's sim time from 0: the verifier,
the run summary and the campaign report read both relative to the bag's start, so a real
lockstep bag moved by 1.8e9 s (log times and header stamps, written again with rosbags) gives
the same verdicts, the same printed times and the same situations."""

from __future__ import annotations

from pathlib import Path

import pytest
from verify.bag_rewrite import rewrite

from cobot_safety.campaign.runner import failure, timeline, trace_of, welder_distances
from cobot_safety.config.folder import ConfigFolder
from cobot_safety.run.bag_summary import read_bag
from cobot_safety.verify.run import lines, shipped_plan, verify

LIVE_START_S = 1.8e9  # ROS time of a live recording


@pytest.fixture(scope="module")
def bags(tmp_path_factory, run_without_controller) -> tuple[Path, Path]:
    """A lockstep run without a safety controller (accidents, failed properties, people's distances)
    and the same bag as a live recording would stamp it."""
    done, s, lockstep = run_without_controller
    assert s is not None and s["accidents"], done.stderr[-4000:]
    return lockstep, rewrite(lockstep, tmp_path_factory.mktemp("time_base") / "live", LIVE_START_S, LIVE_START_S)


def test_the_moved_bag_starts_at_ros_time(bags) -> None:
    from rosbags.rosbag2 import Reader

    lockstep, live = bags
    with Reader(lockstep) as a, Reader(live) as b:
        assert a.start_time == 0 and b.start_time == round(LIVE_START_S * 1e9)


def test_the_verifier_gives_the_same_verdicts_and_times(bags) -> None:
    plan = shipped_plan()
    lockstep, live = (verify(bag, plan) for bag in bags)
    assert lockstep.verdict == "FAIL" and any(v.first_violation for v in lockstep.verdicts)
    assert [v.to_json() for v in live.verdicts] == [v.to_json() for v in lockstep.verdicts]
    assert lines(live, title="bag")[1:] == lines(lockstep, title="bag")[1:]
    assert live.events == lockstep.events


def test_the_summary_gives_the_same_figures(bags) -> None:
    topics = ConfigFolder.installed().topics
    lockstep, live = (read_bag(bag, topics, 1.0) for bag in bags)
    assert lockstep.cycle_time is not None and lockstep.phase_changes == live.phase_changes
    assert live == lockstep and live.stamp_skew == {}


def test_the_campaign_report_gives_the_same_timeline_and_situations(bags, cell) -> None:
    lockstep = bags[0]
    traces = [trace_of(bag) for bag in bags]
    assert timeline(traces[1], cell) == timeline(traces[0], cell)
    bad = [p.to_json() for p in verify(lockstep, shipped_plan()).verdicts if p.verdict != "PASS"]
    situations = [[failure(p, trace, cell, welder_distances(bag)) for p in bad] for trace, bag in zip(traces, bags, strict=True)]
    assert "m from the welder" in " ".join(f["situation"] for f in situations[0])
    assert situations[1] == situations[0]
