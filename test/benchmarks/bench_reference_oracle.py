"""Acceptance sweep: every configuration against the YAP reference, under every set of constants.

    .venv/bin/python test/benchmarks/bench_reference_oracle.py [--setting mdp|dtmc]

test/synthesis/test_reference_oracle.py checks a sample in `make test` (a
pairwise covering set with the default constants, two controllers per
variant); this runs the whole cross product, all 37 configurations under the
default constants and under every variant, in both settings, with the same
comparison.  It prints each sweep's time and every difference, and exits 1 if
there is any (0 when all agree, 2 when the reference is absent).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

TEST = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(TEST))  # the oracle's helpers, imported as pytest imports them

from synthesis.reference import DEFAULTS, MODELS, VARIANTS, differences  # noqa: E402

from cobot_safety.model.cell import load_cell  # noqa: E402
from cobot_safety.synthesis.generation.design_space import all_configurations  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--setting", choices=sorted(MODELS), action="append", help="default: both")
    args = parser.parse_args()
    if not all(path.is_file() for path in MODELS.values()):
        print(f"the reference models are not at {MODELS['mdp'].parent}", file=sys.stderr)
        return 2
    cell = load_cell(TEST.parent / "config" / "workcell" / "risk-model.yaml")
    configs = all_configurations(cell)
    sweeps = {"defaults": DEFAULTS, **VARIANTS}
    started, compared, found_all = time.perf_counter(), 0, []
    for setting in args.setting or ("mdp", "dtmc"):
        for name, constants in sweeps.items():
            began = time.perf_counter()
            count, found = differences(cell, setting, constants, configs)
            compared += count
            found_all += found
            print(f"{setting} {name}: {count} configurations, {len(found)} differ, {time.perf_counter() - began:.1f} s",
                  flush=True)
            for line in found:
                print(f"  {line}")
            if count != len(configs):
                found_all.append(f"{setting} {name}: evaluate gave {count} of {len(configs)} configurations")
    print(f"all: {compared} comparisons, {len(found_all)} differences, {time.perf_counter() - started:.1f} s")
    return 1 if found_all else 0


if __name__ == "__main__":
    sys.exit(main())
