"""Run the digital twin of the welding cell with the safety controller in the loop: `python -m cobot_safety.run_graph`.

Every node runs in its own process (or all in one with --compose) on a ROS
domain of the run's own, in lockstep sim time.  The run ends when the
production cycle completes or the sim-time limit passes; the snooper's bag
holds every message, and the summary is read back from it.

Node logs go to stderr; the summary goes to stdout (one JSON line with --json).
Exit status: 0 the run completed and nothing was lost; 1 a node failed or
messages were lost; 2 bad input; 3 the nodes did not find each other.
"""

from __future__ import annotations

import argparse
import json
import shlex
import sys
import tempfile
import time
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from cobot_safety.config.location import ConfigNotFound, config_dir
from cobot_safety.interface.topics import Device
from cobot_safety.launch import DomainUnavailableError, LaunchOptions, lease_domain_id, run_launch
from cobot_safety.launch.domain import environment_note
from cobot_safety.launch.spec import NodeSpec
from cobot_safety.model.source import ModelError
from cobot_safety.record import bags
from cobot_safety.run.faults import Killer, SimTimeWatcher, parse_fault
from cobot_safety.run.graph import SNOOPER, GraphOptions, Node, build
from cobot_safety.run.summary import read_bag
from cobot_twin.core.config.folder import TwinFolder
from cobot_twin.core.scenario import load_scenario, scenario_path

EXIT_FAILED = 1
EXIT_USAGE = 2


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m cobot_safety.run_graph", description=__doc__.split("\n\n")[0])
    p.add_argument("--scenario", default="U", help="U, MU or a scenario file (default U)")
    p.add_argument("--waits", default=None, help="w1,w2,w3,w4: the scenario's named waits [s]")
    p.add_argument("--seed", type=int, default=1, help="the run's seed (default 1)")
    p.add_argument("--rate", type=float, default=0.0,
                   help="simulated seconds per wall second: 1 real time, 5 five times faster, 0 as fast as possible (default)")
    p.add_argument("--controller", default=None,
                   help="a policy table, 'none', or 'always-stop' (default: config/controllers/default.json)")
    p.add_argument("--compose", action="store_true", help="all nodes in this one process (fast campaigns)")
    p.add_argument("--bag", type=Path, default=None, help="the bag to write (default runs/<scenario>-seed<N>-<time>)")
    p.add_argument("--storage", choices=("mcap", "sqlite3"), default="mcap")
    p.add_argument("--snapshots", type=Path, default=None, help="a PNG of the cell at every change of risk phase")
    p.add_argument("--without", action="append", default=[], metavar="NODE", help="leave a node out (a real device replaces it)")
    p.add_argument("--remap", action="append", default=[], metavar="FROM:=TO", help="remap a topic for every node")
    p.add_argument("--domain-id", type=int, default=None, help="put the graph on this ROS_DOMAIN_ID")
    p.add_argument("--member", action="append", default=[], metavar="NODE",
                   help="a node started outside run_graph that joins the lockstep run (a replay, a simulator)")
    p.add_argument("--sim-limit", type=float, default=None, help="end the run after this much sim time")
    p.add_argument("--fault", action="append", default=[], metavar="kill:NODE@T|silence:NODE@T",
                   help="inject a fault at sim time T (for tests)")
    p.add_argument("--discovery-timeout", type=float, default=30.0)
    p.add_argument("--verify", action="store_true",
                   help="check the bag against the runtime properties and add the verdicts to the summary")
    p.add_argument("--props", type=Path, default=None,
                   help="the properties file for --verify (default config/properties/runtime.yaml; implies --verify)")
    p.add_argument("--json", action="store_true", help="print the summary as one JSON line")
    p.add_argument("--keep-summaries", type=Path, default=None, metavar="DIR",
                   help="keep every node's own summary (JSON) in this folder")
    return p


