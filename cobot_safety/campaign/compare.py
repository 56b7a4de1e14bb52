"""Utility in the twin (RQ2): the same test vectors under the synthesised controller, always-stop and none
(or under the controllers --controllers names: another policy table beside the shipped one, say).

Each controller's tests are a campaign of their own under DIR/<controller>/
(restartable like any other).  The comparison puts side by side what the
twin measured (accidents, hard stops, the time to complete the cycle, the
time in each safety mode) and what the model says of the same controller
(Table 6: productivity and risk, MDP setting, the table's constants).
always-stop is not a point of the design space, so the model has no figure
for it.

The policy tables compared are the controllers under test; none and
always-stop are baselines.  The comparison fails (exit 1) only where a
controller under test fails a test: a property the campaign requires.  What
the tests happened to show (whether none had an accident in these tests,
whether a table completed the cycle faster than always-stop) depends on the
draw: those are findings, reported in the page and the JSON, never the exit
status.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from html import escape
from pathlib import Path
from statistics import mean
from typing import Any

from cobot_safety.campaign.rates import FIGURE, event_rates
from cobot_safety.config.folder import ConfigFolder

ORDER = ("default", "always-stop", "none")
BASELINES = ("always-stop", "none")


def twin_figures(results: list[dict[str, Any]]) -> dict[str, Any]:
    summaries = [r.get("summary") or {} for r in results]
    cycles = [s["cycle_time"] for s in summaries if s.get("cycle_time")]
    modes: dict[str, list[float]] = {}
    for s in summaries:
        for mode, seconds in (s.get("safety_modes") or {}).items():
            modes.setdefault(mode, []).append(seconds)
    rates = event_rates(results)
    events = {FIGURE[which]: rate.events for which, rate in rates.items()}
    tests_with = {f"tests_with_{FIGURE[which]}": rate.tests_with for which, rate in rates.items()}
    return {"tests": len(results), "passed": sum(r["status"] == "passed" for r in results), **events, **tests_with,
            "rates": {FIGURE[which]: rate.to_json() for which, rate in rates.items()},
            "hard_stops": round(mean([s.get("hard_stops") or 0 for s in summaries]), 2) if summaries else 0.0,
            "cycles_completed": len(cycles), "cycle_time": round(mean(cycles), 2) if cycles else None,
            "safety_modes": {m: round(sum(v) / len(results), 2) for m, v in sorted(modes.items())}}


def folder_name(controller: str) -> str:
    """Where a controller's campaign goes under the comparison's folder: a table by its file's stem."""
    return controller if controller in ORDER else Path(controller).stem


def _table_figures(path: Path) -> dict[str, float]:
    """Table 6's productivity and risk of a policy table's configuration, in the model it was synthesised from."""
    from cobot_safety.controller.provenance import recorded_cell
    from cobot_safety.synthesis.generation.design_space import parse_controller
    from cobot_safety.synthesis.storm.evaluate import Evaluator

    table = json.loads(path.read_text())
    cell = recorded_cell(ConfigFolder.installed(), table)
    config = parse_controller(cell, ",".join(f"{k}={v}" for k, v in table["configuration"].items()))
    figures = Evaluator(cell, "mdp", table.get("constants", {})).evaluate([config])[0]
    return {"productivity": figures.productivity, "risk": figures.risk, "states": figures.states}


def model_figures(controllers: tuple[str, ...] = ORDER) -> dict[str, dict[str, float] | None]:
    """Table 6's productivity and risk of each controller: a table's in its own model, none's in the case study's."""
    from cobot_safety.campaign.session import default_table
    from cobot_safety.model.cell import load_cell
    from cobot_safety.synthesis.generation.generator import Configuration
    from cobot_safety.synthesis.storm.evaluate import Evaluator

    out: dict[str, dict[str, float] | None] = {}
    for controller in controllers:
        if controller == "always-stop":
            out[controller] = None
        elif controller == "none":
            cell = load_cell(ConfigFolder.installed().risk_model)
            none = Evaluator(cell, "mdp", {}).evaluate([Configuration(False)])[0]
            out[controller] = {"productivity": none.productivity, "risk": none.risk, "states": none.states}
        else:
            out[controller] = _table_figures(default_table() if controller == "default" else Path(controller))
    return out


def compare(use_case: str, tests: int, seed: int, out: Path, jobs: int, engine: str,
            command: Callable[[str, Path], list[str]], run_campaign: Callable[..., dict[str, Any]],
            controllers: tuple[str, ...] = ORDER) -> dict[str, Any]:
    runs: dict[str, dict[str, Any]] = {}
    for controller in controllers:
        folder = out / folder_name(controller)
        summary = run_campaign(use_case, tests, seed, folder, controller, jobs, engine, False, None,
                               f"{use_case}/{folder_name(controller)}", command(controller, folder))
        results = [json.loads(p.read_text()) for p in sorted((folder / "tests").glob("*/result.json"))]
        runs[controller] = {"summary": summary, "twin": twin_figures(results)}
    model = model_figures(controllers)
    found = findings({c: runs[c]["twin"] for c in controllers})
    tested = under_test(controllers)
    failed = [folder_name(c) for c in tested if runs[c]["twin"]["passed"] < runs[c]["twin"]["tests"]]
    report = out / "report.html"
    _write(report, use_case, tests, seed, runs, model, found, controllers)
    summary = {"use_case": use_case, "tests": tests, "seed": seed, "ok": not failed, "findings": found,
               "under_test": [folder_name(c) for c in tested], "failed": failed,
               "controllers": {folder_name(c): {**runs[c]["twin"], "model": model[c], "report": runs[c]["summary"]["report"]}
                               for c in controllers},
               "report": str(report)}
    (out / "summary.json").write_text(json.dumps(summary, indent=1, sort_keys=True))
    return summary


