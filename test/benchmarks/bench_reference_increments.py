"""Benchmark: Storm on the Table 4 models the paper's author generated with YAP 0.7.1.

    .venv/bin/python test/benchmarks/bench_reference_increments.py [01 02 ... 07]

For each increment of ../shared/reference/hrc-increments/generated, prints
the time to parse and build, the model's figures (states, transitions, |Xi|,
mishap freedom over Xi, finishing), and for the three optimisation queries
(a)-(c) the Pareto curve, the lexicographic policy's figures and the time.
PRISM 4.8.1 needed 38.7 s for query (a) on increment 07 on this machine (the
reference's README).  This is the right-hand side of the oracle the
project's own increments are to match; it is a benchmark, not a test.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from cobot_safety.synthesis.storm import mdp as storm_mdp

REFERENCE = Path(__file__).resolve().parents[2].parent / "shared" / "reference" / "hrc-increments" / "generated"


def spread(s: storm_mdp.Spread | None) -> str:
    return "-" if s is None else f"[{s.min:.4f}, {s.mean:.4f}, {s.max:.4f}]"


def main() -> None:
    if not REFERENCE.is_dir():
        raise SystemExit(f"the reference models are not at {REFERENCE}")
    increments = sys.argv[1:] or [f"{k:02d}" for k in range(1, 8)]
    total = time.perf_counter()
    for inc in increments:
        text = storm_mdp.storm_readable((REFERENCE / f"{inc}-mdp.pm").read_text())
        started = time.perf_counter()
        mdp = storm_mdp.build_text(text)
        built = time.perf_counter() - started
        f = storm_mdp.figures(mdp)
        print(f"{inc}: {f.states} states, {f.transitions} transitions, built in {built:.2f} s; |Xi| {f.unsafe_region}, "
              f"mishap freedom {spread(f.mishap_freedom)}, P(finish) [{f.finish_min:.4f}, {f.finish_max:.4f}]")
        for name, query in storm_mdp.QUERIES.items():
            started = time.perf_counter()
            r = storm_mdp.synthesise(mdp, query)
            seconds = time.perf_counter() - started
            curve = ", ".join(f"({a:.4f}, {b:.4f})" for a, b in r.pareto)
            print(f"  ({name}) {seconds:.2f} s; Pareto {curve}; policy ({r.achieved[0]:.4f}, {r.achieved[1]:.4f}), "
                  f"|Xi| {r.figures.unsafe_region}, mishap freedom {spread(r.figures.mishap_freedom)}")
    print(f"all: {time.perf_counter() - total:.1f} s (PRISM 4.8.1: 38.7 s for query (a) on 07 alone)")


if __name__ == "__main__":
    main()
