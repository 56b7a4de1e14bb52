"""The constants in msg_defs/ are the encodings the model and policy use."""

from __future__ import annotations

import math
import re
from enum import IntEnum
from pathlib import Path

import pytest

from cobot_safety import encodings
from cobot_safety.encodings import DistanceClass, classify_distance

MSG_DIR = Path(__file__).resolve().parents[1] / "msg_defs" / "msg"
CONSTANT = re.compile(r"^\s*uint8\s+([A-Z][A-Z0-9_]*)\s*=\s*(\d+)", re.MULTILINE)


def _msg_constants(name: str) -> dict[str, int]:
    text = (MSG_DIR / f"{name}.msg").read_text()
    return {k: int(v) for k, v in CONSTANT.findall(text)}


def test_every_message_has_an_encoding_entry() -> None:
    assert sorted(encodings.MESSAGE_CONSTANTS) == sorted(p.stem for p in MSG_DIR.glob("*.msg"))


@pytest.mark.parametrize("name", sorted(encodings.MESSAGE_CONSTANTS))
def test_msg_file_constants_match_encodings(name: str) -> None:
    expected: dict[str, int] = {}
    for enum in encodings.MESSAGE_CONSTANTS[name]:
        expected.update({member.name: member.value for member in enum})
    assert _msg_constants(name) == expected


@pytest.mark.parametrize("name", sorted(encodings.MESSAGE_CONSTANTS))
def test_generated_classes_carry_the_constants(name: str) -> None:
    """The built cobot_msgs in the venv, not just the source, has the values."""
    from cobot_msgs import msg

    cls = getattr(msg, name)
    enums: tuple[type[IntEnum], ...] = encodings.MESSAGE_CONSTANTS[name]
    for enum in enums:
        for member in enum:
            assert getattr(cls, member.name) == member.value, f"{name}.{member.name}"


def test_distance_thresholds_default_to_the_original_twin() -> None:
    from cobot_msgs.msg import DistanceMeasurement

    m = DistanceMeasurement()
    assert (m.near_threshold, m.close_threshold) == (2.0, 0.5)
    assert DistanceMeasurement.DEFAULT_NEAR_THRESHOLD == encodings.DEFAULT_NEAR_THRESHOLD_M
    assert DistanceMeasurement.DEFAULT_CLOSE_THRESHOLD == encodings.DEFAULT_CLOSE_THRESHOLD_M


@pytest.mark.parametrize(
    ("distance", "expected"),
    [
        (math.inf, DistanceClass.FAR),
        (2.01, DistanceClass.FAR),
        (2.0, DistanceClass.NEAR),
        (0.51, DistanceClass.NEAR),
        (0.5, DistanceClass.CLOSE),
        (0.0, DistanceClass.CLOSE),
    ],
)
def test_classify_distance_boundaries(distance: float, expected: DistanceClass) -> None:
    assert classify_distance(distance) is expected


@pytest.mark.parametrize(("near", "close"), [(0.5, 2.0), (1.0, 1.0), (2.0, 0.0)])
def test_classify_distance_rejects_bad_thresholds(near: float, close: float) -> None:
    with pytest.raises(ValueError, match="expected 0 < close_threshold < near_threshold"):
        classify_distance(1.0, near, close)


def test_classify_distance_rejects_nan() -> None:
    with pytest.raises(ValueError, match="found NaN"):
        classify_distance(math.nan)


def test_every_kind_of_event_has_a_class_and_every_class_a_home_in_each_reader() -> None:
    """The verifier's counters, the run summary's figures and the campaign's rates name the same classes."""
    from dataclasses import fields

    from cobot_safety.campaign.rates import FIGURE
    from cobot_safety.run.summary import FIGURES, RunSummary
    from cobot_safety.verify.trace import COUNTERS

    for kind in encodings.AccidentKind:
        assert encodings.event_class(kind, 1.0, encodings.SafetyMode.NORMAL) in encodings.EventClass
    assert set(COUNTERS) == set(FIGURE) == set(encodings.EventClass)
    assert set(FIGURE.values()) <= set(FIGURES) & {f.name for f in fields(RunSummary)}
    assert encodings.event_class(encodings.AccidentKind.PC, 0.0, encodings.SafetyMode.STOPPED) is encodings.EventClass.PASSIVE


@pytest.mark.parametrize(("speed", "mode", "kind"), [
    (0.23, encodings.SafetyMode.PFLIM, encodings.AccidentKind.RT),  # the 1,000-test run's test 216
    (0.5, encodings.SafetyMode.PFLIM, encodings.AccidentKind.RC),  # faster than pflim tolerates
    (0.0, encodings.SafetyMode.STOPPED, encodings.AccidentKind.PC),  # the live kill run's contact
    (0.0, encodings.SafetyMode.SRMST, encodings.AccidentKind.PC),
    (0.0, encodings.SafetyMode.PFLIM, encodings.AccidentKind.RT),  # standing still, but in no stop mode
    (0.002, encodings.SafetyMode.STOPPED, encodings.AccidentKind.RT),  # moving at 2 mm/s in a stop: not standing still
])
def test_a_contact_is_of_the_kind_its_speed_and_mode_say(speed, mode, kind) -> None:
    assert encodings.contact_kind(speed, 0.25, mode) is kind
