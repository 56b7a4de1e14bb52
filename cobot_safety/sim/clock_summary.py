"""The lockstep clock's summary, written once for the clock node and the direct clock.

run_graph's summary (cobot_safety.run.summary) reads the clock's figures back
from this dict, whichever host ran the clock, so its keys have one home.
"""

from __future__ import annotations

import time
from typing import Any

from cobot_safety.sim.clock_core import ClockCore, Finished
from cobot_safety.sim.protocol import CLOCK_TOPIC


def with_clock(totals: dict[str, int], clocks_published: int) -> dict[str, int]:
    """The members' counts and the clock's own: the recorder waits for /clock too."""
    return {**totals, CLOCK_TOPIC: clocks_published}


def clock_summary(name: str, core: ClockCore, finished: Finished | None, clocks_published: int,
                  run_wall_started: float | None, run_wall_ended: float | None,
                  phase_walls: dict[str, list[float]]) -> dict[str, Any]:
    """``run_wall_*``: monotonic times of the first step and of the stop; ``phase_walls``: the
    wall seconds of every phase run, by phase name."""
    now = time.monotonic()
    run_wall = (run_wall_ended or now) - (run_wall_started or now)
    return {
        "node": name, "ok": bool(finished and finished.ok),
        "reason": finished.reason if finished else "not finished",
        "steps": core.step + 1 if core.plan else 0, "sim_seconds": core.sim_time_s, "step_s": core.settings.step_s,
        "run_wall_seconds": run_wall, "published": with_clock(core.counts.totals(), clocks_published),
        "dropped": dict(core.dropped), "dropped_at": dict(core.dropped_at),
        "members": sorted(core.declarations), "phases": [p.name for p in core.plan.phases] if core.plan else [],
        "phase_wall_mean_ms": {k: 1e3 * sum(v) / len(v) for k, v in phase_walls.items() if v},
    }
