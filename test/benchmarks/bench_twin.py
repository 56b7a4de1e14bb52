"""Benchmark of the twin: the safety controller's decision latency and the real-time factor of a run.

    .venv/bin/python test/benchmarks/bench_twin.py [--runs 3]

Runs the default use case U (the shipped controller) with every node in its
own process and composed in one process, alternately, and prints:

* the real-time factor (sim time / wall time of the stepping) of each, median
  and range over the runs;
* the decision latency of the safety controller, event in to request out: from
  the moment the sensor node (the range classifier or the light barrier) had
  published the event to the moment the controller had published its
  requests, both taken on the machine's monotonic clock, over DDS between
  processes and in one process; p50 and p99 over every decision of every run;
* the controller's own decision time (inputs complete to requests published).

The paper's twin (C#/Unity, real time): under 1 ms on average, 40 ms at worst.
It is a benchmark, not a test: the machine is shared, so compare the ratios
of one run, not absolute figures across runs.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

from cobot_safety.run.summary import RunSummary


def run(compose: bool, folder: Path) -> tuple[RunSummary, dict[str, dict]]:
    summaries = folder / "nodes"
    args = [sys.executable, "-m", "cobot_safety.run_graph", "--json", "--bag", str(folder / "bag"),
            "--keep-summaries", str(summaries)] + (["--compose"] if compose else [])
    done = subprocess.run(args, capture_output=True, text=True, timeout=600)
    if done.returncode != 0:
        raise SystemExit(f"run_graph failed ({done.returncode}):\n{done.stderr[-3000:]}")
    summary = RunSummary.from_json(json.loads(done.stdout.splitlines()[-1]))
    nodes = {p.stem: json.loads(p.read_text()) for p in summaries.glob("*.json")}
    return summary, nodes


def latencies(nodes: dict[str, dict]) -> list[float]:
    """Event published by a sensor node, to the controller's requests published, per decision step."""
    ends = {}
    for sensor in ("range_classifier", "light_barrier"):
        changed = set(nodes[sensor].get("changed_steps", []))
        for step, _start, end in nodes[sensor]["timeline"]:
            if step in changed:
                ends.setdefault(step, end)
    return [1e3 * (t - ends[step]) for step, t in nodes["safety_controller"]["command_steps"] if step in ends]


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(q * (len(ordered) - 1))))]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    rtf: dict[bool, list[float]] = {False: [], True: []}
    latency: dict[bool, list[float]] = {False: [], True: []}
    decision: list[float] = []
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(args.runs):
            for compose in (False, True):
                summary, nodes = run(compose, Path(tmp) / f"{i}-{compose}")
                rtf[compose].append(summary.real_time_factor)
                latency[compose] += latencies(nodes)
                decision += [1e3 * s for s in nodes["safety_controller"]["decision_wall_s"]]
    print(f"default run (use case U, shipped controller), {args.runs} runs of each, alternating")
    for compose, name in ((False, "separate processes"), (True, "composed, one process")):
        values = rtf[compose]
        print(f"  real-time factor, {name:22s} median {statistics.median(values):6.1f}x  "
              f"(min {min(values):.1f}, max {max(values):.1f})")
    for compose, name in ((False, "over DDS, processes"), (True, "in one process")):
        values = latency[compose]
        print(f"  decision latency, {name:22s} p50 {percentile(values, 0.5):6.2f} ms  p99 {percentile(values, 0.99):6.2f} ms  "
              f"max {max(values):6.2f} ms  ({len(values)} decisions)")
    print(f"  the controller's own decision time          p50 {percentile(decision, 0.5):6.2f} ms  "
          f"p99 {percentile(decision, 0.99):6.2f} ms  mean {statistics.mean(decision):.2f} ms ({len(decision)} decisions)")
    print("  the paper's twin: under 1 ms on average, 40 ms at worst")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
