"""Run cobot-launch as a separate process and watch its output, so tests see
the launcher exactly as a user does (exit code, messages, process tree)."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import threading
from dataclasses import dataclass, field

HANG_GUARD_S = 120.0  # a bound against a hung test, far above any expected run
STARTED = re.compile(r"\[launch\] started (\w+) \(pid (\d+)\)")


@dataclass
class LauncherRun:
    """A cobot-launch process; its stdout and stderr lines are collected."""

    proc: subprocess.Popen[str]
    lines: list[str] = field(default_factory=list)
    _cond: threading.Condition = field(default_factory=threading.Condition)

    @classmethod
    def start(cls, nodes: list[str], env: dict[str, str], *options: str) -> LauncherRun:
        proc = subprocess.Popen(
            [sys.executable, "-m", "cobot_safety.launch", *options, *nodes],
            env=env,
            stdin=subprocess.DEVNULL,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        run = cls(proc)
        for stream in (proc.stdout, proc.stderr):
            threading.Thread(target=run._drain, args=(stream,), daemon=True).start()
        return run

    def _drain(self, stream) -> None:
        for line in stream:
            with self._cond:
                self.lines.append(line.rstrip("\n"))
                self._cond.notify_all()

    def wait_for_line(self, pattern: str, timeout: float = HANG_GUARD_S) -> str:
        """The first output line matching pattern; fails with the output so far."""
        regex = re.compile(pattern)
        with self._cond:
            found = self._cond.wait_for(
                lambda: any(regex.search(x) for x in self.lines) or self.proc.poll() is not None,
                timeout,
            )
            match = [x for x in self.lines if regex.search(x)]
        if not match:
            raise AssertionError(
                f"expected a launcher line matching {pattern!r}, found none "
                f"(exited: {self.proc.poll()}, waited: {found}); output:\n{self.text}"
            )
        return match[0]

    def wait(self, timeout: float = HANG_GUARD_S) -> int:
        try:
            return self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            self.kill_tree()
            raise AssertionError(
                f"launcher still running after {timeout:g} s:\n{self.text}"
            ) from None

    def send(self, sig: signal.Signals) -> None:
        self.proc.send_signal(sig)

    @property
    def text(self) -> str:
        with self._cond:
            return "\n".join(self.lines)

    def child_pids(self) -> dict[str, int]:
        return {m.group(1): int(m.group(2)) for m in map(STARTED.search, self.lines) if m}

    def kill_tree(self) -> None:
        for pid in self.child_pids().values():
            try:
                os.killpg(pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass
        self.proc.kill()


def process_alive(pid: int) -> bool:
    """True if pid exists and is not a zombie."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            state = f.read().rsplit(")", 1)[1].split()[0]
    except (FileNotFoundError, ProcessLookupError):
        return False
    return state not in ("Z", "X")
