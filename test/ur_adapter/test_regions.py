"""The robot's location from the driver's TCP pose and joint states: the region where a motion ended."""

from __future__ import annotations

import pytest

from cobot_safety.encodings import Region
from cobot_safety.model.source import ModelError
from cobot_safety.ur_adapter.regions import RegionTracker, load_robot_regions

from .conftest import CONFIG

JOINTS = ("a", "b")
TABLE = (0.0, 0.85, 1.15 - 0.75)  # in the base frame (the base stands 0.75 m up)
WELD = (0.95, -0.6, 1.03 - 0.75)
HOME = (0.45, 0.30, 1.40 - 0.75)


@pytest.fixture
def tracker():
    return RegionTracker(load_robot_regions(CONFIG / "cell.yaml"), tolerance=0.01)


def test_the_cells_robot_regions_in_the_base_frame():
    regions = load_robot_regions(CONFIG / "cell.yaml")
    assert regions.base == (0.0, 0.0, 0.75)
    assert regions.region(TABLE) == Region.SHARED_TBL and regions.region(WELD) == Region.AT_WELD_SPOT
    assert regions.region(HOME) == Region.IN_CELL


def test_the_start_is_no_event_and_a_motion_reports_where_it_ended(tracker):
    assert tracker.pose(HOME) == []
    tracker.trajectory(JOINTS, (1.0, 2.0))
    assert tracker.pose(TABLE) == [] and tracker.joints(JOINTS, (0.5, 2.0)) == []  # passing through: still running
    assert tracker.joints(JOINTS, (1.0, 2.005)) == [(Region.SHARED_TBL, True)]  # within the tolerance: ended
    tracker.trajectory(JOINTS, (3.0, 3.0))
    tracker.pose(WELD)
    assert tracker.joints(JOINTS, (3.0, 3.0)) == [(Region.SHARED_TBL, False), (Region.AT_WELD_SPOT, True)]
    assert tracker.joints(JOINTS, (3.0, 3.0)) == []  # once


def test_a_motion_cut_short_reports_where_it_stopped(tracker):
    tracker.pose(TABLE)
    tracker.trajectory(JOINTS, (1.0, 1.0))
    tracker.pose(HOME)
    assert tracker.ended() == [(Region.SHARED_TBL, False)]  # left the table, in the cell now
    assert tracker.joints(JOINTS, (1.0, 1.0)) == []  # the cut motion is over


def test_a_region_the_model_does_not_know_is_refused(tmp_path):
    text = (CONFIG / "cell.yaml").read_text().replace("    atWeldSpot: {", "    atWelder: {")
    bad = tmp_path / "cell.yaml"
    bad.write_text(text)
    with pytest.raises(ModelError) as error:
        load_robot_regions(bad)
    assert "atWelder" in str(error.value) and "a region of the model" in str(error.value)
