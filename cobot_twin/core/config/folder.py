"""The configuration folder as the twin sees it: cobot_safety's ConfigFolder (model, topics,
the deployed nodes' settings) extended with the twin's own files, the cell's geometry, the
twin's timing, the safety modes' limits and the process controller's skills."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from cobot_safety.config.folder import ConfigFolder
from cobot_twin.core.config.cell import CellConfig, load_cell_config
from cobot_twin.core.config.safety_modes import SafetyModes, load_safety_modes
from cobot_twin.core.config.timing import TwinConfig, load_twin_config


@dataclass(frozen=True)
class TwinFolder(ConfigFolder):
    # ------------------------------------------------------------ the twin's layout
    @property
    def timing_file(self) -> Path:
        return self.root / "twin.yaml"

    @property
    def skills_file(self) -> Path:
        return self.root / "skills.yaml"

    # ------------------------------------------------------------ its contents
    @property
    def geometry(self) -> CellConfig:
        return self.load("geometry", lambda: load_cell_config(self.geometry_file))

    @property
    def twin(self) -> TwinConfig:
        return self.load("twin", lambda: load_twin_config(self.timing_file))

    @property
    def modes(self) -> SafetyModes:
        return self.load("modes", lambda: load_safety_modes(self.safety_modes_file))
