"""What the subcommands of ``python -m cobot_safety.synthesis`` share: the model options and the output.

Progress and warnings go to stderr, the result to stdout as JSON, so that it
can be piped.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from cobot_safety.config.folder import ConfigFolder
from cobot_safety.model.cell import Cell, load_cell
from cobot_safety.synthesis.generation.design_space import UsageError


def progress(message: str) -> None:
    print(message, file=sys.stderr, flush=True)


def emit(data: Any) -> None:
    sys.stdout.write(json.dumps(data, indent=2) + "\n")


def cell_of(args: argparse.Namespace) -> Cell:
    """The cell of ``--model`` (default: the work cell in config/)."""
    path = Path(args.model) if args.model else ConfigFolder.installed().risk_model
    if not path.exists():
        raise UsageError(f"--model: expected a risk model file, found no file at {path}")
    return load_cell(path)


def add_model_options(p: argparse.ArgumentParser, setting: str = "mdp") -> None:
    p.add_argument("--model", help="risk model file (default: the work cell in config/)")
    p.add_argument("--setting", choices=("mdp", "dtmc"), default=setting)
    p.add_argument("--const", help="NAME=VALUE,... for model constants and design parameters")


def add_controller_option(p: argparse.ArgumentParser, with_all: bool = True) -> None:
    group = p.add_mutually_exclusive_group()
    group.add_argument("--controller", help="'none' or KEY=OPTION,... e.g. HC=HCSrmstIdleVis,HCres=HCres2,HRW=HRWmit2,HS=ssmon")
    if with_all:
        group.add_argument("--all", action="store_true", help="no controller and every combination of options (default)")
