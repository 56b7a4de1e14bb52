"""The shipped policy table, for the controller's tests (the shipped cell is test/conftest.py's)."""

from __future__ import annotations

from pathlib import Path

import pytest

from cobot_safety.controller.table import PolicyTable


@pytest.fixture(scope="module")
def shipped_table() -> Path:
    return Path(__file__).resolve().parents[2] / "config" / "controllers" / "default.json"


@pytest.fixture(scope="module")
def table(shipped_table: Path) -> PolicyTable:
    return PolicyTable.load(shipped_table)
