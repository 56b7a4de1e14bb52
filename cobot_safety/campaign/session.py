"""One campaign from start to report: the plan, the tests still to run, coverage and the summary."""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cobot_safety.campaign.coverage import Combo, Coverage, all_combos, measure, names
from cobot_safety.campaign.rates import event_rates
from cobot_safety.campaign.report import write_report
from cobot_safety.campaign.runner import TestJob, combo_key
from cobot_safety.campaign.spec import Campaign, campaign_path, load_campaign
from cobot_safety.campaign.store import RESULT, Plan, folder_of, forget, prepare, sha256, write_json
from cobot_safety.campaign.vectors import TestVector, draw
from cobot_safety.config.folder import ConfigFolder
from cobot_safety.model.cell import Cell

BASELINES = ("none", "always-stop")


def default_table() -> Path:
    return ConfigFolder.installed().default_controller


def resolve_controller(controller: str) -> tuple[str, Path, str | None]:
    """(what run_graph gets, the table whose model gives the reachable set, its hash)."""
    from cobot_safety.controller.table import PolicyTable

    if controller in BASELINES:
        return controller, default_table(), None
    path = default_table() if controller == "default" else Path(controller)
    PolicyTable.load(path)  # a bad table is refused before any test runs (TableError, a ValueError)
    return ("default" if controller == "default" else str(path.resolve())), path, sha256(path)


@dataclass
class Session:
    out: Path
    cell: Cell
    campaign: Campaign
    plan: Plan
    table: Path
    todo: list[TestVector]
    done: list[dict[str, Any]]
    combos: list[Combo]

    @classmethod
    def open(cls, use_case: str, tests: int, seed: int, out: Path, controller: str, engine: str,
             snapshots: bool) -> Session:
        folder = ConfigFolder.installed()
        run_controller, table, table_hash = resolve_controller(controller)
        # the model the table was synthesised from: its reachable set is what the coverage counts against
        from cobot_safety.controller.provenance import recorded_cell
        from cobot_safety.controller.table import PolicyTable

        cell = recorded_cell(folder, PolicyTable.load(table).meta)
        campaign = load_campaign(campaign_path(use_case, folder.campaigns), cell)
        vectors = tuple(draw(campaign, tests, seed))
        plan = Plan(campaign.name, campaign.file, sha256(campaign.file), tuple(str(f) for f in campaign.scenarios), campaign.wait_names,
                    seed, run_controller, table_hash, sha256(folder.runtime_properties), engine, snapshots,
                    vectors, campaign.fail_on)
        todo, done = prepare(out, plan)
        return cls(out, cell, campaign, plan, table, todo, done, all_combos(campaign, cell))

    def forget(self, index: int) -> None:
        vector = next((v for v in self.plan.vectors if v.index == index), None)
        if vector is None:
            raise ValueError(f"--rerun: expected a test of this campaign (1 to {len(self.plan.vectors)}), found {index}")
        forget(self.out, index)
        self.done = [r for r in self.done if r["test"] != index]
        self.todo = [vector]  # only this one: the others stay as they are

    def run(self, jobs: int, cluster: str | None, rerun: Callable[[int], str],
            hear: Callable[[dict[str, Any]], None]) -> None:
        self.done += run_all(self.plan, self.todo, self.out, self.combos, jobs, cluster, rerun, hear)
        self.todo = []

    def finish(self, wall: float) -> dict[str, Any]:
        from cobot_safety.campaign.reachable import reachable_sets

        results = sorted(self.done, key=lambda r: r["test"])
        reachable = reachable_sets(self.cell, self.table, self.combos)
        shown = {r["test"]: {c: {tuple(v) for v in r["shown"].get(combo_key(c), [])} for c in self.combos}
                 for r in results}
        coverage = measure(self.campaign, self.cell, reachable, shown)
        report = self.out / "report.html"
        table_name = self.table.name if self.plan.controller not in BASELINES else f"{self.table.name} (the shipped controller)"
        parameters = {"use case": f"{self.campaign.name} ({Path(self.campaign.file).name})",
                      "scenario": _variants(self.campaign, results), "controller": self.plan.controller,
                      "campaign seed": str(self.plan.seed), "engine": self.plan.engine,
                      "test vector": f"{', '.join(self.campaign.wait_names)}: uniform with sum {self.campaign.total:g} s",
                      "tests fail on": ", ".join(f"{c}s" for c in self.plan.fail_on),
                      "wall time of this run": f"{wall:.0f} s"}
        hangs = {r["test"]: r["teardown_hangs"] for r in results if r.get("teardown_hangs")}
        if hangs:
            parameters["teardown hangs (not failures)"] = "; ".join(
                f"test {t}: {', '.join(nodes)}" for t, nodes in sorted(hangs.items()))
        write_report(report, f"Campaign {self.campaign.name}: {len(results)} tests", parameters, results, coverage,
                     self.cell, table_name)
        failed = [{"test": r["test"], "property": f["property"], "factor": f.get("factor"), "verdict": f["verdict"],
                   "time": f["time"], "situation": f["situation"]}
                  for r in results if r["status"] != "passed"
                  for f in (r["failures"] or [{"property": "the run", "verdict": "ERROR", "time": None,
                                               "situation": (r.get("error") or "").splitlines()[0]}])]
        situations, phases = coverage.situation_totals(), coverage.phase_totals()
        rates = event_rates(results)
        summary = {"use_case": self.campaign.name, "tests": len(results),
                   "passed": sum(r["status"] == "passed" for r in results),
                   "failed_tests": [r["test"] for r in results if r["status"] != "passed"], "failed": failed,
                   "coverage": {"situations": list(situations), "phases": list(phases),
                                "missing": _missing(coverage, self.cell)},
                   "fail_on": list(self.plan.fail_on),
                   "events": {which.value: rate.to_json() for which, rate in rates.items()},
                   "teardown_hangs": {"count": sum(len(n) for n in hangs.values()), "tests": hangs},
                   "wall_seconds": round(wall, 1), "report": str(report), "seconds": _seconds(results),
                   "retried": [r["test"] for r in results if r.get("attempts", 1) > 1]}
        write_json(self.out / "summary.json", summary)
        return summary


