"""``python -m cobot_safety.synthesis scale``: Table 4 of the seven increments, written to a folder.

Progress goes to stderr; stdout gets the Markdown table, or a JSON summary
with ``--json``.  Bad input raises UsageError or ValueError before anything
is computed or written; the command line turns them into exit status 2.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from cobot_safety.synthesis.generation.design_space import UsageError


def add_to(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("scale", help="Table 4: the seven increments in the MDP setting (table4.csv, .md, .png)")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--source", default="project", help="project (default: the project's increments) or reference "
                   "(the author's YAP 0.7.1 files)")
    p.add_argument("--reference", help="the hrc-increments reference folder (default: ../shared/reference/hrc-increments "
                   "beside the checkout)")
    p.add_argument("--increments", help="N,N,... (default: all)")
    p.add_argument("--json", action="store_true", help="JSON summary on stdout")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from cobot_safety.synthesis.study import scale, scale_report

    source = scale.source_named(args.source, args.reference)
    numbers = scale.chosen_numbers(source, increments(args.increments))
    out = Path(args.out)
    scale_report.check_out(out)
    _progress(f"Table 4 from the {source.name} increments ({source.note}) ...")
    started = time.perf_counter()
    rows = scale.table(source, numbers, progress=_progress)
    seconds = time.perf_counter() - started
    paths = scale_report.write(rows, out, source.name)
    _progress(f"done in {seconds:.1f} s")
    if args.json:
        sys.stdout.write(json.dumps({"source": source.name, "seconds": seconds,
                                     "files": {k: str(v) for k, v in paths.items()},
                                     "rows": [scale.row_json(r) for r in rows]}, indent=2) + "\n")
    else:
        sys.stdout.write(paths["table4.md"].read_text())
    return 0


def increments(spec: str | None) -> tuple[int, ...] | None:
    """``--increments 1,2,7`` as numbers (None: all of the source's)."""
    if spec is None:
        return None
    try:
        return tuple(int(part) for part in spec.split(","))
    except ValueError:
        raise UsageError(f"--increments: expected numbers such as 1,2,7, found {spec!r}") from None


def _progress(message: str) -> None:
    print(message, file=sys.stderr, flush=True)
