"""Equations (1) and (2) on the work cell's risk gradient."""

from __future__ import annotations

from cobot_safety.model.cell import Cell
from cobot_safety.synthesis.generation.gradient import (
    fit_to_actor,
    mitigation_update,
    most_permissive,
    resumption_target,
)


def test_mitigation_only_switches_to_a_mode_that_does_not_increase_risk(cell: Cell) -> None:
    g = cell.risk.mode_gradient
    assert mitigation_update(g, "normal", "srmst") == "srmst"
    assert mitigation_update(g, "srmst", "hguid") == "srmst"  # hguid is riskier than srmst
    assert mitigation_update(g, "pflim", "hguid") == "hguid"  # equal risk: switching is allowed
    assert mitigation_update(g, "pflim", "ssmon") == "pflim"
    assert mitigation_update(g, "ssmon", "pflim") == "pflim"
    assert mitigation_update(g, "stopped", "ssmon") == "stopped"
    assert mitigation_update(g, "normal", None) == "normal"


def test_mitigation_keeps_an_activity_the_actor_cannot_take(cell: Cell) -> None:
    g = cell.risk.activity_gradient
    robot = cell.process.actors["robotArm"].valid_activities
    assert mitigation_update(g, "exchWrkp", "idle", robot) == "exchWrkp"
    assert mitigation_update(g, "welding", "off", robot) == "off"


def test_most_permissive_and_resumption_targets(cell: Cell) -> None:
    g = cell.risk.mode_gradient
    assert most_permissive(g, ["srmst", "stopped", "hguid"]) == "hguid"
    assert most_permissive(g, ["stopped", "pflim", "ssmon"]) == "ssmon"
    assert most_permissive(g, ["stopped", "pflim"]) == "pflim"
    # resuming HS while HC and HRW are present: hguid (HC) and pflim (HRW) are equally risky; the first stays
    assert resumption_target(g, "normal", ["hguid", "pflim"]) == "hguid"
    assert resumption_target(g, "normal", ["pflim", "ssmon"]) == "pflim"
    assert resumption_target(g, "normal", ["ssmon"]) == "ssmon"
    assert resumption_target(g, "normal", []) == "normal"


def test_an_actor_resumes_to_the_most_permissive_activity_it_can_do(cell: Cell) -> None:
    g = cell.risk.activity_gradient
    welder = cell.process.actors["weldingMachine"].valid_activities
    assert fit_to_actor(g, "exchWrkp", welder) == "idle"
    assert fit_to_actor(g, "welding", welder) == "welding"
    assert fit_to_actor(g, "off", ("welding",)) is None
