"""Coverage: what a trace shows, against what Storm says the model reaches under the shipped controller."""

from __future__ import annotations

import pytest
from verify.story import Story, write

from cobot_safety.campaign.coverage import all_combos, measure, names, shown
from cobot_safety.campaign.reachable import reachable_sets
from cobot_safety.campaign.session import default_table
from cobot_safety.verify.run import load, shipped_plan


@pytest.fixture(scope="module")
def reachable(cell, campaign_u):
    return reachable_sets(cell, default_table(), all_combos(campaign_u, cell))


def test_the_model_reaches_what_the_use_case_is_about(cell, reachable) -> None:
    def reached(combo, *values):
        return any(names(cell, combo, v) == values for v in reachable[combo])

    assert reached(("wact", "hloc"), "welding", "atWeldSpot")  # HC's situation
    assert reached(("ract", "lgtBar"), "exchWrkp", "1")  # HRW's
    assert reached(("wact", "hloc"), "off", "atTable")  # before the cycle starts
    assert not reached(("wact", "hloc"), "off", "atWeldSpot")  # the welder is switched on before anyone walks
    assert not reached(("safmod",), "stopped")  # the shipped controller never asks for it
    assert not any(names(cell, ("HSp",), v) == ("mis",) for v in reachable[("HSp",)])  # paths end at a mishap


def test_a_trace_shows_combinations_from_each_variables_first_message_on(tmp_path, cell) -> None:
    trace, _ = load(write(tmp_path / "bag", Story()), shipped_plan())
    lgt = {names(cell, ("ract", "lgtBar"), v) for v in shown(trace, ("ract", "lgtBar"))}
    assert lgt == {("exchWrkp", "0"), ("exchWrkp", "1")}
    phases = {names(cell, ("HRWp",), v)[0] for v in shown(trace, ("HRWp",))}
    assert phases == {"inact", "act", "mit1", "mit2", "mit", "res"}  # a microsecond each still counts
    region = {names(cell, ("rloc", "hloc"), v) for v in shown(trace, ("rloc", "hloc"))}
    assert region == {("sharedTbl", "atTable"), ("sharedTbl", "sharedTbl")}


def test_measure_counts_only_what_the_model_reaches(tmp_path, cell, campaign_u, reachable) -> None:
    trace, _ = load(write(tmp_path / "bag", Story()), shipped_plan())
    combos = all_combos(campaign_u, cell)
    coverage = measure(campaign_u, cell, reachable, {1: {c: shown(trace, c) for c in combos}, 2: {}})
    covered, total = coverage.situation_totals()
    unique = {c.combo: c for _, group in coverage.situations for c in group}
    assert 0 < covered < total == sum(len(c.reachable) for c in unique.values())
    hrw = next(c for c in coverage.phases if c.combo == ("HRWp",))
    assert not hrw.missing and all(tests == [1] for tests in hrw.hits.values())
    hs = next(c for c in coverage.phases if c.combo == ("HSp",))
    assert {names(cell, ("HSp",), v)[0] for v in hs.missing} == {"act", "mit1", "mit2", "mit", "res"}
    assert coverage.phase_totals() == (6 + 1 + 1, 18)  # HRW's six, inact of HS and of HC
