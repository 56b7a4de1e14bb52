"""Benchmark of a test campaign: the wall time per test, and how it splits.

    .venv/bin/python test/benchmarks/bench_campaign.py [--tests 20] [--use-case U] [--separate]

Runs one campaign (composed runs by default, two at a time) into a temporary
folder and prints, per test on average:

* the test's wall time: its run_graph run in a warm worker from start to
  end, and reading its bag back for coverage and the timeline;
* start-up: the nodes, DDS discovery, the matching of the lockstep protocol,
  and the shutdown (the wall time less the two below; the worker's imports
  are paid once, by its first test);
* simulation: the lockstep stepping of the run (sim time over the real-time factor);
* verification: the runtime properties on the bag;

and the campaign's own wall time, with the report (coverage against Storm's
reachable states, a timeline PNG per test).  With --separate every node of a
test has its own process.  It is a benchmark, not a test: the machine is
shared, compare ratios of one run.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tests", type=int, default=20)
    parser.add_argument("--use-case", default="U")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--separate", action="store_true", help="every node in its own process")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench-campaign-") as tmp:
        out = Path(tmp) / "c"
        command = [sys.executable, "-m", "cobot_safety.campaign", "--use-case", args.use_case, "--tests", str(args.tests),
                   "--seed", str(args.seed), "--out", str(out), "--jobs", "2", "--json"]
        if not args.separate:
            command.append("--compose")
        started = time.perf_counter()
        done = subprocess.run(command, capture_output=True, text=True, timeout=7200)
        wall = time.perf_counter() - started
        if done.returncode == 2:
            raise SystemExit(done.stderr)
        summary = json.loads(done.stdout.splitlines()[-1])
        results = [json.loads(p.read_text()) for p in sorted((out / "tests").glob("*/result.json"))]
        test = [r["seconds"]["test"] for r in results]
        run = [r["seconds"].get("run") or 0.0 for r in results]
        verify = [r["seconds"].get("verify") or 0.0 for r in results]
        startup = [t - r - v for t, r, v in zip(test, run, verify, strict=True)]
        sim = [(r.get("summary") or {}).get("sim_seconds") or 0.0 for r in results]
        mode = "separate processes" if args.separate else "composed"
        print(f"{args.tests} tests of {args.use_case} ({mode}, 2 at a time): {summary['passed']} passed; "
              f"campaign wall {wall:.1f} s ({wall / args.tests:.2f} s per test)")
        print(f"per test, mean (min-max): wall {statistics.mean(test):.2f} s ({min(test):.2f}-{max(test):.2f}); "
              f"start-up and shutdown {statistics.mean(startup):.2f} s; simulation {statistics.mean(run):.2f} s "
              f"({statistics.mean(sim):.1f} s sim); verification {1e3 * statistics.mean(verify):.0f} ms")
        share = {k: 100 * statistics.mean(v) / statistics.mean(test) for k, v in
                 (("start-up", startup), ("simulation", run), ("verification", verify))}
        print("share of a test's wall time: " + ", ".join(f"{k} {v:.0f} %" for k, v in share.items()))
        print(f"coverage: situations {summary['coverage']['situations']}, phases {summary['coverage']['phases']}")


if __name__ == "__main__":
    main()
