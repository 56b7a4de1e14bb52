"""Running the twin's graph from the tests, and reading its bags back."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path
from typing import Any

HANG_GUARD_S = 300.0
# what a run's summary showed that must not depend on the host that ran it (wall times do; and
# "processes" and "composed" differ between one process and one per node)
SIM_FIGURES = ("ok", "reason", "sim_seconds", "cycle_completed", "cycle_time", "factors", "accidents", "safety_modes",
               "hard_stops", "phase_changes", "recorded", "lost", "dropped", "killed", "stamp_skew", "seed", "scenario",
               "controller", "nodes")


def run_graph(*args: str, env: dict[str, str], timeout: float = HANG_GUARD_S) -> tuple[subprocess.CompletedProcess[str], dict[str, Any] | None]:
    """run_graph with --json: the process and its summary (None if it printed none)."""
    done = subprocess.run([sys.executable, "-m", "cobot_safety.run_graph", "--json", *args], env=env,
                          capture_output=True, text=True, timeout=timeout)
    lines = [line for line in done.stdout.splitlines() if line.startswith("{")]
    return done, (json.loads(lines[-1]) if lines else None)


def messages(bag: Path, *topics: str) -> list[tuple[str, float, Any]]:
    """(topic, sim time, message) of the given topics (all when none), in the bag's order."""
    from rosbags.rosbag2 import Reader

    from cobot_safety.record.bags import typestore

    store = typestore()
    out = []
    with Reader(bag) as reader:
        for connection, stamp, raw in reader.messages():
            if not topics or connection.topic in topics:
                out.append((connection.topic, stamp * 1e-9, store.deserialize_cdr(raw, connection.msgtype)))
    return out


def canonical_stream(bag: Path) -> list[tuple[str, int, bytes]]:
    """Every message as (topic, timestamp, CDR re-serialised by rosbags): DDS leaves the CDR's
    alignment padding undefined, so raw bytes may differ where the content does not."""
    from rosbags.rosbag2 import Reader

    from cobot_safety.record.bags import typestore

    store = typestore()
    with Reader(bag) as reader:
        return [(c.topic, t, bytes(store.serialize_cdr(store.deserialize_cdr(raw, c.msgtype), c.msgtype)))
                for c, t, raw in reader.messages()]


COMMAND_TOPICS = ("/safety/mode_request", "/robot/mode_request", "/welder/mode_request",
                  "/cell/notification_request", "/workbench/notification_request")


def controller_decisions(bag: Path, requester: str = "safety_controller") -> list[tuple[float, str, str]]:
    """What the safety controller commanded, when: (time, topic, the request's fields)."""
    out = []
    for topic, t, msg in messages(bag, *COMMAND_TOPICS):
        if msg.requester == requester:
            fields = {k: getattr(msg, k) for k in ("mode", "requested_activity", "channel", "signal") if hasattr(msg, k)}
            out.append((round(t, 3), topic, json.dumps(fields, sort_keys=True, default=int)))
    return out
