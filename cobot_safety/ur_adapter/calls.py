"""The adapter's service calls to the driver: asynchronous, one at a time in the commander's
order, each with a timeout, and the safeguard stop ahead of everything.

Nothing here blocks a callback: a call is sent and its future looked at on the adapter's
turns; one unanswered after ``timeout`` is withdrawn and counts as failed.  Only the start
waits, boundedly, for every service to be there (DriverMissing names the missing ones).
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from std_srvs.srv import Trigger as TriggerSrv
from ur_msgs.srv import SetIO, SetSpeedSliderFraction

from cobot_safety.ur_adapter.actions import Action, Dashboard, SetOutput, SetSlider, Trigger
from cobot_safety.ur_adapter.wiring import DriverNames


class DriverMissing(RuntimeError):
    """A service of the driver was not there within the start's wait."""


@dataclass
class Pending:
    action: Action
    future: Any
    deadline: float
    done: Callable[[], None] | None  # what to do once the robot confirmed (a lamp's status)


@dataclass(frozen=True)
class Outcome:
    action: Action
    ok: bool
    why: str  # for the log: refused, timed out


def describe(action: Action) -> str:
    if isinstance(action, SetSlider):
        return f"set_speed_slider({action.fraction:g})"
    if isinstance(action, SetOutput):
        return f"set_io({action.purpose}: pin {action.pin} = {int(action.state)})"
    return f"dashboard {action.service.value}"


class DriverCalls:
    def __init__(self, node: Any, names: DriverNames, timeout: float) -> None:
        self.node = node
        self.timeout = timeout
        self.slider = node.create_client(SetSpeedSliderFraction, names.set_speed_slider)
        self.io = node.create_client(SetIO, names.set_io)
        self.dashboard = {Dashboard.PAUSE: node.create_client(TriggerSrv, names.pause),
                          Dashboard.PLAY: node.create_client(TriggerSrv, names.play)}
        self.queue: deque[tuple[Action, Callable[[], None] | None]] = deque()
        self.in_flight: Pending | None = None
        self.urgent: list[Pending] = []
        self.sent: list[Action] = []  # every call sent, in order (the summary's)

    def clients(self) -> list[Any]:
        return [self.slider, self.io, *self.dashboard.values()]

    def wait_for_driver(self, wait_s: float) -> None:
        """Every service there within ``wait_s`` (graph events; nothing needs to spin), else DriverMissing."""
        for client in self.clients():
            client.wait_for_service(timeout_sec=wait_s)
            # later clients had the same time to appear: look again without waiting
        missing = [c.srv_name for c in self.clients() if not c.service_is_ready()]
        if missing:
            raise DriverMissing(f"expected the UR driver's services within {wait_s:g} s, missing: "
                                + ", ".join(missing) + " (is ur_robot_driver running on this ROS_DOMAIN_ID?)")

    def submit(self, actions: list[Action], now: float, done: Callable[[], None] | None = None) -> None:
        """Queue ``actions`` (a newer slider replaces a queued one); the safeguard stop goes out at once."""
        for action in actions:
            if isinstance(action, SetOutput) and action.purpose == "safeguard_stop":
                self.queue.clear()
                self.urgent.append(self._send(action, now, done))
                continue
            if isinstance(action, SetSlider):
                self.queue = deque(q for q in self.queue if not isinstance(q[0], SetSlider))
            self.queue.append((action, done))
        self._next(now)

    def poll(self, now: float) -> list[Outcome]:
        """Calls answered or timed out since the last poll; the next queued call goes out."""
        outcomes: list[Outcome] = []
        for pending in [*self.urgent, *([self.in_flight] if self.in_flight else [])]:
            outcome = self._settled(pending, now)
            if outcome is None:
                continue
            outcomes.append(outcome)
            if pending is self.in_flight:
                self.in_flight = None
            else:
                self.urgent.remove(pending)
            if outcome.ok and pending.done is not None:
                pending.done()
        self._next(now)
        return outcomes

    def _next(self, now: float) -> None:
        if self.in_flight is None and self.queue:
            action, done = self.queue.popleft()
            self.in_flight = self._send(action, now, done)

    def _settled(self, pending: Pending, now: float) -> Outcome | None:
        if pending.future.done():
            response = pending.future.result()
            ok = response is not None and bool(response.success)
            return Outcome(pending.action, ok, "" if ok else "refused (success false)")
        if now >= pending.deadline:
            client = self._client(pending.action)
            client.remove_pending_request(pending.future)
            return Outcome(pending.action, False, f"no answer within {self.timeout:g} s")
        return None

    def _client(self, action: Action) -> Any:
        if isinstance(action, SetSlider):
            return self.slider
        if isinstance(action, SetOutput):
            return self.io
        return self.dashboard[action.service]

    def _send(self, action: Action, now: float, done: Callable[[], None] | None) -> Pending:
        if isinstance(action, SetSlider):
            request: Any = SetSpeedSliderFraction.Request(speed_slider_fraction=action.fraction)
        elif isinstance(action, SetOutput):
            # state is a float32: the int constants must become floats (an int is sent as 0)
            state = SetIO.Request.STATE_ON if action.state else SetIO.Request.STATE_OFF
            request = SetIO.Request(fun=SetIO.Request.FUN_SET_DIGITAL_OUT, pin=action.pin, state=float(state))
        else:
            assert isinstance(action, Trigger)
            request = TriggerSrv.Request()
        self.sent.append(action)
        return Pending(action, self._client(action).call_async(request), now + self.timeout, done)
