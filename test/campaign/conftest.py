"""The shipped cell and campaigns."""

from __future__ import annotations

import pytest

from cobot_safety.campaign.spec import Campaign, load_campaign
from cobot_safety.config.location import config_dir
from cobot_safety.model.cell import Cell, load_cell


@pytest.fixture(scope="session")
def cell() -> Cell:
    return load_cell(config_dir() / "workcell" / "risk-model.yaml")


@pytest.fixture(scope="session")
def campaign_u(cell) -> Campaign:
    return load_campaign(config_dir() / "campaigns" / "U.yaml", cell)
