"""Campaign files: the shipped ones load, and every mistake names file, line and field."""

from __future__ import annotations

from pathlib import Path

import pytest

from cobot_safety.campaign.spec import campaign_path, load_campaign
from cobot_safety.config.location import config_dir
from cobot_safety.model.source import ModelError

WAITS = {"enter_workbench": 1.0, "at_workbench": 3.0, "enter_cell": 1.5, "at_welder": 4.0}


def write(tmp_path: Path, body: str) -> Path:
    (tmp_path / "scenario.yaml").write_text("unused: the waits are given\n")
    path = tmp_path / "campaign.yaml"
    path.write_text("format: cobot-campaign\nversion: 1\nname: T\nscenario: scenario.yaml\n" + body)
    return path


GOOD_SITUATIONS = "situations:\n  - name: g\n    pairs: [[wact, hloc]]\n    values: [safmod]\n"


def test_the_shipped_campaigns_load(cell) -> None:
    for name in ("U", "MU", "U_timed"):
        c = load_campaign(campaign_path(name, config_dir() / "campaigns"), cell)
        assert c.wait_names == tuple(WAITS) and 0 < c.total < 20
        assert ("wact", "hloc") in c.combos() and ("HRWp",) in c.combos()


@pytest.mark.parametrize(("body", "says"), [
    ("vector: {total: 10}\nsituations:\n  - name: g\n    pairs: [[wact, hlo]]\n", "'hlo'"),
    ("vector: {total: 10}\nsituations:\n  - name: g\n    pairs: [[wact]]\n", "a pair of variables"),
    ("vector: {total: 10, lower: {at_desk: 1}}\n" + GOOD_SITUATIONS, "a wait of the scenario"),
    ("vector: {total: 4, lower: {at_welder: 5}}\n" + GOOD_SITUATIONS, "bounds that admit a vector summing to 4"),
    ("vector: {total: -1}\n" + GOOD_SITUATIONS, "seconds > 0"),
    ("vector: {total: 10}\nsituations: []\n", "at least one group"),
    ("vector: {total: 10}\nsituations:\n  - name: g\n", "pairs or values"),
    ("vector: {total: 10, spread: 2}\n" + GOOD_SITUATIONS, "unknown field 'spread'"),
    ("vector: {total: 10}\nfail_on: [incident]\n" + GOOD_SITUATIONS, "a list that includes accident"),
    ("vector: {total: 10}\nfail_on: [accident, passive]\n" + GOOD_SITUATIONS, "a passive contact fails nothing"),
    ("vector: {total: 10}\nfail_on: accident\n" + GOOD_SITUATIONS, "a list of event classes"),
])
def test_every_mistake_is_named(tmp_path, cell, body, says) -> None:
    path = write(tmp_path, body)
    with pytest.raises(ModelError) as err:
        load_campaign(path, cell, WAITS)
    assert says in str(err.value) and str(path) in str(err.value)


@pytest.mark.parametrize(("given", "fail_on"), [("", ("accident",)), ("fail_on: [incident, accident]\n", ("accident", "incident"))])
def test_a_campaign_fails_on_accidents_unless_it_says_incidents_too(tmp_path, cell, given, fail_on) -> None:
    assert load_campaign(write(tmp_path, "vector: {total: 10}\n" + given + GOOD_SITUATIONS), cell, WAITS).fail_on == fail_on


def test_a_missing_scenario_is_named(tmp_path, cell) -> None:
    path = tmp_path / "c.yaml"
    path.write_text("format: cobot-campaign\nversion: 1\nname: T\nscenario: nowhere.yaml\nvector: {total: 1}\n" + GOOD_SITUATIONS)
    with pytest.raises(ModelError, match="'nowhere.yaml': no such file"):
        load_campaign(path, cell, WAITS)


def test_an_unknown_use_case_lists_the_shipped_ones(tmp_path) -> None:
    with pytest.raises(ModelError, match=r"a shipped use case \(MU, U, U_timed\) or a campaign file"):
        campaign_path("V", config_dir() / "campaigns")


def test_the_variants_of_a_use_case_have_weights_that_sum_to_one(cell) -> None:
    c = load_campaign(config_dir() / "campaigns" / "U.yaml", cell)
    assert [p.name for p in c.scenarios] == ["U.yaml", "U_late.yaml", "U_early.yaml"]
    assert c.weights == pytest.approx((0.6, 0.2, 0.2))


def variants(tmp_path: Path, entries: str, late_waits: str | None) -> Path:
    scenarios = config_dir() / "scenarios"
    u = (scenarios / "U.yaml").read_text()
    (tmp_path / "one.yaml").write_text(u)
    (tmp_path / "two.yaml").write_text(u if late_waits is None else u.replace(
        u[u.index("waits:"):u.index("operators:")], "waits:\n  " + late_waits + "\n"))
    path = tmp_path / "campaign.yaml"
    path.write_text("format: cobot-campaign\nversion: 1\nname: T\nscenario:\n" + entries
                    + "vector: {total: 10}\n" + GOOD_SITUATIONS)
    return path


EXTRA = "enter_workbench: 1\n  at_workbench: 3\n  enter_cell: 1.5\n  at_welder: 4\n  extra: 1"


@pytest.mark.parametrize(("entries", "waits", "line", "says"), [
    ("  - {file: one.yaml, weight: 3}\n  - {file: two.yaml}\n", EXTRA, 6,
     "a variant with the named waits of one.yaml (enter_workbench, at_workbench, enter_cell, at_welder), "
     "found two.yaml with enter_workbench, at_workbench, enter_cell, at_welder, extra"),
    ("  - {file: one.yaml, weight: 0}\n", None, 5, "a weight > 0"),
    ("  - one.yaml\n  - one.yaml\n", None, 6, "each variant once"),
    ("  - {file: three.yaml}\n", None, 5, "'three.yaml': no such file"),
    ("  - {file: one.yaml, share: 2}\n", None, 5, "share"),
    ("  []\n", None, 4, "an empty list"),
])
def test_a_bad_variant_is_named(tmp_path, cell, entries, waits, line, says) -> None:
    path = variants(tmp_path, entries, waits)
    with pytest.raises(ModelError) as err:
        load_campaign(path, cell)
    assert f"{path}:{line}" in str(err.value) and says in str(err.value), str(err.value)
