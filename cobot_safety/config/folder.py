"""The configuration folder as one typed object: which file holds what, spelled in one place,
and what the deployed nodes load from it (the model, the topics, their settings).

Everything that reads the configuration asks a ConfigFolder for its files instead of
joining names itself, so a new layout is a change here only.  The twin extends it with its
own files (cobot_twin.config.folder.TwinFolder).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Self, TypeVar

from cobot_safety.config.location import config_dir
from cobot_safety.config.nodes import NodeSettings, load_node_settings
from cobot_safety.interface.topics import InterfaceMap, load_interface
from cobot_safety.model.cell import Cell, load_cell

RISK_MODEL = "risk-model.yaml"  # the file name of every cell's model (the case study's and each increment's)

T = TypeVar("T")


@dataclass(frozen=True)
class ConfigFolder:
    """One configuration folder; its files are loaded on first use and then kept."""

    root: Path
    # what was loaded, by name; the shared folders of one root share it (see shared)
    loaded: dict[str, Any] = field(default_factory=dict, compare=False, repr=False)

    @classmethod
    def installed(cls) -> Self:
        """The installed folder (or COBOT_SAFETY_CONFIG's), ConfigNotFound if there is none: an
        object of its own on what :meth:`shared` shares of it (the same files, named alike)."""
        root = config_dir()
        return cls(root, _shared_contents(root, _last_edit(root)))

    @classmethod
    def shared(cls, root: Path | None = None) -> Self:
        """One object per folder, kind and process (default: the installed folder, named as
        :meth:`installed` names it): composed nodes share the parsed, read-only files, the
        twin's nodes (a TwinFolder) and the deployed ones (a ConfigFolder) too, and the run's
        plan, instead of each parsing every file again.  A folder whose files were edited
        since (a newer modification time) is read afresh, so a process that runs test after
        test sees the folder as it is."""
        folder = Path(root).resolve() if root else config_dir()
        return _shared(cls, folder, _last_edit(folder))

    def load(self, name: str, loader: Callable[[], T]) -> T:
        """The contents ``name``, loaded by ``loader`` the first time they are asked for."""
        if name not in self.loaded:
            self.loaded[name] = loader()
        return self.loaded[name]

    # ------------------------------------------------------------ the layout
    @property
    def workcell(self) -> Path:
        return self.root / "workcell"

    @property
    def risk_model(self) -> Path:
        return self.workcell / RISK_MODEL

    def increment_model(self, number: int) -> Path:
        """The model of one step of the incremental case study (workcell/increments/NN)."""
        return self.workcell / "increments" / f"{number:02d}" / RISK_MODEL

    @property
    def interface_file(self) -> Path:
        return self.root / "interface.yaml"

    @property
    def nodes_file(self) -> Path:
        return self.root / "nodes.yaml"

    @property
    def safety_modes_file(self) -> Path:
        """What each safety mode lets the robot do, and the separation rule (twin and UR adapter)."""
        return self.root / "safety-modes.yaml"

    @property
    def geometry_file(self) -> Path:
        """cell.yaml: the cell's geometry (the twin builds it; the ur_adapter reads the robot's regions)."""
        return self.root / "cell.yaml"

    @property
    def ur_file(self) -> Path:
        """The UR adapter's driver names and the cell's wiring into the robot's I/O."""
        return self.root / "ur.yaml"

    @property
    def default_controller(self) -> Path:
        """The shipped policy table."""
        return self.root / "controllers" / "default.json"

    @property
    def runtime_properties(self) -> Path:
        """The twin's properties: they read its ground truth and its process controller."""
        return self.root / "properties" / "runtime.yaml"

    @property
    def cell_properties(self) -> Path:
        """A real cell's properties: only what the deployed nodes and the cell's drivers publish."""
        return self.root / "properties" / "real-cell.yaml"

    @property
    def scenarios(self) -> Path:
        return self.root / "scenarios"

    @property
    def campaigns(self) -> Path:
        return self.root / "campaigns"

    @property
    def dds_profile(self) -> Path:
        return self.root / "dds" / "fastdds.xml"

    # ------------------------------------------------------------ the contents
    @property
    def cell(self) -> Cell:
        return self.load("cell", lambda: load_cell(self.risk_model))

    def cell_models(self) -> list[Path]:
        """The turn-based cell models this folder ships: the case study's, then its variants,
        each in a folder of its own under workcell/ (two-operators/); a policy table may have
        been synthesised from any of them, and they share the case study's interface."""
        return [self.risk_model, *sorted(self.workcell.glob(f"*/{RISK_MODEL}"))]

    def cell_at(self, risk_model: Path) -> Cell:
        """One of :meth:`cell_models`, loaded once."""
        if Path(risk_model) == self.risk_model:
            return self.cell
        return self.load(f"cell:{risk_model}", lambda: load_cell(Path(risk_model)))

    @property
    def topics(self) -> InterfaceMap:
        return self.load("topics", lambda: load_interface(self.interface_file, self.cell))

    @property
    def nodes(self) -> NodeSettings:
        return self.load("nodes", lambda: load_node_settings(self.nodes_file))

    def topic(self, key: str) -> str:
        return self.topics[key].name

    def use_interface(self, file: Path) -> InterfaceMap:
        """Read the topics from ``file`` instead of the folder's interface.yaml, for every node of
        this process that shares the folder (deploy --interface: a cell's own topic names).
        Checked against the cell's model first (ModelError)."""
        topics = load_interface(Path(file), self.cell)
        self.loaded["topics"] = topics
        return topics


def _last_edit(root: Path) -> int:
    """The newest modification time (ns) of the folder's files, 0 for none."""
    return max((p.stat().st_mtime_ns for p in root.rglob("*") if p.is_file()), default=0)


# One entry per folder (and kind), replaced when the folder is edited: a warm worker that runs
# test after test on folders it edits keeps only what it parsed of each folder's latest state.
_CONTENTS: dict[Path, tuple[int, dict[str, Any]]] = {}
_FOLDERS: dict[tuple[type, Path], tuple[int, ConfigFolder]] = {}


def _shared(cls: type[ConfigFolder], root: Path, edited: int) -> ConfigFolder:
    kept = _FOLDERS.get((cls, root))
    if kept is None or kept[0] != edited:
        kept = (edited, cls(root, _shared_contents(root, edited)))
        _FOLDERS[(cls, root)] = kept
    return kept[1]


def _shared_contents(root: Path, edited: int) -> dict[str, Any]:
    kept = _CONTENTS.get(root)
    if kept is None or kept[0] != edited:
        kept = (edited, {})
        _CONTENTS[root] = kept
    return kept[1]
