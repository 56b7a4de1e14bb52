"""Run a campaign's tests: each a whole run_graph run with --verify, in a warm worker, then read back.

A test is a run_graph run (``run_graph.execute``, in the worker's own
process) with its own seed and its own leased ROS_DOMAIN_ID, writing its bag
and its log into the test's folder.  Where the worker runs is the caller's
choice (pool.py: warm processes on this machine; cluster.py: Dask workers);
whoever runs it hands back the result record, and the session writes it, so
the store's resume rule holds whatever ran the test.  After the run, the bag
is read once more where it was written: what the test showed (coverage), its
timeline, and where everybody was at each failure.
"""

from __future__ import annotations

import os
import shlex
import shutil
import socket
import sys
import time
import traceback
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from cobot_safety.campaign.coverage import Combo, shown
from cobot_safety.campaign.store import TIMELINE, Plan, folder_of
from cobot_safety.campaign.timeline import png, timeline_label
from cobot_safety.campaign.vectors import TestVector
from cobot_safety.encodings import EventClass
from cobot_safety.model.cell import Cell
from cobot_safety.model.names import SAFETY_MODE
from cobot_safety.run.summary import RunSummary
from cobot_safety.verify.check import required
from cobot_safety.verify.trace import Trace

RUN_MODULE = ("-m", "cobot_safety.run_graph")


def combo_key(combo: Combo) -> str:
    return ",".join(combo)


def run_command(plan: Plan, vector: TestVector, folder: Path) -> list[str]:
    args = [*RUN_MODULE, "--json", "--verify", "--scenario", plan.scenarios[vector.variant],
            "--waits", ",".join(f"{w:g}" for w in vector.waits), "--seed", str(vector.seed), "--bag", str(folder / "bag")]
    if plan.controller != "default":
        args += ["--controller", plan.controller]
    args += ["--engine", plan.engine]
    if plan.snapshots:
        args += ["--snapshots", str(folder / "snapshots")]
    return [sys.executable, *args]


