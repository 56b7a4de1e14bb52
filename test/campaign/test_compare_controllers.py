"""campaign compare --controllers: what it expects of the controllers it is given."""

from __future__ import annotations

from cobot_safety.campaign.compare import _checks, folder_name


def _twin(accidents: int, cycle: float | None) -> dict:
    return {"accidents": accidents, "cycle_time": cycle}


def test_the_default_three_keep_their_checks() -> None:
    checks = _checks({"default": _twin(0, 40.0), "always-stop": _twin(0, 90.0), "none": _twin(3, 30.0)})
    assert checks == {"the synthesised controller has no accident": True,
                      "it completes the cycle faster than always-stop": True, "none has accidents": True}


def test_another_table_is_checked_for_accidents_by_its_name() -> None:
    checks = _checks({"default": _twin(0, 40.0), "config/controllers/two-operators.json": _twin(1, 38.0)})
    assert checks == {"the synthesised controller has no accident": True, "two-operators has no accident": False}
    assert folder_name("config/controllers/two-operators.json") == "two-operators" and folder_name("none") == "none"
