"""Run the digital twin of the welding cell with the safety controller in the loop: `python -m cobot_safety.run_graph`.

Every node runs in its own process (or all in one with --compose) on a ROS
domain of the run's own, or all in one process in memory, without DDS
(--engine direct), in lockstep sim time, or, with --live, in real time
on the ROS clock, each twin on its own rate and the safety controller
event-driven, as on a real cell.  The run ends when the
production cycle completes or the sim-time limit passes; the snooper's bag
holds every message, and the summary is read back from it.

Node logs go to stderr; the summary goes to stdout (one JSON line with --json).
Exit status: 0 the run completed and nothing was lost; 1 a node failed or
messages were lost; 2 bad input; 3 the nodes did not find each other.
"""

from __future__ import annotations

import argparse
import contextlib
import hashlib
import json
import shlex
import shutil
import sys
import tempfile
import time
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

from cobot_safety.config.folder import ConfigFolder
from cobot_safety.config.location import ConfigNotFound
from cobot_safety.controller.provenance import (
    ALLOW_FLAG,
    ModelMismatch,
    check_model,
    model_files,
    recorded_cell,
    refusal,
)
from cobot_safety.interface.topics import Device
from cobot_safety.launch import DomainUnavailableError, lease_domain_id
from cobot_safety.launch.domain import environment_note
from cobot_safety.model.cell import Cell
from cobot_safety.model.source import ModelError
from cobot_safety.record import bags
from cobot_safety.run.faults import FaultKind, check_faults, parse_fault
from cobot_safety.run.graph import GraphOptions, Node, build
from cobot_safety.run.option_checks import engine, refused
from cobot_safety.run.outcome import EXIT_FAILED, RunOutcome
from cobot_safety.run.plan import Engine, RunPlan
from cobot_safety.run.summary import RunSummary, summarise
from cobot_safety.run.ur_robot import ROBOTS, ur_remaps
from cobot_twin.core.config.folder import TwinFolder
from cobot_twin.core.scenario import load_scenario, scenario_path

EXIT_USAGE = 2
DISCOVERY_TIMEOUT_S = 30.0


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m cobot_safety.run_graph", description=__doc__.split("\n\n")[0])
    p.add_argument("--scenario", default="U", help="U, MU or a scenario file (default U)")
    p.add_argument("--waits", default=None, help="w1,w2,w3,w4: the scenario's named waits [s]")
    p.add_argument("--seed", type=int, default=1, help="the run's seed (default 1)")
    p.add_argument("--rate", type=float, default=None,
                   help="simulated seconds per wall second: 1 real time, 5 five times faster, 0 as fast as possible (default)")
    p.add_argument("--live", action="store_true",
                   help="run live in real time on the ROS clock (no lockstep; --sim-limit is then wall seconds)")
    p.add_argument("--controller", default=None,
                   help="a policy table, 'none', or 'always-stop' (default: config/controllers/default.json)")
    p.add_argument(ALLOW_FLAG, action="store_true",
                   help="run a policy table whose recorded model hashes differ from the loaded model's "
                        "(for experiments; a warning, and the mismatch is written into the bag's metadata)")
    p.add_argument("--engine", choices=[e.value for e in Engine], default=None,
                   help="processes: one process per node, over DDS (default); compose: every node in this one "
                        "process, over DDS; direct: every node in this one process, in memory (no DDS; fastest)")
    p.add_argument("--compose", action="store_true", help="short for --engine compose")
    p.add_argument("--bag", type=Path, default=None, help="the bag to write (default runs/<scenario>-seed<N>-<time>)")
    p.add_argument("--storage", choices=("mcap", "sqlite3"), default="mcap")
    p.add_argument("--snapshots", type=Path, default=None, help="a PNG of the cell at every change of risk phase")
    p.add_argument("--without", action="append", default=[], metavar="NODE", help="leave a node out (a real device replaces it)")
    p.add_argument("--robot", choices=ROBOTS, default="direct",
                   help="direct: the robot twin's robot/* face (default); ur: its UR driver face, with the ur_adapter")
    p.add_argument("--remap", action="append", default=[], metavar="FROM:=TO", help="remap a topic for every node")
    p.add_argument("--domain-id", type=int, default=None, help="put the graph on this ROS_DOMAIN_ID")
    p.add_argument("--member", action="append", default=[], metavar="NODE",
                   help="a node started outside run_graph that joins the lockstep run (a replay, a simulator)")
    p.add_argument("--sim-limit", type=float, default=None, help="end the run after this much sim time")
    p.add_argument("--fault", action="append", default=[], metavar="kill:NODE@T|silence:NODE@T",
                   help="inject a fault at sim time T (for tests)")
    p.add_argument("--discovery-timeout", type=float, default=None,
                   help="seconds the nodes have to find each other over DDS (default 30)")
    p.add_argument("--verify", action="store_true",
                   help="check the bag against the runtime properties and add the verdicts to the summary")
    p.add_argument("--props", type=Path, default=None,
                   help="the properties file for --verify (default config/properties/runtime.yaml; implies --verify)")
    p.add_argument("--monitor", action="store_true",
                   help="add the online monitor (runtime properties while the run goes on); its verdicts go into the summary")
    p.add_argument("--json", action="store_true", help="print the summary as one JSON line")
    p.add_argument("--keep-summaries", type=Path, default=None, metavar="DIR",
                   help="keep every node's own summary (JSON) in this folder")
    return p


