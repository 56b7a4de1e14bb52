"""The shipped campaigns (the cell fixture is in test/conftest.py)."""

from __future__ import annotations

import pytest

from cobot_safety.campaign.spec import Campaign, load_campaign
from cobot_safety.config.location import config_dir
from cobot_safety.model.cell import Cell


@pytest.fixture(scope="session")
def campaign_u(cell: Cell) -> Campaign:
    return load_campaign(config_dir() / "campaigns" / "U.yaml", cell)
