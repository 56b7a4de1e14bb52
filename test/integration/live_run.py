"""A live run_graph under the test's eyes: its stderr read as it comes, its nodes' pids known.

Live runs are in wall time, so a test that acts on a node (SIGSTOP, SIGKILL) must
do it while the run goes on; this starts run_graph, lets the test wait for a line
of its output (with a timeout), and hands back the summary at the end.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Any

STARTED = re.compile(r"\[launch\] started (\w+) \(pid (\d+)\)")
LIVE_START = "the live run starts"


class LiveRun:
    def __init__(self, *args: str, env: dict[str, str]) -> None:
        self.proc = subprocess.Popen([sys.executable, "-m", "cobot_safety.run_graph", "--json", "--live", *args], env=env,
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.lines: list[str] = []
        self.pids: dict[str, int] = {}
        self._changed = threading.Condition()
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()

    def _read(self) -> None:
        assert self.proc.stderr is not None
        for line in self.proc.stderr:
            with self._changed:
                self.lines.append(line)
                if m := STARTED.search(line):
                    self.pids[m.group(1)] = int(m.group(2))
                self._changed.notify_all()

    def wait_for(self, text: str, timeout: float, after: int = 0) -> tuple[int, float]:
        """The index of the first line from ``after`` that contains ``text``, and the wall time it was seen."""
        deadline = time.monotonic() + timeout
        with self._changed:
            while True:
                for i in range(after, len(self.lines)):
                    if text in self.lines[i]:
                        return i, time.time()
                left = deadline - time.monotonic()
                if left <= 0 or self.proc.poll() is not None:
                    raise AssertionError(f"no {text!r} within {timeout:g} s:\n" + "".join(self.lines[-40:]))
                self._changed.wait(min(left, 0.2))

    def finish(self, timeout: float = 120.0) -> tuple[int, dict[str, Any] | None, str]:
        out, _ = self.proc.communicate(timeout=timeout)
        self._reader.join(5.0)
        lines = [line for line in out.splitlines() if line.startswith("{")]
        return self.proc.returncode, (json.loads(lines[-1]) if lines else None), "".join(self.lines)

    def kill(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.communicate(timeout=30)


def log_times(bag: Path, topic: str) -> list[tuple[float, Any]]:
    """(log time [s], message) of one topic of a bag."""
    from twin_run import messages

    return [(t, m) for _topic, t, m in messages(bag, topic)]
