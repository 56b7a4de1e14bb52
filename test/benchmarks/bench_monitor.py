"""The online monitor against the offline verifier, at volume, and its speed and latency.

    .venv/bin/python test/benchmarks/bench_monitor.py [--campaign DIR] [--tests 100] [--skip-live | --live-only]

(a) Equality: a U campaign of ``--tests`` tests (``--engine direct``; or the bags of an
    existing campaign folder with ``--campaign``), MU and ``--controller none`` runs (seeds
    1-3), and the verifier's planted-fault bags: each bag replayed through the monitor and
    verified offline, property by property (verdict and first violation to 1 ms; and the
    whole verdict, context and obligation included).  Prints the counts equal / different.
(b) Speed: events per second of one monitor with every property, on each bag's messages
    (deserialised beforehand: the monitor's own cost, not rosbags').
(c) Live: ``run_graph --live --compose --monitor`` for U, U with ``--controller none`` and MU:
    the final verdicts against the verifier on that run's bag, and the first violations'
    differences (live timing: the monitor's receive times against the recorder's); for
    ``--controller none`` the latency from the turn of the deciding message to the publish
    of the diagnostics that show it (p50 / p99), and the accident to its ERROR, end to end.
Not collected by pytest (a benchmark, minutes long).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "test"))


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", *args], capture_output=True, text=True, cwd=REPO, check=False)


def make_bags(out: Path, tests: int, campaign: Path | None) -> list[Path]:
    from verify.story import Story, write
    from verify.test_planted_faults import FAULTS

    if campaign is None:
        campaign = out / "campaign"
        done = _run("cobot_safety.campaign", "--use-case", "U", "--tests", str(tests), "--seed", "7", "--jobs", "2",
                    "--engine", "direct", "--out", str(campaign), "--json")
        print(f"campaign: exit {done.returncode}", flush=True)
    bags = sorted(p for p in campaign.glob("tests/*/bag") if (p / "metadata.yaml").is_file())
    for name, args in {f"{s}-{c}-{seed}": ("--scenario", s, "--seed", str(seed), *(("--controller", "none") if c == "none" else ()))
                       for s in ("MU", "U") for c in ("default", "none") for seed in (1, 2, 3)
                       if not (s == "U" and c == "default")}.items():
        done = _run("cobot_safety.run_graph", "--engine", "direct", "--json", "--bag", str(out / name), *args)
        if (out / name / "metadata.yaml").is_file():
            bags.append(out / name)
        else:
            print(f"{name}: no bag (exit {done.returncode})", flush=True)
    bags.append(write(out / "story-nominal", Story(), "mcap"))
    for i, (change, _) in enumerate(FAULTS.values()):
        bags.append(write(out / f"story-fault{i}", Story(**change), "mcap"))  # type: ignore[arg-type]
    return bags


def compare(bags: list[Path]) -> None:
    from cobot_safety.monitor.replay import replay
    from cobot_safety.verify.run import shipped_plan, verify

    plan = shipped_plan()
    same = whole = different = 0
    offline_s = online_s = 0.0
    for bag in bags:
        t0 = time.perf_counter()
        offline = verify(bag, plan)
        t1 = time.perf_counter()
        online, _ = replay(bag, plan)
        offline_s, online_s = offline_s + t1 - t0, online_s + time.perf_counter() - t1
        for a, b in zip(offline.verdicts, online.verdicts, strict=True):
            at_a, at_b = a.first_violation, b.first_violation
            if a.verdict == b.verdict and (at_a == at_b or (at_a is not None and at_b is not None and abs(at_a - at_b) < 1e-3)):
                same += 1
                whole += a.to_json() == b.to_json()
            else:
                different += 1
                print(f"DIFFERENT {bag} {a.name}: offline {a.verdict} {at_a}, replay {b.verdict} {at_b}", flush=True)
    print(f"(a) {len(bags)} bags, {same + different} verdicts: {same} equal (verdict and first violation to 1 ms; "
          f"{whole} equal in every field), {different} different; verifier {offline_s:.1f} s, replay {online_s:.1f} s")


def speed(bags: list[Path]) -> None:
    from rosbags.rosbag2 import Reader

    from cobot_safety.monitor.core import Monitor
    from cobot_safety.record.bags import log_origin, typestore
    from cobot_safety.verify.run import shipped_plan

    plan, store = shipped_plan(), typestore()
    rates, total_events, total_s = [], 0, 0.0
    for bag in bags:
        monitor = Monitor(plan)
        wanted, events = monitor.topics, []
        with Reader(bag) as reader:
            origin = log_origin(reader)
            for c, stamp, raw in reader.messages():
                msg = store.deserialize_cdr(raw, c.msgtype) if c.topic in wanted else None
                events.append((c.topic, (stamp - origin) * 1e-9, msg))
        t0 = time.perf_counter()
        for topic, t, msg in events:
            if msg is None:
                monitor.advance(t)
            else:
                monitor.message(topic, t, msg)
        monitor.finish()
        spent = time.perf_counter() - t0
        rates.append(len(events) / spent)
        total_events, total_s = total_events + len(events), total_s + spent
    print(f"(b) one monitor, {len(plan.properties.properties)} properties: {total_events / total_s:,.0f} events/s over "
          f"{total_events} events of {len(bags)} bags (per bag: min {min(rates):,.0f}, median "
          f"{statistics.median(rates):,.0f}); goal 50,000/s")


LIVE_RUNS = {"U": (), "U-none": ("--controller", "none"), "MU": ("--scenario", "MU")}


def _live_run(out: Path, name: str, args: tuple[str, ...]) -> dict | None:
    """One ``run_graph --live --compose --monitor`` run; the monitor's own summary (None: it has none)."""
    from cobot_safety.launch.child_env import child_environment
    from cobot_safety.launch.domain import lease_domain_id

    with lease_domain_id() as lease:
        env = child_environment(sys.executable, lease.domain_id)
        done = subprocess.run([sys.executable, "-m", "cobot_safety.run_graph", "--live", "--compose", "--monitor",
                               *args, "--json", "--bag", str(out / name), "--keep-summaries", str(out / f"{name}-summaries"),
                               "--domain-id", str(lease.domain_id)],
                              capture_output=True, text=True, cwd=REPO, env=env, check=False)
    own_file = out / f"{name}-summaries" / "monitor.json"
    if not own_file.is_file():
        print(f"(c) live {name}: no monitor summary (exit {done.returncode}): {done.stderr[-1500:]}")
        return None
    return json.loads(own_file.read_text())


