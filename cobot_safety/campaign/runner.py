"""Run a campaign's tests: each a whole run_graph run with --verify, in parallel, then read back.

A test is a child process (``python -m cobot_safety.run_graph --json --verify``)
with its own seed and its own leased ROS_DOMAIN_ID, writing its bag into the
test's folder.  The child dies with the campaign (PR_SET_PDEATHSIG), so an
interrupted campaign leaves no run behind to write into a folder that the
restart clears.  After the run, the bag is read once more here: what the
test showed (coverage), its timeline, and where everybody was at each
failure.
"""

from __future__ import annotations

import ctypes
import json
import shlex
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ThreadPoolExecutor, wait
from dataclasses import asdict
from pathlib import Path
from typing import Any

from cobot_safety.campaign.coverage import Combo, shown
from cobot_safety.campaign.store import RESULT, Plan, folder_of, write_json
from cobot_safety.campaign.vectors import TestVector
from cobot_safety.model.cell import Cell
from cobot_safety.model.names import SAFETY_MODE
from cobot_safety.run.summary import RunSummary
from cobot_safety.verify.trace import Trace

PR_SET_PDEATHSIG = 1
RUN_TIMEOUT_S = 900.0


def combo_key(combo: Combo) -> str:
    return ",".join(combo)


def run_command(plan: Plan, vector: TestVector, folder: Path) -> list[str]:
    args = ["-m", "cobot_safety.run_graph", "--json", "--verify", "--scenario", plan.scenarios[vector.variant],
            "--waits", ",".join(f"{w:g}" for w in vector.waits), "--seed", str(vector.seed), "--bag", str(folder / "bag")]
    if plan.controller != "default":
        args += ["--controller", plan.controller]
    args += ["--engine", plan.engine]
    if plan.snapshots:
        args += ["--snapshots", str(folder / "snapshots")]
    return [sys.executable, *args]


def _die_with_parent() -> None:
    ctypes.CDLL(None).prctl(PR_SET_PDEATHSIG, signal.SIGTERM)


class Children:
    """The running tests' processes, so that an interrupted campaign stops them and records nothing."""

    def __init__(self) -> None:
        self.stopping = threading.Event()
        self._lock = threading.Lock()
        self._running: set[subprocess.Popen[str]] = set()

    def run(self, command: list[str], log: Path) -> tuple[int, str] | None:
        """(exit code, stdout), or None when the campaign is stopping."""
        with open(log, "w") as err:
            child = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=err, text=True, preexec_fn=_die_with_parent)
            with self._lock:
                self._running.add(child)
            try:
                stdout, _ = child.communicate(timeout=RUN_TIMEOUT_S)
            except subprocess.TimeoutExpired:
                child.kill()
                stdout, _ = child.communicate()
                stdout += "\n"  # no summary: the test records an error
            finally:
                with self._lock:
                    self._running.discard(child)
        return None if self.stopping.is_set() else (child.returncode, stdout)

    def stop(self) -> None:
        self.stopping.set()
        with self._lock:
            for child in self._running:
                child.terminate()


def run_test(plan: Plan, vector: TestVector, out: Path, cell: Cell, combos: Sequence[Combo], rerun: str,
             children: Children) -> dict[str, Any] | None:
    """Run one test and write its result (the last file of its folder); None if the campaign stopped meanwhile."""
    folder = folder_of(out, vector.index)
    folder.mkdir(parents=True, exist_ok=True)
    command = run_command(plan, vector, folder)
    started = time.perf_counter()
    done = children.run(command, folder / "log.txt")
    if done is None:
        return None
    exit_code, stdout = done
    wall = time.perf_counter() - started
    result: dict[str, Any] = {
        "test": vector.index, "vector": asdict(vector), "waits": dict(zip(plan.wait_names, vector.waits, strict=True)),
        "scenario": Path(plan.scenarios[vector.variant]).name,
        "seed": vector.seed, "command": shlex.join(["python", *command[1:]]), "rerun": rerun, "exit_code": exit_code,
        "seconds": {"test": round(wall, 3)}, "failures": [], "shown": {}, "error": None}
    summary = _summary(stdout)
    verification = summary.verification if summary is not None else None
    if summary is None or verification is None or verification.get("verdict") == "BAD INPUT":
        tail = (folder / "log.txt").read_text()[-1500:]
        reason = (verification or {}).get("error") or f"run_graph exited {exit_code}"
        result.update(status="error", error=f"{reason}; the end of its log:\n{tail}")
    else:
        result["summary"] = summary.figures()
        result["teardown_hangs"] = list(summary.teardown_hangs)  # reported, not a failure
        result["verification"] = verification
        result["seconds"].update(run=summary.run_wall_seconds, verify=verification.get("seconds"))
        trace = trace_of(folder / "bag")
        result["shown"] = {combo_key(c): sorted(list(v) for v in shown(trace, c)) for c in combos}
        result["timeline"] = timeline(trace, cell)
        bad = [p for p in verification["properties"] if p["verdict"] != "PASS"]
        where = welder_distances(folder / "bag") if bad else {}
        result["failures"] = [failure(p, trace, cell, where) for p in bad]
        run_ok = summary.ok and not summary.lost
        result["status"] = "passed" if verification["verdict"] == "PASS" and run_ok else "failed"
        if not run_ok:
            result["failures"].insert(0, {"property": "the run", "factor": None, "verdict": "FAIL", "time": None,
                                          "situation": f"{summary.reason}; lost {summary.lost}"})
    snapshots = folder / "snapshots"
    result["snapshots"] = sorted(p.name for p in snapshots.glob("*.png")) if snapshots.is_dir() else []
    write_json(folder / RESULT, result)
    return result


def _summary(stdout: str) -> RunSummary | None:
    """The run's summary: run_graph's last JSON line (None if it printed none, or not a summary)."""
    for line in reversed(stdout.strip().splitlines()):
        try:
            data = json.loads(line)
        except json.JSONDecodeError:
            continue
        try:
            return RunSummary.from_json(data)
        except (KeyError, TypeError, AttributeError):
            return None
    return None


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
            "persons": dict(trace.persons), "accidents": trace.accidents}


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


def run_all(plan: Plan, todo: Sequence[TestVector], out: Path, cell: Cell, combos: Sequence[Combo], jobs: int,
            rerun: Callable[[int], str], progress: Callable[[dict[str, Any]], None]) -> list[dict[str, Any]]:
    """Run the tests, ``jobs`` at a time; ``progress`` hears of each result as it comes."""
    results: list[dict[str, Any]] = []
    pending = list(todo)
    children = Children()
    with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        running: set[Future[dict[str, Any] | None]] = set()
        try:
            while pending or running:
                while pending and len(running) < jobs:
                    v = pending.pop(0)
                    running.add(pool.submit(run_test, plan, v, out, cell, combos, rerun(v.index), children))
                finished, running = wait(running, return_when=FIRST_COMPLETED)
                for future in finished:
                    result = future.result()
                    if result is not None:
                        results.append(result)
                        progress(result)
        except BaseException:
            children.stop()
            raise
    return results
