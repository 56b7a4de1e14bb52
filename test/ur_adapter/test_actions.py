"""The adapter's pure mapping: every safety mode as the driver's calls, and every refusal."""

from __future__ import annotations

import math

import pytest

from cobot_safety.encodings import SafetyMode
from cobot_safety.ur_adapter.actions import (
    Dashboard,
    SetOutput,
    SetSlider,
    Trigger,
    UrCommander,
    clamp_slider,
)

PLAY, PAUSE = Trigger(Dashboard.PLAY), Trigger(Dashboard.PAUSE)
# config/ur.yaml: safeguard stop on output 0 (low stops), reduced mode on 1 (high reduces)
RELEASED, STOP = SetOutput(0, True, "safeguard_stop"), SetOutput(0, False, "safeguard_stop")
REDUCED_ON, REDUCED_OFF = SetOutput(1, True, "reduced_mode"), SetOutput(1, False, "reduced_mode")


def sliders(actions):
    return [a.fraction for a in actions if isinstance(a, SetSlider)]


def test_normal_releases_the_safeguard_sets_full_speed_and_plays(ur_config):
    assert UrCommander(ur_config).request(SafetyMode.NORMAL) == [RELEASED, REDUCED_OFF, SetSlider(1.0), PLAY]


def test_pflim_is_the_reduced_mode_and_a_slider_of_0_3(ur_config):
    c = UrCommander(ur_config)
    c.request(SafetyMode.NORMAL)
    assert c.request(SafetyMode.PFLIM) == [REDUCED_ON, SetSlider(0.3)]
    assert c.request(SafetyMode.NORMAL) == [REDUCED_OFF, SetSlider(1.0)]


@pytest.mark.parametrize("mode", [SafetyMode.SRMST, SafetyMode.HGUID])
def test_srmst_and_hguid_pause_and_play_resumes(ur_config, mode):
    c = UrCommander(ur_config)
    c.request(SafetyMode.NORMAL)
    assert c.request(mode) == [PAUSE]
    assert c.request(mode) == []  # a repeated request changes nothing
    assert c.request(SafetyMode.NORMAL) == [PLAY]


def test_stopped_is_the_safeguard_stop_output_and_leaving_it_plays(ur_config):
    c = UrCommander(ur_config)
    c.request(SafetyMode.NORMAL)
    assert c.request(SafetyMode.STOPPED) == [STOP]
    assert c.request(SafetyMode.NORMAL) == [RELEASED, PLAY]


def test_ssmon_follows_the_separation_rule_and_pauses_at_standstill(ur_config):
    rule = ur_config.separation
    c = UrCommander(ur_config)
    c.request(SafetyMode.NORMAL)
    assert c.request(SafetyMode.SSMON) == [PAUSE]  # nothing measured yet: stand still
    far = rule.standstill_distance + rule.stopping_time * rule.max_robot_speed * 0.5  # half speed allowed
    actions = c.distance(far)
    assert actions == [SetSlider(0.5), PLAY]
    assert c.distance(rule.standstill_distance) == [PAUSE]  # at S_p(0): a pause, never a slider of 0
    assert c.distance(math.inf) == [SetSlider(1.0), PLAY]


def test_ssmon_slider_is_rounded_down_to_its_step(ur_config):
    c = UrCommander(ur_config)
    rule = ur_config.separation
    for fraction in [0.011, 0.049, 0.051, 0.33, 0.999]:
        separation = rule.standstill_distance + rule.stopping_time * rule.max_robot_speed * fraction
        slider = c.ssmon_slider(separation)
        assert slider is None or (0.01 <= slider <= fraction + 1e-9)
    assert c.ssmon_slider(rule.standstill_distance + 0.2 * 0.33) == pytest.approx(0.30)


def test_distance_outside_ssmon_sends_nothing(ur_config):
    c = UrCommander(ur_config)
    c.request(SafetyMode.NORMAL)
    assert c.distance(0.0) == []


@pytest.mark.parametrize("fraction", [-1.0, 0.0, 0.009, math.nan, -math.inf])
def test_a_slider_below_the_drivers_minimum_is_a_pause(fraction):
    assert clamp_slider(fraction) is None


@pytest.mark.parametrize("fraction,expected", [(0.01, 0.01), (0.5, 0.5), (1.0, 1.0), (1.7, 1.0), (math.inf, None)])
def test_a_slider_is_clamped_into_the_drivers_range(fraction, expected):
    assert clamp_slider(fraction) == expected


def test_no_sequence_of_inputs_sends_a_slider_outside_the_drivers_range(ur_config):
    c = UrCommander(ur_config)
    sent = []
    for mode in SafetyMode:
        sent += sliders(c.request(mode))
        for d in [-1.0, 0.0, 0.3, 0.55, 0.6, 0.8, 2.0, math.inf]:
            sent += sliders(c.distance(d))
    assert sent and all(0.01 <= s <= 1.0 for s in sent)


def test_a_failed_call_trips_the_safeguard_stop_until_the_next_request(ur_config):
    c = UrCommander(ur_config)
    c.request(SafetyMode.NORMAL)
    assert c.failed(SetSlider(1.0), "refused") == [STOP]
    assert c.tripped == "refused"
    assert c.request(SafetyMode.PFLIM) == [RELEASED, REDUCED_ON, SetSlider(0.3), PLAY]  # everything again
    assert c.tripped is None


def test_a_silent_controller_trips_the_safeguard_stop_until_its_next_request(ur_config):
    c = UrCommander(ur_config)
    c.request(SafetyMode.SSMON)
    assert c.trip("the safety controller is silent") == [STOP]
    assert c.trip("the safety controller is silent") == []  # already stopped
    assert c.request(SafetyMode.NORMAL)[0] == RELEASED


def test_a_failed_safeguard_stop_is_sent_again(ur_config):
    c = UrCommander(ur_config)
    c.request(SafetyMode.STOPPED)
    assert c.failed(STOP, "no answer") == [STOP]
    assert c.failed(STOP, "no answer") == [STOP]


def test_lamps_are_their_outputs(ur_config):
    c = UrCommander(ur_config)
    assert c.lamp(workbench=False, lit=True) == SetOutput(2, True, "cell_lamp")
    assert c.lamp(workbench=True, lit=False) == SetOutput(3, False, "workbench_lamp")
