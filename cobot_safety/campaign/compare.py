"""Utility in the twin (RQ2): the same test vectors under the synthesised controller, always-stop and none.

Each controller's tests are a campaign of their own under DIR/<controller>/
(restartable like any other).  The comparison puts side by side what the
twin measured (accidents, hard stops, the time to complete the cycle, the
time in each safety mode) and what the model says of the same controller
(Table 6: productivity and risk, MDP setting, the table's constants).
always-stop is not a point of the design space, so the model has no figure
for it.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from html import escape
from pathlib import Path
from statistics import mean
from typing import Any

from cobot_safety.config.folder import ConfigFolder

ORDER = ("default", "always-stop", "none")


def twin_figures(results: list[dict[str, Any]]) -> dict[str, Any]:
    summaries = [r.get("summary") or {} for r in results]
    cycles = [s["cycle_time"] for s in summaries if s.get("cycle_time")]
    modes: dict[str, list[float]] = {}
    for s in summaries:
        for mode, seconds in (s.get("safety_modes") or {}).items():
            modes.setdefault(mode, []).append(seconds)
    return {"tests": len(results), "passed": sum(r["status"] == "passed" for r in results),
            "tests_with_accidents": sum(bool(s.get("accidents")) for s in summaries),
            "accidents": sum(len(s.get("accidents") or []) for s in summaries),
            "hard_stops": round(mean([s.get("hard_stops") or 0 for s in summaries]), 2) if summaries else 0.0,
            "cycles_completed": len(cycles), "cycle_time": round(mean(cycles), 2) if cycles else None,
            "safety_modes": {m: round(sum(v) / len(results), 2) for m, v in sorted(modes.items())}}


def model_figures() -> dict[str, dict[str, float] | None]:
    """Table 6's productivity and risk of the shipped controller and of none."""
    from cobot_safety.campaign.session import default_table
    from cobot_safety.model.cell import load_cell
    from cobot_safety.synthesis.generation.design_space import parse_controller
    from cobot_safety.synthesis.generation.generator import Configuration
    from cobot_safety.synthesis.storm.evaluate import Evaluator

    cell = load_cell(ConfigFolder.installed().risk_model)
    table = json.loads(default_table().read_text())
    config = parse_controller(cell, ",".join(f"{k}={v}" for k, v in table["configuration"].items()))
    shipped, none = Evaluator(cell, "mdp", table.get("constants", {})).evaluate([config, Configuration(False)])
    return {"default": {"productivity": shipped.productivity, "risk": shipped.risk},
            "always-stop": None, "none": {"productivity": none.productivity, "risk": none.risk}}


def compare(use_case: str, tests: int, seed: int, out: Path, jobs: int, engine: str,
            command: Callable[[str, Path], list[str]], run_campaign: Callable[..., dict[str, Any]]) -> dict[str, Any]:
    runs: dict[str, dict[str, Any]] = {}
    for controller in ORDER:
        folder = out / controller
        summary = run_campaign(use_case, tests, seed, folder, controller, jobs, engine, False, None,
                               f"{use_case}/{controller}", command(controller, folder))
        results = [json.loads(p.read_text()) for p in sorted((folder / "tests").glob("*/result.json"))]
        runs[controller] = {"summary": summary, "twin": twin_figures(results)}
    model = model_figures()
    shipped, stop, none = (runs[c]["twin"] for c in ORDER)
    checks = {"the synthesised controller has no accident": shipped["accidents"] == 0,
              "it completes the cycle faster than always-stop": (shipped["cycle_time"] or 1e9) < (stop["cycle_time"] or 1e9),
              "none has accidents": none["accidents"] > 0}
    report = out / "report.html"
    _write(report, use_case, tests, seed, runs, model, checks)
    summary = {"use_case": use_case, "tests": tests, "seed": seed, "ok": all(checks.values()), "checks": checks,
               "controllers": {c: {**runs[c]["twin"], "model": model[c], "report": runs[c]["summary"]["report"]}
                               for c in ORDER},
               "report": str(report)}
    (out / "summary.json").write_text(json.dumps(summary, indent=1, sort_keys=True))
    return summary


def _write(path: Path, use_case: str, tests: int, seed: int, runs: dict[str, Any], model: dict[str, Any],
           checks: dict[str, bool]) -> None:
    modes = sorted({m for r in runs.values() for m in r["twin"]["safety_modes"]})
    head = "".join(f"<th>{escape(c)}</th>" for c in ORDER)

    def row(label: str, cells: list[str]) -> str:
        return f"<tr><th>{escape(label)}</th>" + "".join(f"<td>{escape(x)}</td>" for x in cells) + "</tr>"

    def fmt(x: Any, unit: str = "") -> str:
        return "—" if x is None else (f"{x:.2f}{unit}" if isinstance(x, float) else f"{x}{unit}")

    twin = [runs[c]["twin"] for c in ORDER]
    rows = [row("tests passed", [f"{t['passed']} of {t['tests']}" for t in twin]),
            row("accidents (tests with one)", [f"{t['accidents']} ({t['tests_with_accidents']})" for t in twin]),
            row("hard stops per test", [fmt(t["hard_stops"]) for t in twin]),
            row("cycles completed", [f"{t['cycles_completed']} of {t['tests']}" for t in twin]),
            row("mean time to complete the cycle", [fmt(t["cycle_time"], " s") for t in twin])]
    rows += [row(f"mean time in {m}", [fmt(t["safety_modes"].get(m, 0.0), " s") for t in twin]) for m in modes]
    rows += [row("model: productivity (Table 6)", [fmt(model[c]["productivity"]) if model[c] else "not in the design space"
                                                    for c in ORDER]),
             row("model: risk (Table 6)", [fmt(model[c]["risk"]) if model[c] else "not in the design space" for c in ORDER])]
    links = "".join(f"<li><a href='{escape(c)}/report.html'>{escape(c)}</a></li>" for c in ORDER)
    verdicts = "".join(f"<li class='{'passed' if ok else 'failed'}'>{escape(k)}: {'yes' if ok else 'NO'}</li>"
                       for k, ok in checks.items())
    html = ("<!DOCTYPE html><html><head><meta charset='utf-8'><title>compare</title><style>"
            "body{font-family:sans-serif;margin:1.5em}table{border-collapse:collapse}td,th{border:1px solid #bbb;"
            "padding:3px 8px}.passed{color:#070}.failed{color:#b00}</style></head><body>"
            f"<h1>Utility in the twin: use case {escape(use_case)}, {tests} test vectors, seed {seed}</h1>"
            f"<p>The same vectors under each controller. The model's figures are Table 6's (MDP setting, the shipped "
            f"table's constants).</p><table><tr><th></th>{head}</tr>{''.join(rows)}</table><ul>{verdicts}</ul>"
            f"<p>Each controller's own campaign report:</p><ul>{links}</ul></body></html>")
    path.write_text(html)
