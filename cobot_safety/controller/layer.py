"""The deployed safety layer: the sensor watchdog in front of the chosen policy.

This is the API a node hosts: here is what arrived and the time now, what
is there to publish?  The lockstep node calls it once per step with the
step's messages and the step's time; a live node can call it on every
message with the clock's time.  The policy is chosen once, by
:func:`load_policy`, from the ``--controller`` string.
"""

from __future__ import annotations

import hashlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from cobot_safety.controller.baselines import AlwaysStop, NoController
from cobot_safety.controller.policy import Policy, Response
from cobot_safety.controller.supervisor import FailSafeSupervisor, sensor_variables
from cobot_safety.controller.table import PolicyTable
from cobot_safety.controller.watchdog import SensorWatchdog
from cobot_safety.model.cell import Cell
from cobot_safety.model.names import SAFETY_MODE

NONE = "none"
ALWAYS_STOP = "always-stop"


@dataclass(frozen=True)
class Arrivals:
    """What reached the controller since it last responded."""

    changes: Sequence[tuple[str, int]]  # monitored (variable, value), in arrival order
    heard: Sequence[str]  # the sensor variables that reported
    reset: bool  # the operator pressed the reset button


@dataclass(frozen=True)
class ChosenPolicy:
    """The ``--controller`` choice, read: the policy, how to name it, and the table it came from."""

    policy: Policy
    description: str
    table: PolicyTable | None = None
    sha256: str | None = None  # of the table file


def load_policy(spec: str | None, default_table: Path, cell: Cell, settle_time: float) -> ChosenPolicy:
    """'none', 'always-stop', or a policy table file (None: ``default_table``)."""
    if spec == NONE:
        return ChosenPolicy(NoController(cell), spec)
    if spec == ALWAYS_STOP:
        return ChosenPolicy(AlwaysStop(cell), spec)
    path = Path(spec) if spec else default_table
    table = PolicyTable.load(path)
    return ChosenPolicy(FailSafeSupervisor(cell, table, settle_time), str(path), table,
                        hashlib.sha256(path.read_bytes()).hexdigest())


class SafetyLayer:
    """Counts silent sensors as detections, then lets the policy respond."""

    def __init__(self, cell: Cell, policy: Policy, sensor_timeout: float) -> None:
        self.cell = cell
        self.policy = policy
        self.watchdog = SensorWatchdog(sensor_variables(cell), sensor_timeout)
        values = cell.variable_values()
        self.alarm_value = {s: (len(values[s]) - 1 if s in values else cell.process.variables[s].high)
                            for s in self.sensors}  # the most alarming reading: what a silent sensor counts as

    @property
    def sensors(self) -> list[str]:
        return self.watchdog.sensors

    def start(self, view: Mapping[str, int]) -> None:
        """The first observation (the model's initial state, overridden by what arrived)."""
        self.policy.start({v: int(view[v]) for v in self.cell.risk.interface.monitored})

    def respond(self, arrivals: Arrivals, now: float) -> Response:
        self.watchdog.heard(arrivals.heard, now)
        observed = dict(self.policy.view)
        for var, value in arrivals.changes:
            observed[var] = int(value)
        report = self.watchdog.check(now)
        for sensor in report.lost:
            observed[sensor] = self.alarm_value[sensor]
        response = Response(events=list(report.events))
        self.policy.respond(now, observed, report.lost, arrivals.reset, response)
        return response

    @property
    def phases(self) -> Mapping[str, int]:
        return self.policy.phases

    @property
    def safety_mode(self) -> int:
        return int(self.policy.view.get(SAFETY_MODE, 0))
