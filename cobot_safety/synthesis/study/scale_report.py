"""Writers of the Table 4 rows (``scale.Row``): ``table4.csv``, ``table4.md`` and ``table4.png``.

All three are rendered in memory, then each is written to a temporary file
in the output folder and renamed, so a failure leaves no half-written table.
"""

from __future__ import annotations

import csv
import io
import os
from pathlib import Path
from typing import Sequence

from cobot_safety.files import write_all_atomic
from cobot_safety.synthesis.storm.mdp import Spread
from cobot_safety.synthesis.study.scale import QUERY_NAMES, Row

FILES = ("table4.csv", "table4.md", "table4.png")


def probability(x: float) -> str:
    """The paper's style: two decimals, no leading zero, no trailing zeros (0.9263 -> .93, 1.0 -> 1).

    A value short of 1 (or above 0) never shows as 1 (or 0): it gets a third
    decimal, and beyond that ``>.999`` (``<.001``)."""
    for digits in (2, 3):
        text = f"{x:.{digits}f}".rstrip("0").rstrip(".")
        text = text[1:] if text.startswith("0.") else text or "0"
        if not ((text == "1" and x < 1.0) or (text == "0" and x > 0.0)):
            return text
    return ">.999" if x > 0.5 else "<.001"


def spread(s: Spread | None) -> str:
    return "–" if s is None else f"[{probability(s.min)}, {probability(s.mean)}, {probability(s.max)}]"


def _count(n: int | None) -> str:
    return "–" if n is None else str(n)


def factor_labels(rows: Sequence[Row]) -> list[str]:
    """Table 4's F column: the first row's factors, then what each row adds to the one before."""
    labels, before = [], None
    for row in rows:
        factors = row.description.factors
        if before is None:
            labels.append(", ".join(factors))
        else:
            added = [f for f in factors if f not in before]
            labels.append("+" + ", ".join(added) if added else "=")
        before = set(factors)
    return labels


def _spread_cells(s: Spread | None) -> list[object]:
    return ["", "", ""] if s is None else [s.min, s.mean, s.max]


def csv_text(rows: Sequence[Row]) -> str:
    head = ["increment", "F", "factors", "mr", "c", "R_F", "generation_ms", "build_s", "figures_s",
            "mf_min", "mf_mean", "mf_max", "xi", "states", "transitions", "finish_min", "finish_max"]
    for q in QUERY_NAMES:
        head += [f"{q}_mf_min", f"{q}_mf_mean", f"{q}_mf_max", f"{q}_xi", f"{q}_states", f"{q}_transitions",
                 f"{q}_point_1", f"{q}_point_2", f"{q}_achieved_1", f"{q}_achieved_2", f"{q}_pareto", f"{q}_s"]
    head.append("total_s")
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(head)
    for row, label in zip(rows, factor_labels(rows), strict=True):
        d, f = row.description, row.figures
        cells: list[object] = [f"{row.number:02d}", label, " ".join(d.factors), _count(d.options), _count(d.constraints),
                               _count(d.risk_states), row.generation_seconds * 1000, row.build_seconds, row.figures_seconds,
                               *_spread_cells(f.mishap_freedom), f.unsafe_region, f.states, f.transitions,
                               f.finish_min, f.finish_max]
        by_name = {q.query: q for q in row.queries}
        for name in QUERY_NAMES:
            q = by_name.get(name)
            if q is None:
                cells += [""] * 12
                continue
            cells += [*_spread_cells(q.mishap_freedom), q.unsafe_region, q.states, q.transitions, *q.point, *q.achieved,
                      ";".join(f"{a}:{b}" for a, b in q.pareto), q.seconds]
        cells.append(row.seconds)
        writer.writerow(["" if c == "–" else c for c in cells])
    return out.getvalue()


