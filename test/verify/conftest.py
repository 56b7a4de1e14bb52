"""Bags written by the tests themselves (story.py), and the shipped properties."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest

from cobot_safety.verify.run import VerifyPlan, shipped_plan

from .story import Story, write


@pytest.fixture(scope="session")
def shipped() -> VerifyPlan:
    return shipped_plan()


@pytest.fixture
def story_bag(tmp_path: Path) -> Callable[..., Path]:
    """Write a story's bag in this test's folder: story_bag(name, storage=..., **faults)."""

    def make(name: str = "bag", storage: str = "mcap", **faults: object) -> Path:
        return write(tmp_path / name, Story(**faults), storage)  # type: ignore[arg-type]

    return make
