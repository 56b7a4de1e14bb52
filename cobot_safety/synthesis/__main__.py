"""Command line: ``python -m cobot_safety.synthesis {evaluate,check,export-prism,pareto,policy,scale}``.

Progress and warnings go to stderr; stdout carries only the result, so that
it can be piped.  Exit status: 0 success, 1 a result the user asked to treat
as failure (``check --strict``; nothing feasible in ``pareto``), 2 bad input.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Sequence

from cobot_safety.config.location import ConfigNotFound
from cobot_safety.model.cell import Cell
from cobot_safety.model.source import ModelError
from cobot_safety.synthesis import export_cli
from cobot_safety.synthesis.cli_options import (
    add_controller_option,
    add_model_options,
    cell_of,
    emit,
    progress,
)
from cobot_safety.synthesis.generation.design_space import (
    UsageError,
    all_configurations,
    label,
    parse_constants,
    parse_controller,
)
from cobot_safety.synthesis.generation.generator import Configuration
from cobot_safety.synthesis.search.policy import PolicyConflict
from cobot_safety.synthesis.storm.engine import StormError
from cobot_safety.synthesis.storm.family import available_cores
from cobot_safety.synthesis.study import scale_cli


def _configurations(cell: Cell, args: argparse.Namespace, default_all: bool = True) -> tuple[list[Configuration], bool]:
    """The configurations asked for, and whether the answer is a list."""
    if getattr(args, "all", False) or (args.controller is None and default_all):
        return all_configurations(cell), True
    if args.controller is None:
        raise UsageError("--controller: expected 'none' or KEY=OPTION,... (or --all)")
    return [parse_controller(cell, args.controller)], False


def cmd_evaluate(args: argparse.Namespace) -> int:
    from cobot_safety.synthesis.storm.evaluate import Evaluator

    cell = cell_of(args)
    constants = parse_constants(cell, args.const)
    configs, as_list = _configurations(cell, args)
    start = time.perf_counter()
    progress(f"evaluating {len(configs)} configuration(s) in the {args.setting} setting ...")
    figures = Evaluator(cell, args.setting, constants, jobs=args.jobs).evaluate(configs)
    progress(f"done in {time.perf_counter() - start:.2f} s")
    data = [f.to_json() for f in figures]
    if args.json:
        emit(data if as_list else data[0])
        return 0
    factor_names = [f.name for f in cell.factors]
    head = f"{'controller':58s} {'prod':>8s} {'risk':>8s} " + " ".join(f"{'risk_' + n:>9s}" for n in factor_names)
    head += f" {'nuis':>7s} {'disr':>7s} {'effort':>7s} {'p_fin':>6s} {'mf_mean':>7s} {'states':>6s}"
    print(head)
    for config, row in zip(configs, data, strict=True):
        mf = row["mishap_freedom"]["mean"]  # type: ignore[index]
        line = f"{label(cell, config):58s} {row['productivity']:8.2f} {row['risk']:8.2f} "
        line += " ".join(f"{row['risk_' + n]:9.2f}" for n in factor_names)
        line += f" {row['nuisance']:7.2f} {row['disruption']:7.2f} {row['effort']:7.2f} {row['p_finish']:6.3f}"
        line += f" {mf if mf is None else f'{mf:.3f}':>7} {row['states']:6d}"
        print(line)
    return 0


def cmd_check(args: argparse.Namespace) -> int:
    from cobot_safety.synthesis.storm.check import Checker, Thresholds, render

    cell = cell_of(args)
    constants = parse_constants(cell, args.const)
    configs, _ = _configurations(cell, args)
    thresholds = Thresholds(args.detect_steps, args.p_handle, args.p_resume, args.p_mishap_free, args.p_longrun_mishap)
    progress(f"checking {len(configs)} configuration(s) in the {args.setting} setting ...")
    reports = Checker(cell, args.setting, constants, thresholds).check(configs)
    if args.json:
        emit([r.to_json() for r in reports])
    else:
        shown = ", ".join(f"{k}={v}" for k, v in constants.items()) or "defaults"
        print(render(reports, f"well-formedness and correctness (paper Table 3), {args.setting} setting, constants: {shown}"))
    return 1 if args.strict and not all(r.passed for r in reports) else 0


def cmd_pareto(args: argparse.Namespace) -> int:
    from cobot_safety.synthesis.search.pareto import SearchSettings, search
    from cobot_safety.synthesis.search.pareto_report import write_outputs

    cell = cell_of(args)
    constants = parse_constants(cell, args.const)
    settings = SearchSettings(args.population, args.generations, args.seed, args.max_risk, args.max_nuisance)
    progress(f"NSGA-II over {', '.join(n for n in cell.process.parameters if n not in constants)} "
             f"(population {settings.population}, {settings.generations} generations, seed {settings.seed})")
    result = search(cell, args.setting, constants, settings, progress=progress)
    for item in result.infeasible:
        progress(f"infeasible: {item.label}: {item.reason}")
    if not result.front:
        progress("error: no configuration satisfies the hard constraints; nothing was relaxed")
        emit({"feasible": 0, "infeasible": [i.__dict__ for i in result.infeasible]})
        return 1
    paths = write_outputs(result, Path(args.out))
    chosen = result.chosen
    emit({"feasible_points": result.candidates, "front": len(result.front), "infeasible": len(result.infeasible),
          "chosen": chosen.to_json() if chosen else None, "files": {k: str(v) for k, v in paths.items()}})
    return 0


def cmd_policy(args: argparse.Namespace) -> int:
    from cobot_safety.synthesis.search.policy import extract
    from cobot_safety.synthesis.storm.evaluate import Evaluator

    cell = cell_of(args)
    constants = parse_constants(cell, args.const)
    if args.chosen:
        if args.controller:
            raise UsageError("--chosen and --controller: expected one of them, found both")
        try:
            chosen = json.loads(Path(args.chosen).read_text())
            solution = chosen["chosen"]
            spec = ",".join(f"{k}={v}" for k, v in solution["controller"].items())
            constants = {**chosen.get("constants", {}), **solution.get("parameters", {}), **constants}
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise UsageError(f"--chosen: expected a chosen.json written by 'pareto', found {args.chosen} ({exc})") from None
        constants = parse_constants(cell, ",".join(f"{k}={v}" for k, v in constants.items()))
        config = parse_controller(cell, spec)
    elif args.controller:
        config = parse_controller(cell, args.controller)
    else:
        raise UsageError("expected --chosen FILE or --controller KEY=OPTION,...")
    progress(f"verifying {label(cell, config)} ...")
    figures = {setting: Evaluator(cell, setting, constants).evaluate([config])[0].to_json() for setting in ("mdp", "dtmc")}
    progress("extracting the controller from an optimal scheduler ...")
    extraction = extract(cell, config, constants, args.objective, figures)
    out = Path(args.out)
    extraction.table.write(out)
    emit({"written": str(out), "entries": len(extraction.table.entries), "configuration": extraction.table.meta["configuration"],
          "model_sha256": extraction.model.sha256, "scheduler": extraction.table.meta["scheduler"]})
    return 0


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(prog="python -m cobot_safety.synthesis", description=__doc__.splitlines()[0])
    sub = top.add_subparsers(dest="command", required=True)

    p = sub.add_parser("evaluate", help="figures of configurations (Table 6, Formula 3)")
    add_model_options(p)
    add_controller_option(p)
    p.add_argument("--jobs", type=int, default=available_cores(), help="processes to split the configurations over (default: the cores)")
    p.add_argument("--json", action="store_true", help="JSON on stdout")
    p.set_defaults(run=cmd_evaluate)

    p = sub.add_parser("check", help="well-formedness and correctness report (Table 3)")
    add_model_options(p)
    add_controller_option(p)
    p.add_argument("--json", action="store_true")
    p.add_argument("--strict", action="store_true", help="exit 1 when a requirement is violated")
    p.add_argument("--detect-steps", type=int, default=4)
    p.add_argument("--p-handle", type=float, default=0.9)
    p.add_argument("--p-resume", type=float, default=0.9)
    p.add_argument("--p-mishap-free", type=float, default=0.9)
    p.add_argument("--p-longrun-mishap", type=float, default=0.1)
    p.set_defaults(run=cmd_check)

    export_cli.add_to(sub)

    p = sub.add_parser("pareto", help="NSGA-II search of Formula (6), Pareto front")
    add_model_options(p, setting="dtmc")
    p.add_argument("--population", type=int, default=24)
    p.add_argument("--generations", type=int, default=12)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--max-risk", type=float, help="hard constraint: risk at most this")
    p.add_argument("--max-nuisance", type=float, help="hard constraint: nuisance at most this")
    p.add_argument("--out", required=True, help="output folder")
    p.set_defaults(run=cmd_pareto)

    p = sub.add_parser("policy", help="extract the policy table of a controller")
    p.add_argument("--model")
    p.add_argument("--const")
    p.add_argument("--chosen", help="chosen.json written by 'pareto'")
    p.add_argument("--controller")
    p.add_argument("--objective", choices=("mishap", "finish"), default="mishap")
    p.add_argument("--out", required=True)
    p.set_defaults(run=cmd_policy)

    scale_cli.add_to(sub)
    return top


def main(argv: Sequence[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        return int(args.run(args))
    except (ModelError, UsageError, ConfigNotFound) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        print(f"error: {exc.filename or ''}: {exc.strerror or exc}", file=sys.stderr)
        return 2
    except (StormError, PolicyConflict) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
