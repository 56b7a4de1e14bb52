"""Benchmark of the live safety controller's decision latency, beside today's lockstep figure.

    .venv/bin/python test/benchmarks/bench_live_latency.py [--sim-limit 75] [--toggle-hz 5]

Runs the whole use case U live (``run_graph --live``, every node in its own
process) without its two sensing nodes, the range classifier and the light
barrier, which a stand-in in a process of its own replaces
(live_latency_probes.py): it flips cell/distance between far and near and
holds the barrier clear.  A watcher, in a third process, times the arrival of
the controller's requests on the command channels and of its risk-state
changes.

Measured, live: from the stand-in's time.monotonic() right before it publishes
a flip to the watcher's time.monotonic() on arrival of the first request
after it (CLOCK_MONOTONIC is one clock for the machine, so times of two
processes compare): sensor publish -> DDS -> controller (Algorithm 2) ->
DDS -> another process.  A flip counts as a decision if a request arrives
before the next flip and within --window; the flips with none (the policy
ignored them, e.g. near while the robot and the welder are idle, or the
request came later) are counted apart.  The lockstep figure ends where the
controller publishes; the live one one DDS hop later, in the watcher.
The first risk-state change after a flip is reported alike, and the
controller's own decision time (its turn: message in to requests published).

Why the distance: near/far decides HS (mitigation pflim, resumption to
normal) whenever the robot or the welder works, nearly the whole cycle; the
light barrier decides HRW only while the robot is at the shared table, too
seldom for 300 decisions in a run.

Lockstep, in the same invocation: bench_twin's figure (the sensor node's event
published to the controller's requests published, separate processes), from
one default run.  The paper's twin: under 1 ms mean, 40 ms worst.
It is a benchmark, not a test: no figure is asserted; the machine is shared,
so compare the figures of one invocation.
"""

from __future__ import annotations

import argparse
import json
import signal
import statistics
import subprocess
import sys
import tempfile
from bisect import bisect_right
from pathlib import Path

from bench_twin import latencies, percentile
from bench_twin import run as lockstep_run

from cobot_safety.launch.child_env import child_environment
from cobot_safety.launch.domain import lease_domain_id

PROBES = Path(__file__).with_name("live_latency_probes.py")
REPLACED = ("range_classifier", "light_barrier")
GOAL_P99_MS = 2.0


def first_after(flips: list[float], arrivals: list[float], window_s: float) -> tuple[list[float], int]:
    """Per flip, the delay to the first arrival after it (before the next flip, within the window); and how
    many flips had none."""
    arrivals = sorted(arrivals)
    delays, none = [], 0
    for i, t in enumerate(flips):
        end = min(flips[i + 1] if i + 1 < len(flips) else float("inf"), t + window_s)
        j = bisect_right(arrivals, t)
        if j < len(arrivals) and arrivals[j] < end:
            delays.append(1e3 * (arrivals[j] - t))
        else:
            none += 1
    return delays, none


def live_run(args: argparse.Namespace, folder: Path) -> tuple[dict, dict, dict, dict]:
    """The live graph without the sensing nodes, the stand-in and the watcher on one leased domain: the
    run's summary, the controller's, the stand-in's and the watcher's."""
    with lease_domain_id() as lease:
        env = child_environment(sys.executable, lease.domain_id)
        summaries = {role: folder / f"{role}.json" for role in ("sensor", "watcher")}
        probes = [subprocess.Popen([sys.executable, str(PROBES), "watcher", "--summary", str(summaries["watcher"])],
                                   env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True),
                  subprocess.Popen([sys.executable, str(PROBES), "sensor", "--summary", str(summaries["sensor"]),
                                    "--toggle-hz", str(args.toggle_hz)],
                                   env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)]
        try:
            without = [arg for node in REPLACED for arg in ("--without", node)]
            done = subprocess.run([sys.executable, "-m", "cobot_safety.run_graph", "--live", "--json", *without,
                                   "--sim-limit", str(args.sim_limit), "--domain-id", str(lease.domain_id),
                                   "--bag", str(folder / "bag"), "--keep-summaries", str(folder / "nodes")],
                                  env=env, capture_output=True, text=True, timeout=args.sim_limit + 300)
        finally:
            for probe in probes:
                probe.send_signal(signal.SIGINT)
            logs = [probe.communicate(timeout=30)[0] for probe in probes]
    if done.returncode != 0 or not all(p.exists() for p in summaries.values()):
        raise SystemExit(f"live run failed ({done.returncode}):\n{done.stderr[-3000:]}\n" + "\n".join(logs)[-2000:])
    run = json.loads(done.stdout.splitlines()[-1])
    controller = json.loads((folder / "nodes" / "safety_controller.json").read_text())
    return run, controller, json.loads(summaries["sensor"].read_text()), json.loads(summaries["watcher"].read_text())