def _options(args: argparse.Namespace, argv: list[str]) -> RunPlan:
    """The run's plan from the command line and the configuration folder (ModelError, ValueError on bad input)."""
    folder = TwinFolder.installed()
    cell, topics, geometry, twin = folder.cell, folder.topics, folder.geometry, folder.twin
    scenario = load_scenario(scenario_path(args.scenario, folder.scenarios), geometry, set(cell.process.constants))
    waits = [float(w) for w in args.waits.split(",")] if args.waits else None
    if waits is not None:
        scenario = scenario.with_waits(waits)
    chosen = _controller(args.controller, folder, cell, args.allow_model_mismatch)
    faults = tuple(parse_fault(f) for f in args.fault)
    bag = args.bag or Path("runs") / f"{scenario.name}-seed{args.seed}-{datetime.now(timezone.utc):%Y%m%d-%H%M%S}"
    if bag.exists():
        raise ValueError(f"--bag: expected a path that does not exist yet, found {bag}")
    bag.parent.mkdir(parents=True, exist_ok=True)
    meta = {bags.META_SEED: str(args.seed), bags.META_SCENARIO: scenario.file, bags.META_WAITS: json.dumps(scenario.waits),
            bags.META_CONTROLLER: chosen.name, bags.META_STEP: f"{twin.step:g}",
            bags.META_COMMAND: shlex.join(["python", "-m", "cobot_safety.run_graph", *argv])}
    if chosen.file is not None:
        meta[bags.META_CONTROLLER_SHA256] = hashlib.sha256(chosen.file.read_bytes()).hexdigest()
    if chosen.mismatch:
        meta[bags.META_MODEL_MISMATCH] = chosen.mismatch
    graph = GraphOptions(
        scenario=scenario.file, operators=[o.id for o in scenario.operators], seed=args.seed, rate=args.rate or 0.0,
        live=bool(args.live),
        step=twin.step, sim_limit=args.sim_limit or scenario.sim_limit or twin.sim_limit, linger=twin.linger,
        controller=chosen.name, allow_model_mismatch=bool(chosen.mismatch), constants=chosen.constants,
        bag=bag, storage=args.storage, waits=waits,
        snapshots=args.snapshots, without=list(args.without),
        silence={f.node: f.at for f in faults if f.kind is FaultKind.SILENCE}, meta=meta,
        process_status=topics[Device.PROCESS_STATUS].name, outside_members=list(args.member), robot=args.robot,
        monitor=bool(args.monitor), props=args.props)
    remaps = [*args.remap, *(ur_remaps(folder) if args.robot == "ur" else [])]
    recorded = topics.remapped(remaps)  # the names the bag holds
    checker = None
    if args.verify or args.props:
        from cobot_safety.verify.run import verify_plan

        checker = verify_plan(args.props, recorded)
    if args.monitor:  # a properties file the monitor cannot evaluate online is refused before any node starts
        from cobot_safety.monitor.fragment import online_properties
        from cobot_safety.verify.run import verify_plan

        online_properties((checker or verify_plan(args.props, recorded)).properties)
    return RunPlan(graph, recorded, scenario.name, faults, checker, engine=engine(args),
                   remaps=tuple(remaps),
                   discovery_timeout_s=DISCOVERY_TIMEOUT_S if args.discovery_timeout is None else args.discovery_timeout,
                   stamp_skew_limit=folder.nodes.recording.stamp_skew_limit)


