"""config/properties/real-cell.yaml: the properties a real cell's bag is checked against, without the twin.

A cell's bag has no ground truth (truth/accidents, truth/operator_region) and no
process/status of the twin's process controller: the story's bag is written
without them.  The shipped twin properties refuse it; the cell's pass it, and
each planted fault fails exactly its property, at the time it arose.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from cobot_safety.config.folder import ConfigFolder
from cobot_safety.interface.topics import Device
from cobot_safety.monitor.fragment import online_properties
from cobot_safety.verify.run import VerifyPlan, shipped_plan, verify
from cobot_safety.verify.trace import BadBag

from .story import Story, write

TWIN_ONLY = {Device.ACCIDENTS, Device.OPERATOR_REGION, Device.PROCESS_STATUS}

FAULTS = {
    # fault: (how the story changes, {property: (verdict, first violation)})
    "detection comes too late": ({"detect_at": 3.6}, {"hrw_detected": ("FAIL", 3.0)}),
    "mishap phase": ({"mishap_at": 4.5}, {"hrw_no_mishap": ("FAIL", 4.5)}),
    "mode request never complied with": ({"mode_complies": False}, {"mode_compliance": ("FAIL", 3.4)}),
    "lamp request never complied with": ({"lamp_complies": False}, {"notification_compliance": ("FAIL", 3.4)}),
    # silent from 6.0 s on: lost at 6.0 + alive_within, and no stop follows
    "light barrier falls silent, no stop": ({"light_barrier_until": 6.0}, {"sensor_loss_stops": ("FAIL", 6.6)}),
    "light barrier falls silent, the stop too late": ({"light_barrier_until": 6.0, "stop_at": 7.2},
                                                       {"sensor_loss_stops": ("FAIL", 6.6)}),
}


@pytest.fixture(scope="module")
def cell() -> VerifyPlan:
    return shipped_plan(str(ConfigFolder.installed().cell_properties))


def _cell_bag(tmp_path: Path, **faults: object) -> Path:
    return write(tmp_path / "bag", Story(**faults, skip_topics=set(TWIN_ONLY)))  # type: ignore[arg-type]


def _not_passed(result) -> dict[str, tuple[str, float | None]]:
    return {v.name: (v.verdict, v.first_violation) for v in result.verdicts if v.verdict != "PASS"}


def test_a_cell_bag_passes_the_cell_properties_and_is_refused_by_the_twin_ones(tmp_path: Path, cell, shipped) -> None:
    bag = _cell_bag(tmp_path)
    result = verify(bag, cell)
    assert result.verdict == "PASS" and _not_passed(result) == {}
    assert len(result.verdicts) == len(cell.properties.properties) > 0
    with pytest.raises(BadBag, match="the bag has no topic"):
        verify(bag, shipped)


def test_the_cell_properties_all_run_online_and_leave_out_the_twins_ground_truth(cell) -> None:
    """deploy --monitor runs the same file online; the properties of the ground truth stay with the twin."""
    assert len(online_properties(cell.properties)) == len(cell.properties.properties)
    names = {p.name for p in cell.properties.properties}
    assert not names & {"no_accident", "cycle", "hrw_belief", "hs_belief", "hc_belief"}
    assert {"sensor_loss_stops", "mode_compliance", "hrw_detected"} <= names


@pytest.mark.parametrize("fault", FAULTS)
def test_a_planted_fault_fails_exactly_its_cell_property_at_its_time(fault: str, tmp_path: Path, cell) -> None:
    change, expected = FAULTS[fault]
    result = verify(_cell_bag(tmp_path, **change), cell)
    assert _not_passed(result) == expected


def test_a_silent_sensor_answered_by_the_stop_within_d_passes(tmp_path: Path, cell) -> None:
    result = verify(_cell_bag(tmp_path, light_barrier_until=6.0, stop_at=6.9), cell)
    assert _not_passed(result) == {}


def test_deploy_reports_a_failing_cell_bag_as_not_verified_naming_the_property(tmp_path: Path, cell) -> None:
    from cobot_safety.deploy.cli import verification

    passed, text = verification(_cell_bag(tmp_path, mode_complies=False), cell)
    assert not passed and text[0].startswith("[deploy] verification: FAIL")
    assert any("mode_compliance" in line and "FAIL" in line for line in text), text
    passed, text = verification(write(tmp_path / "twin-only", Story(skip_topics={Device.RISK_STATE})), cell)
    assert not passed and "error" in text[0] and "safety/risk_state" in text[0], text