def run_all(plan: Plan, todo: Sequence[TestVector], out: Path, combos: Sequence[Combo], jobs: int, cluster: str | None,
            rerun: Callable[[int], str], progress: Callable[[dict[str, Any]], None]) -> list[dict[str, Any]]:
    """Run the tests, ``jobs`` at a time on warm local workers, or on a Dask cluster (``local:N``,
    ``tcp://HOST:PORT``); each result is written here as it comes, then ``progress`` hears of it."""
    # a worker elsewhere has another working directory: it gets the folders' absolute paths
    where = out if cluster is None else out.resolve()
    work = [TestJob.of(plan, v, where, combos, rerun(v.index)) for v in todo]
    run_jobs: Callable[[Sequence[TestJob], int], Iterator[dict[str, Any]]]
    if cluster is None:
        from cobot_safety.campaign.pool import run_local as run_jobs
    else:
        from cobot_safety.campaign.cluster import Cluster

        run_jobs = Cluster.parse(cluster).run
    results: list[dict[str, Any]] = []
    for result in run_jobs(work, jobs):
        folder = folder_of(out, result["test"])
        folder.mkdir(parents=True, exist_ok=True)  # a worker on another machine wrote its bag there, not here
        write_json(folder / RESULT, result)
        results.append(result)
        progress(result)
    return results


def _missing(coverage: Coverage, cell: Cell) -> dict[str, list[list[str]]]:
    """The reachable combinations no test showed, by combination, in value names."""
    covers = {c.combo: c for _, group in coverage.situations for c in group} | {c.combo: c for c in coverage.phases}
    return {combo_key(combo): [list(names(cell, combo, v)) for v in sorted(c.missing)]
            for combo, c in covers.items() if c.missing}


def _seconds(results: list[dict[str, Any]]) -> dict[str, float]:
    """Mean seconds per test: in all, the stepping of the run, and the verification."""
    def mean(key: str) -> float:
        values = [r["seconds"].get(key) or 0.0 for r in results]
        return round(sum(values) / len(values), 3) if values else 0.0

    return {"test": mean("test"), "run": mean("run"), "verify": mean("verify")}


def _variants(campaign: Campaign, results: list[dict[str, Any]]) -> str:
    """The scenario, or each variant with its weight and how many tests ran it."""
    if len(campaign.scenarios) == 1:
        return campaign.scenarios[0].name
    ran = [sum(1 for r in results if r.get("scenario") == f.name) for f in campaign.scenarios]
    return "; ".join(f"{f.name} (weight {w:.2f}, {n} tests)" for f, w, n in zip(campaign.scenarios, campaign.weights, ran, strict=True))
