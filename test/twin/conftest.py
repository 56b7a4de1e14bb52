"""The twin's configuration, loaded once, and scenes built from it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from cobot_safety.config.nodes import load_node_settings
from cobot_twin.core.config.cell import load_cell_config
from cobot_twin.core.config.safety_modes import load_safety_modes
from cobot_twin.core.config.timing import load_twin_config
from cobot_twin.core.scene import Scene

CONFIG = Path(__file__).resolve().parents[2] / "config"


@pytest.fixture(scope="session")
def cell_config():
    return load_cell_config(CONFIG / "cell.yaml")


@pytest.fixture(scope="session")
def twin_config():
    return load_twin_config(CONFIG / "twin.yaml")


@pytest.fixture(scope="session")
def range_settings():
    """The range classifier's settings: a deployed node's, so from nodes.yaml, not twin.yaml."""
    return load_node_settings(CONFIG / "nodes.yaml").range_classifier


@pytest.fixture(scope="session")
def modes():
    return load_safety_modes(CONFIG / "safety-modes.yaml")


@pytest.fixture
def scene(cell_config):
    s = Scene(cell_config)
    yield s
    s.close()


@pytest.fixture
def rng():
    return np.random.default_rng(7)
