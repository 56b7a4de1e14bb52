"""The robot's reports as the cell's channels: the mode in force and the light curtain."""

from __future__ import annotations

import pytest

from cobot_safety.encodings import SafetyMode
from cobot_safety.ur_adapter.status import CurtainReader, StatusReader, scaling_fraction
from cobot_safety.ur_adapter.wiring import Pin


def reader(ur_mode, scaling, running):
    r = StatusReader()
    r.ur_mode, r.scaling, r.running = ur_mode, scaling, running
    return r


def test_speed_scaling_is_read_in_percent():
    assert scaling_fraction(30.0) == pytest.approx(0.3)
    assert scaling_fraction(100.0) == 1.0


def test_nothing_is_reported_before_the_robots_safety_mode_is_known():
    assert reader(None, 1.0, True).current(SafetyMode.NORMAL, None) is None


@pytest.mark.parametrize("ur_mode", [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13])
def test_every_stop_of_the_robot_is_stopped(ur_mode):
    assert reader(ur_mode, 0.0, False).current(SafetyMode.NORMAL, None).mode == SafetyMode.STOPPED


@pytest.mark.parametrize("requested,scaling,running,expected", [
    (SafetyMode.NORMAL, 1.0, True, SafetyMode.NORMAL),
    (SafetyMode.SSMON, 0.3, True, SafetyMode.SSMON),
    (SafetyMode.NORMAL, 0.0, True, SafetyMode.SRMST),  # paused: scaling 0
    (SafetyMode.NORMAL, 1.0, False, SafetyMode.SRMST),
    (SafetyMode.HGUID, 0.0, True, SafetyMode.HGUID),
    (SafetyMode.SSMON, 0.0, True, SafetyMode.SSMON),  # ssmon's own standstill at a small separation
    (None, None, True, SafetyMode.NORMAL),
])
def test_the_mode_in_force_in_the_robots_normal_mode(requested, scaling, running, expected):
    assert reader(1, scaling, running).current(requested, None).mode == expected


def test_reduced_is_pflim_and_a_tripped_adapter_is_stopped():
    assert reader(2, 0.3, True).current(SafetyMode.PFLIM, None).mode == SafetyMode.PFLIM
    status = reader(1, 1.0, True).current(SafetyMode.NORMAL, "set_io refused")
    assert status.mode == SafetyMode.STOPPED and "set_io refused" in status.reason


def test_the_status_is_reported_on_change_of_mode_or_of_the_scaling_by_a_tenth():
    r = reader(1, 1.0, True)
    assert r.changed(SafetyMode.NORMAL, None).reason == "ur NORMAL, speed scaling 1.00, program running"
    assert r.changed(SafetyMode.NORMAL, None) is None
    r.scaling = 0.95
    assert r.changed(SafetyMode.NORMAL, None) is None
    r.scaling = 0.3
    assert "speed scaling 0.30" in r.changed(SafetyMode.NORMAL, None).reason
    r.ur_mode = 5
    assert r.changed(SafetyMode.NORMAL, None).mode == SafetyMode.STOPPED


def test_the_curtain_is_published_on_change_and_every_heartbeat_while_io_states_comes():
    c = CurtainReader(Pin(4, active=False), heartbeat=0.5, timeout=0.2)
    clear = [(pin, True) for pin in range(18)]
    broken = [(pin, pin != 4) for pin in range(18)]
    assert c.io_states(0.0, clear) is False  # the first reading is published
    assert c.io_states(0.008, clear) is None
    assert c.io_states(0.016, broken) is True
    assert c.tick(0.1) is None
    c.io_states(0.5, broken)
    assert c.tick(0.52) is True  # heartbeat
    assert c.tick(0.9) is None  # io_states silent: no heartbeat, no guess
    assert c.stale(0.9)


def test_a_missing_input_pin_is_noticed():
    c = CurtainReader(Pin(4, active=False), heartbeat=0.5, timeout=0.2)
    assert c.io_states(0.0, [(0, True)]) is None and c.missing_pin
