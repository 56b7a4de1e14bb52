"""``python -m cobot_safety.synthesis export-prism``: the PRISM-language model of either controller design.

The turn-based design (the default) writes the case study's model with its
decision constants fixed by ``--controller``, or left open in the DTMC
setting; the multi-event-concurrent design writes a Table 4 increment's MDP,
whose options are the scheduler's.  Either way the file is written under a
temporary name and renamed, and stdout gets a JSON summary with its hash.
"""

from __future__ import annotations

import argparse
import hashlib
from pathlib import Path

from cobot_safety.files import write_atomic
from cobot_safety.synthesis.cli_options import (
    add_controller_option,
    add_model_options,
    cell_of,
    emit,
    progress,
)
from cobot_safety.synthesis.generation.design_space import (
    UsageError,
    parse_constants,
    parse_controller,
)

TURN_BASED, CONCURRENT = "turn-based", "multi-event-concurrent"  # the controller designs export-prism writes


def add_to(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("export-prism", help="write the PRISM-language model")
    add_model_options(p)
    add_controller_option(p, with_all=False)
    p.add_argument("--design", choices=(TURN_BASED, CONCURRENT), default=TURN_BASED,
                   help=f"controller design (default {TURN_BASED}); {CONCURRENT} reads a concurrent risk model "
                        "(default: the last Table 4 increment) and leaves the options to the MDP's scheduler")
    p.add_argument("--out", required=True)
    p.set_defaults(run=run)


def _export_concurrent(args: argparse.Namespace) -> int:
    """The multi-event-concurrent design: an MDP whose options are the scheduler's, so nothing to fix."""
    from cobot_safety.model.concurrent.loader import load_concurrent_risk
    from cobot_safety.synthesis.concurrent.generator import generate
    from cobot_safety.synthesis.study.increments import NUMBERS
    from cobot_safety.synthesis.study.increments import path as increment_path

    for option, value in (("--controller", args.controller), ("--const", args.const)):
        if value:
            raise UsageError(f"{option}: the {CONCURRENT} design leaves every option to the MDP's scheduler; "
                             f"expected no {option}, found {value!r}")
    if args.setting != "mdp":
        raise UsageError(f"--setting: the {CONCURRENT} design is an MDP; expected mdp, found {args.setting}")
    path = Path(args.model) if args.model else increment_path(NUMBERS[-1])
    if not path.exists():
        raise UsageError(f"--model: expected a concurrent risk model file, found no file at {path}")
    text = generate(load_concurrent_risk(path))
    out = Path(args.out)
    write_atomic(out, text)
    commands = sum(1 for line in text.splitlines() if line.startswith("[") and " -> " in line)
    emit({"written": str(out), "design": CONCURRENT, "setting": "mdp", "commands": commands,
          "sha256": hashlib.sha256(text.encode()).hexdigest()})
    return 0


def run(args: argparse.Namespace) -> int:
    from cobot_safety.synthesis.generation.generator import Generator

    if args.design == CONCURRENT:
        return _export_concurrent(args)
    cell = cell_of(args)
    constants = parse_constants(cell, args.const)
    if args.controller is None and args.setting == "mdp":
        raise UsageError("--controller: the MDP setting fixes the decision parameters; expected 'none' or KEY=OPTION,...")
    config = parse_controller(cell, args.controller) if args.controller else None
    generator = Generator(cell)
    for warning in generator.warnings:
        progress(f"warning: {warning}")
    model = generator.generate(args.setting, constants, configuration=config, open_parameters=args.setting == "dtmc")
    out = Path(args.out)
    write_atomic(out, model.text)
    emit({"written": str(out), "setting": args.setting, "commands": model.commands, "sha256": model.sha256,
          "open_constants": [line.split()[2].rstrip(";") for line in model.text.splitlines()
                             if line.startswith("const ") and "=" not in line]})
    return 0
