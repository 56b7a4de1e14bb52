"""The clock leading a live run (no steps): start once matched, the staged end, without ROS."""

from __future__ import annotations

import pytest

from cobot_safety.sim.clock_core import ClockCore
from cobot_safety.sim.clock_terms import (
    ClockSettings,
    ClockState,
    Finished,
    SendHalt,
    SendMatch,
    SendStart,
    SendStep,
    SendStop,
)
from cobot_safety.sim.core import LiveTiming
from cobot_safety.sim.protocol import Declaration, Phase

A = Declaration("a", Phase.HUMANS, {"/x": "std_msgs/msg/Bool"}, ())
B = Declaration("b", Phase.CONTROL, {"/y": "std_msgs/msg/Bool"}, ("/x",))
REC = Declaration("rec", Phase.RECORD, {}, ("*",))


def lead(**kw) -> ClockCore:
    c = ClockCore(ClockSettings(("a", "b", "rec"), **{"sim_limit_s": 10.0, "linger_s": 0.5, "live": True, **kw}))
    for d in (A, B, REC):
        c.declare(d)
    assert isinstance(c.poll(100.0)[0], SendMatch)
    for m in ("a", "b", "rec"):
        c.matched(m)
    assert c.poll(100.5) == [SendStart()]
    return c


def test_a_live_run_starts_once_matched_and_never_steps() -> None:
    c = lead()
    assert c.state is ClockState.RUN
    assert c.poll(105.0) == [] and c.sim_time_s == pytest.approx(4.5)  # wall seconds since START
    assert not any(isinstance(a, SendStep) for a in c.poll(106.0))


def test_the_end_halts_the_publishers_then_stops_the_recorder_with_their_final_counts() -> None:
    c = lead()
    c.poll(103.0)
    c.request_stop("cycle completed")
    assert c.poll(103.4) == []  # linger: 0.5 s of wall time
    assert c.poll(103.6) == [SendHalt()] and c.waiting_for == {"a", "b"}
    c.stopped("a", {"/x": 40})
    assert c.poll(103.7) == []
    c.stopped("b", {"/y": 7})
    (stop,) = c.poll(103.8)
    assert isinstance(stop, SendStop) and stop.totals == {"/x": 40, "/y": 7} and c.waiting_for == {"rec"}
    c.stopped("rec", {})
    assert c.poll(103.9) == [Finished(True, "cycle completed")]


def test_the_time_limit_is_wall_seconds_and_a_silent_member_does_not_hold_the_end() -> None:
    c = lead(stop_timeout_s=2.0)
    assert c.poll(110.6) == [SendHalt()] and c.stop_reason == "time limit of 10 s"
    c.stopped("a", {"/x": 1})
    c.drop("rec", "its node is gone from the ROS graph")
    assert c.poll(111.0) == []  # b has not answered yet
    stop, done = c.poll(113.0)  # b never answers: stop anyway, and say so; no recorder is left to wait for
    assert isinstance(stop, SendStop) and "no final counts from b" in c.log[-1]
    assert done == Finished(True, "time limit of 10 s")


def test_a_live_node_needs_a_rate_or_arrivals() -> None:
    assert LiveTiming(rate_hz=20.0, on_arrival=True).rate_hz == 20.0
    with pytest.raises(ValueError, match="a rate, on-arrival turns, or both"):
        LiveTiming()
    with pytest.raises(ValueError, match="expected a rate > 0 Hz, found 0"):
        LiveTiming(rate_hz=0)
