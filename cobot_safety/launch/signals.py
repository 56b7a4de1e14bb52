"""The launcher's own signals: caught for the launch, recorded, and passed on to the children.

SIGINT and SIGTERM to the launcher must not kill it before its children: it
records them here and the launch loop forwards them in order.  A second
signal cuts the shutdown short.
"""

from __future__ import annotations

import signal
import threading
from collections.abc import Iterator
from contextlib import contextmanager


class Stop:
    """Signals received by the launcher, recorded by the handler."""

    def __init__(self) -> None:
        self.received: list[int] = []
        self.event = threading.Event()

    def handler(self, signum: int, _frame: object) -> None:
        self.received.append(signum)
        self.event.set()

    @property
    def first(self) -> int | None:
        return self.received[0] if self.received else None


@contextmanager
def forward_signals(stop: Stop) -> Iterator[None]:
    """Catch SIGINT and SIGTERM for the duration of the launch; the launch loop
    passes them on to the children. Only possible in the main thread."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {sig: signal.signal(sig, stop.handler) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
