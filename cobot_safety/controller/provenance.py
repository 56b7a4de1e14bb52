"""Does a policy table belong to the model it runs against?

A policy table is verified for the model it was synthesised from, and for no other: the
same table run against an edited risk or process model controls a cell whose figures no one
has checked.  The table records the SHA-256 of both model files (``model.risk_model`` and
``model.process_model``, written by the synthesis); here those are compared with the files
actually loaded: the folder's model whose hash the table records (:func:`recorded_cell`; the
case study's when none has).  The check is pure (the files' hashes are read once, by :func:`model_files`),
so run_graph can refuse a mismatch before any node starts and the controller node can refuse
it when started alone.
"""

from __future__ import annotations

import hashlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cobot_safety.config.folder import ConfigFolder
from cobot_safety.model.cell import Cell

RISK_MODEL = "risk_model"
PROCESS_MODEL = "process_model"
ALLOW_FLAG = "--allow-model-mismatch"


class ModelMismatch(ValueError):
    """A policy table synthesised from other model files than the loaded ones."""


@dataclass(frozen=True)
class ModelFile:
    """One model file as loaded: its role in the table's record, where it is, what it holds."""

    role: str  # RISK_MODEL or PROCESS_MODEL, the key in the table's ``model`` record
    path: Path
    sha256: str

    @classmethod
    def read(cls, role: str, path: Path) -> ModelFile:
        return cls(role, Path(path), hashlib.sha256(Path(path).read_bytes()).hexdigest())


@dataclass(frozen=True)
class Mismatch:
    """A model file whose content is not the one the table was synthesised from."""

    loaded: ModelFile
    recorded_sha256: str | None  # None: the table records no hash for this file
    recorded_file: str | None  # the file name the table records

    def describe(self) -> str:
        what = self.loaded.role.replace("_", " ")
        recorded = (f"the table records sha256 {self.recorded_sha256}" if self.recorded_sha256
                    else "the table records no model hash")
        named = f" (of {self.recorded_file})" if self.recorded_file and self.recorded_sha256 else ""
        return f"{what} {self.loaded.path} has sha256 {self.loaded.sha256}, {recorded}{named}"


def model_files(cell: Cell) -> tuple[ModelFile, ...]:
    """The loaded cell's risk model and the process model it names, hashed."""
    return (ModelFile.read(RISK_MODEL, Path(cell.risk.file)), ModelFile.read(PROCESS_MODEL, Path(cell.process.file)))


def recorded_cell(folder: ConfigFolder, meta: Mapping[str, Any]) -> Cell:
    """The model a table was synthesised from, as the folder ships it: of the folder's cell
    models (the case study's and its variants, such as the two-operator cell), the one whose
    risk model's hash the table records.  A table that records none of them is checked
    against the case study's model, so that :func:`check_model` names the mismatch."""
    model = meta.get("model")
    record = model.get(RISK_MODEL) if isinstance(model, Mapping) else None
    recorded = record.get("sha256") if isinstance(record, Mapping) else None
    for path in folder.cell_models():
        if recorded and ModelFile.read(RISK_MODEL, path).sha256 == recorded:
            return folder.cell_at(path)
    return folder.cell


def check_model(meta: Mapping[str, Any], files: Sequence[ModelFile]) -> list[Mismatch]:
    """The loaded files whose hash differs from the one the table's meta records (or that it records none of)."""
    model = meta.get("model")
    model = model if isinstance(model, Mapping) else {}
    out = []
    for file in files:
        record = model.get(file.role)
        record = record if isinstance(record, Mapping) else {}
        recorded = record.get("sha256")
        recorded = recorded if isinstance(recorded, str) and recorded else None
        if recorded != file.sha256:
            name = record.get("file")
            out.append(Mismatch(file, recorded, name if isinstance(name, str) else None))
    return out


def refusal(table_file: Path | str, mismatches: Sequence[Mismatch]) -> str:
    """One message naming the table, every mismatching file and both hashes of each."""
    return (f"the policy table {table_file} was not synthesised from the loaded model: "
            + "; ".join(m.describe() for m in mismatches)
            + f" (synthesise a table for this model, or run it anyway with {ALLOW_FLAG})")


def verified_figures(meta: Mapping[str, Any]) -> str:
    """The table's configuration and its verified mishap freedom, in one line (for the start-up log)."""
    configuration = meta.get("configuration")
    config = (", ".join(f"{k}={v}" for k, v in configuration.items()) if isinstance(configuration, Mapping) and configuration
              else "not recorded")
    figures = []
    verified = meta.get("verified")
    for setting, values in (verified.items() if isinstance(verified, Mapping) else ()):
        freedom = values.get("mishap_freedom") if isinstance(values, Mapping) else None
        if isinstance(freedom, Mapping):
            parts = " ".join(f"{k} {v:.4g}" for k, v in freedom.items() if isinstance(v, (int, float)))
            figures.append(f"{setting}: {parts}")
    freedom_text = "; ".join(figures) if figures else "not recorded"
    return f"configuration {config}; verified mishap freedom {freedom_text}"