def _live_against_verifier(out: Path, name: str, own: dict) -> None:
    """The monitor's final verdicts and first violations against the verifier on the run's bag."""
    from cobot_safety.verify.run import shipped_plan, verify

    offline = {v.name: v for v in verify(out / name, shipped_plan()).verdicts}
    online = {v["name"]: v for v in own["verdicts"]}
    diff = {n: (v.verdict, online[n]["verdict"] if n in online else None) for n, v in offline.items()
            if n not in online or online[n]["verdict"] != v.verdict}
    offsets = {n: online[n]["first_violation"] - v.first_violation for n, v in offline.items()
               if v.first_violation is not None and n in online and online[n]["first_violation"] is not None}
    worst = max((abs(d) for d in offsets.values()), default=0.0)
    origin = (own["origin_s"] - _bag_start_s(out / name)) * 1e3
    print(f"(c) live {name}: final verdicts vs the verifier on the run's bag: {len(offline) - len(diff)} equal, "
          f"{len(diff)} different {diff or ''}; first violations (monitor - verifier): "
          f"{', '.join(f'{n} {d * 1e3:+.1f} ms' for n, d in sorted(offsets.items())) or 'none'}"
          f" (max |diff| {worst * 1e3:.1f} ms); the monitor's origin - the bag's start: {origin:+.2f} ms; FAIL known at {own['known_at']}", flush=True)


def live(out: Path) -> None:
    for name, args in LIVE_RUNS.items():
        own = _live_run(out, name, args)
        if own is None:
            continue
        _live_against_verifier(out, name, own)
        if name != "U-none":
            continue
        lat = sorted(own["latencies_s"])
        if lat:
            p50, p99 = lat[len(lat) // 2], lat[min(len(lat) - 1, round(0.99 * (len(lat) - 1)))]
            print(f"    live latency, deciding message's turn -> diagnostics published: p50 {p50 * 1e3:.2f} ms, "
                  f"p99 {p99 * 1e3:.2f} ms, max {lat[-1] * 1e3:.2f} ms over {len(lat)} changes ({own['messages']} messages)")
        print(f"    end to end, as the recorder received them: accident message -> first /diagnostics with no_accident "
              f"ERROR: {_accident_to_error(out / name) * 1e3:.1f} ms (goal: within 20 ms)")


def _bag_start_s(bag: Path) -> float:
    from rosbags.rosbag2 import Reader

    from cobot_safety.record.bags import log_origin

    with Reader(bag) as reader:
        return log_origin(reader) * 1e-9


def _accident_to_error(bag: Path) -> float:
    """Log time of the first /diagnostics showing no_accident as ERROR minus that of the first accident (s)."""
    from rosbags.rosbag2 import Reader

    from cobot_safety.record.bags import typestore

    store, accident = typestore(), None
    with Reader(bag) as reader:
        for c, stamp, raw in reader.messages():
            if c.topic == "/truth/accidents" and accident is None:
                accident = stamp
            elif c.topic == "/diagnostics" and accident is not None:
                msg = store.deserialize_cdr(raw, c.msgtype)
                if any(st.name == "monitor: no_accident" and st.level == 2 for st in msg.status):
                    return (stamp - accident) * 1e-9
    return float("nan")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--campaign", type=Path, default=None, help="the bags of this campaign folder (default: run one)")
    p.add_argument("--tests", type=int, default=100)
    p.add_argument("--skip-live", action="store_true")
    p.add_argument("--live-only", action="store_true", help="only (c): the live runs against the verifier")
    args = p.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench-monitor-") as tmp:
        out = Path(tmp)
        if args.live_only:
            live(out)
            return
        bags = make_bags(out, args.tests, args.campaign)
        compare(bags)
        speed(bags)
        if not args.skip_live:
            live(out)


if __name__ == "__main__":
    main()
