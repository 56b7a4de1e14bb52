"""The lockstep protocol's bookkeeping and the clock's state machine, without ROS."""

from __future__ import annotations

import pytest

from cobot_safety.sim.clock_core import ClockCore
from cobot_safety.sim.clock_terms import (
    GONE,
    ClockSettings,
    ClockState,
    Finished,
    SendHold,
    SendMatch,
    SendStep,
    SendStop,
)
from cobot_safety.sim.kill_holds import HOLD_TIMEOUT_S, KillHolds
from cobot_safety.sim.protocol import Counts, Declaration, InputGate, Phase, Plan

A = Declaration("a", Phase.HUMANS, {"/x": "std_msgs/msg/Bool"}, ())
B = Declaration("b", Phase.SENSORS, {"/y": "std_msgs/msg/Bool"}, ("/x",))
REC = Declaration("rec", Phase.RECORD, {}, ("*",))


def test_the_plan_counts_who_publishes_and_who_listens() -> None:
    plan = Plan({"a": A, "b": B, "rec": REC})
    assert plan.phases == [Phase.HUMANS, Phase.SENSORS, Phase.RECORD]
    assert (plan.subscribers("/x"), plan.publishers("/x"), plan.subscribers("/y")) == (2, 1, 1)
    clash = Declaration("c", Phase.SENSORS, {"/x": "std_msgs/msg/Int32"}, ())
    assert Plan({"a": A, "c": clash}).conflicts() == ["/x: a publishes std_msgs/msg/Bool, c publishes std_msgs/msg/Int32"]


def test_counts_never_go_back_and_the_gate_waits_for_what_is_in_flight() -> None:
    counts = Counts()
    counts.report("a", {"/x": 3})
    counts.report("a", {"/x": 2})  # a late, re-delivered ack
    counts.report("b", {"/x": 1})
    assert counts.totals() == {"/x": 4}
    gate = InputGate()
    gate.expect(counts.totals(), ["/x"])
    for _ in range(3):
        gate.arrived("/x")
    assert gate.missing() == {"/x": 1}
    gate.arrived("/x")
    assert gate.missing() == {}


def clock(**kw) -> ClockCore:
    return ClockCore(ClockSettings(("a", "b"), **{"step_s": 0.1, "sim_limit_s": 0.3, **kw}))


def start(c: ClockCore, now: float = 0.0) -> list:
    c.declare(A)
    c.declare(B)
    out = c.poll(now)
    assert isinstance(out[0], SendMatch)
    c.matched("a")
    c.matched("b")
    return c.poll(now)


def test_phases_run_in_order_and_each_waits_for_its_members() -> None:
    c = clock()
    first = start(c)
    assert [(a.step, a.phase) for a in first] == [(0, Phase.HUMANS)] and first[0].first_phase
    assert c.poll(0.0) == []  # a has not answered
    c.done("a", 0, Phase.HUMANS, {"/x": 1})
    (sensors,) = c.poll(0.0)
    assert (sensors.phase, sensors.totals) == (Phase.SENSORS, {"/x": 1})
    c.done("b", 0, Phase.SENSORS, {"/y": 1})
    (nxt,) = c.poll(0.0)
    assert isinstance(nxt, SendStep) and (nxt.step, nxt.phase, nxt.stamp_s) == (1, Phase.HUMANS, pytest.approx(0.1))


def test_the_sim_limit_and_a_requested_stop_end_the_run() -> None:
    c = clock()
    start(c)
    for step in range(4):
        c.done("a", step, Phase.HUMANS, {})
        c.poll(0.0)
        c.done("b", step, Phase.SENSORS, {})
        out = c.poll(0.0)
    assert isinstance(out[0], SendStop) and c.stop_reason == "sim-time limit of 0.3 s"
    c.stopped("a", {})
    c.stopped("b", {})
    assert c.poll(0.0) == [Finished(True, "sim-time limit of 0.3 s")]
    c2 = clock(sim_limit_s=100)
    start(c2)
    c2.request_stop("cycle done")
    c2.done("a", 0, Phase.HUMANS, {})
    c2.poll(0.0)
    c2.done("b", 0, Phase.SENSORS, {})
    assert isinstance(c2.poll(0.0)[0], SendStop)


def test_the_rate_paces_the_steps_on_the_wall_clock() -> None:
    c = clock(rate=1.0, sim_limit_s=10)
    start(c, now=100.0)
    c.done("a", 0, Phase.HUMANS, {})
    c.poll(100.0)
    c.done("b", 0, Phase.SENSORS, {})
    assert c.poll(100.05) == [] and c.poll(100.099) == []  # 0.1 s of sim time takes 0.1 s of wall time
    assert c.poll(100.1)[0].step == 1


def test_a_member_that_disappears_leaves_the_run_and_silence_before_the_start_fails_it() -> None:
    c = clock(sim_limit_s=10)
    start(c)
    c.drop("a", "its node is gone from the ROS graph")
    (sensors,) = c.poll(0.0)
    assert sensors.phase == Phase.SENSORS and "a left the run" in c.log[0] and c.dropped_at == {"a": 0.0}
    late = clock(declare_timeout_s=5.0)
    late.declare(A)
    assert late.poll(0.0) == []
    assert late.poll(6.0) == [Finished(False, "members did not declare themselves within 5 s: b")]


def run_step(c: ClockCore, step: int, now: float = 0.0) -> list:
    c.done("a", step, Phase.HUMANS, {})
    c.poll(now)
    c.done("b", step, Phase.SENSORS, {})
    return c.poll(now)


def test_a_kill_fault_holds_the_clock_before_its_step_until_the_runner_resumes() -> None:
    """Separate processes: the step at which the kill is due begins only after RESUME, without the killed member."""
    c = clock(sim_limit_s=10, hold_at=(0.2,))
    start(c)
    assert isinstance(run_step(c, 0)[0], SendStep)  # 0.1 s: nothing due
    assert run_step(c, 1) == [SendHold(2, pytest.approx(0.2))]
    assert c.poll(1.0) == [] and c.step == 1  # held: a second HOLD is not sent either
    c.killed("a")
    c.resume(7)  # a stale or foreign RESUME changes nothing
    assert c.poll(1.0) == []
    c.resume(2)
    steps = c.poll(1.0)  # a's phase has nobody to wait for now
    assert [(s.step, s.phase) for s in steps] == [(2, Phase.HUMANS), (2, Phase.SENSORS)]
    assert c.dropped == {"a": GONE} and c.dropped_at == {"a": 0.2}


def test_a_kill_at_zero_holds_before_the_first_step_and_a_runner_that_never_answers_fails_the_run() -> None:
    c = clock(hold_at=(0.0,))
    assert start(c) == [SendHold(0, 0.0)] and c.state is ClockState.MATCH
    c.resume(0)
    assert isinstance(c.poll(0.0)[0], SendStep) and c.dropped == {}
    silent = clock(sim_limit_s=10, hold_at=(0.1,))
    start(silent, now=100.0)
    assert run_step(silent, 0, now=100.0) == [SendHold(1, pytest.approx(0.1))]
    assert silent.poll(100.0 + HOLD_TIMEOUT_S / 2) == []
    (end,) = silent.poll(100.0 + HOLD_TIMEOUT_S + 1)
    assert isinstance(end, Finished) and not end.ok and "the runner did not answer" in end.reason


def test_a_live_clock_never_holds() -> None:
    assert not KillHolds([]).due(5.0) and KillHolds([3.0, 1.0]).times == [1.0, 3.0]
