"""Forward each child's output line by line, with the child's name in front.

One reader thread per child: a child's pipe must be drained continuously or
the child blocks once the pipe buffer is full. A shared lock keeps the lines
of different children from interleaving mid-line.
"""

from __future__ import annotations

import threading
from collections import deque
from typing import BinaryIO, TextIO


class PrefixedForwarder:
    """Copies lines from a binary pipe to a text sink as `[name] line`."""

    def __init__(
        self,
        name: str,
        pipe: BinaryIO,
        sink: TextIO,
        lock: threading.Lock,
        width: int = 0,
        keep_last: int = 20,
    ) -> None:
        self.name = name
        self._pipe = pipe
        self._sink = sink
        self._lock = lock
        self._prefix = f"[{name}]".ljust(width + 2) + " "
        self.last_lines: deque[str] = deque(maxlen=keep_last)
        self._thread = threading.Thread(target=self._run, name=f"output-{name}", daemon=True)

    def start(self) -> None:
        self._thread.start()

    def _run(self) -> None:
        for raw in iter(self._pipe.readline, b""):
            line = raw.decode("utf-8", errors="replace").rstrip("\r\n")
            self.last_lines.append(line)
            with self._lock:
                self._sink.write(self._prefix + line + "\n")
                self._sink.flush()
        self._pipe.close()

    def join(self, timeout: float) -> None:
        """Wait for the end of the child's output (EOF on its pipe)."""
        self._thread.join(timeout)