def under_test(controllers: tuple[str, ...]) -> list[str]:
    """The controllers under test: the policy tables (the baselines are there to be compared with)."""
    return [c for c in controllers if c not in BASELINES]


def findings(twin: dict[str, dict[str, Any]]) -> dict[str, bool]:
    """What these tests showed, each a statement that held or did not: whether each table had no accident
    and, beside always-stop, completed the cycle faster; whether none had an accident.  They depend on the
    draw (6 tests of seed 3 gave none no accident), so they are reported, not judged."""
    found: dict[str, bool] = {}
    for c in under_test(tuple(twin)):
        name = "the synthesised controller" if c == "default" else folder_name(c)
        found[f"{name} had no accident in these tests"] = twin[c]["accidents"] == 0
        if "always-stop" in twin:
            faster = (twin[c]["cycle_time"] or 1e9) < (twin["always-stop"]["cycle_time"] or 1e9)
            found[f"{'it' if c == 'default' else name} completed the cycle faster than always-stop"] = faster
    if "none" in twin:
        found["none had an accident in these tests"] = twin["none"]["accidents"] > 0
    return found


def _write(path: Path, use_case: str, tests: int, seed: int, runs: dict[str, Any], model: dict[str, Any],
           found: dict[str, bool], controllers: tuple[str, ...]) -> None:
    modes = sorted({m for r in runs.values() for m in r["twin"]["safety_modes"]})
    head = "".join(f"<th>{escape(folder_name(c))}</th>" for c in controllers)

    def row(label: str, cells: list[str]) -> str:
        return f"<tr><th>{escape(label)}</th>" + "".join(f"<td>{escape(x)}</td>" for x in cells) + "</tr>"

    def fmt(x: Any, unit: str = "") -> str:
        return "—" if x is None else (f"{x:.2f}{unit}" if isinstance(x, float) else f"{x}{unit}")

    twin = [runs[c]["twin"] for c in controllers]
    rows = [row("tests passed", [f"{t['passed']} of {t['tests']}" for t in twin]),
            *(row(f"{key.replace('_', ' ')} (tests with one; per 1,000 tests, 95 % interval)",
                  [_rate(t["rates"][key]) for t in twin]) for key in FIGURE.values()),
            row("hard stops per test", [fmt(t["hard_stops"]) for t in twin]),
            row("cycles completed", [f"{t['cycles_completed']} of {t['tests']}" for t in twin]),
            row("mean time to complete the cycle", [fmt(t["cycle_time"], " s") for t in twin])]
    rows += [row(f"mean time in {m}", [fmt(t["safety_modes"].get(m, 0.0), " s") for t in twin]) for m in modes]
    rows += [row("model: productivity (Table 6)", [fmt(model[c]["productivity"]) if model[c] else "not in the design space"
                                                    for c in controllers]),
             row("model: risk (Table 6)", [fmt(model[c]["risk"]) if model[c] else "not in the design space" for c in controllers]),
             row("model: states (MDP)", [fmt(model[c]["states"]) if model[c] else "—" for c in controllers])]
    links = "".join(f"<li><a href='{escape(folder_name(c))}/report.html'>{escape(folder_name(c))}</a></li>" for c in controllers)
    verdicts = "".join(f"<li>{escape(k)}: {'yes' if ok else 'no'}</li>" for k, ok in found.items())
    html = ("<!DOCTYPE html><html><head><meta charset='utf-8'><title>compare</title><style>"
            "body{font-family:sans-serif;margin:1.5em}table{border-collapse:collapse}td,th{border:1px solid #bbb;"
            "padding:3px 8px}.passed{color:#070}.failed{color:#b00}</style></head><body>"
            f"<h1>Utility in the twin: use case {escape(use_case)}, {tests} test vectors, seed {seed}</h1>"
            f"<p>The same vectors under each controller. The model's figures are Table 6's (MDP setting, the shipped "
            f"table's constants).</p><table><tr><th></th>{head}</tr>{''.join(rows)}</table>"
            f"<h2>Findings of these tests</h2><p>What these test vectors showed; another draw may show otherwise, "
            f"so they do not fail the comparison.</p><ul>{verdicts}</ul>"
            f"<p>Each controller's own campaign report:</p><ul>{links}</ul></body></html>")
    path.write_text(html)


def _rate(rate: dict[str, Any]) -> str:
    lo, hi = rate["interval_95"]
    return f"{rate['events']} ({rate['tests_with']}); {rate['per_1000_tests']:.1f} ({lo:.1f} to {hi:.1f})"
