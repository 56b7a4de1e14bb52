"""The summary of a run: what run_graph prints, and what a campaign or a benchmark reads back.

run_graph prints it as one JSON line (``--json``) or as text; the campaign
runs run_graph as a child process and reads the line back with
``RunSummary.from_json``, so the writer and every reader share one type
instead of agreeing on some thirty string keys.  The JSON keys are the
documented ones; a run whose bag is incomplete has no ``cycle_time``,
``safety_modes``, ``hard_stops`` and ``phase_changes`` (and ``factors`` and
``accidents``, ``incidents`` and ``passive_contacts`` are null), a run without ``--verify`` no ``verification``, a run
in which no node died unplanned no ``died``.

``stamp_skew`` names the topics whose header stamps are further than
config/nodes.yaml's ``recording.stamp_skew_limit`` from the time they were
recorded (a device with another clock).  It is reported, not a failure: the
figures and the verdicts come from log times, which the skew does not touch.

``teardown_hangs`` (present when not empty) names the nodes whose part of the
run was complete but whose teardown then hung (rclpy inside DDS); reported, not
a failure: the verdict comes from what the run did.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from cobot_safety.config.location import ConfigNotFound, config_dir
from cobot_safety.encodings import EventClass
from cobot_safety.record.stamps import StampSkew
from cobot_safety.run.bag_summary import FactorOutcome, read_bag
from cobot_safety.run.graph import CLOCK, MONITOR, SNOOPER, Node
from cobot_safety.run.outcome import RunOutcome
from cobot_safety.run.plan import RunPlan

if TYPE_CHECKING:
    from cobot_safety.verify.run import VerifyPlan

PASS = "PASS"
# what a run showed, without which run it was (what a campaign keeps of each test)
FIGURES = ("accidents", "incidents", "passive_contacts", "factors", "cycle_completed", "cycle_time", "safety_modes", "hard_stops", "sim_seconds",
           "wall_seconds", "run_wall_seconds", "real_time_factor", "lost", "dropped", "reason", "ok")


@dataclass(frozen=True)
class Death:
    """A node that ended unplanned (killed from outside, crashed) while the others went on."""

    how: str  # "killed by SIGKILL", "exit code 1", "raised ValueError: ..."
    at: float | None  # the sim time it left the run (the clock dropped it), if known

    def __str__(self) -> str:
        return f"({self.how})" + (f" at {self.at:g} s sim" if self.at is not None else "")


@dataclass(frozen=True)
class RunSummary:
    bag: str
    seed: int
    scenario: str
    controller: str  # the policy table's path, "none", "always-stop" or "default"
    nodes: list[str]
    processes: int
    composed: bool
    ok: bool  # the hosts and the clock ended the run as planned
    reason: str  # why the run ended
    sim_seconds: float
    wall_seconds: float  # run_graph from the first node's start to the last one's end
    run_wall_seconds: float  # the lockstep stepping alone
    real_time_factor: float | None
    dropped: dict[str, str]  # member -> why it left the run
    killed: dict[str, float]  # node -> sim time a kill fault ended it
    recorded: dict[str, int]  # topic -> messages in the bag
    lost: dict[str, Any]  # topic -> messages published but not recorded (or why the bag is incomplete)
    cycle_completed: bool
    # None when the snooper did not finish its bag: nothing below was read from it
    accidents: list[dict[str, Any]] | None = None  # RC, WS (encodings.EventClass: each event's class)
    incidents: list[dict[str, Any]] | None = None  # RT: an active touch within the mode's limits
    passive_contacts: list[dict[str, Any]] | None = None  # a person touched a robot standing still in a stop mode
    factors: dict[str, FactorOutcome] | None = None
    cycle_time: float | None = None
    safety_modes: dict[str, float] | None = None  # seconds in each mode
    hard_stops: int | None = None
    phase_changes: list[tuple[float, str, str]] | None = None  # (time, factor, phase)
    verification: dict[str, Any] | None = None  # the verifier's JSON, with --verify
    died: dict[str, Death] = field(default_factory=dict)  # node -> its unplanned end; the run fails
    stamp_skew: dict[str, StampSkew] | None = None  # topic -> its messages stamped off their log time
    teardown_hangs: list[str] = field(default_factory=list)  # nodes that hung in teardown after a complete run
    monitor: dict[str, Any] | None = None  # with --monitor: its final verdicts and when each FAIL was known
    # the verifier's reading of the bag (verify.trace.Trace), for a caller in this process; never in the JSON:
    # a campaign's worker takes its coverage and timeline from it instead of reading the bag once more
    trace: Any = field(default=None, repr=False, compare=False)

    @property
    def bag_read(self) -> bool:
        return self.factors is not None

    @property
    def passed(self) -> bool:
        """The run ended as planned, lost nothing, and (with --verify) every property holds."""
        verdict = PASS if self.verification is None else self.verification.get("verdict")
        return self.ok and not self.lost and verdict == PASS

    def to_json(self) -> dict[str, Any]:
        data: dict[str, Any] = {
            "bag": self.bag, "seed": self.seed, "scenario": self.scenario, "controller": self.controller,
            "nodes": list(self.nodes), "processes": self.processes, "composed": self.composed, "ok": self.ok,
            "reason": self.reason, "sim_seconds": self.sim_seconds, "wall_seconds": self.wall_seconds,
            "run_wall_seconds": self.run_wall_seconds, "real_time_factor": self.real_time_factor,
            "dropped": dict(self.dropped), "killed": dict(self.killed), "recorded": dict(self.recorded),
            "lost": dict(self.lost), "cycle_completed": self.cycle_completed, "accidents": self.accidents,
            "incidents": self.incidents, "passive_contacts": self.passive_contacts,
            "factors": None if self.factors is None else {k: v.to_json() for k, v in sorted(self.factors.items())}}
        if self.bag_read:
            data.update(cycle_time=self.cycle_time, safety_modes=self.safety_modes, hard_stops=self.hard_stops,
                        phase_changes=[list(c) for c in self.phase_changes or []],
                        stamp_skew={k: v.to_json() for k, v in (self.stamp_skew or {}).items()})
        if self.verification is not None:
            data["verification"] = self.verification
        if self.died:
            data["died"] = {k: {"how": d.how, "at": d.at} for k, d in self.died.items()}
        if self.teardown_hangs:
            data["teardown_hangs"] = list(self.teardown_hangs)
        if self.monitor is not None:
            data["monitor"] = self.monitor
        return data

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> RunSummary:
        factors = data["factors"]
        changes = data.get("phase_changes")
        skew = data.get("stamp_skew")
        return cls(
            bag=data["bag"], seed=data["seed"], scenario=data["scenario"], controller=data["controller"],
            nodes=list(data["nodes"]), processes=data["processes"], composed=data["composed"], ok=data["ok"],
            reason=data["reason"], sim_seconds=data["sim_seconds"], wall_seconds=data["wall_seconds"],
            run_wall_seconds=data["run_wall_seconds"], real_time_factor=data["real_time_factor"],
            dropped=data["dropped"], killed=data["killed"], recorded=data["recorded"], lost=data["lost"],
            cycle_completed=data["cycle_completed"], accidents=data["accidents"],
            incidents=data.get("incidents"), passive_contacts=data.get("passive_contacts"),
            factors=None if factors is None else {k: FactorOutcome(**v) for k, v in factors.items()},
            cycle_time=data.get("cycle_time"), safety_modes=data.get("safety_modes"), hard_stops=data.get("hard_stops"),
            phase_changes=None if changes is None else [(t, f, p) for t, f, p in changes],
            verification=data.get("verification"),
            died={k: Death(d["how"], d["at"]) for k, d in data.get("died", {}).items()},
            stamp_skew=None if skew is None else {k: StampSkew.from_json(v) for k, v in skew.items()},
            teardown_hangs=list(data.get("teardown_hangs", [])), monitor=data.get("monitor"))

    def figures(self) -> dict[str, Any]:
        """The JSON of FIGURES (null where the bag did not give one)."""
        data = self.to_json()
        return {k: data.get(k) for k in FIGURES}

    def dumps(self) -> str:
        """The one JSON line run_graph prints with --json."""
        return json.dumps(self.to_json(), sort_keys=True)

    def lines(self) -> list[str]:
        """The text run_graph prints without --json (the verifier's report goes below)."""
        out = [f"cobot_safety twin: scenario {self.scenario}, seed {self.seed}, controller {_shown(self.controller)}",
               f"  {len(self.nodes)} nodes in {self.processes} process(es); {self.sim_seconds:.1f} s sim in "
               f"{self.run_wall_seconds:.1f} s wall ({self.real_time_factor}x real time); {self.reason}"]
        out += [f"  died: {name} {death}" for name, death in self.died.items()]
        if self.factors is not None:
            for name, f in sorted(self.factors.items()):
                out.append(f"  {name}: activated {f.activated}, mitigated {f.mitigated}, resumed {f.resumed}")
            for label, events in (("accidents", self.accidents), ("incidents", self.incidents),
                                  ("passive contacts", self.passive_contacts)):
                out.append(f"  {label}: {len(events or [])}"
                           + "".join(f"\n    {a['time']:.2f} s {a['description']}" for a in events or []))
            out.append(f"  cycle completed: {self.cycle_completed}" + (f" at {self.cycle_time:.1f} s" if self.cycle_time else ""))
            out.append("  safety modes: " + ", ".join(f"{k} {v:.1f} s" for k, v in (self.safety_modes or {}).items()))
        out.append(f"  bag: {self.bag} ({sum(self.recorded.values())} messages on {len(self.recorded)} topics, "
                   + ("nothing lost" if not self.lost else f"LOST {self.lost}") + ")")
        for topic, skew in sorted((self.stamp_skew or {}).items()):
            out.append(f"  stamp skew: {skew.describe(topic)}")
        if self.dropped:
            out.append("  left the run: " + "; ".join(f"{k}: {v}" for k, v in self.dropped.items()))
        if self.teardown_hangs:
            out.append("  teardown hung after a complete run (not a failure): " + ", ".join(self.teardown_hangs))
        if self.monitor is not None:
            fails = ", ".join(f"{n} (first violation {t:.3f} s, known at {self.monitor['known_at'].get(n, float('nan')):.3f} s)"
                              for n, t in self.monitor["first_violation"].items())
            out.append(f"  monitor: {self.monitor['verdict']}" + (f": {fails}" if fails else ""))
        return out


def _shown(controller: str) -> str:
    """A controller file inside the installed configuration, as the checkout names it."""
    try:
        return "config/" + str(Path(controller).relative_to(config_dir()))
    except (ValueError, ConfigNotFound):
        return controller


def _read(path: Path) -> dict[str, Any]:
    """A node's own summary; empty when the node did not write one (it crashed, or was killed)."""
    try:
        return json.loads(path.read_text())
    except (OSError, json.JSONDecodeError):
        return {}


def summarise(plan: RunPlan, nodes: list[Node], summaries: Path, outcome: RunOutcome,
              wall: float) -> tuple[RunSummary, list[str]]:
    """The run's summary, from the hosts' outcome, the clock's and the snooper's own summaries and the bag;
    and the verifier's report (the properties that did not pass), for the text output."""
    opts = plan.graph
    clock = _read(summaries / f"{CLOCK}.json")
    snooper = _read(summaries / f"{SNOOPER}.json")
    bag = Path(snooper.get("bag", str(opts.bag)))
    sim = float(clock.get("sim_seconds", 0.0))
    run_wall = float(clock.get("run_wall_seconds", 0.0))
    common: dict[str, Any] = dict(
        bag=str(bag), seed=opts.seed, scenario=plan.scenario, controller=opts.controller or "default",
        nodes=[n.name for n in nodes], processes=outcome.processes, composed=plan.engine.one_process,
        ok=bool(outcome.ok and clock.get("ok")), reason=clock.get("reason", outcome.reason), sim_seconds=sim,
        wall_seconds=round(wall, 3), run_wall_seconds=round(run_wall, 3),
        real_time_factor=round(sim / run_wall, 2) if run_wall > 0 else None, dropped=clock.get("dropped", {}),
        killed=outcome.killed, died=_deaths(outcome, clock), teardown_hangs=list(outcome.teardown_hangs))
    if MONITOR in common["nodes"]:
        common["monitor"] = _monitor(_read(summaries / f"{MONITOR}.json"))
    if not (snooper.get("complete") and bag.exists()):
        return RunSummary(**common, recorded=snooper.get("recorded", {}), cycle_completed=False,
                          lost={"bag": "incomplete: the snooper did not finish"}), []
    read = read_bag(bag, plan.topics, plan.stamp_skew_limit)
    published = snooper.get("published", {})
    lost = {t: n - read.recorded.get(t, 0) for t, n in published.items() if read.recorded.get(t, 0) != n}
    verification, report, trace = _verify(bag, plan.checker) if plan.checker is not None else (None, [], None)
    return RunSummary(**common, recorded=read.recorded, lost=lost, cycle_completed=read.cycle_completed,
                      accidents=read.of_class(EventClass.ACCIDENT),
                      incidents=read.of_class(EventClass.INCIDENT), passive_contacts=read.of_class(EventClass.PASSIVE),
                      factors=dict(read.factors), cycle_time=read.cycle_time,
                      safety_modes=read.safety_modes, hard_stops=read.hard_stops,
                      phase_changes=list(read.phase_changes), verification=verification,
                      stamp_skew=dict(read.stamp_skew), trace=trace), report


def _monitor(own: dict[str, Any]) -> dict[str, Any]:
    """The monitor's verdicts as the run's summary gives them (empty when it wrote no summary)."""
    from cobot_safety.verify.check import overall

    verdicts = own.get("verdicts", [])
    return {"verdict": overall(verdicts) if verdicts else "NONE", "properties": {v["name"]: v["verdict"] for v in verdicts},
            "first_violation": {v["name"]: v["first_violation"] for v in verdicts if v["verdict"] == "FAIL"},
            "known_at": dict(own.get("known_at", {})), "messages": own.get("messages", 0)}


def _deaths(outcome: RunOutcome, clock: dict[str, Any]) -> dict[str, Death]:
    """The host says how a node ended; the clock, when it dropped it from the run."""
    left_at = clock.get("dropped_at", {})
    return {name: Death(how, left_at.get(name)) for name, how in outcome.died.items()}


def _verify(bag: Path, checker: VerifyPlan) -> tuple[dict[str, Any], list[str], Any]:
    """The verdicts on the bag just recorded, their report (the properties that did not pass), and the trace read."""
    from cobot_safety.verify.run import lines, verify
    from cobot_safety.verify.trace import BadBag

    try:
        result = verify(bag, checker)
    except BadBag as exc:
        return {"verdict": "BAD INPUT", "error": str(exc)}, [f"verification: error: {exc}"], None
    return result.to_json(), lines(result, title="verification", passes=False), result.trace
