"""Benchmark: how much faster than compose the direct engine could be at most, on this machine.

    .venv/bin/python test/benchmarks/bench_direct_floor.py [--tests 5] [--seed 2] [--use-case U]

Runs ``--tests`` runs of the use case with ``--verify`` in this one warm process
(as a campaign worker does, after one warm-up run per engine), first composed,
then direct, and prints each engine's wall seconds a test.  During the direct
runs it times, per test, the work that no host can take away:

- pybullet's calls (the laser's ray casts, the contact and distance queries,
  the poses set on the scene): every engine steps the same twin;
- rclpy's CDR serialisation and deserialisation: the direct engine passes the
  messages serialised, so that its bags equal the DDS engines'.

Everything else (the nodes' and the hosts' Python, the bag's writing, the
verification) is counted as the rest.  The bound it prints is compose's wall
time over that floor: the compose / direct ratio of a direct engine whose own
Python cost nothing.  It is a benchmark, not a test; compare the figures of
one run.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from collections import defaultdict
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pybullet
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy

from cobot_safety import run_graph
from cobot_safety.campaign.runner import timeline, trace_of
from cobot_safety.campaign.worker import warm_cell

SPENT: dict[str, float] = defaultdict(float)
CDR = ("rclpy_serialize", "rclpy_deserialize")


def _timed(kind: str, call: Callable[..., Any]) -> Callable[..., Any]:
    def timed(*args: Any, **kwargs: Any) -> Any:
        started = time.perf_counter()
        try:
            return call(*args, **kwargs)
        finally:
            SPENT[kind] += time.perf_counter() - started
    return timed


def count_the_floor() -> None:
    """Every pybullet function and rclpy's CDR calls, timed (they are looked up at each call)."""
    for name in dir(pybullet):
        value = getattr(pybullet, name)
        if callable(value) and not name.startswith("_") and not isinstance(value, type):
            setattr(pybullet, name, _timed("pybullet", value))
    for name in CDR:
        setattr(_rclpy, name, _timed("cdr", getattr(_rclpy, name)))


def one_test(engine: str, use_case: str, seed: int, folder: Path) -> float:
    """One campaign test's work in this process: the run with --verify, then the bag read back."""
    bag = folder / f"{engine}-{seed}"
    argv = ["--json", "--verify", "--scenario", use_case, "--seed", str(seed), "--bag", str(bag), "--engine", engine]
    started = time.perf_counter()
    code, summary, _ = run_graph.execute(run_graph.parser().parse_args(argv), argv)
    if code != 0 or summary is None:
        raise SystemExit(f"{engine}, seed {seed}: the run exited {code}")
    timeline(trace_of(bag), warm_cell())
    return time.perf_counter() - started


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tests", type=int, default=5)
    parser.add_argument("--seed", type=int, default=2, help="the first test's seed; the warm-up run takes seed - 1")
    parser.add_argument("--use-case", default="U")
    args = parser.parse_args()
    warm_cell()
    seeds = range(args.seed, args.seed + args.tests)
    wall: dict[str, float] = {}
    with tempfile.TemporaryDirectory(prefix="bench-floor-") as tmp:
        for engine in ("compose", "direct"):
            if engine == "direct":
                count_the_floor()
            one_test(engine, args.use_case, args.seed - 1, Path(tmp))  # warm-up: imports, first scene, caches
            SPENT.clear()
            wall[engine] = sum(one_test(engine, args.use_case, s, Path(tmp)) for s in seeds) / args.tests
    floor = {kind: SPENT[kind] / args.tests for kind in ("pybullet", "cdr")}
    rest = wall["direct"] - sum(floor.values())
    print(f"{args.tests} tests of {args.use_case}, seeds {seeds.start}-{seeds.stop - 1}, one warm process")
    print(f"compose: {wall['compose']:.3f} s a test")
    print(f"direct:  {wall['direct']:.3f} s a test (compose / direct {wall['compose'] / wall['direct']:.2f})")
    for kind, seconds in floor.items():
        print(f"  {kind:<9} {seconds:.3f} s ({seconds / wall['direct']:.0%})")
    print(f"  the rest  {rest:.3f} s ({rest / wall['direct']:.0%}): the nodes' and hosts' Python, the bag, the verification")
    print(f"bound: compose / (pybullet + cdr) = {wall['compose'] / sum(floor.values()):.2f}, "
          "the ratio of a direct engine whose own Python cost nothing")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
