"""Benchmark: wall time of ``python -m cobot_safety.synthesis evaluate --all``.

Prints its figures; it asserts nothing (these machines are shared and noisy).
For a ratio measured side by side in the same run, it also times the naive
way, one Storm build per configuration (what a PRISM run over the decision
constants does), and compares both against the 29 s that PRISM 4.8.1 took for
the same 37 configurations on this machine (figure from the issue).

    .venv/bin/python test/benchmarks/bench_evaluate_all.py [--repeat 3]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
PRISM_SECONDS = 29.0


def time_cli(setting: str, *extra: str) -> float:
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "cobot_safety.synthesis", "evaluate", "--all", "--json", "--setting", setting, *extra],
                   cwd=REPO, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def time_one_build_per_configuration(setting: str) -> float:
    from cobot_safety.model.cell import load_cell
    from cobot_safety.synthesis.generation.design_space import all_configurations
    from cobot_safety.synthesis.storm.evaluate import Evaluator

    cell = load_cell(REPO / "config" / "workcell" / "risk-model.yaml")
    evaluator = Evaluator(cell, setting)
    start = time.perf_counter()
    for config in all_configurations(cell):
        evaluator.evaluate([config])
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    print(f"evaluate --all, 37 configurations, {args.repeat} runs each (wall time, whole command incl. interpreter start)")
    for setting in ("mdp", "dtmc"):
        cli, single = [], []
        for _ in range(args.repeat):  # interleaved, so both see the same machine
            cli.append(time_cli(setting))
            single.append(time_cli(setting, "--jobs", "1"))
        naive = time_one_build_per_configuration(setting)
        best, median = min(cli), statistics.median(cli)
        print(f"  {setting:4s}: evaluate --all  best {best:6.2f} s  median {median:6.2f} s  "
              f"(--jobs 1: median {statistics.median(single):6.2f} s) "
              f"| one build per configuration (in-process) {naive:6.2f} s  -> {naive / median:4.1f}x slower")
        print(f"        vs PRISM 4.8.1 ({PRISM_SECONDS:.0f} s): {PRISM_SECONDS / median:4.1f}x faster (median), "
              f"{PRISM_SECONDS / best:4.1f}x (best)")


if __name__ == "__main__":
    main()
