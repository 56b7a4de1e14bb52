"""A test's timeline as a small PNG: factor phases, the safety mode, and where each person was.

matplotlib draws it headless (Agg), in the worker right after the test (so a
campaign's report does not draw a thousand of them one after the other: it
reads them); a vertical line marks each of the twin's events, coloured by its
class (EVENT_COLOURS); the report embeds it, so the report stays one file.  The layout is
fixed: matplotlib's tight_layout took half of the drawing's time.
"""

from __future__ import annotations

import io
from collections.abc import Sequence
from typing import Any

from cobot_safety.encodings import EventClass
from cobot_safety.model.cell import Cell
from cobot_safety.model.names import SAFETY_MODE

# the line drawn at each of the twin's events, by class: an accident red, an incident orange, a passive contact grey
EVENT_COLOURS = {EventClass.ACCIDENT.value: "red", EventClass.INCIDENT.value: "darkorange", EventClass.PASSIVE.value: "grey"}


def _steps(points: Sequence[Sequence[float]], end: float) -> tuple[list[float], list[float]]:
    xs = [float(t) for t, _ in points] + [end]
    ys = [float(v) for _, v in points] + [float(points[-1][1])]
    return xs, ys


def timeline_label(test: int) -> str:
    """The plot's title, where the worker draws it and where the report draws one it cannot read."""
    return f"test {test}"


def png(timeline: dict[str, Any], cell: Cell, title: str) -> bytes:
    """The timeline plot as PNG bytes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = cell.variable_values()
    end = float(timeline["end"]) or 1.0
    values = timeline["values"]
    fig, axes = plt.subplots(3, 1, figsize=(8.0, 3.6), sharex=True, dpi=80)
    phases = [f.phase for f in cell.factors if f.phase in values]
    for phase in phases:
        xs, ys = _steps(values[phase], end)
        axes[0].step(xs, ys, where="post", label=phase, linewidth=1.2)
    axes[0].set_yticks(range(len(names[phases[0]])) if phases else [])
    axes[0].set_yticklabels(names[phases[0]] if phases else [], fontsize=6)
    axes[0].legend(fontsize=6, loc="upper right", ncol=len(phases))
    if SAFETY_MODE in values:
        xs, ys = _steps(values[SAFETY_MODE], end)
        axes[1].step(xs, ys, where="post", color="black", linewidth=1.2)
        axes[1].set_yticks(range(len(names[SAFETY_MODE])))
        axes[1].set_yticklabels(names[SAFETY_MODE], fontsize=6)
    for person, line in sorted(timeline["persons"].items()):
        if line:
            xs, ys = _steps(line, end)
            axes[2].step(xs, ys, where="post", label=person, linewidth=1.2)
    axes[2].set_yticks(range(len(names["hloc"])))
    axes[2].set_yticklabels(names["hloc"], fontsize=6)
    axes[2].legend(fontsize=6, loc="upper right")
    # a timeline kept before the classes were told apart lists its events as accidents
    for event in timeline.get("events", timeline.get("accidents", [])):
        colour = EVENT_COLOURS.get(event.get("class", EventClass.ACCIDENT.value), "red")
        for ax in axes:
            ax.axvline(float(event["time"]), color=colour, linewidth=0.8)
    axes[2].set_xlabel("sim time [s]", fontsize=7)
    axes[0].set_title(title, fontsize=8)
    for ax in axes:
        ax.tick_params(labelsize=6)
        ax.set_xlim(0, end)
    fig.subplots_adjust(left=0.11, right=0.99, top=0.93, bottom=0.11, hspace=0.12)
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png")
    plt.close(fig)
    return buffer.getvalue()
