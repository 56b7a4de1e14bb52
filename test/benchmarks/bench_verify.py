"""Benchmark of offline trace verification: 100 bags of default U runs, verified with --jobs 2.

    .venv/bin/python test/benchmarks/bench_verify.py [--bags N] [--folder DIR]

Records N bags of use case U with the shipped controller (composed runs,
seeds 1..N, two at a time) into DIR (kept, and reused when it already holds
them), then times the whole command ``python -m cobot_safety.verify --json
--jobs 2`` over all of them, and ``--jobs 1`` in the same run for the ratio.
It prints the verdicts, the change points per bag and the time per bag.

For scale it also checks one property of the first bag on a dense
resampling at the twin's step, the way the field notes warn against: mtl's
cost grows with the square of the samples, and the change points are what
keep a bag to a fraction of a second.

Target (issue 7): 100 bags in at most 60 s with --jobs 2 on this 2-core
machine.  It is a benchmark, not a test: the machine is shared.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path


def record(folder: Path, seed: int) -> Path:
    bag = folder / f"U-seed{seed}"
    if not (bag / "metadata.yaml").exists():
        done = subprocess.run([sys.executable, "-m", "cobot_safety.run_graph", "--compose", "--seed", str(seed),
                               "--bag", str(bag), "--json"], capture_output=True, text=True, timeout=600)
        if done.returncode != 0:
            raise SystemExit(f"run_graph --seed {seed} failed ({done.returncode}):\n{done.stderr[-3000:]}")
    return bag


def verify(bags: list[Path], jobs: int) -> tuple[float, list[dict]]:
    started = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "cobot_safety.verify", "--json", "--jobs", str(jobs),
                           *map(str, bags)], capture_output=True, text=True, timeout=3600)
    wall = time.perf_counter() - started
    if done.returncode == 2:
        raise SystemExit(f"verify refused its input:\n{done.stderr}")
    return wall, [json.loads(line) for line in done.stdout.splitlines()]


def dense(bag: Path, name: str, step: float) -> tuple[int, float, int, float]:
    """One property on change points and on samples every ``step``: (points, seconds, samples, seconds)."""
    from cobot_safety.verify.check import DT
    from cobot_safety.verify.run import load, shipped_plan
    from cobot_safety.verify.signals import atoms

    s = shipped_plan()
    prop = next(p for p in s.properties.properties if p.name == name)
    trace, signals = load(bag, s)
    data = {n: signals.get(n) for n in atoms(prop.formula)}
    started = time.perf_counter()
    sparse_verdict = prop.formula(data, time=False, quantitative=False, dt=DT)
    sparse = time.perf_counter() - started
    grid = [i * step for i in range(int(trace.end / step) + 1)]

    def held(points: list[tuple[float, bool]], t: float) -> bool:
        return [v for pt, v in points if pt <= t + 1e-12][-1]

    sampled = {n: [(t, held(points, t)) for t in grid] for n, points in data.items()}
    started = time.perf_counter()
    dense_verdict = prop.formula(sampled, time=False, quantitative=False, dt=DT)
    dense_s = time.perf_counter() - started
    assert sparse_verdict == dense_verdict, (name, sparse_verdict, dense_verdict)
    return sum(len(p) for p in data.values()), sparse, len(grid) * len(data), dense_s


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bags", type=int, default=100)
    parser.add_argument("--folder", type=Path, default=None, help="where the bags are kept (default: a temporary folder)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench-verify-") as tmp:
        folder = args.folder or Path(tmp)
        folder.mkdir(parents=True, exist_ok=True)
        started = time.perf_counter()
        with ThreadPoolExecutor(max_workers=2) as pool:
            bags = list(pool.map(lambda seed: record(folder, seed), range(1, args.bags + 1)))
        print(f"{len(bags)} bags of use case U (seeds 1..{args.bags}) in {folder}: {time.perf_counter() - started:.0f} s")
        wall2, results = verify(bags, 2)
        wall1, serial = verify(bags, 1)
        assert [r["verdict"] for r in results] == [r["verdict"] for r in serial]
        verdicts = {v: sum(r["verdict"] == v for r in results) for v in ("PASS", "FAIL", "INCONCLUSIVE")}
        points = [r["change_points"] for r in results]
        per_bag = [r["seconds"] for r in results]
        print(f"verdicts: {verdicts}")
        for r in results:
            if r["verdict"] != "PASS":
                bad = [f"{p['name']} {p['verdict']} {p['first_violation'] or p.get('open_since')}"
                       for p in r["properties"] if p["verdict"] != "PASS"]
                print(f"  {r['bag']}: {'; '.join(bad)}")
        print(f"properties per bag: {len(results[0]['properties'])}, signals per bag: {results[0]['signals']}")
        print(f"change points per bag: median {statistics.median(points):.0f}, min {min(points)}, max {max(points)}")
        print(f"time per bag (in the worker, read + decide): median {1e3 * statistics.median(per_bag):.0f} ms, "
              f"max {1e3 * max(per_bag):.0f} ms")
        print(f"whole command, {len(bags)} bags: --jobs 2 {wall2:.1f} s ({1e3 * wall2 / len(bags):.0f} ms per bag), "
              f"--jobs 1 {wall1:.1f} s; ratio {wall1 / wall2:.2f}; target <= 60 s with --jobs 2")
        sparse_n, sparse_s, dense_n, dense_s = dense(bags[0], "hrw_detected", 0.1)
        print(f"one property (hrw_detected) on {bags[0].name}: {sparse_n} change points {1e3 * sparse_s:.0f} ms; "
              f"dense every 0.1 s, {dense_n} samples, {dense_s:.1f} s (same verdict); ratio {dense_s / sparse_s:.0f}x")


if __name__ == "__main__":
    main()
