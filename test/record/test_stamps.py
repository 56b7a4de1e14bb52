"""Header stamps against log times, in bags written here with rosbags: a topic whose sender's clock
is an hour ahead is counted and reported, the others and small offsets are not."""

from __future__ import annotations

from pathlib import Path

import pytest
from verify.bag_rewrite import rewrite
from verify.story import Story, write

from cobot_safety.config.folder import ConfigFolder
from cobot_safety.record.stamps import StampSkew, stamp_skew
from cobot_safety.run.bag_summary import read_bag

HOUR_S = 3600.0
DISTANCE = "/cell/distance"  # the range classifier's measurements: a header, every 0.1 s of the story


@pytest.fixture
def story(tmp_path: Path) -> Path:
    return write(tmp_path / "story", Story())


def distances(bag: Path) -> int:
    from rosbags.rosbag2 import Reader

    with Reader(bag) as reader:
        return sum(c.msgcount for c in reader.connections if c.topic == DISTANCE)


def test_a_bag_stamped_with_its_own_log_times_has_no_skew(story: Path) -> None:
    assert stamp_skew(story, 1.0) == {}


def test_a_topic_stamped_an_hour_ahead_is_counted_with_its_offset(story: Path, tmp_path: Path) -> None:
    ahead = rewrite(story, tmp_path / "ahead", stamp_shift_s={DISTANCE: HOUR_S})
    n = distances(story)
    assert n > 10
    assert stamp_skew(ahead, 1.0) == {DISTANCE: StampSkew(messages=n, skewed=n, largest_s=HOUR_S)}
    assert stamp_skew(ahead, 1.0)[DISTANCE].describe(DISTANCE) == (
        f"{DISTANCE}: {n} of {n} messages stamped up to 3600.0 s ahead of the receiver")


@pytest.mark.parametrize(("shift_s", "skewed"), [(0.5, False), (-0.5, False), (1.5, True), (-1.5, True)])
def test_only_offsets_beyond_the_limit_count_either_way(story: Path, tmp_path: Path, shift_s: float,
                                                         skewed: bool) -> None:
    found = stamp_skew(rewrite(story, tmp_path / "shifted", stamp_shift_s={DISTANCE: shift_s}), 1.0)
    n = distances(story)
    assert found == ({DISTANCE: StampSkew(messages=n, skewed=n, largest_s=shift_s)} if skewed else {})


def test_the_run_summary_reports_what_the_function_finds(story: Path, tmp_path: Path) -> None:
    ahead = rewrite(story, tmp_path / "ahead", stamp_shift_s={DISTANCE: HOUR_S})
    topics = ConfigFolder.installed().topics
    assert read_bag(ahead, topics, 1.0).stamp_skew == stamp_skew(ahead, 1.0) != {}
    assert read_bag(story, topics, 1.0).stamp_skew == {}
