"""Benchmark: the whole of Table 4 (``cobot_safety.synthesis.study.scale``), timed per increment.

    .venv/bin/python test/benchmarks/bench_scale.py [--source project|reference] [--reference DIR]

For every increment, prints the time of the generation, of Storm's parse and
build, of the model's figures and of the three optimisation queries (each:
the Pareto curve, the policy and its figures), and the total, next to PRISM
4.8.1's 38.7 s for query (a) alone on increment 07 (measured on the
reference file, the reference's README).  The whole table is expected to take
less than that.  Default source: the project's increments if the module
exists, else the reference.  It is a benchmark, not a test: the machine is
shared, so compare ratios of one run.
"""

from __future__ import annotations

import argparse
import sys
import time

from cobot_safety.synthesis.study import scale

PRISM_07_A = 38.7  # s, PRISM 4.8.1, query (a) on increment 07


def main() -> int:
    args = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    args.add_argument("--source", choices=tuple(scale.SOURCES))
    args.add_argument("--reference")
    opts = args.parse_args()
    name = opts.source
    if name is None:
        try:
            scale.project_source()
            name = "project"
        except scale.SourceUnavailable:
            name = "reference"
    source = scale.source_named(name, opts.reference)
    print(f"source: {source.name} ({source.note})")
    print(f"{'inc':>3} {'states':>7} {'gen [s]':>8} {'build':>7} {'figures':>7} {'(a)':>7} {'(b)':>7} {'(c)':>7} {'row':>7}")
    started = time.perf_counter()
    for number in source.numbers:
        row = scale.measure(source, number)
        q = {r.query: r.seconds for r in row.queries}
        print(f"{number:3d} {row.figures.states:7d} {row.generation_seconds:8.3f} {row.build_seconds:7.2f} "
              f"{row.figures_seconds:7.2f} {q['a']:7.2f} {q['b']:7.2f} {q['c']:7.2f} {row.seconds:7.2f}", flush=True)
    total = time.perf_counter() - started
    verdict = "faster" if total < PRISM_07_A else "NOT faster"
    print(f"all seven increments, three queries each: {total:.1f} s; PRISM 4.8.1: {PRISM_07_A} s for query (a) on "
          f"07 alone; the whole table is {verdict} ({total / PRISM_07_A:.2f} of it)")
    return 0 if total < PRISM_07_A else 1


if __name__ == "__main__":
    sys.exit(main())
