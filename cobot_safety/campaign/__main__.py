"""Randomised use-case test campaigns in the twin: `python -m cobot_safety.campaign`.

    python -m cobot_safety.campaign --use-case U|MU|FILE --tests N --seed S --out DIR
        [--controller FILE|none|always-stop] [--jobs N | --cluster local:N|tcp://HOST:PORT]
        [--engine processes|compose|direct] [--compose] [--snapshots] [--json] [--rerun K]
    python -m cobot_safety.campaign compare --tests N --seed S --out DIR [--use-case U] [--jobs N | --cluster C]
        [--engine E] [--compose] [--json]

Every test is a run_graph run with its own seed, ROS domain and bag, checked
with the runtime properties, on a warm worker: one of ``--jobs`` processes of
this machine, or of a Dask cluster's (``--cluster``).  DIR gets report.html
(one file, opens offline) and summary.json; the summary is also printed last,
as one JSON line.  Run the same command again to finish an interrupted
campaign.  A test fails on an accident, and on an incident too where the
campaign file says ``fail_on: [accident, incident]``; the summary gives the
accidents, incidents and passive contacts per 1,000 tests either way.  Exit
status: 0 every test passed; 1 a test failed or could not run; 2 bad input.
``compare`` exits 0 when it ran and reported, 1 when a controller under test
(a policy table, not a baseline) failed a test, 2 on bad input: what the
tests happened to show of the baselines is a finding, not a failure.
"""

from __future__ import annotations

import argparse
import functools
import json
import os
import shlex
import sys
import time
from pathlib import Path
from typing import Any, Sequence

from cobot_safety.campaign.compare import ORDER
from cobot_safety.campaign.rates import FIGURE, Rate
from cobot_safety.campaign.store import CampaignMismatch
from cobot_safety.config.location import ConfigNotFound
from cobot_safety.encodings import EventClass
from cobot_safety.model.source import ModelError
from cobot_safety.run.plan import Engine

EXIT_FAILED = 1
EXIT_BAD_INPUT = 2
CONTROLLERS = ("default", "always-stop", "none")


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--tests", type=int, required=True, help="how many tests")
    p.add_argument("--seed", type=int, required=True, help="the campaign's seed: every vector and run seed comes from it")
    p.add_argument("--out", type=Path, required=True, help="the campaign's folder (run again to finish it)")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="tests run at once (default: the cores)")
    p.add_argument("--cluster", default=None, metavar="local:N|tcp://HOST:PORT",
                   help="run the tests on Dask: an embedded cluster of N worker processes, or an existing scheduler's "
                        "workers (default: --jobs warm workers of this machine)")
    p.add_argument("--engine", choices=[e.value for e in Engine], default=None,
                   help="how each test's nodes run (run_graph --engine): processes (default), compose, direct (fastest)")
    p.add_argument("--compose", action="store_true", help="short for --engine compose")
    p.add_argument("--json", action="store_true", help="print only the JSON summary")


def run_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m cobot_safety.campaign", description=__doc__.splitlines()[0])
    p.add_argument("--use-case", default="U", help="U, MU or a campaign file (config/campaigns/)")
    _common(p)
    p.add_argument("--controller", default="default",
                   help="a policy table, 'none' or 'always-stop' (default: config/controllers/default.json)")
    p.add_argument("--snapshots", action="store_true", help="a PNG of the cell at every change of risk phase, in the report")
    p.add_argument("--rerun", type=int, default=None, metavar="K", help="run test K again, then rebuild the report")
    return p


def compare_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m cobot_safety.campaign compare",
                                description="the same test vectors with the synthesised controller, always-stop and none")
    p.add_argument("--use-case", default="U", help="U, MU or a campaign file (config/campaigns/)")
    p.add_argument("--controllers", default=",".join(ORDER),
                   help="the controllers to compare, comma-separated: 'default', 'always-stop', 'none' or policy table files "
                        f"(default: {','.join(ORDER)})")
    _common(p)
    return p


def _progress(total: int, label: str) -> Any:
    """A progress bar on stderr for a terminal, a line per test otherwise."""
    from tqdm import tqdm

    bar = tqdm(total=total, file=sys.stderr, unit="test", desc=label, disable=not sys.stderr.isatty())
    counts = {"passed": 0, "failed": 0, "error": 0}

    def hear(result: dict[str, Any]) -> None:
        counts[result["status"]] += 1
        bar.set_postfix(counts)
        bar.update(1)
        if bar.disable:
            print(f"[campaign] {label}: test {result['test']} {result['status']} ({result['seconds']['test']:.1f} s); "
                  f"{sum(counts.values())} of {total}", file=sys.stderr, flush=True)

    return bar, hear


