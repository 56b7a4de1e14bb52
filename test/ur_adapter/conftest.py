from __future__ import annotations

from pathlib import Path

import pytest

from cobot_safety.ur_adapter.wiring import UrConfig, load_ur_config

CONFIG = Path(__file__).resolve().parents[2] / "config"


@pytest.fixture
def ur_config() -> UrConfig:
    return load_ur_config(CONFIG / "ur.yaml", CONFIG / "safety-modes.yaml")
