"""Benchmark: the three engines against their targets, from one run on this machine.

    .venv/bin/python test/benchmarks/bench_engine_targets.py [--tests 3] [--seed 2] [--use-case U] [--campaign 1000]

Runs the same ``--tests`` tests of the use case with ``--verify`` in this one
warm process (as a campaign worker does, each engine after one warm-up run),
with separate processes (the default engine), composed and direct, and prints
each engine's wall seconds a test, the ratios processes / direct (target at
least 5) and compose / direct (target at least 1.5), and beside them the floor:
the pybullet and CDR seconds a direct test cannot lose, timed during the direct
runs as bench_direct_floor.py times them.  It checks that the three engines
gave every test the same verdicts (the verification, property by property) and
exits 1 if not.  ``--campaign N`` then runs the volume target too: a campaign of N
tests of the use case (seed 1) with ``--engine direct --cluster local:2``, its whole
wall time against at most 600 s for 1,000 (10 minutes; about 10 minutes to run,
so off by default).  It is a benchmark, not a test: it prints the figures and asserts
no wall time; the machine is shared, so compare the ratios of one run.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from bench_cluster import run as run_campaign
from bench_direct_floor import SPENT, count_the_floor

from cobot_safety import run_graph
from cobot_safety.campaign.runner import timeline, trace_of
from cobot_safety.campaign.worker import warm_cell

ENGINES = ("processes", "compose", "direct")  # direct last: the floor's timing wraps pybullet and rclpy for good
TARGETS = {"processes": 5.0, "compose": 1.5}  # engine / direct, at least
CAMPAIGN_TARGET_S = 600.0  # 1,000 tests of U, --engine direct --cluster local:2, at most


def one_test(engine: str, use_case: str, seed: int, folder: Path) -> tuple[float, Any]:
    """A campaign test's work in this process (the run with --verify, then the bag read back): its
    wall seconds and its verdicts (overall and per property; None for a run without a summary)."""
    bag = folder / f"{engine}-{seed}"
    argv = ["--json", "--verify", "--scenario", use_case, "--seed", str(seed), "--bag", str(bag), "--engine", engine]
    started = time.perf_counter()
    code, summary, _ = run_graph.execute(run_graph.parser().parse_args(argv), argv)
    if summary is None:
        raise SystemExit(f"{engine}, seed {seed}: the run exited {code} without a summary")
    timeline(trace_of(bag), warm_cell())
    verification = summary.verification or {}
    verdicts = (verification.get("verdict"), [(p.get("name"), p.get("verdict")) for p in verification.get("properties", [])])
    return time.perf_counter() - started, verdicts


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tests", type=int, default=3)
    parser.add_argument("--seed", type=int, default=2, help="the first test's seed; the warm-up runs take seed - 1")
    parser.add_argument("--use-case", default="U")
    parser.add_argument("--campaign", type=int, default=0, metavar="N",
                        help="then a campaign of N tests on --cluster local:2 against the 10-minute target (1000)")
    args = parser.parse_args()
    warm_cell()
    seeds = range(args.seed, args.seed + args.tests)
    wall: dict[str, float] = {}
    verdicts: dict[str, list[Any]] = {}
    with tempfile.TemporaryDirectory(prefix="bench-targets-") as tmp:
        for engine in ENGINES:
            if engine == "direct":
                count_the_floor()
            one_test(engine, args.use_case, args.seed - 1, Path(tmp))  # warm-up: imports, first scene, caches
            SPENT.clear()
            runs = [one_test(engine, args.use_case, s, Path(tmp)) for s in seeds]
            wall[engine] = sum(seconds for seconds, _ in runs) / args.tests
            verdicts[engine] = [v for _, v in runs]
            print(f"{engine}: {wall[engine]:.3f} s a test", flush=True)
    floor = {kind: SPENT[kind] / args.tests for kind in ("pybullet", "cdr")}
    direct = wall["direct"]
    print(f"{args.tests} tests of {args.use_case} with --verify, seeds {seeds.start}-{seeds.stop - 1}, one warm process")
    print(f"{'engine':10s} {'s a test':>9s} {'/ direct':>9s} {'target':>7s}")
    for engine in ENGINES:
        target = TARGETS.get(engine)
        print(f"{engine:10s} {wall[engine]:9.3f} {wall[engine] / direct:9.2f} "
              + (f"{'>= ' + format(target, 'g'):>7s} {'met' if wall[engine] / direct >= target else 'NOT met'}"
                 if target else f"{'':>7s}"))
    print(f"floor of a direct test: pybullet {floor['pybullet']:.3f} s + CDR {floor['cdr']:.3f} s = "
          f"{sum(floor.values()):.3f} s ({sum(floor.values()) / direct:.0%} of it); the rest "
          f"{direct - sum(floor.values()):.3f} s")
    same = all(verdicts[e] == verdicts["direct"] for e in ENGINES)
    for i, seed in enumerate(seeds):
        line = ", ".join(f"{e} {verdicts[e][i][0]}" for e in ENGINES)
        print(f"  seed {seed}: {line}" + ("" if all(verdicts[e][i] == verdicts["direct"][i] for e in ENGINES)
                                           else "   DIFFER (per property)"))
    print(f"the same verdicts from every engine: {same}")
    if args.campaign:
        with tempfile.TemporaryDirectory(prefix="bench-targets-campaign-") as tmp:
            done = run_campaign("campaign", [sys.executable, "-m", "cobot_safety.campaign", "--use-case", args.use_case,
                                             "--tests", str(args.campaign), "--seed", "1", "--engine", "direct",
                                             "--json", "--cluster", "local:2", "--out", str(Path(tmp) / "c")])
        budget = CAMPAIGN_TARGET_S * args.campaign / 1000
        print(f"{args.campaign} tests on local:2: {done['wall']:.1f} s, target at most {budget:.0f} s: "
              + ("met" if done["wall"] <= budget else "NOT met"))
    return 0 if same else 1


if __name__ == "__main__":
    raise SystemExit(main())
