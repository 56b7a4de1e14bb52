"""Broken copies of the shipped configuration (the cell fixture is in test/conftest.py)."""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Callable

import pytest

CONFIG = Path(__file__).resolve().parents[2] / "config"


@pytest.fixture
def edited(tmp_path: Path) -> Callable[[str, str, str], Path]:
    """Copy config/, replace one text in one file (relative to config/), return the copy's folder."""

    def make(file: str, old: str, new: str) -> Path:
        root = tmp_path / "config"
        shutil.copytree(CONFIG, root)
        target = root / file
        text = target.read_text()
        assert old in text, f"test setup: {old!r} not in {file}"
        target.write_text(text.replace(old, new, 1))
        return root

    return make
