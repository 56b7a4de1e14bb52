"""deploy --monitor: the online monitor in a process of its own, beside the deployed nodes.

A diagnostic must not be able to stop the safety controller.  In the deploy
process a node that raises ends the process, and a monitor busy with a burst
of messages would delay the controller's turns on their one executor.  In a
process of its own it can do neither: deploy watches it, says so when it ends
early (the cell goes on), and at the stop asks it to finish and reads its
final verdicts from its summary.
"""

from __future__ import annotations

import json
import shutil
import signal
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

MODULE = "cobot_safety.monitor.node"
STOP_TIMEOUT_S = 10.0  # at the stop: its final verdicts and its summary, then it is killed


@dataclass
class MonitorChild:
    process: subprocess.Popen
    folder: Path  # holds its summary; removed at the stop
    ended_early: int | None = None  # its exit status, when it ended before the stop
    lines: list[str] = field(default_factory=list)

    @classmethod
    def start(cls, command: list[str]) -> MonitorChild:
        """Start ``python -m cobot_safety.monitor.node`` with ``command`` (its options and ROS arguments)."""
        folder = Path(tempfile.mkdtemp(prefix="deploy-monitor-"))
        summary = ["--summary", str(folder / "summary.json")]
        # its stdout onto deploy's stderr: deploy's stdout is the report
        process = subprocess.Popen([sys.executable, "-m", MODULE, *summary, *command], stdout=sys.stderr.fileno())
        return cls(process, folder)

    def poll(self) -> None:
        """Called from deploy's spin loop: says once, on stderr, that the monitor ended early."""
        if self.ended_early is None and (code := self.process.poll()) is not None:
            self.ended_early = code
            print(f"[deploy] monitor: ended early (exit {code}); the deployed nodes go on", file=sys.stderr, flush=True)

    def stop(self) -> dict[str, Any] | None:
        """Ask it to finish (SIGINT) and wait for it; its summary, None if it wrote none."""
        try:
            if self.process.poll() is None:
                self.process.send_signal(signal.SIGINT)
            try:
                self.process.wait(timeout=STOP_TIMEOUT_S)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
            try:
                return json.loads((self.folder / "summary.json").read_text())
            except (OSError, json.JSONDecodeError):
                return None
        finally:
            shutil.rmtree(self.folder, ignore_errors=True)


def report(child: MonitorChild, summary: dict[str, Any] | None) -> list[str]:
    """The monitor's part of deploy's final report."""
    if summary is None:
        return [f"[deploy] monitor: no verdicts (it ended with exit {child.process.returncode} and wrote no summary)"]
    verdicts = summary.get("verdicts", [])
    early = f"; it had ended early (exit {child.ended_early})" if child.ended_early is not None else ""
    lines = [f"[deploy] monitor: {sum(v['verdict'] == 'PASS' for v in verdicts)} of {len(verdicts)} properties "
             f"passed, {summary.get('messages', 0)} messages{early}"]
    lines += [f"[deploy]   monitor {v['verdict']}: {v['name']}"
              + (f" (first violation at {v['first_violation']:.3f} s)" if v.get("first_violation") is not None else "")
              for v in verdicts if v["verdict"] != "PASS"]
    return lines