@dataclass(frozen=True)
class TestJob:
    """One test as a worker gets it: the run_graph command (the engine is one of its options) and what
    reading the bag back needs.  Small and plain, so that it pickles to a Dask worker and goes as JSON
    to a local one."""

    vector: TestVector
    command: tuple[str, ...]
    folder: str
    scenario: str  # the variant's file name
    wait_names: tuple[str, ...]
    combos: tuple[Combo, ...]
    rerun: str
    fail_on: tuple[str, ...] = ("accident",)  # the event classes that fail the test (store.Plan.fail_on)

    @classmethod
    def of(cls, plan: Plan, vector: TestVector, out: Path, combos: Sequence[Combo], rerun: str) -> TestJob:
        folder = folder_of(out, vector.index)
        return cls(vector, tuple(run_command(plan, vector, folder)), str(folder), Path(plan.scenarios[vector.variant]).name,
                   plan.wait_names, tuple(tuple(c) for c in combos), rerun, plan.fail_on)

    def to_json(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> TestJob:
        return cls(TestVector(**{**data["vector"], "waits": tuple(data["vector"]["waits"])}), tuple(data["command"]),
                   data["folder"], data["scenario"], tuple(data["wait_names"]), tuple(tuple(c) for c in data["combos"]),
                   data["rerun"], tuple(data.get("fail_on", ("accident",))))


def record(job: TestJob, exit_code: int | None, wall: float) -> dict[str, Any]:
    """A test's result record before the run's figures: what ran, where, and how it ended."""
    vector = job.vector
    return {"test": vector.index, "vector": asdict(vector), "waits": dict(zip(job.wait_names, vector.waits, strict=True)),
            "scenario": job.scenario,
            "seed": vector.seed, "command": shlex.join(["python", *job.command[1:]]), "rerun": job.rerun,
            "exit_code": exit_code,
            "seconds": {"test": round(wall, 3)}, "failures": [], "shown": {}, "error": None, "snapshots": [],
            "worker": {"pid": os.getpid(), "host": socket.gethostname()}, "attempts": 1}


def set_error(result: dict[str, Any], folder: Path, reason: str) -> None:
    log = folder / "log.txt"
    tail = log.read_text(errors="replace")[-1500:] if log.exists() else ""
    result.update(status="error", error=f"{reason}; the end of its log:\n{tail}")


def run_one(job: TestJob, cell: Cell) -> dict[str, Any]:
    """Run one test in this process and read its bag back: its result record (written by the caller).

    The folder is cleared first: a worker lost mid-test may have left half of it."""
    folder = Path(job.folder)
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    started = time.perf_counter()
    with _stderr_to(folder / "log.txt"), _environment_kept():
        exit_code, summary = _execute(list(job.command[len(RUN_MODULE) + 1:]))
    result = record(job, exit_code, time.perf_counter() - started)
    verification = summary.verification if summary is not None else None
    if summary is None or verification is None or verification.get("verdict") == "BAD INPUT":
        reason = (verification or {}).get("error") or f"run_graph exited {exit_code}"
        set_error(result, folder, reason)
    else:
        result["summary"] = summary.figures()
        result["teardown_hangs"] = list(summary.teardown_hangs)  # reported, not a failure
        result["verification"] = verification
        result["seconds"].update(run=summary.run_wall_seconds, verify=verification.get("seconds"))
        trace = summary.trace if summary.trace is not None else trace_of(folder / "bag")
        result["shown"] = {combo_key(c): sorted(list(v) for v in shown(trace, c)) for c in job.combos}
        result["timeline"] = timeline(trace, cell)
        (folder / TIMELINE).write_bytes(png(result["timeline"], cell, timeline_label(job.vector.index)))
        bad = [p for p in verification["properties"] if fails(p, job.fail_on)]
        where = welder_distances(folder / "bag") if bad else {}
        result["failures"] = [failure(p, trace, cell, where) for p in bad]
        run_ok = summary.ok and not summary.lost
        result["status"] = "passed" if not bad and run_ok else "failed"
        if not run_ok:
            result["failures"].insert(0, {"property": "the run", "factor": None, "verdict": "FAIL", "time": None,
                                          "situation": f"{summary.reason}; lost {summary.lost}"})
    snapshots = folder / "snapshots"
    result["snapshots"] = sorted(p.name for p in snapshots.glob("*.png")) if snapshots.is_dir() else []
    return result


def fails(prop: dict[str, Any], fail_on: Sequence[str]) -> bool:
    """Whether a property's verdict fails the test: a required property that did not pass, or an incident
    property that failed where the campaign fails on incidents (otherwise it is counted, not failed)."""
    if prop["verdict"] == "PASS":
        return False
    return required(prop) or EventClass.INCIDENT.value in fail_on


def _execute(argv: list[str]) -> tuple[int, RunSummary | None]:
    """run_graph in this process: its exit status and summary (None if it made none: bad input, a crash)."""
    from cobot_safety import run_graph

    try:
        code, summary, _ = run_graph.execute(run_graph.parser().parse_args(argv), argv)
    except SystemExit as exc:  # argparse refused the options
        return (exc.code if isinstance(exc.code, int) else 2), None
    except Exception:  # a crash of the run is the test's error, not the worker's
        traceback.print_exc()
        return 1, None
    return code, summary


@contextmanager
def _environment_kept() -> Iterator[None]:
    """The worker's environment as it was: a composed run puts its domain there, and the next test leases its own."""
    saved = dict(os.environ)
    try:
        yield
    finally:
        os.environ.clear()
        os.environ.update(saved)


@contextmanager
def _stderr_to(log: Path) -> Iterator[None]:
    """The run's stderr (Python's, the C libraries', the node processes') into the test's log, as a child's was."""
    sys.stderr.flush()
    saved = os.dup(2)
    fd = os.open(log, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    try:
        os.dup2(fd, 2)
        yield
    finally:
        sys.stderr.flush()
        os.dup2(saved, 2)
        os.close(fd)
        os.close(saved)


def trace_of(bag: Path) -> Trace:
    """A test's bag as the verifier reads it (the shipped interface and properties)."""
    from cobot_safety.verify.run import load, shipped_plan

    trace, _ = load(bag, shipped_plan())
    return trace


def welder_distances(bag: Path) -> dict[str, list[tuple[float, float]]]:
    """Each person's distance to the welder's tip over time (from the bag's start, as the trace's),
    from the people's poses in the bag."""
    import math

    from rosbags.rosbag2 import Reader

    from cobot_safety.interface.topics import Device
    from cobot_safety.record.bags import log_origin, typestore
    from cobot_safety.verify.run import shipped_plan
    from cobot_twin.core.config.folder import TwinFolder
    from cobot_twin.core.human import JOINTS

    tip = TwinFolder.installed().geometry.weld_tip
    topic = shipped_plan().topics[Device.HUMANS].absolute
    x, y = JOINTS.index("base_x"), JOINTS.index("base_y")
    store, out = typestore(), {}
    with Reader(bag) as reader:
        connections = [c for c in reader.connections if c.topic == topic]
        origin = log_origin(reader)
        for connection, stamp, raw in reader.messages(connections=connections):
            msg = store.deserialize_cdr(raw, connection.msgtype)
            d = math.hypot(msg.position[x] - tip[0], msg.position[y] - tip[1])
            out.setdefault(msg.header.frame_id, []).append(((stamp - origin) * 1e-9, round(d, 2)))
    return out


def timeline(trace: Trace, cell: Cell) -> dict[str, Any]:
    """What the report plots: the phases, the safety mode, the activities and where everybody was."""
    keep = [f.phase for f in cell.factors] + [SAFETY_MODE, "ract", "wact", "rloc"]
    return {"end": trace.end, "values": {v: trace.values[v] for v in keep if v in trace.values},
            "persons": dict(trace.persons), "events": trace.events}


def _at(points: Sequence[Sequence[float]], t: float) -> int:
    value = int(points[0][1])
    for pt, pv in points:
        if pt <= t + 1e-9:
            value = int(pv)
    return value


def situation(trace: Trace, cell: Cell, t: float, distances: dict[str, list[tuple[float, float]]] | None = None) -> str:
    """Where everybody was at ``t`` (region, and how far from the welder), and what the machines did."""
    names = cell.variable_values()
    people = []
    for person, line in sorted(trace.persons.items()):
        if line and line[0][0] <= t + 1e-9:
            far = [d for when, d in (distances or {}).get(person, []) if when <= t + 1e-9]
            people.append(f"{person} at {names['hloc'][_at(line, t)]}" + (f" ({far[-1]:.1f} m from the welder)" if far else ""))
    v = {k: _at(trace.values[k], t) for k in ("ract", "rloc", "wact", SAFETY_MODE) if k in trace.values}
    machines = []
    if "ract" in v:
        machines.append(f"robot {names['ract'][v['ract']]}" + (f" at {names['rloc'][v['rloc']]}" if "rloc" in v else ""))
    if "wact" in v:
        machines.append(f"welder {names['wact'][v['wact']]}")
    if SAFETY_MODE in v:
        machines.append(f"safety mode {names['safmod'][v['safmod']]}")
    return "; ".join([", ".join(people) or "nobody in the cell", *machines])


def failure(prop: dict[str, Any], trace: Trace, cell: Cell,
            distances: dict[str, list[tuple[float, float]]] | None = None) -> dict[str, Any]:
    t = prop["first_violation"] if prop["verdict"] == "FAIL" else prop.get("open_since")
    where = situation(trace, cell, t, distances) if t is not None else ""
    if prop["verdict"] == "INCONCLUSIVE" and prop.get("obligation"):
        where = f"{where} ({prop['obligation']})" if where else prop["obligation"]
    return {"property": prop["name"], "factor": prop["factor"], "verdict": prop["verdict"], "time": t, "situation": where}