def markdown_text(rows: Sequence[Row], source: str) -> str:
    head = ["inc", "F", "mr/c", "\\|R(F)\\|", "t_gen [ms]", "t_build [s]", "P¬A [µ]", "\\|Ξ\\|", "sta/tra"]
    for q, name in QUERY_NAMES.items():
        head += [f"({q}) {name} P¬A [µ]", "\\|Ξ\\|", "t [s]"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for row, label in zip(rows, factor_labels(rows), strict=True):
        d, f = row.description, row.figures
        cells = [f"{row.number:02d}", label, f"{_count(d.options)}/{_count(d.constraints)}", _count(d.risk_states),
                 f"{row.generation_seconds * 1000:.1f}", f"{row.build_seconds:.2f}", spread(f.mishap_freedom),
                 f"{f.unsafe_region:,}", f"{f.states:,}/{f.transitions:,}"]
        by_name = {q.query: q for q in row.queries}
        for name in QUERY_NAMES:
            q = by_name.get(name)
            cells += ["–"] * 3 if q is None else [spread(q.mishap_freedom), f"{q.unsafe_region:,}", f"{q.seconds:.2f}"]
        lines.append("| " + " | ".join(cells) + " |")
    total = sum(r.seconds for r in rows)
    lines += ["", f"Source: {source}. P¬A: mishap freedom [min, mean, max] over Ξ (the F-unsafe states, ANYREC and "
              "not MISHAP), the MDP's minimum without a controller, the policy's value with one. t [s]: Storm's Pareto "
              "curve, the policy and its figures. mr: mitigation and resumption options; c: constraints; – where the "
              f"source does not tell. Total {total:.1f} s."]
    return "\n".join(lines) + "\n"


def png_bytes(rows: Sequence[Row]) -> bytes:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    x = [r.number for r in rows]
    ticks = [f"{r.number:02d}\n{label}" for r, label in zip(rows, factor_labels(rows), strict=True)]
    fig, (sizes, times) = plt.subplots(1, 2, figsize=(11, 4.2))
    for name, values in (("states", [r.figures.states for r in rows]),
                         ("transitions", [r.figures.transitions for r in rows]),
                         ("|Ξ|", [r.figures.unsafe_region for r in rows])):
        sizes.plot(x, [max(v, 1) for v in values], marker="o", label=name)
    sizes.set_title("MDP size")
    tiny = 1e-5  # a time of zero has no place on a log scale
    series = [("generation", [r.generation_seconds for r in rows]), ("build", [r.build_seconds for r in rows]),
              ("figures", [r.figures_seconds for r in rows])]
    for name in QUERY_NAMES:
        series.append((f"query ({name})", [next((q.seconds for q in r.queries if q.query == name), 0.0) for r in rows]))
    series.append(("row total", [r.seconds for r in rows]))
    for name, values in series:
        times.plot(x, [max(v, tiny) for v in values], marker="o", label=name)
    times.set_title("time [s]")
    for ax in (sizes, times):
        ax.set_yscale("log")
        ax.set_xticks(x, ticks, fontsize=8)
        ax.set_xlabel("increment")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    out = io.BytesIO()
    fig.savefig(out, format="png", dpi=120)
    plt.close(fig)
    return out.getvalue()


def check_out(out: Path) -> None:
    """Raise ValueError unless ``out`` is, or can become, a writable folder (nothing is created)."""
    probe = out
    while not probe.exists():
        if probe.parent == probe:
            break
        probe = probe.parent
    if not probe.is_dir():
        raise ValueError(f"--out {out}: expected a folder to write to, found a file at {probe}")
    if not os.access(probe, os.W_OK | os.X_OK):
        raise ValueError(f"--out {out}: expected a writable folder, found {probe} not writable")


def write(rows: Sequence[Row], out: Path, source: str) -> dict[str, Path]:
    """Write the three files into ``out`` (made if missing); returns their paths."""
    contents = {"table4.csv": csv_text(rows).encode(), "table4.md": markdown_text(rows, source).encode(),
                "table4.png": png_bytes(rows)}
    out.mkdir(parents=True, exist_ok=True)
    write_all_atomic({out / name: (lambda tmp, data=data: tmp.write_bytes(data)) for name, data in contents.items()})
    return {name: out / name for name in contents}
