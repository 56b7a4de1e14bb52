"""Benchmark: one campaign in memory (``--engine direct``) against the same campaign over DDS (``--compose``).

    .venv/bin/python test/benchmarks/bench_campaign_engines.py [--tests 100] [--jobs 1,2] [--seed 11]
        [--engines direct,compose] [--use-case U]

For each ``--jobs`` value it runs the campaign once per engine, same seed,
same machine, one after the other in this one run, and prints each
campaign's wall time (as the campaign reports it: from its first test to its
report), the mean seconds per test, and the ratio of each engine's wall time
to the first engine's.  The engines must agree: the verdicts of every test,
the failures and the coverage (situations and phases, and what is missing)
are compared, and any difference makes the exit status 1.  It is a
benchmark, not a test: the machine is shared, so compare the ratios of one
run, never wall times across runs.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

SAME = ("tests", "passed", "failed_tests", "failed", "coverage")  # what the engines must agree on


def campaign(use_case: str, tests: int, seed: int, engine: str, jobs: int, out: Path) -> dict[str, Any]:
    command = [sys.executable, "-m", "cobot_safety.campaign", "--use-case", use_case, "--tests", str(tests),
               "--seed", str(seed), "--out", str(out), "--engine", engine, "--jobs", str(jobs), "--json"]
    done = subprocess.run(command, capture_output=True, text=True, timeout=4 * 3600)
    lines = done.stdout.strip().splitlines()
    if done.returncode == 2 or not lines:
        raise SystemExit(f"{engine}, --jobs {jobs}: the campaign did not run:\n{done.stderr[-3000:]}")
    return json.loads(lines[-1])


def verdicts(out: Path) -> dict[int, str]:
    return {r["test"]: r["status"] for r in (json.loads(p.read_text()) for p in sorted((out / "tests").glob("*/result.json")))}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tests", type=int, default=100)
    parser.add_argument("--use-case", default="U")
    parser.add_argument("--seed", type=int, default=11)
    parser.add_argument("--jobs", default="1,2", help="comma-separated: each value is one pair of campaigns")
    parser.add_argument("--engines", default="direct,compose", help="comma-separated; the first is the reference")
    args = parser.parse_args()
    engines = args.engines.split(",")
    differences = 0
    print(f"{args.tests} tests of {args.use_case}, seed {args.seed}")
    print(f"{'jobs':>4}  {'engine':<10} {'wall s':>8} {'s/test':>7} {'ratio':>6}  passed  coverage (situations, phases)")
    for jobs in (int(j) for j in args.jobs.split(",")):
        with tempfile.TemporaryDirectory(prefix="bench-engines-") as tmp:
            runs = {e: campaign(args.use_case, args.tests, args.seed, e, jobs, Path(tmp) / e) for e in engines}
            tests = {e: verdicts(Path(tmp) / e) for e in engines}
        first = engines[0]
        for e in engines:
            s = runs[e]
            ratio = s["wall_seconds"] / runs[first]["wall_seconds"]
            cov = s["coverage"]
            print(f"{jobs:>4}  {e:<10} {s['wall_seconds']:>8.1f} {s['wall_seconds'] / s['tests']:>7.2f} {ratio:>6.2f}  "
                  f"{s['passed']:>3}/{s['tests']:<3} {cov['situations']}, {cov['phases']}")
            if e != first:
                unlike = [k for k in SAME if s[k] != runs[first][k]] + (["verdicts"] if tests[e] != tests[first] else [])
                if unlike:
                    differences += 1
                    print(f"      {e} differs from {first} in: {', '.join(unlike)}")
    print("the engines agree on every verdict and the coverage" if not differences else f"{differences} difference(s)")
    return 1 if differences else 0


if __name__ == "__main__":
    sys.exit(main())
