"""Acceptance: ``evaluate --all`` in the MDP setting reproduces the paper's Table 6 (T=50, alarms 0.5)."""

from __future__ import annotations

from cobot_safety.model.cell import Cell
from cobot_safety.synthesis.generation.design_space import all_configurations, describe
from cobot_safety.synthesis.storm.evaluate import Evaluator

# (HRW, HS) -> (productivity, rounded risk); HC's options make no difference here
TABLE6 = {
    ("HRWmit3", "stopped"): (37.06, 0), ("HRWmit2", "stopped"): (44.75, 9), ("HRWmit3", "pflim"): (46.26, 49),
    ("HRWmit3", "ssmon"): (48.15, 59), ("HRWmit2", "pflim"): (49.90, 58), ("HRWmit2", "ssmon"): (51.42, 68),
}


def test_table_6(cell: Cell) -> None:
    configs = all_configurations(cell)
    figures = Evaluator(cell, "mdp", {"T": 50, "alarmIntensity1": 0.5, "alarmIntensity2": 0.5}).evaluate(configs)
    none = figures[0]
    assert none.controller is None
    assert round(none.productivity, 2) == 64.19 and round(none.risk) == 291
    seen = set()
    for config, fig in zip(configs[1:], figures[1:], strict=True):
        chosen = describe(cell, config)
        assert chosen is not None
        key = (chosen["HRW"], chosen["HS"])
        assert (round(fig.productivity, 2), round(fig.risk)) == TABLE6[key], (chosen, fig.productivity, fig.risk)
        seen.add(key)
    assert seen == set(TABLE6)


def test_splitting_over_processes_keeps_order_and_figures(cell: Cell) -> None:
    """Bounded rewards and counts are the same; unbounded probabilities agree within the solver's
    precision (value iteration stops on a criterion over the whole family it runs on)."""
    configs = all_configurations(cell)[::5]
    one = Evaluator(cell, "dtmc", {"T": 20}).evaluate(configs)
    two = Evaluator(cell, "dtmc", {"T": 20}, jobs=2).evaluate(configs)
    assert [f.controller for f in two] == [describe(cell, c) for c in configs]
    for a, b in zip(one, two, strict=True):
        for key in ("productivity", "risk", "nuisance", "disruption", "effort", "states", "transitions", "hazard_states"):
            assert getattr(a, key) == getattr(b, key), key
        assert abs(a.p_finish - b.p_finish) < 1e-6
        for agg in ("min", "mean", "max"):
            assert abs(a.mishap_freedom[agg] - b.mishap_freedom[agg]) < 1e-6
