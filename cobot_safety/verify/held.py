"""Whether a device has taken up a mitigation's request, so that it must keep it: the trace variables ``taken_<v>``.

Table 1's mitigations are states to keep ("the welder switched off, the robot
in its monitored stop"), not only to begin.  The compliance properties check
that a device takes a request up within a bound; ``<v>_held`` checks that it
then keeps it until the safety controller asks for another value.

A request of the safety controller binds when it is part of a mitigation: a
risk state of the controller logged within STEP_WINDOW of it moves a factor
into act, mit1 or mit2.  (One step of the controller publishes its requests
and its phases in no fixed order: in the twin at one log time, the mode's
request before the phases and the welder's after them; live within a few
milliseconds.)  A request that comes with a resumption does
not bind: once it is taken up, the process controller drives the device again
(the welder, asked to weld again when HC resumes, stops by itself when the
weld is done).  ``taken_<v>`` is 1 while a binding request has been taken up
(the device reported the value asked for) and a mitigation is in force (some
factor in act, mit1, mit2 or mit); a new request of v, or the end of every
mitigation, sets it to 0.

A device may report, within STEP_WINDOW after a request, a value it took
before it heard the request (the welder starts the process controller's weld
in the step in which the safety controller asks it to idle): that is not a
departure, and the request is taken up with the device's next report of the
value asked for.  A request that is not yet taken up binds nothing here: the
compliance properties judge it.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Protocol

from cobot_safety.encodings import FactorPhase

MITIGATING = frozenset({FactorPhase.ACT, FactorPhase.MIT1, FactorPhase.MIT2, FactorPhase.MIT})  # in force
STEP_WINDOW = 0.05  # s: longer than one step's publishing, shorter than the controller's period (0.1 s)
ENTERING = frozenset({FactorPhase.ACT, FactorPhase.MIT1, FactorPhase.MIT2})  # a mitigation begins or goes further


def taken(var: str) -> str:
    """The one spelling of the trace variable that says whether ``var``'s request was taken up under a mitigation."""
    return f"taken_{var}"


class _Values(Protocol):
    values: dict[str, list[tuple[float, int]]]

    def set(self, var: str, t: float, value: int) -> None: ...


@dataclass
class _Request:
    at: float = 0.0
    binding: bool | None = False  # None: not yet known (a risk state within STEP_WINDOW may tell)
    reached: bool = False  # the device reported the value asked for since the request
    already: bool = False  # it had the value when asked: taken up once STEP_WINDOW passes without another report


class Holds:
    """Keeps ``taken_<v>`` of every controlled variable up to date, message by message (TraceFeed calls it)."""

    def __init__(self, controlled: Iterable[str], phases: Iterable[str], requested: dict[str, str]) -> None:
        self.controlled = tuple(controlled)
        self.phases = tuple(phases)
        self.requested = requested  # controlled variable -> its request's trace variable
        self.requests = {v: _Request() for v in self.controlled}
        self.last_phases = {p: int(FactorPhase.INACT) for p in self.phases}
        self.last_entry = -1.0  # when a risk state last moved a factor into ENTERING

    def initial(self) -> dict[str, int]:
        return {taken(v): 0 for v in self.controlled}

    def update(self, rec: _Values, t: float, new_requests: set[str], risk_state: bool,
               reported: frozenset[str] = frozenset()) -> None:
        """After one message at ``t``: ``new_requests`` are the variables whose request it changed,
        ``reported`` those whose device status it was; ``risk_state`` says whether it was the
        controller's risk state (its phases are in ``rec``)."""
        def now(var: str) -> int:
            return rec.values[var][-1][1]

        for v in new_requests:
            self.requests[v] = _Request(t, True if t - self.last_entry <= STEP_WINDOW else None,
                                        already=now(v) == now(self.requested[v]))
        phases = {p: now(p) for p in self.phases}
        if risk_state:
            if any(phases[p] != self.last_phases[p] and phases[p] in ENTERING for p in self.phases):
                self.last_entry = t
                for request in self.requests.values():
                    if request.binding is None:
                        request.binding = True
            self.last_phases = phases
        for request in self.requests.values():
            if request.binding is None and t - request.at > STEP_WINDOW:
                request.binding = False  # no mitigation began with it: a resumption's request, or a stop's
        in_force = any(v in MITIGATING for v in phases.values())
        for v, request in self.requests.items():
            at_value = now(v) == now(self.requested[v])
            if t - request.at <= STEP_WINDOW:
                # the device may not have heard the request yet: a report of another value is its state before
                if v in reported and not at_value:
                    request.already = False
                elif v in reported:
                    request.reached = True
            else:
                request.reached = request.reached or at_value or request.already
            if not in_force and request.binding is not None:
                request.binding = False  # every mitigation ended: what it asked for binds no longer
            value = int(bool(request.binding) and request.reached and in_force)
            if value != now(taken(v)):
                rec.set(taken(v), t, value)