def run_campaign(use_case: str, tests: int, seed: int, out: Path, controller: str, jobs: int, engine: str,
                 snapshots: bool, rerun: int | None, label: str, command: list[str],
                 cluster: str | None = None) -> dict[str, Any]:
    from cobot_safety.campaign.cluster import Cluster
    from cobot_safety.campaign.session import Session

    on = Cluster.parse(cluster) if cluster is not None else None  # a bad address is refused before anything runs
    session = Session.open(use_case, tests, seed, out, controller, engine, snapshots)
    if rerun is not None:
        session.forget(rerun)
    where = f"{min(jobs, max(1, len(session.todo)))} at a time" if on is None else f"on {on.describe()}"
    print(f"[campaign] {label}: {len(session.done)} of {len(session.plan.vectors)} tests done already, "
          f"{len(session.todo)} to run, {where}; in {out}", file=sys.stderr, flush=True)
    bar, hear = _progress(len(session.todo), label)
    started = time.perf_counter()
    try:
        session.run(jobs, cluster, lambda i: shlex.join([*command, "--rerun", str(i)]), hear)
    finally:
        bar.close()
    return session.finish(time.perf_counter() - started)


def _print(summary: dict[str, Any], as_json: bool, lines: list[str]) -> None:
    if not as_json:
        print("\n".join(lines))
    print(json.dumps(summary, sort_keys=True), flush=True)


def _lines(s: dict[str, Any]) -> list[str]:
    cov = s["coverage"]
    out = [f"campaign {s['use_case']}: {s['tests']} tests, {s['passed']} passed, {len(s['failed_tests'])} failed; "
           f"situations {cov['situations'][0]}/{cov['situations'][1]}, phases {cov['phases'][0]}/{cov['phases'][1]}; "
           f"{s['wall_seconds']:.0f} s; report {s['report']}"]
    out += [f"  {FIGURE[EventClass(key)].replace('_', ' ')}: {Rate(e['events'], e['tests_with'], e['tests']).text()}"
            for key, e in s["events"].items()]
    out += [f"  test {f['test']}: {f['property']} {f['verdict']}" + (f" at {f['time']:.2f} s" if f["time"] is not None else "")
            + f": {f['situation']}" for f in s["failed"]]
    out += [f"  test {t}: teardown hung in {', '.join(nodes)} after a complete run (not a failure)"
            for t, nodes in s["teardown_hangs"]["tests"].items()]
    return out


def _compare_lines(s: dict[str, Any]) -> list[str]:
    under = ", ".join(s["under_test"]) or "none"
    verdict = (f"compare: FAIL: {', '.join(s['failed'])} failed a test" if s["failed"]
               else f"compare: every test of the controllers under test ({under}) passed")
    return [verdict, *(f"  finding: {k}: {'yes' if ok else 'no'}" for k, ok in s["findings"].items()),
            f"  report {s['report']}"]


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    comparing = bool(argv) and argv[0] == "compare"
    args = (compare_parser() if comparing else run_parser()).parse_args(argv[1:] if comparing else argv)
    for name in ("tests", "jobs"):
        if getattr(args, name) < 1:
            print(f"campaign: error: --{name}: expected at least 1, found {getattr(args, name)}", file=sys.stderr)
            return EXIT_BAD_INPUT
    if args.compose and args.engine not in (None, Engine.COMPOSE):
        print(f"campaign: error: --compose: short for --engine compose; expected no --engine {args.engine} with it",
              file=sys.stderr)
        return EXIT_BAD_INPUT
    engine = str(args.engine or (Engine.COMPOSE if args.compose else Engine.PROCESSES).value)
    chosen = ["--engine", engine] if engine != Engine.PROCESSES else []
    base = ["python", "-m", "cobot_safety.campaign", "--use-case", args.use_case, "--tests", str(args.tests),
            "--seed", str(args.seed), "--out"]
    on_cluster = ["--cluster", args.cluster] if args.cluster else []
    run = functools.partial(run_campaign, cluster=args.cluster)
    try:
        if comparing:
            from cobot_safety.campaign.compare import compare

            summary = compare(args.use_case, args.tests, args.seed, args.out, args.jobs, engine,
                              lambda c, out: [*base, str(out), "--controller", c, *chosen, *on_cluster],
                              run, tuple(c for c in args.controllers.split(",") if c))
            _print(summary, args.json, _compare_lines(summary))
            return 0 if summary["ok"] else EXIT_FAILED
        command = [*base, str(args.out), *(["--controller", args.controller] if args.controller != "default" else []),
                   *chosen, *(["--snapshots"] if args.snapshots else []), *on_cluster]
        summary = run(args.use_case, args.tests, args.seed, args.out, args.controller, args.jobs, engine,
                      args.snapshots, args.rerun, args.use_case, command)
    except (ModelError, ConfigNotFound, CampaignMismatch, ValueError) as exc:
        print(f"campaign: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print(f"campaign: interrupted; run the same command again to finish {args.out}", file=sys.stderr)
        return 130
    _print(summary, args.json, _lines(summary))
    return 0 if summary["passed"] == summary["tests"] else EXIT_FAILED


if __name__ == "__main__":
    sys.exit(main())
