"""Range classification of any LaserScan into far, near and close (the DistanceMeasurement).

Pure numpy, so a real scanner's scans are classified exactly as the twin's.
The first scans teach the background contour (what is always there: the
fence, the pedestal, the welder), as safety scanners are taught a reference
contour; a return near the contour is ignored, anything nearer is an
intrusion, and the nearest intrusion is the measured distance.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from cobot_safety.encodings import DistanceClass, classify_distance


@dataclass(frozen=True)
class Measurement:
    distance: float
    bearing: float
    classification: DistanceClass


@dataclass
class RangeClassifier:
    near: float
    close: float
    reference_scans: int
    tolerance: float
    _reference: list[np.ndarray] = field(default_factory=list)

    @property
    def taught(self) -> bool:
        return len(self._reference) >= self.reference_scans

    def classify(self, ranges: np.ndarray, angle_min: float, angle_increment: float) -> Measurement | None:
        """None while the background is being taught; then the nearest intrusion."""
        ranges = np.asarray(ranges, dtype=float)
        if not self.taught:
            self._reference.append(ranges)
            return None
        background = np.min(np.stack(self._reference), axis=0)
        if background.shape != ranges.shape:
            raise ValueError(f"expected scans of {background.shape[0]} ranges (the taught contour), found {ranges.shape[0]}")
        valid = np.isfinite(ranges) & (ranges < background - self.tolerance)
        if not valid.any():
            return Measurement(math.inf, 0.0, DistanceClass.FAR)
        i = int(np.argmin(np.where(valid, ranges, np.inf)))
        distance = float(ranges[i])
        return Measurement(distance, angle_min + i * angle_increment, classify_distance(distance, self.near, self.close))
