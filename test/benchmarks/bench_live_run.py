"""Benchmark of the live deployment: the whole use case U live, in real time, as a real cell runs it.

    .venv/bin/python test/benchmarks/bench_live_run.py [--seeds 1] [--modes separate,compose]

Runs ``run_graph --live --verify`` of U (every node in its own process, and
composed in one), then the lockstep run of the same seed for comparison, and
prints for each: whether the cycle completed and when, the factors activated,
mitigated and resumed, accidents, messages recorded and lost, the verifier's
verdict, and the wall time.  A live run takes the cycle's time in wall time
(about 41 s for U), so this is a benchmark, not a test; the tests run short
live scenarios (test/integration/test_live.py).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from cobot_safety.run.summary import RunSummary


def run(mode: str, seed: int, folder: Path, logs: Path | None) -> tuple[int, RunSummary | None, float]:
    args = [sys.executable, "-m", "cobot_safety.run_graph", "--json", "--verify", "--seed", str(seed),
            "--bag", str(folder / f"{mode}-{seed}")]
    args += {"separate": ["--live"], "compose": ["--live", "--compose"], "lockstep": ["--compose"]}[mode]
    began = time.monotonic()
    done = subprocess.run(args, capture_output=True, text=True, timeout=900)
    wall = time.monotonic() - began
    if logs is not None and done.returncode != 0:
        logs.mkdir(parents=True, exist_ok=True)
        (logs / f"{mode}-{seed}.log").write_text(done.stderr)
        print(f"{mode} seed {seed}: exit {done.returncode}, its log in {logs / f'{mode}-{seed}.log'}", file=sys.stderr)
    lines = [line for line in done.stdout.splitlines() if line.startswith("{")]
    if not lines:
        print(f"{mode} seed {seed}: run_graph exit {done.returncode}, no summary:\n{done.stderr[-3000:]}", file=sys.stderr)
        return done.returncode, None, wall
    return done.returncode, RunSummary.from_json(json.loads(lines[-1])), wall


def row(mode: str, seed: int, code: int, s: RunSummary | None, wall: float) -> str:
    if s is None:
        return f"{mode:9} {seed:4}  exit {code}: no summary"
    d = s.to_json()
    factors = " ".join(f"{k}:{v['activated']}/{v['mitigated']}/{v['resumed']}" for k, v in sorted(d["factors"].items()))
    cycle = f"{d['cycle_time']:.2f}" if d.get("cycle_time") is not None else "-"
    verdict = d.get("verification", {}).get("verdict", "-") if isinstance(d.get("verification"), dict) else "-"
    recorded = sum(d["recorded"].values())
    return (f"{mode:9} {seed:4}  exit {code}  cycle {str(d['cycle_completed']):5} at {cycle:>6} s  {factors}  "
            f"accidents {len(d['accidents'])}  messages {recorded:5} lost {sum(d['lost'].values())}  verify {verdict}  "
            f"wall {wall:5.1f} s")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", default="1", help="comma-separated seeds")
    parser.add_argument("--modes", default="separate,compose,lockstep")
    parser.add_argument("--logs", type=Path, default=None, help="keep the log of every failed run in this folder")
    args = parser.parse_args()
    print("mode      seed  exit  cycle  factors (activated/mitigated/resumed)  accidents  messages  verify  wall")
    with tempfile.TemporaryDirectory(prefix="bench-live-") as tmp:
        for seed in (int(x) for x in args.seeds.split(",")):
            for mode in args.modes.split(","):
                print(row(mode, seed, *run(mode, seed, Path(tmp), args.logs)), flush=True)


if __name__ == "__main__":
    main()
