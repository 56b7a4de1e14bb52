"""The monitor's statuses as messages: a cobot_msgs MonitorVerdict each, and one DiagnosticArray of them all.

Pure functions (no node), so the node's callbacks only publish.  The
diagnostics follow the ROS convention that standard tools read: one
DiagnosticStatus per property, named ``monitor: <property>``, level OK while
it holds (or passed), WARN while an obligation is open (or was open at the end),
ERROR once it failed, and the times as key-values.
"""

from __future__ import annotations

import math
from typing import Any

from cobot_safety.encodings import MonitorState
from cobot_safety.monitor.decide import Status
from cobot_safety.verify.check import Verdict

NAME_PREFIX = "monitor: "
HARDWARE_ID = "cobot_safety.monitor"


def state_of(status: Status) -> MonitorState:
    return MonitorState[status.state]


def final_status(verdict: Verdict, known: Status) -> Status:
    """The status a verdict of the end gives (a FAIL or PASS keeps when it was known)."""
    if verdict.verdict == "INCONCLUSIVE":
        return Status("INCONCLUSIVE", open_since=verdict.open_since, what=verdict.obligation or "")
    if verdict.verdict == known.state:
        return known
    return Status(verdict.verdict, first_violation=verdict.first_violation)


def _number(value: float | None) -> float:
    return math.nan if value is None else float(value)


def verdict_message(name: str, factor: str | None, status: Status, stamp: Any) -> Any:
    from cobot_msgs.msg import MonitorVerdict

    msg = MonitorVerdict()
    msg.header.stamp = stamp
    msg.property, msg.factor, msg.state = name, factor or "", int(state_of(status))
    msg.first_violation, msg.known_at = _number(status.first_violation), _number(status.known_at)
    msg.open_since, msg.due = _number(status.open_since), _number(status.due)
    msg.obligation = status.what
    return msg


def _text(status: Status) -> str:
    if status.state == "FAIL":
        return f"failed: first violation at {status.first_violation:.3f} s"
    if status.state == "OPEN":
        due = f", decided by {status.due:.3f} s" if status.due is not None else ""
        return f"open since {status.open_since:.3f} s: {status.what}{due}"
    if status.state == "INCONCLUSIVE":
        return f"inconclusive: {status.what}"
    return "passed" if status.state == "PASS" else "holds so far"


def diagnostic_status(name: str, factor: str | None, status: Status) -> Any:
    from diagnostic_msgs.msg import DiagnosticStatus, KeyValue

    level = {"FAIL": DiagnosticStatus.ERROR, "OPEN": DiagnosticStatus.WARN,
             "INCONCLUSIVE": DiagnosticStatus.WARN}.get(status.state, DiagnosticStatus.OK)
    values = [("state", status.state), ("factor", factor or "")]
    for key in ("first_violation", "known_at", "open_since", "due"):
        value = getattr(status, key)
        if value is not None:
            values.append((f"{key}_s", f"{value:.6f}"))
    return DiagnosticStatus(level=level, name=NAME_PREFIX + name, message=_text(status), hardware_id=HARDWARE_ID,
                            values=[KeyValue(key=k, value=v) for k, v in values])


def diagnostic_array(statuses: list[tuple[str, str | None, Status]], stamp: Any) -> Any:
    from diagnostic_msgs.msg import DiagnosticArray

    msg = DiagnosticArray()
    msg.header.stamp = stamp
    msg.status = [diagnostic_status(n, f, s) for n, f, s in statuses]
    return msg
