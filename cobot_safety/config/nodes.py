"""config/nodes.yaml: the settings of the nodes a real cell deploys (range classifier, safety controller,
the recording).

They are the same on the twin and on a real cell, so they live apart from the twin's
timing (twin.yaml): a deployment ships this file and no twin.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from cobot_safety.config.fields import positive
from cobot_safety.model.source import load_yaml


@dataclass(frozen=True, kw_only=True)
class RangeClassifierSettings:
    near: float
    close: float
    reference_scans: int  # the first scans teach the background contour
    reference_tolerance: float


@dataclass(frozen=True, kw_only=True)
class SafetyControllerSettings:
    sensor_timeout: float  # a sensor silent this long counts as a detection (and a fault)
    settle_time: float  # the devices may take this long to report all effects of one process action
    heartbeat_rate: float  # live: the risk state is published at least this often (Hz)


@dataclass(frozen=True, kw_only=True)
class RecordingSettings:
    # a header stamp further than this from its message's log time (the receiver's clock) is
    # counted and reported in the run's summary: a device whose clock is not the run's
    stamp_skew_limit: float


@dataclass(frozen=True, kw_only=True)
class NodeSettings:
    file: str
    range_classifier: RangeClassifierSettings
    safety_controller: SafetyControllerSettings
    recording: RecordingSettings


def load_node_settings(path: Path) -> NodeSettings:
    doc = load_yaml(path)
    doc.header("cobot-nodes", "range_classifier", "safety_controller", "recording")
    rc = doc["range_classifier"].only("near", "close", "reference_scans", "reference_tolerance")
    near, close = positive(rc["near"]), positive(rc["close"])
    if not close < near:
        raise rc["close"].fail(f"a close distance below the near distance {near}", repr(close))
    scans = rc["reference_scans"].integer()
    if scans < 1:
        raise rc["reference_scans"].fail("an integer >= 1", repr(scans))
    sc = doc["safety_controller"].only("sensor_timeout", "settle_time", "heartbeat_rate")
    recording = doc["recording"].only("stamp_skew_limit")
    return NodeSettings(
        file=str(path),
        range_classifier=RangeClassifierSettings(near=near, close=close, reference_scans=scans,
                                                 reference_tolerance=positive(rc["reference_tolerance"])),
        safety_controller=SafetyControllerSettings(sensor_timeout=positive(sc["sensor_timeout"]),
                                                   settle_time=sc["settle_time"].number(),
                                                   heartbeat_rate=positive(sc["heartbeat_rate"])),
        recording=RecordingSettings(stamp_skew_limit=positive(recording["stamp_skew_limit"])))