def row(name: str, values: list[float]) -> str:
    if not values:
        return f"  {name:50s} (none)"
    return (f"  {name:50s} {percentile(values, 0.5):7.2f} {percentile(values, 0.99):7.2f} "
            f"{statistics.mean(values):7.2f} {max(values):7.2f} {len(values):6d}")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sim-limit", type=float, default=75.0, help="wall seconds of the live run")
    parser.add_argument("--toggle-hz", type=float, default=5.0, help="flips of the stand-in's reading per second")
    parser.add_argument("--lockstep-runs", type=int, default=3, help="lockstep runs of the default use case, for its figure")
    parser.add_argument("--window", type=float, default=0.15,
                        help="seconds after a flip (at most until the next one) its reaction may take")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        lockstep: list[float] = []
        for i in range(args.lockstep_runs):
            lockstep += latencies(lockstep_run(False, Path(tmp) / f"lockstep-{i}")[1])
        (Path(tmp) / "live").mkdir()
        run, controller, sensor, watcher = live_run(args, Path(tmp) / "live")
    # the stand-in flips on until it is stopped; only the flips while the controller ran can be decided
    flips = [t for t, _near in sensor["flips"] if t < (watcher["last_risk_at"] or 0.0)]
    requests, no_request = first_after(flips, [t for t, _topic, _reason in watcher["requests"]], args.window)
    risk, no_risk = first_after(flips, watcher["risk_changes"], args.window)
    modes = ", ".join(f"{mode} {s:.1f} s" for mode, s in (run["safety_modes"] or {}).items())
    print(f"decision latency of the safety controller, use case U; live: {len(flips)} flips far/near at "
          f"{args.toggle_hz:g} Hz by a stand-in for {' and '.join(REPLACED)}, {run['wall_seconds']:.0f} s wall "
          f"(run ok: {run['ok']}, {run['reason']}; accidents: {len(run['accidents'] or [])}; "
          f"fail-safe stop: {controller['failsafe'] or 'none'}; modes: {modes})")
    print(f"  {'[ms]':50s} {'p50':>7s} {'p99':>7s} {'mean':>7s} {'max':>7s} {'count':>6s}")
    print(row("live: sensor publish -> request arrives", requests))
    print(row("live: sensor publish -> risk-state change arrives", risk))
    print(row("live: the controller's own decision time", [1e3 * s for s in controller["decision_wall_s"]]))
    print(row("lockstep: sensor event -> requests published", lockstep))
    print("  " + "the paper's twin (C#/Unity, real time)".ljust(50) + "    mean < 1 ms, worst 40 ms")
    print(f"  flips with no request within {1e3 * args.window:.0f} ms (none decided, or later): {no_request}; "
          f"with no risk-state change: {no_risk}")
    if requests:
        p99 = percentile(requests, 0.99)
        print(f"  goal p99 <= {GOAL_P99_MS:.0f} ms over DDS: {'met' if p99 <= GOAL_P99_MS else 'not met'} ({p99:.2f} ms); "
              f"live / lockstep p99: {p99 / percentile(lockstep, 0.99):.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
