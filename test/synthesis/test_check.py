"""The well-formedness and correctness report (Table 3) on known configurations."""

from __future__ import annotations

from cobot_safety.model.cell import Cell
from cobot_safety.synthesis.generation.design_space import parse_controller
from cobot_safety.synthesis.storm.check import Checker, render

ALL_STOP = "HC=HCSrmstIdleVis,HCres=HCres2,HRW=HRWmit3,HS=stopped"
HAND_GUIDED = "HC=HCHguidAud,HCres=HCres2,HRW=HRWmit2,HS=ssmon"


def results(cell: Cell, setting: str, spec: str) -> dict[str, object]:
    report = Checker(cell, setting).check([parse_controller(cell, spec)])[0]
    return {r.requirement.id: r for r in report.results}


def test_the_all_stop_controller(cell: Cell) -> None:
    r = results(cell, "dtmc", ALL_STOP)
    assert r["final_reachable"].holds and r["no_early_deadlock"].holds and r["initial_not_final"].holds
    assert r["mishap_free"].holds and r["mishap_free"].value == 1.0
    assert r["longrun_mishap"].holds
    assert not r["HC_can_occur"].holds  # stopping on HS means HC never arises: a vacuity warning
    assert r["HS_mitigated"].holds and r["HS_mitigated"].premise_states > 0
    assert r["HC_mitigated"].value is None and r["HC_mitigated"].premise_states == 0


def test_hand_guided_welding_deadlocks_early(cell: Cell) -> None:
    r = results(cell, "mdp", HAND_GUIDED)
    assert not r["no_early_deadlock"].holds and r["no_early_deadlock"].value > 0
    assert not r["HC_mitigated"].holds and r["HC_mitigated"].violating_states > 0


def test_the_report_is_readable(cell: Cell) -> None:
    reports = Checker(cell, "mdp").check([parse_controller(cell, ALL_STOP), parse_controller(cell, "none")])
    text = render(reports, "header")
    assert "configuration HC=HCSrmstIdleVis" in text and "configuration none" in text
    assert "EF final" in text and 'P{}max=? [F "final"]'.replace("{}", "") in text
    assert "summary: " in text
