"""The sensor watchdog: which sensors have been silent for too long.

A sensor that stops reporting may be a cable, a crash or a person blocking
it; the fail-safe answer is to count it as a detection.  The watchdog only
keeps the time each sensor was last heard and reports the changes in what is
lost, with the time passed in, so the same code serves a lockstep run and a
live node.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

TOLERANCE_S = 1e-9  # a sensor heard exactly sensor_timeout ago is not lost yet


@dataclass(frozen=True)
class WatchdogReport:
    """The sensors lost now, and the log lines for those that changed."""

    lost: frozenset[str]
    events: tuple[str, ...]


class SensorWatchdog:
    """Sensors heard at times; a sensor is lost after ``sensor_timeout`` without a report.

    Until the first check, no time has passed: every sensor counts as heard
    at the first check's time.
    """

    def __init__(self, sensors: Iterable[str], sensor_timeout: float) -> None:
        self.sensors = sorted(set(sensors))
        self.sensor_timeout = sensor_timeout
        self._heard: dict[str, float] = {}
        self._start: float | None = None
        self._lost: frozenset[str] = frozenset()

    @property
    def lost(self) -> frozenset[str]:
        return self._lost

    def heard(self, sensors: Iterable[str], now: float) -> None:
        """These sensors reported at ``now``."""
        if self._start is None:
            self._start = now
        for sensor in sensors:
            self._heard[sensor] = now

    def check(self, now: float) -> WatchdogReport:
        """Which sensors are lost at ``now``, and the events of the ones that changed."""
        if self._start is None:
            self._start = now
        start = self._start
        lost = frozenset(s for s in self.sensors if now - self._heard.get(s, start) > self.sensor_timeout + TOLERANCE_S)
        events = [f"sensor {s} silent for more than {self.sensor_timeout:g} s: counted as a detection"
                  for s in sorted(lost - self._lost)]
        events += [f"sensor {s} reports again" for s in sorted(self._lost - lost)]
        self._lost = lost
        return WatchdogReport(lost, tuple(events))
