"""Which node crashed: every callback a node registers is guarded, and its first exception is kept on the node.

Composed (every node on one executor), an exception that escapes a callback
would leave the executor with no word of whose it was, and end every node at
once.  Guarded, the exception stays with the node that raised it: the host
takes that node out of the run and the others go on, as when its process dies.
Alone in its process, the host raises the kept exception again, so the
process ends with the traceback and a non-zero exit as it did unguarded.
"""

from __future__ import annotations

import functools
import traceback
from collections.abc import Callable
from typing import Any


class CrashGuard:
    """Mixed in before rclpy's Node: its subscriptions' and timers' callbacks are guarded."""

    crash: Exception | None = None  # the first exception a callback raised; the node is dead from then on

    def guarded(self, callback: Callable[..., Any]) -> Callable[..., Any]:
        """``callback``, run only while the node is alive; its exception is kept, not raised.  The
        wrapper shows the callback's signature (rclpy reads it to pass a MessageInfo or not)."""

        @functools.wraps(callback)
        def run(*args: Any, **kwargs: Any) -> Any:
            if self.crash is not None:
                return None
            try:
                return callback(*args, **kwargs)
            except Exception as exc:  # noqa: BLE001 - kept on the node; its host decides
                self.crash = exc
                return None

        return run

    def create_subscription(self, msg_type: Any, topic: str, callback: Callable[..., Any], *args: Any,
                            **kwargs: Any) -> Any:
        return super().create_subscription(msg_type, topic, self.guarded(callback), *args, **kwargs)  # type: ignore[misc]

    def create_timer(self, timer_period_sec: float, callback: Callable[..., Any], *args: Any, **kwargs: Any) -> Any:
        return super().create_timer(timer_period_sec, self.guarded(callback), *args, **kwargs)  # type: ignore[misc]


def describe_crash(exc: BaseException) -> str:
    """'raised ValueError: bad beam count', for the run's summary."""
    return f"raised {type(exc).__name__}: {exc}" if str(exc) else f"raised {type(exc).__name__}"


def crash_report(name: str, exc: BaseException) -> str:
    """The node's name and the traceback, for the log."""
    return f"node {name!r} crashed and leaves the run:\n" + "".join(traceback.format_exception(exc)).rstrip()
