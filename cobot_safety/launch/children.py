"""One child process: started in its own process group, signalled as a group,
and described in words when it ends."""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import signal
import subprocess
import threading
from collections.abc import Callable
from typing import TextIO

from cobot_safety.launch.child_env import child_environment
from cobot_safety.launch.output import PrefixedForwarder
from cobot_safety.launch.spec import NodeSpec

_PR_SET_PDEATHSIG = 1


def parent_death_hook(sig: signal.Signals = signal.SIGTERM) -> Callable[[], None] | None:
    """A pre-exec hook that makes Linux send the child ``sig`` when its parent
    dies, even by SIGKILL, so that no child outlives the process that started it
    (None where the C library has no prctl)."""
    name = ctypes.util.find_library("c")
    if name is None:
        return None
    try:
        prctl = ctypes.CDLL(name, use_errno=True).prctl
    except (OSError, AttributeError):
        return None

    def hook() -> None:
        prctl(_PR_SET_PDEATHSIG, sig, 0, 0, 0)

    return hook


_PREEXEC = parent_death_hook()  # a node gets SIGTERM: it still writes its summary


def describe_returncode(code: int) -> str:
    """'exit code 3' or 'killed by SIGSEGV', from a Popen returncode."""
    if code < 0:
        try:
            return f"killed by {signal.Signals(-code).name}"
        except ValueError:
            return f"killed by signal {-code}"
    return f"exit code {code}"


class ChildProcess:
    """A launched NodeSpec. The child leads its own process group, so the
    terminal's Ctrl-C reaches only the launcher, which forwards it in order,
    and a signal to the group also reaches anything the child started."""

    def __init__(
        self, spec: NodeSpec, domain_id: int, sink: TextIO, sink_lock: threading.Lock, width: int
    ) -> None:
        self.spec = spec
        env = child_environment(spec.argv[0], domain_id, dict(spec.env))
        try:
            self._popen = subprocess.Popen(
                list(spec.argv),
                env=env,
                stdin=subprocess.DEVNULL,
                stdout=subprocess.PIPE,
                stderr=subprocess.STDOUT,
                start_new_session=True,
                preexec_fn=_PREEXEC,
            )
        except OSError as exc:
            raise OSError(f"could not start node {spec.name!r} ({spec.argv[0]}): {exc}") from exc
        assert self._popen.stdout is not None
        self.output = PrefixedForwarder(spec.name, self._popen.stdout, sink, sink_lock, width)
        self.output.start()
        self.signals_sent: list[signal.Signals] = []

    @property
    def name(self) -> str:
        return self.spec.name

    @property
    def pid(self) -> int:
        return self._popen.pid

    def poll(self) -> int | None:
        return self._popen.poll()

    def wait(self, timeout: float) -> int | None:
        try:
            return self._popen.wait(timeout)
        except subprocess.TimeoutExpired:
            return None

    def send(self, sig: signal.Signals) -> None:
        """Signal the child's whole process group, if it is still there."""
        self.signals_sent.append(sig)
        try:
            os.killpg(self._popen.pid, sig)
        except ProcessLookupError:
            pass

    def kill_leftovers(self) -> None:
        """SIGKILL whatever is left in the child's process group after the
        child itself ended (grandchildren it did not stop)."""
        try:
            os.killpg(self._popen.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
