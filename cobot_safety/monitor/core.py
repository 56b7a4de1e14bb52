"""The monitor's pure core: messages in log-time order in, the status of every property out, verdicts at the end.

No ROS: the replay feeds it a bag, the node feeds it what it receives.  It is
built from the verifier's own plan (model, topic map, properties), reads the
topics the verifier reads (the interface file), refuses a properties file it
cannot evaluate online (NotOnline, file:line) and a topic of the wrong type
(BadType, the verifier's words).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from cobot_safety.monitor.decide import PropertyMonitor, Status
from cobot_safety.monitor.fragment import OnlineProperty, online_properties
from cobot_safety.monitor.online_signals import OPEN, OnlineSignals
from cobot_safety.verify.check import Verdict, with_severity
from cobot_safety.verify.run import VerifyPlan


class BadType(ValueError):
    """A wanted topic with another message type than the interface file's."""


@dataclass(frozen=True)
class Change:
    """A property whose status changed: what a node publishes at once."""

    name: str
    status: Status


class Monitor:
    def __init__(self, plan: VerifyPlan) -> None:
        self.plan = plan
        self.online: tuple[OnlineProperty, ...] = online_properties(plan.properties)
        used = {a for o in self.online for a in o.atoms}
        self.signals = OnlineSignals(plan.cell, plan.topics, plan.bindings, plan.controller,
                                     plan.properties.signals, plan.properties.alive_within, used)
        initial = {name: line.value() for name, line in self.signals.lines.items()}
        self.properties = [PropertyMonitor(o, initial) for o in self.online]
        self.by_atom: dict[str, list[int]] = {}
        for i, o in enumerate(self.online):
            for a in o.atoms:
                self.by_atom.setdefault(a, []).append(i)
        self.windowed = [i for i, o in enumerate(self.online) if o.horizon > 0]  # decided with a delay: ticked
        self.now = 0.0
        self.end = 0.0
        self.messages = 0
        self.changes: list[Change] = []  # status changes since the last take_changes

    @property
    def topics(self) -> dict[str, str]:
        """Every topic the monitor reads, with its message type (the interface file's)."""
        return dict(self.signals.feed.expected)

    def check_type(self, topic: str, msgtype: str) -> None:
        why = self.signals.feed.wrong_type(topic, msgtype)
        if why:
            raise BadType(why)

    def message(self, topic: str, t: float, msg: Any) -> None:
        """One message of a wanted topic, logged at ``t`` s from the start (not before the previous one)."""
        self.messages += 1
        if t > self.now:
            self.advance(t)
        self.end = max(self.end, t)
        self.signals.message(topic, t, msg)

    def advance(self, now: float, complete: bool = False) -> None:
        """The stream reached ``now`` (a message of any topic, or a step of the clock): decide what that allows.
        ``complete``: every message up to ``now`` has been fed (a lockstep step's inbox), so ``now`` itself closes."""
        self.signals.advance(now)
        self.now, self.end = max(self.now, now), max(self.end, now)
        settled = now + OPEN if complete else now - OPEN
        touched = self._dispatch(self.signals.settle(settled + OPEN), settled)
        for i in self.windowed:
            prop = self.properties[i]
            if prop.status.state == "OPEN" and i not in touched:
                before = prop.status
                prop.tick(settled)
                if prop.status is not before:
                    self.changes.append(Change(prop.online.prop.name, prop.status))

    def _dispatch(self, closed: dict[str, list[tuple[float, bool]]], settled: float) -> set[int]:
        """Hand the closed change points to the properties that name them; the properties touched."""
        touched: dict[int, list[tuple[float, str, bool]]] = {}
        for atom, points in closed.items():
            for i in self.by_atom.get(atom, ()):
                touched.setdefault(i, []).extend((t, atom, v) for t, v in points)
        for i, points in touched.items():
            points.sort(key=lambda p: p[0])
            prop = self.properties[i]
            before = prop.status
            prop.points(points, settled)
            if prop.status is not before:
                self.changes.append(Change(prop.online.prop.name, prop.status))
        return set(touched)

    def take_changes(self) -> list[Change]:
        out, self.changes = self.changes, []
        return out

    def statuses(self) -> dict[str, Status]:
        return {p.online.prop.name: p.status for p in self.properties}

    def finish(self, end: float | None = None) -> list[Verdict]:
        """The verdicts of the whole stream (the end: a STOP, Ctrl-C, the bag's last message)."""
        end = self.end if end is None else max(end, self.end)
        self.signals.advance(end)
        self._dispatch(self.signals.settle(float("inf")), end - OPEN)
        return [with_severity(p.finish(end), p.online.prop) for p in self.properties]

    def change_points(self) -> int:
        """Change points of every signal the properties name (the verifier's count)."""
        return sum(self.signals.lines[a].count for a in {a for o in self.online for a in o.atoms})
