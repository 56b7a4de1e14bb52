"""Fixtures for the synthesis tests: the work cell model, and broken copies of it."""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Callable

import pytest

CONFIG = Path(__file__).resolve().parents[2] / "config" / "workcell"


@pytest.fixture
def broken(tmp_path: Path) -> Callable[[str, str, str], Path]:
    """Copy the model files, replace one text in one of them, return the risk model's path."""

    def make(file: str, old: str, new: str) -> Path:
        for name in ("risk-model.yaml", "process.yaml"):
            shutil.copy(CONFIG / name, tmp_path / name)
        target = tmp_path / file
        text = target.read_text()
        assert old in text, f"test setup: {old!r} not in {file}"
        target.write_text(text.replace(old, new, 1))
        return tmp_path / "risk-model.yaml"

    return make
