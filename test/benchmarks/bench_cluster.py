"""Benchmark of a campaign on Dask: the local pool against `--cluster local:2`, same seed, same machine.

    .venv/bin/python test/benchmarks/bench_cluster.py [--tests 10] [--engine compose] [--seed 1]
    .venv/bin/python test/benchmarks/bench_cluster.py --engine direct --tests 1000 --cluster-only

Runs the same campaign twice into a temporary folder, with ``--jobs 2`` warm
local workers and on an embedded Dask cluster of two worker processes, and
prints each one's wall time, its tests per minute, whether every test passed,
and whether the two agree on the verdicts, the failures and the coverage
(they must: the workers differ, the tests do not).  ``--cluster-only`` runs
the cluster alone (the acceptance run of 1,000 tests: all pass, full
coverage, its wall time).  It is a benchmark, not a test: the machine is
shared, compare ratios of one run.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

SAME = ("tests", "passed", "failed_tests", "failed", "coverage")


def engine_options(engine: str) -> list[str]:
    """The campaign's options for an engine: composed and separate processes are the options of today."""
    return {"compose": ["--compose"], "processes": []}.get(engine, ["--engine", engine])


def run(label: str, command: list[str]) -> dict[str, Any]:
    started = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, timeout=6 * 3600)
    wall = time.perf_counter() - started
    if done.returncode == 2 or not done.stdout.strip():
        raise SystemExit(f"{label}: {done.stderr[-3000:]}")
    summary = json.loads(done.stdout.strip().splitlines()[-1])
    tests = summary["tests"]
    situations, phases = summary["coverage"]["situations"], summary["coverage"]["phases"]
    print(f"{label}: {tests} tests, {summary['passed']} passed, retried {summary['retried'] or 'none'}; "
          f"wall {wall:.1f} s ({60 * tests / wall:.1f} tests per minute); situations {situations[0]}/{situations[1]}, "
          f"phases {phases[0]}/{phases[1]}; mean per test {summary['seconds']['test']:.2f} s", flush=True)
    return {"wall": wall, "summary": summary}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tests", type=int, default=10)
    parser.add_argument("--use-case", default="U")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--engine", default="compose", help="compose, processes or direct")
    parser.add_argument("--workers", type=int, default=2, help="local pool jobs and Dask workers")
    parser.add_argument("--cluster-only", action="store_true", help="only the Dask cluster (the 1,000-test run)")
    parser.add_argument("--keep", type=Path, default=None,
                        help="write the campaigns under this new folder and keep them (default: a temporary one)")
    args = parser.parse_args()
    if args.keep is not None and args.keep.exists():
        raise SystemExit(f"--keep: expected a folder that does not exist yet, found {args.keep}")
    with tempfile.TemporaryDirectory(prefix="bench-cluster-") as scratch:
        tmp = str(args.keep) if args.keep is not None else scratch
        base = [sys.executable, "-m", "cobot_safety.campaign", "--use-case", args.use_case, "--tests", str(args.tests),
                "--seed", str(args.seed), *engine_options(args.engine), "--json"]
        print(f"{args.tests} tests of {args.use_case}, seed {args.seed}, engine {args.engine}, "
              f"{args.workers} workers", flush=True)
        pool = None
        if not args.cluster_only:
            pool = run(f"local pool (--jobs {args.workers})",
                       [*base, "--jobs", str(args.workers), "--out", str(Path(tmp) / "pool")])
        cluster = run(f"Dask (--cluster local:{args.workers})",
                      [*base, "--cluster", f"local:{args.workers}", "--out", str(Path(tmp) / "cluster")])
        s = cluster["summary"]
        full = s["coverage"]["situations"][0] == s["coverage"]["situations"][1] and \
            s["coverage"]["phases"][0] == s["coverage"]["phases"][1]
        print(f"cluster: all passed {s['passed'] == s['tests']}, full coverage {full}")
        for f in s["failed"]:  # each failed test's properties, or the run's error
            print(f"  failed: test {f['test']}: {f['property']} {f['verdict']} at {f['time']}: {f['situation']}")
        if pool is not None:
            same = {k: pool["summary"][k] for k in SAME} == {k: s[k] for k in SAME}
            print(f"the same verdicts, failures and coverage: {same}; "
                  f"cluster wall / pool wall {cluster['wall'] / pool['wall']:.2f}")


if __name__ == "__main__":
    main()
