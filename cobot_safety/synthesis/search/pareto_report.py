"""The outputs of the design-space search: pareto.csv, pareto.json, pareto.png and chosen.json.

Each is written to a temporary name first and renamed once all are written,
so that a folder never holds a front from one run and a choice from another.
The documented keys stay as they are: the first objective, the efficiency
R_prod / (R_disruption + R_effort), is written as "productivity".
"""

from __future__ import annotations

import csv
import io
import json
from dataclasses import asdict
from pathlib import Path

from cobot_safety.files import write_all_atomic
from cobot_safety.model import names
from cobot_safety.synthesis.search.pareto import HARD_CONSTRAINTS, Candidate, SearchResult


def _row(c: Candidate) -> dict[str, object]:
    row: dict[str, object] = {"controller": c.label}
    row.update(c.parameters)
    row.update(productivity=c.efficiency, nuisance=c.nuisance, risk=c.risk, prod=c.prod,
               disruption=c.disruption, effort=c.effort)
    row.update({names.risk(k): v for k, v in c.risk_factors.items()})
    return row


def write_outputs(result: SearchResult, out: Path) -> dict[str, Path]:
    """pareto.csv, pareto.json, pareto.png and chosen.json in ``out`` (written to temporary names first)."""
    out.mkdir(parents=True, exist_ok=True)
    paths = {"csv": out / "pareto.csv", "json": out / "pareto.json", "png": out / "pareto.png", "chosen": out / "chosen.json"}
    rows = [_row(c) for c in result.front]
    table = io.StringIO(newline="")
    writer = csv.DictWriter(table, fieldnames=list(rows[0]) if rows else ["controller"])
    writer.writeheader()
    writer.writerows(rows)
    document = {
        "setting": result.setting,
        "constants": result.constants,
        "search": {**asdict(result.settings), "algorithm": "NSGA-II (pymoo)", "parameters": result.parameters,
                   "candidates_evaluated": result.candidates},
        "objectives": {"productivity": "max R_prod/(R_disruption+R_effort) [C<=T]", "nuisance": "min R_nuisance [C<=T]",
                       "risk": "min sum_f s_f R_risk_f [C<=T]"},
        "hard_constraints": HARD_CONSTRAINTS,
        "front": [c.to_json() for c in result.front],
        "infeasible": [asdict(i) for i in result.infeasible],
        "chosen": result.chosen.to_json() if result.chosen else None,
        "choice_rule": result.choice_rule,
    }
    chosen = {"chosen": document["chosen"], "choice_rule": result.choice_rule, "setting": result.setting,
              "constants": result.constants}
    write_all_atomic({
        paths["csv"]: lambda tmp: tmp.write_text(table.getvalue(), newline=""),
        paths["json"]: lambda tmp: tmp.write_text(json.dumps(document, indent=2) + "\n"),
        paths["png"]: lambda tmp: plot_front(result, tmp),
        paths["chosen"]: lambda tmp: tmp.write_text(json.dumps(chosen, indent=2) + "\n"),
    })
    return paths


def plot_front(result: SearchResult, path: Path) -> None:
    """Two projections of the 3D front, as in the paper's Fig. 18."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(12, 6.5))
    labels = sorted({c.label for c in result.front})
    cmap = plt.get_cmap("tab20", max(len(labels), 1))
    for i, name in enumerate(labels):
        pts = [c for c in result.front if c.label == name]
        short = ",".join(pts[0].controller.values()) or name  # the options, without the result's choice keys
        axes[0].scatter([c.risk for c in pts], [c.efficiency for c in pts], s=18, color=cmap(i), label=short)
        axes[1].scatter([c.nuisance for c in pts], [c.efficiency for c in pts], s=18, color=cmap(i))
    if result.chosen:
        axes[0].scatter([result.chosen.risk], [result.chosen.efficiency], s=120, facecolors="none", edgecolors="black", label="chosen")
        axes[1].scatter([result.chosen.nuisance], [result.chosen.efficiency], s=120, facecolors="none", edgecolors="black")
    axes[0].set_xlabel("risk")
    axes[1].set_xlabel("nuisance")
    for ax in axes:
        ax.set_ylabel("productivity / (disruption + effort)")
        ax.grid(alpha=0.3)
    fig.suptitle(f"Pareto front ({result.setting}, T={result.constants.get('T', 'default')}, {len(result.front)} points)")
    if labels:
        fig.legend(loc="lower center", ncol=3, fontsize=7)
        fig.subplots_adjust(bottom=0.36)
    fig.savefig(path, dpi=110)
    plt.close(fig)
