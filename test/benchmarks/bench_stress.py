"""Benchmark: the stress family (case study plus n maintenance workers) with Storm's engines.

    .venv/bin/python test/benchmarks/bench_stress.py [--workers 0 1 2] [--engines sparse dd hybrid] [--timeout 600]

For each member (cobot_safety.synthesis.study.stress), generates the MDP of the
shipped controller's configuration, then builds and checks it with each
engine in a child process of its own.  Per member and engine, it prints the
states, transitions, the time to build, the time to check two properties
(the most likely mishap, the most likely end of the cycle), and the child's
peak memory (max RSS), or that it did not finish within the timeout.  It is
a benchmark, not a test: the machine is shared; compare ratios of one run.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

PROPERTIES = 'Pmax=? [ F "MISHAP" ]; Pmax=? [ F "final" ]'  # P0, P1 in the output


def child(path: str, engine: str) -> None:
    import resource

    import stormpy
    from stormpy.core._modelchecking import Engine

    stormpy.developer.set_log_level(stormpy.developer.LogLevel.ERR)
    program = stormpy.parse_prism_program(path)
    if engine != "sparse":  # the symbolic builder wants no formulas or constants left in the labels
        program = program.substitute_constants().substitute_formulas()
    props = stormpy.parse_properties(PROPERTIES, program)
    started = time.perf_counter()
    if engine == "sparse":
        options = stormpy.BuilderOptions()
        options.set_build_all_labels()
        model = stormpy.build_model(program, options=options)
    else:
        model = stormpy.build_symbolic_model(program, props)
    built = time.perf_counter() - started
    print(json.dumps({"states": model.nr_states, "transitions": model.nr_transitions, "build": built}), flush=True)
    init = stormpy.parse_properties('"init"', program)[0]
    for index, prop in enumerate(props):  # one line per property: a slow one does not hide the others
        started = time.perf_counter()
        result = stormpy.model_checking(model, prop, engine=Engine(engine))
        if engine == "sparse":
            value = result.get_value(model.initial_states[0])
        else:
            result.filter(stormpy.model_checking(model, init, engine=Engine(engine)))
            value = result.get_max()
        print(json.dumps({f"check{index}": time.perf_counter() - started, f"value{index}": value,
                          "peak_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}), flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--engines", nargs="+", default=["sparse", "dd", "hybrid"], choices=["sparse", "dd", "hybrid"])
    parser.add_argument("--timeout", type=float, default=600.0, help="seconds per member and engine")
    parser.add_argument("--child", nargs=2, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(*args.child)
        return
    from cobot_safety.config.location import config_dir
    from cobot_safety.synthesis.study import stress

    with tempfile.TemporaryDirectory(prefix="bench-stress-") as tmp:
        for n in args.workers:
            started = time.perf_counter()
            model = stress.generate(config_dir() / "workcell" / "risk-model.yaml", n, Path(tmp) / f"w{n}")
            print(f"member {n} ({n} maintenance workers): generated in {time.perf_counter() - started:.2f} s")
            for engine in args.engines:
                command = [sys.executable, __file__, "--child", str(model), engine]
                lines: list[dict] = []
                try:
                    done = subprocess.run(command, capture_output=True, text=True, timeout=args.timeout)
                    lines = [json.loads(x) for x in done.stdout.splitlines() if x.startswith("{")]
                    status = "" if done.returncode == 0 else f" (exit {done.returncode}: {done.stderr.strip()[-200:]})"
                except subprocess.TimeoutExpired as exc:
                    out = exc.stdout.decode() if isinstance(exc.stdout, bytes) else (exc.stdout or "")
                    lines = [json.loads(x) for x in out.splitlines() if x.startswith("{")]
                    status = f" (did not finish within {args.timeout:g} s)"
                figures = {k: v for line in lines for k, v in line.items()}
                size = f"{figures['states']:,} states, {figures['transitions']:,} transitions, " if "states" in figures else ""
                build = f"build {figures['build']:.1f} s" if "build" in figures else "build not done"
                check = "".join(f", P{k} = {figures[f'value{k}']:.6f} in {figures[f'check{k}']:.1f} s"
                                for k in range(2) if f"check{k}" in figures)
                peak = f", peak {figures['peak_mb']:.0f} MB" if "peak_mb" in figures else ""
                print(f"  {engine:7s} {size}{build}{check}{peak}{status}", flush=True)


if __name__ == "__main__":
    main()
