"""What every node of the twin shares: arguments, configuration, topics, message helpers."""

from __future__ import annotations

import argparse
from dataclasses import dataclass
from functools import cached_property, lru_cache
from pathlib import Path
from typing import Any

from cobot_safety.interface.topics import InterfaceMap, load_interface
from cobot_safety.model.cell import Cell, load_cell
from cobot_safety.paths import config_dir
from cobot_safety.sim.member import sender_key as by_sender
from cobot_twin.core.config import (
    CellConfig,
    SafetyModes,
    TwinConfig,
    load_cell_config,
    load_safety_modes,
    load_twin_config,
)

__all__ = ["SAFETY_CONTROLLER", "Setup", "add_common", "by_sender", "fill"]

SAFETY_CONTROLLER = "safety_controller"  # default node name of the safety controller (its requests win)


def add_common(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    parser.add_argument("--seed", type=int, default=0, help="the run's seed (each node derives its own stream)")
    parser.add_argument("--config", type=Path, default=None, help="configuration folder (default: the installed one)")
    return parser


@dataclass
class Setup:
    """The configuration a node reads, loaded on first use."""

    folder: Path

    @classmethod
    def of(cls, args: argparse.Namespace) -> "Setup":
        """One Setup per configuration folder and process: composed nodes share the parsed,
        read-only configuration instead of each parsing every file again."""
        return _setup(Path(args.config or config_dir()).resolve())

    @cached_property
    def cell(self) -> Cell:
        return load_cell(self.folder / "workcell" / "risk-model.yaml")

    @cached_property
    def topics(self) -> InterfaceMap:
        return load_interface(self.folder / "interface.yaml", self.cell)

    @cached_property
    def geometry(self) -> CellConfig:
        return load_cell_config(self.folder / "cell.yaml")

    @cached_property
    def twin(self) -> TwinConfig:
        return load_twin_config(self.folder / "twin.yaml")

    @cached_property
    def modes(self) -> SafetyModes:
        return load_safety_modes(self.folder / "safety-modes.yaml")

    def topic(self, key: str) -> str:
        return self.topics[key].name


@lru_cache(maxsize=None)
def _setup(folder: Path) -> Setup:
    return Setup(folder)


def fill(msg: Any, stamp: Any, **fields: Any) -> Any:
    msg.header.stamp = stamp
    for key, value in fields.items():
        setattr(msg, key, value)
    return msg