@dataclass(frozen=True)
class ChosenController:
    """The --controller choice, read and checked against the loaded model before any node starts."""

    name: str  # what the controller node gets: the table's path, 'none' or 'always-stop'
    file: Path | None  # the policy table's file; None for a baseline
    constants: dict[str, float]  # the table's design parameters, for the people's obedience
    mismatch: str = ""  # with --allow-model-mismatch: how the table's model differs from the loaded one


def _controller(name: str | None, folder: ConfigFolder, cell: Cell, allow_mismatch: bool) -> ChosenController:
    """A baseline ('none', 'always-stop') has no table; no name means the shipped default table.

    A table synthesised from other model files than the loaded ones is refused (ModelMismatch),
    or, with --allow-model-mismatch, run with a warning."""
    if name in ("none", "always-stop"):
        return ChosenController(name, None, {})
    from cobot_safety.controller.table import PolicyTable

    file = Path(name) if name else folder.default_controller
    table = PolicyTable.load(file)
    constants = {k: float(v) for k, v in table.meta.get("constants", {}).items() if k in cell.process.parameters}
    mismatches = check_model(table.meta, model_files(recorded_cell(folder, table.meta)))
    if not mismatches:
        return ChosenController(str(file), file, constants)
    message = refusal(file, mismatches)
    if not allow_mismatch:
        raise ModelMismatch(message)
    print(f"run_graph: warning: {ALLOW_FLAG}: {message}", file=sys.stderr, flush=True)
    return ChosenController(str(file), file, constants, message)


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    code, summary, report = execute(args, sys.argv[1:] if argv is None else argv)
    if summary is not None:
        _print(summary, report, args.json)
    return code


def execute(args: argparse.Namespace, argv: list[str]) -> tuple[int, RunSummary | None, list[str]]:
    """One run in this process: (exit status, its summary, the report lines); no summary for bad input.

    A campaign's warm worker calls this test after test, so that imports and set-up are paid once;
    ``argv`` is what the bag's metadata records as the command."""
    if problem := refused(args):
        print(f"run_graph: error: {problem}", file=sys.stderr)
        return EXIT_USAGE, None, []
    with tempfile.TemporaryDirectory(prefix="cobot-run-") as tmp:
        summaries = Path(tmp)
        try:
            plan = _options(args, argv)
            nodes = build(plan.graph, summaries)
            check_faults(plan.faults, [n.name for n in nodes])
            lease = lease_domain_id(args.domain_id) if plan.engine.over_dds else None
        except (ModelError, ValueError, ConfigNotFound, DomainUnavailableError, OSError) as exc:
            print(f"run_graph: error: {exc}", file=sys.stderr)
            return EXIT_USAGE, None, []
        with lease if lease is not None else contextlib.nullcontext():
            if lease is not None:
                print(f"[launch] {lease.describe()}", file=sys.stderr, flush=True)
                if note := environment_note(args.domain_id):
                    print(f"[launch] note: {note}", file=sys.stderr, flush=True)
            wall = time.monotonic()
            outcome = _run(nodes, lease.domain_id if lease is not None else None, plan)
            wall = time.monotonic() - wall
        if args.keep_summaries is not None:
            args.keep_summaries.mkdir(parents=True, exist_ok=True)
            for path in summaries.glob("*.json"):
                shutil.copy(path, args.keep_summaries / path.name)
        summary, report = summarise(plan, nodes, summaries, outcome, wall)
    if not outcome.ok:
        return outcome.exit_code or EXIT_FAILED, summary, report
    return (0 if summary.passed else EXIT_FAILED), summary, report


def _run(nodes: list[Node], domain_id: int | None, plan: RunPlan) -> RunOutcome:
    """The nodes run by the engine the plan asks for: one process each, or all in this process
    over DDS (composed) or in memory (direct, without a domain)."""
    if plan.engine is Engine.PROCESSES:
        from cobot_safety.run.processes import run_separate

        assert domain_id is not None
        return run_separate(nodes, domain_id, plan)
    from cobot_safety.sim.spin import StopFlag

    stop = StopFlag()
    stop.install()
    if plan.engine is Engine.DIRECT:
        from cobot_safety.run.direct import run_direct

        return run_direct(nodes, plan, stop)
    from cobot_safety.run.compose import run_composed

    assert domain_id is not None
    return run_composed(nodes, domain_id, plan, stop)


def _print(summary: RunSummary, report: list[str], as_json: bool) -> None:
    if as_json:
        print(summary.dumps())
    else:
        print("\n".join(summary.lines() + ["  " + line for line in report]))


if __name__ == "__main__":
    sys.exit(main())
