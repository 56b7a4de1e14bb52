"""campaign compare --controllers: what it finds of the controllers it is given, and which of them it judges."""

from __future__ import annotations

from cobot_safety.campaign.compare import findings, folder_name, under_test


def _twin(accidents: int, cycle: float | None) -> dict:
    return {"accidents": accidents, "cycle_time": cycle}


def test_the_default_three_give_their_findings() -> None:
    found = findings({"default": _twin(0, 40.0), "always-stop": _twin(0, 90.0), "none": _twin(3, 30.0)})
    assert found == {"the synthesised controller had no accident in these tests": True,
                     "it completed the cycle faster than always-stop": True, "none had an accident in these tests": True}


def test_a_baseline_without_accidents_is_a_finding_that_did_not_hold() -> None:
    found = findings({"default": _twin(0, 40.0), "none": _twin(0, 30.0)})
    assert found["none had an accident in these tests"] is False


def test_another_table_is_found_by_its_name_and_only_tables_are_under_test() -> None:
    found = findings({"default": _twin(0, 40.0), "config/controllers/two-operators.json": _twin(1, 38.0)})
    assert found == {"the synthesised controller had no accident in these tests": True,
                     "two-operators had no accident in these tests": False}
    assert folder_name("config/controllers/two-operators.json") == "two-operators" and folder_name("none") == "none"
    assert under_test(("default", "always-stop", "none", "x.json")) == ["default", "x.json"]
