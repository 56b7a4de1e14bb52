"""Run the cobot node graph: `python -m cobot_safety.run_graph`.

For now the graph is the two-node demo (cobot_safety.demo): a distance sensor
and a listener answering with safety mode requests, each in its own process,
on a ROS_DOMAIN_ID of their own. It runs for --duration seconds after
discovery, stops both nodes, and prints what they exchanged.

Node output and launcher logs go to stderr; the summary goes to stdout.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cobot_safety.encodings import DistanceClass, SafetyMode
from cobot_safety.launch import (
    DomainUnavailableError,
    LaunchOptions,
    LaunchResult,
    lease_domain_id,
    module_node,
    run_launch,
)
from cobot_safety.launch.domain import environment_note
from cobot_safety.launch.graph_probe import RclpyGraphProbe

EXIT_NOTHING_EXCHANGED = 4
EXIT_USAGE = 2

SENSOR = "distance_sensor"
LISTENER = "mode_listener"


@dataclass(frozen=True)
class DemoSummary:
    """What the run showed, read back from the nodes' summary files."""

    result: LaunchResult
    duration_s: float
    sensor: dict[str, Any] | None
    listener: dict[str, Any] | None

    @property
    def exchanged(self) -> bool:
        return bool(
            self.sensor
            and self.listener
            and self.listener["received"] > 0
            and self.sensor["answers"] > 0
        )

    def lines(self) -> list[str]:
        r = self.result
        discovery = "not reached" if r.discovery_s is None else f"{r.discovery_s:.2f} s"
        out = [
            f"cobot_safety demo graph: 2 node processes on ROS_DOMAIN_ID {r.domain_id}, "
            f"discovery {discovery}, run {self.duration_s:g} s"
        ]
        if self.sensor is None:
            out.append(f"  {SENSOR}: no summary (the node did not stop cleanly)")
        else:
            counts = self.sensor["published_by_class"]
            by = ", ".join(f"{c.name} {counts.get(c.name, 0)}" for c in DistanceClass)
            out.append(
                f"  {SENSOR}: published {self.sensor['published']} DistanceMeasurement "
                f"({by}); received {self.sensor['answers']} SafetyModeRequest answers"
            )
        if self.listener is None:
            out.append(f"  {LISTENER}: no summary (the node did not stop cleanly)")
        else:
            counts = self.listener["answered_by_mode"]
            by = ", ".join(f"{m.name} {counts[m.name]}" for m in SafetyMode if m.name in counts)
            out.append(
                f"  {LISTENER}: received {self.listener['received']} DistanceMeasurement; "
                f"answered {self.listener['answered']} SafetyModeRequest ({by or 'none'})"
            )
        verdict = "OK" if r.ok and self.exchanged else "FAILED"
        why = (
            r.reason
            if not r.ok
            else ("messages went both ways" if self.exchanged else "no messages were exchanged")
        )
        out.append(f"result: {verdict}: {why}")
        return out


def _read_summary(path: Path) -> dict[str, Any] | None:
    try:
        return json.loads(path.read_text())
    except (OSError, json.JSONDecodeError):
        return None


def run_demo(
    duration_s: float, rate_hz: float, domain_id: int | None, discovery_timeout_s: float
) -> DemoSummary:
    options = LaunchOptions(discovery_timeout_s=discovery_timeout_s, duration_s=duration_s)
    with (
        tempfile.TemporaryDirectory(prefix="cobot-run-graph-") as tmp,
        lease_domain_id(domain_id) as lease,
    ):
        print(f"[launch] {lease.describe()}", file=sys.stderr, flush=True)
        if note := environment_note(domain_id):
            print(f"[launch] note: {note}", file=sys.stderr, flush=True)
        sensor_file, listener_file = Path(tmp, "sensor.json"), Path(tmp, "listener.json")
        specs = [
            module_node(
                SENSOR,
                "cobot_safety.demo.distance_sensor",
                "--rate",
                f"{rate_hz:g}",
                "--summary",
                str(sensor_file),
            ),
            module_node(
                LISTENER, "cobot_safety.demo.mode_listener", "--summary", str(listener_file)
            ),
        ]
        result = run_launch(specs, lease.domain_id, RclpyGraphProbe, options, output=sys.stderr)
        return DemoSummary(
            result, duration_s, _read_summary(sensor_file), _read_summary(listener_file)
        )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m cobot_safety.run_graph", description=__doc__.split("\n\n")[1]
    )
    parser.add_argument(
        "--duration", type=float, default=5.0, help="seconds to run after discovery (default 5)"
    )
    parser.add_argument(
        "--rate", type=float, default=20.0, help="distance measurements per second (default 20)"
    )
    parser.add_argument(
        "--domain-id",
        type=int,
        default=None,
        help="use this ROS_DOMAIN_ID instead of leasing a free one",
    )
    parser.add_argument(
        "--discovery-timeout",
        type=float,
        default=20.0,
        help="seconds the nodes get to discover each other (default 20)",
    )
    args = parser.parse_args(argv)
    if not args.duration > 0:
        parser.error(f"expected --duration > 0 seconds, found {args.duration}")
    if not args.rate > 0:
        parser.error(f"expected --rate > 0 Hz, found {args.rate}")
    try:
        summary = run_demo(args.duration, args.rate, args.domain_id, args.discovery_timeout)
    except (DomainUnavailableError, ValueError) as exc:
        print(f"run_graph: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    print("\n".join(summary.lines()), flush=True)
    if not summary.result.ok:
        return summary.result.exit_code
    return 0 if summary.exchanged else EXIT_NOTHING_EXCHANGED


if __name__ == "__main__":
    sys.exit(main())