def _options(args: argparse.Namespace) -> tuple[GraphOptions, dict[str, Any]]:
    folder = TwinFolder.installed()
    cell, topics, geometry, twin = folder.cell, folder.topics, folder.geometry, folder.twin
    scenario = load_scenario(scenario_path(args.scenario, folder.scenarios), geometry, set(cell.process.constants))
    waits = [float(w) for w in args.waits.split(",")] if args.waits else None
    if waits is not None:
        scenario = scenario.with_waits(waits)
    constants: dict[str, float] = {}
    controller = args.controller
    controller_file = None
    if controller not in ("none", "always-stop"):
        from cobot_safety.controller.table import PolicyTable

        controller_file = Path(controller) if controller else folder.default_controller
        table = PolicyTable.load(controller_file)
        constants = {k: float(v) for k, v in table.meta.get("constants", {}).items() if k in cell.process.parameters}
        controller = str(controller_file)
    faults = [parse_fault(f) for f in args.fault]
    silence = {f.node: f.at for f in faults if f.kind == "silence"}
    bag = args.bag or Path("runs") / f"{scenario.name}-seed{args.seed}-{datetime.now(timezone.utc):%Y%m%d-%H%M%S}"
    if bag.exists():
        raise ValueError(f"--bag: expected a path that does not exist yet, found {bag}")
    bag.parent.mkdir(parents=True, exist_ok=True)
    import hashlib

    meta = {bags.META_SEED: str(args.seed), bags.META_SCENARIO: scenario.file, bags.META_WAITS: json.dumps(scenario.waits),
            bags.META_CONTROLLER: controller or "", bags.META_STEP: f"{twin.step:g}",
            bags.META_COMMAND: shlex.join(["python", "-m", "cobot_safety.run_graph", *sys.argv[1:]])}
    if controller_file is not None:
        meta[bags.META_CONTROLLER_SHA256] = hashlib.sha256(controller_file.read_bytes()).hexdigest()
    opts = GraphOptions(
        scenario=scenario.file, operators=[o.id for o in scenario.operators], seed=args.seed, rate=args.rate,
        step=twin.step, sim_limit=args.sim_limit or scenario.sim_limit or twin.sim_limit, linger=twin.linger,
        controller=controller, constants=constants, bag=bag, storage=args.storage, waits=waits,
        snapshots=args.snapshots, without=list(args.without), silence=silence, meta=meta,
        process_status=topics[Device.PROCESS_STATUS].name, outside_members=list(args.member))
    recorded = topics.remapped(args.remap)  # the names the bag holds
    checker = None
    if args.verify or args.props:
        from cobot_safety.verify.run import make_setup

        checker = make_setup(args.props, recorded)
    return opts, {"topics": recorded, "scenario": scenario, "faults": faults, "verify": checker}


def _read(path: Path) -> dict[str, Any] | None:
    try:
        return json.loads(path.read_text())
    except (OSError, json.JSONDecodeError):
        return None


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    if args.rate < 0:
        print(f"run_graph: error: --rate: expected >= 0, found {args.rate}", file=sys.stderr)
        return EXIT_USAGE
    with tempfile.TemporaryDirectory(prefix="cobot-run-") as tmp:
        summaries = Path(tmp)
        try:
            opts, extra = _options(args)
            nodes = build(opts, summaries)
            lease = lease_domain_id(args.domain_id)
        except (ModelError, ValueError, ConfigNotFound, DomainUnavailableError, OSError) as exc:
            print(f"run_graph: error: {exc}", file=sys.stderr)
            return EXIT_USAGE
        with lease:
            print(f"[launch] {lease.describe()}", file=sys.stderr, flush=True)
            if note := environment_note(args.domain_id):
                print(f"[launch] note: {note}", file=sys.stderr, flush=True)
            wall = time.monotonic()
            outcome = _run(nodes, lease.domain_id, args, extra["faults"])
            wall = time.monotonic() - wall
        if args.keep_summaries is not None:
            import shutil

            args.keep_summaries.mkdir(parents=True, exist_ok=True)
            for path in summaries.glob("*.json"):
                shutil.copy(path, args.keep_summaries / path.name)
        return _report(args, opts, nodes, summaries, extra, outcome, wall)


def _run(nodes: list[Node], domain_id: int, args: argparse.Namespace, faults: list) -> dict[str, Any]:
    from cobot_safety.sim.spin import StopFlag

    if args.compose:
        from cobot_safety.run.compose import run_composed

        stop = StopFlag()
        stop.install()
        result = run_composed(nodes, domain_id, args.remap, stop, faults)
        return {"ok": result.ok, "reason": result.reason, "exit_code": 0 if result.ok else EXIT_FAILED,
                "killed": result.killed, "processes": 1}
    from cobot_safety.launch.graph_probe import RclpyGraphProbe

    specs = []
    for node in nodes:
        ros = ["--ros-args", "-r", f"__node:={node.name}", *[x for r in args.remap for x in ("-r", r)]]
        specs.append(NodeSpec(node.name, (sys.executable, "-m", node.module, *node.args, *ros), node.name))
    watcher = SimTimeWatcher(domain_id) if any(f.kind == "kill" for f in faults) else None
    killer = Killer(faults, (lambda: watcher.now) if watcher else (lambda: 0.0))
    try:
        result = run_launch(specs, domain_id, RclpyGraphProbe,
                            LaunchOptions(discovery_timeout_s=args.discovery_timeout, lead="clock"),
                            output=sys.stderr, on_poll=killer.poll, tolerated=killer.killed)
    finally:
        if watcher is not None:
            watcher.close()
    return {"ok": result.ok, "reason": result.reason, "exit_code": result.exit_code, "killed": dict(killer.times),
            "processes": len(specs)}


