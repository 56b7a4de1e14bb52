"""The verifier's own story bags and plan, for the monitor's tests."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest
from verify.story import Story, write

from cobot_safety.verify.run import VerifyPlan, shipped_plan


@pytest.fixture(scope="session")
def shipped() -> VerifyPlan:
    return shipped_plan()


@pytest.fixture
def story_bag(tmp_path: Path) -> Callable[..., Path]:
    def make(name: str = "bag", **faults: object) -> Path:
        return write(tmp_path / name, Story(**faults), "mcap")  # type: ignore[arg-type]

    return make
