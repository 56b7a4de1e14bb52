"""Campaign files: the shipped ones load, and every mistake names file, line and field."""

from __future__ import annotations

from pathlib import Path

import pytest

from cobot_safety.campaign.spec import campaign_path, load_campaign
from cobot_safety.model.source import ModelError
from cobot_safety.paths import config_dir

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
])
def test_every_mistake_is_named(tmp_path, cell, body, says) -> None:
    path = write(tmp_path, body)
    with pytest.raises(ModelError) as err:
        load_campaign(path, cell, WAITS)
    assert says in str(err.value) and str(path) in str(err.value)


def test_a_missing_scenario_is_named(tmp_path, cell) -> None:
    path = tmp_path / "c.yaml"
    path.write_text("format: cobot-campaign\nversion: 1\nname: T\nscenario: nowhere.yaml\nvector: {total: 1}\n" + GOOD_SITUATIONS)
    with pytest.raises(ModelError, match="'nowhere.yaml': no such file"):
        load_campaign(path, cell, WAITS)


def test_an_unknown_use_case_lists_the_shipped_ones(tmp_path) -> None:
    with pytest.raises(ModelError, match=r"a shipped use case \(MU, U, U_timed\) or a campaign file"):
        campaign_path("V", config_dir() / "campaigns")