def _report(args: argparse.Namespace, opts: GraphOptions, nodes: list[Node], summaries: Path, extra: dict[str, Any],
            outcome: dict[str, Any], wall: float) -> int:
    clock = _read(summaries / "clock.json") or {}
    snooper = _read(summaries / f"{SNOOPER}.json") or {}
    bag_path = Path(snooper.get("bag", str(opts.bag)))
    data: dict[str, Any] = {"bag": str(bag_path), "seed": opts.seed, "scenario": extra["scenario"].name,
                            "controller": opts.controller or "default", "nodes": [n.name for n in nodes],
                            "processes": outcome["processes"], "composed": bool(args.compose),
                            "ok": bool(outcome["ok"] and clock.get("ok")), "reason": clock.get("reason", outcome["reason"])}
    sim = float(clock.get("sim_seconds", 0.0))
    run_wall = float(clock.get("run_wall_seconds", 0.0))
    data.update(sim_seconds=sim, wall_seconds=round(wall, 3), run_wall_seconds=round(run_wall, 3),
                real_time_factor=round(sim / run_wall, 2) if run_wall > 0 else None, dropped=clock.get("dropped", {}),
                killed=outcome["killed"])
    report: list[str] = []
    if snooper.get("complete") and bag_path.exists():
        summary = read_bag(bag_path, extra["topics"])
        data.update(accidents=summary.accidents, factors={k: v.to_json() for k, v in sorted(summary.factors.items())},
                    cycle_completed=summary.cycle_completed, cycle_time=summary.cycle_time,
                    safety_modes=summary.safety_modes, hard_stops=summary.hard_stops, recorded=summary.recorded,
                    phase_changes=[list(c) for c in summary.phase_changes])
        published = snooper.get("published", {})
        data["lost"] = {t: n - summary.recorded.get(t, 0) for t, n in published.items() if summary.recorded.get(t, 0) != n}
        if extra["verify"] is not None:
            data["verification"], report = _verify(bag_path, extra["verify"])
    else:
        data.update(accidents=None, factors=None, cycle_completed=False, recorded=snooper.get("recorded", {}),
                    lost={"bag": "incomplete: the snooper did not finish"})
    ok = data["ok"] and not data["lost"] and data.get("verification", {}).get("verdict", "PASS") == "PASS"
    if args.json:
        print(json.dumps(data, sort_keys=True))
    else:
        print("\n".join(_lines(data) + ["  " + line for line in report]))
    if not outcome["ok"]:
        return int(outcome["exit_code"]) or EXIT_FAILED
    return 0 if ok else EXIT_FAILED


def _verify(bag: Path, checker: Any) -> tuple[dict[str, Any], list[str]]:
    """The verdicts on the bag just recorded, and their report (the properties that did not pass)."""
    from cobot_safety.verify.run import lines, verify
    from cobot_safety.verify.trace import BadBag

    try:
        result = verify(bag, checker)
    except BadBag as exc:
        return {"verdict": "BAD INPUT", "error": str(exc)}, [f"verification: error: {exc}"]
    return result.to_json(), lines(result, title="verification", passes=False)


def _shown(controller: str) -> str:
    """A controller file inside the installed configuration, as the checkout names it."""
    try:
        return "config/" + str(Path(controller).relative_to(config_dir()))
    except (ValueError, ConfigNotFound):
        return controller


def _lines(d: dict[str, Any]) -> list[str]:
    out = [f"cobot_safety twin: scenario {d['scenario']}, seed {d['seed']}, controller {_shown(d['controller'])}",
           f"  {len(d['nodes'])} nodes in {d['processes']} process(es); {d['sim_seconds']:.1f} s sim in "
           f"{d['run_wall_seconds']:.1f} s wall ({d['real_time_factor']}x real time); {d['reason']}"]
    if d.get("factors") is not None:
        for name, f in d["factors"].items():
            out.append(f"  {name}: activated {f['activated']}, mitigated {f['mitigated']}, resumed {f['resumed']}")
        out.append(f"  accidents: {len(d['accidents'])}" + "".join(f"\n    {a['time']:.2f} s {a['description']}" for a in d["accidents"]))
        out.append(f"  cycle completed: {d['cycle_completed']}" + (f" at {d['cycle_time']:.1f} s" if d.get("cycle_time") else ""))
        out.append("  safety modes: " + ", ".join(f"{k} {v:.1f} s" for k, v in d["safety_modes"].items()))
    out.append(f"  bag: {d['bag']} ({sum(d['recorded'].values())} messages on {len(d['recorded'])} topics, "
               + ("nothing lost" if not d["lost"] else f"LOST {d['lost']}") + ")")
    if d["dropped"]:
        out.append("  left the run: " + "; ".join(f"{k}: {v}" for k, v in d["dropped"].items()))
    return out


if __name__ == "__main__":
    sys.exit(main())
