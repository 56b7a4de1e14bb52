"""Acceptance of the direct engine: its bags equal the DDS hosts', case by case, and how much faster it is.

    .venv/bin/python test/benchmarks/bench_engines.py [--seeds 1-10] [--cases U,MU,none,always-stop,kill-controller,kill-scanner]
        [--separate-seeds 1,2] [--keep DIR]

For every case and seed it runs ``run_graph --engine direct`` and
``--engine compose`` (alternating which goes first), and for the seeds of
``--separate-seeds`` also ``--engine processes``, and compares each DDS bag
with the direct one message for message (twin_run.canonical_stream: topic,
log time, content) and the summaries' sim figures (twin_run.SIM_FIGURES).
It prints a table (case, seed, messages, equal?, wall direct, wall compose,
ratio, and the same for CPU time; and the separate run where there is
one) and exits 1 on any difference.  A wall time is the whole run_graph child, start-up, run,
summary and (for U and MU) verification, as a campaign's test pays it.

It is a benchmark, not a test: the machine is shared, so compare the ratios
of one run, not absolute figures across runs.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "integration"))
from twin_run import SIM_FIGURES, canonical_stream, run_graph  # noqa: E402

CASES: dict[str, tuple[str, ...]] = {
    "U": ("--scenario", "U", "--verify"),
    "MU": ("--scenario", "MU", "--verify"),
    "none": ("--controller", "none"),
    "always-stop": ("--controller", "always-stop"),
    "kill-controller": ("--fault", "kill:safety_controller@8", "--sim-limit", "40"),
    "kill-scanner": ("--fault", "kill:laser_scanner@8", "--sim-limit", "40"),
}
RUN_TIMEOUT_S = 900.0


def seeds(text: str) -> list[int]:
    """'1-10' or '1,3,5'."""
    if "-" in text:
        low, high = text.split("-")
        return list(range(int(low), int(high) + 1))
    return [int(s) for s in text.split(",") if s]


@dataclass(frozen=True)
class Cost:
    wall: float  # seconds of the run_graph child, start to end
    cpu: float  # its user + system CPU seconds (every thread): on a loaded machine the fairer figure


def run(engine: str, args: tuple[str, ...], seed: int, bag: Path) -> tuple[dict, Cost]:
    before, started = _children_cpu(), time.monotonic()
    done, summary = run_graph("--engine", engine, "--seed", str(seed), "--bag", str(bag), *args, env=dict(os.environ),
                              timeout=RUN_TIMEOUT_S)
    cost = Cost(time.monotonic() - started, _children_cpu() - before)
    if summary is None:
        raise SystemExit(f"{engine} {args} seed {seed}: no summary (exit {done.returncode}):\n{done.stderr[-3000:]}")
    return summary, cost


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def differences(direct: dict, other: dict, direct_bag: Path, other_bag: Path) -> list[str]:
    out = [k for k in SIM_FIGURES if direct.get(k) != other.get(k)]
    if not other_bag.is_dir():  # the run ended without its bag: say why rather than fail on reading it
        return [*out, f"no bag (ok {other.get('ok')}, {other.get('reason')}; lost {other.get('lost')}; died {other.get('died')})"]
    if canonical_stream(direct_bag) != canonical_stream(other_bag):
        out.append("stream")
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", default="1-10")
    parser.add_argument("--cases", default=",".join(CASES))
    parser.add_argument("--separate-seeds", default="1", help="seeds also run in separate processes ('' for none)")
    parser.add_argument("--keep", type=Path, default=None, metavar="DIR", help="keep the bags of a case that differs here")
    args = parser.parse_args()
    unknown = [c for c in args.cases.split(",") if c not in CASES]
    if unknown:
        parser.error(f"--cases: expected some of {', '.join(CASES)}, found {', '.join(unknown)}")
    separate = set(seeds(args.separate_seeds)) if args.separate_seeds else set()
    failures = 0
    ratios: list[float] = []
    cpu_ratios: list[float] = []
    print(f"{'case':16s} {'seed':>4s} {'messages':>8s} {'equal?':>6s} {'wall direct':>11s} {'wall compose':>12s} "
          f"{'ratio':>6s} {'cpu direct':>10s} {'cpu compose':>11s} {'ratio':>6s} {'wall processes':>14s} {'equal?':>6s}",
          flush=True)
    with tempfile.TemporaryDirectory(prefix="bench-engines-") as tmp:
        for case in args.cases.split(","):
            for seed in seeds(args.seeds):
                folder = Path(tmp) / f"{case}-{seed}"
                order = ("direct", "compose") if seed % 2 else ("compose", "direct")
                results = {engine: run(engine, CASES[case], seed, folder / engine) for engine in order}
                (direct, d), (composed, c) = results["direct"], results["compose"]
                diff = differences(direct, composed, folder / "direct", folder / "compose")
                line = (f"{case:16s} {seed:4d} {sum(direct['recorded'].values()):8d} {'yes' if not diff else 'NO':>6s} "
                        f"{d.wall:11.1f} {c.wall:12.1f} {c.wall / d.wall:6.2f} {d.cpu:10.1f} {c.cpu:11.1f} "
                        f"{c.cpu / d.cpu:6.2f}")
                ratios.append(c.wall / d.wall)
                cpu_ratios.append(c.cpu / d.cpu)
                if seed in separate:
                    processes, p = run("processes", CASES[case], seed, folder / "processes")
                    diff_p = differences(direct, processes, folder / "direct", folder / "processes")
                    line += f" {p.wall:14.1f} {'yes' if not diff_p else 'NO':>6s}"
                    diff += [f"processes: {d}" for d in diff_p]
                print(line + (f"   differs: {', '.join(diff)}" if diff else ""), flush=True)
                failures += bool(diff)
                if diff and args.keep is not None:
                    shutil.copytree(folder, args.keep / folder.name, dirs_exist_ok=True)
                shutil.rmtree(folder, ignore_errors=True)
    print(f"{len(ratios)} cases, {failures} differ; compose / direct: wall time median {statistics.median(ratios):.2f}x "
          f"({min(ratios):.2f} to {max(ratios):.2f}), CPU time median {statistics.median(cpu_ratios):.2f}x "
          f"({min(cpu_ratios):.2f} to {max(cpu_ratios):.2f})")
    return 1 if failures else 0


if __name__ == "__main__":
    raise SystemExit(main())
