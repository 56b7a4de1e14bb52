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
