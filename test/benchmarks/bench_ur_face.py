"""Acceptance of the robot twin's UR face (run_graph --robot ur): the same risk phases and factor
outcomes as the direct face, and the faults stopping the robot through its safeguard input.

    .venv/bin/python test/benchmarks/bench_ur_face.py [--seeds 1-10] [--separate-seeds 1,2,3]
        [--faults kill:safety_controller@8,silence:laser_scanner@8,kill:light_barrier@8] [--keep DIR]

For every seed it runs U composed with the direct face and with the UR face (lockstep, --verify),
and for the seeds of --separate-seeds the UR face in separate processes too.  A UR run agrees
with the direct one when its risk phases (factor, phase, in order), its factor outcomes and its
accidents (none) are the same, its cycle completes and the verifier passes; the table shows also
how far its phase changes and its cycle end are from the direct run's (the adapter's calls take
a step each, so the times may differ by a few steps).  Each fault runs composed with --robot ur
for 30 s of sim time and must stop the robot through the safeguard input (ur_checks).  Exits 1
on any disagreement.  A benchmark, not a test: the machine is shared, so wall times are only
indicative.
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "integration"))
from twin_run import run_graph  # noqa: E402
from ur_checks import safeguard_low_at, safeguard_stop_problems  # noqa: E402

RUN_TIMEOUT_S = 900.0
FAULTS = "kill:safety_controller@8,silence:laser_scanner@8,kill:light_barrier@8"


def seeds(text: str) -> list[int]:
    if "-" in text:
        low, high = text.split("-")
        return list(range(int(low), int(high) + 1))
    return [int(s) for s in text.split(",") if s]


def one(folder: Path, name: str, *args: str) -> tuple[dict[str, Any] | None, float, str]:
    started = time.monotonic()
    done, summary = run_graph(*args, "--bag", str(folder / name), env=dict(os.environ), timeout=RUN_TIMEOUT_S)
    wall = time.monotonic() - started
    if done.returncode == 0 and summary is not None and "cycle_time" in summary:
        return summary, wall, ""
    return None, wall, f"exit {done.returncode}: {(summary or {}).get('reason')}: {done.stderr[-800:]}"


def phases(summary: dict[str, Any]) -> list[tuple[str, str]]:
    return [(factor, phase) for _t, factor, phase in summary["phase_changes"]]


def compare(direct: dict[str, Any], ur: dict[str, Any]) -> list[str]:
    problems = []
    if phases(ur) != phases(direct):
        problems.append(f"risk phases differ: {phases(ur)} vs {phases(direct)}")
    if ur["factors"] != direct["factors"]:
        problems.append(f"factor outcomes differ: {ur['factors']} vs {direct['factors']}")
    if ur["accidents"]:
        problems.append(f"accidents: {ur['accidents']}")
    if not ur["cycle_completed"]:
        problems.append(f"cycle not completed: {ur['reason']}")
    if ur["verification"]["verdict"] != "PASS":
        problems.append("verifier: " + ", ".join(p["name"] for p in ur["verification"]["properties"] if p["verdict"] != "PASS"))
    return problems


def shift(direct: dict[str, Any], ur: dict[str, Any]) -> float:
    """The largest time difference of corresponding phase changes (where the sequences agree)."""
    pairs = zip(direct["phase_changes"], ur["phase_changes"], strict=False)
    return max((abs(a[0] - b[0]) for a, b in pairs), default=0.0)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seeds", default="1-10")
    p.add_argument("--separate-seeds", default="1,2,3")
    p.add_argument("--faults", default=FAULTS)
    p.add_argument("--keep", type=Path, default=None, help="keep the bags here")
    args = p.parse_args()
    folder = Path(tempfile.mkdtemp(prefix="bench-ur-"))
    failed = 0
    print(f"{'seed':>4} {'engine':9} {'cycle direct':>12} {'cycle ur':>9} {'max shift':>9} {'verdict':8} "
          f"{'wall direct':>11} {'wall ur':>8}  agrees")
    try:
        separate = set(seeds(args.separate_seeds))
        for seed in seeds(args.seeds):
            base = ("--scenario", "U", "--seed", str(seed), "--verify")
            direct, wall_d, err_d = one(folder, f"direct-{seed}", "--compose", *base)
            runs = [("compose", ("--compose",))] + ([("processes", ())] if seed in separate else [])
            for engine, extra in runs:
                ur, wall_u, err_u = one(folder, f"ur-{engine}-{seed}", *extra, "--robot", "ur", *base)
                problems = [e for e in (err_d, err_u) if e]
                if not problems and direct and ur:
                    problems = compare(direct, ur)
                failed += bool(problems)
                cycle = f"{ur['cycle_time']}" if ur else "-"
                verdict = ur["verification"]["verdict"] if ur else "-"
                cycle_direct = direct["cycle_time"] if direct else "-"
                print(f"{seed:>4} {engine:9} {cycle_direct!s:>12} {cycle:>9} "
                      f"{shift(direct, ur) if direct and ur else 0:>9.1f} {verdict:8} {wall_d:>11.1f} {wall_u:>8.1f}  "
                      f"{'yes' if not problems else 'NO: ' + '; '.join(problems)}", flush=True)
        for fault in [f for f in args.faults.split(",") if f]:
            name = fault.replace(":", "-").replace("@", "-")
            s, wall, err = one(folder, name, "--compose", "--robot", "ur", "--fault", fault, "--sim-limit", "30")
            problems = [err] if err else []
            latency = "-"
            if s is not None and not err:
                node = fault.split(":")[1].split("@")[0]
                at = s["killed"][node] if fault.startswith("kill") else float(fault.split("@")[1])
                problems += [f"accidents {s['accidents']}"] if s["accidents"] else []
                problems += safeguard_stop_problems(folder / name, at)
                low = safeguard_low_at(folder / name, at)
                latency = f"{low - at:.1f} s" if low is not None else "never"
            failed += bool(problems)
            print(f"fault {fault:28} wall {wall:5.1f} s  safeguard output low after {latency}; stopped through it: "
                  f"{'yes' if not problems else 'NO: ' + '; '.join(problems)}", flush=True)
    finally:
        if args.keep is not None:
            shutil.copytree(folder, args.keep, dirs_exist_ok=True)
        shutil.rmtree(folder, ignore_errors=True)
    print(f"{'all agree' if not failed else f'{failed} disagreements'}")
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
