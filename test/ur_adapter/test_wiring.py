"""config/ur.yaml's loader: the shipped file, and clear errors (file, field, expected, found)."""

from __future__ import annotations

import pytest

from cobot_safety.model.source import ModelError
from cobot_safety.ur_adapter.wiring import load_ur_config

from .conftest import CONFIG


def test_the_shipped_wiring(ur_config):
    assert ur_config.driver.set_speed_slider == "io_and_status_controller/set_speed_slider"
    assert ur_config.timing.service_timeout >= 0.6  # the driver waits ~0.55 s for the robot's confirmation
    assert ur_config.wiring.safeguard_stop.pin == 0 and ur_config.wiring.safeguard_stop.active is False
    assert ur_config.separation.standstill_distance == pytest.approx(1.6 * 0.3 + 0.15)


@pytest.mark.parametrize("old,new,field,expected", [
    ("format: cobot-ur", "format: cobot-nodes", "format", "'cobot-ur'"),
    ("reduced_mode: {pin: 1,", "reduced_mode: {pin: 0,", "wiring.reduced_mode.pin", "an output of its own"),
    ("cell_lamp: {pin: 2,", "cell_lamp: {pin: 18,", "wiring.cell_lamp.pin", "a digital pin 0-17"),
    ("pflim_slider: 0.3", "pflim_slider: 0.0", "pflim_slider", "a speed slider in [0.01, 1.0]"),
    ("service_timeout: 1.0", "service_timeout: -1", "timing.service_timeout", "a number > 0"),
    ("  play: dashboard_client/play", "  plya: dashboard_client/play", "driver.plya", "one of the fields"),
])
def test_a_mistake_names_the_file_the_field_and_what_was_expected(tmp_path, old, new, field, expected):
    text = (CONFIG / "ur.yaml").read_text()
    assert old in text
    bad = tmp_path / "ur.yaml"
    bad.write_text(text.replace(old, new))
    with pytest.raises(ModelError) as error:
        load_ur_config(bad, CONFIG / "safety-modes.yaml")
    message = str(error.value)
    assert str(bad) in message and field in message and expected in message
