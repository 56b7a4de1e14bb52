"""The two baselines the synthesised controller is compared with (paper Sec. 7.1, RQ2).

``none`` never intervenes: it shows what the cell does without a safety
controller.  ``always-stop`` is the conventional answer: any sensor trip stops
the robot, and only the operator's reset, with the cell clear, resumes.  Both
are ``Policy`` implementations, so they run in the same node, behind the
same sensor watchdog, as the policy table.
"""

from __future__ import annotations

from collections.abc import Mapping

from cobot_safety.controller.policy import Response
from cobot_safety.encodings import FactorPhase, SafetyMode
from cobot_safety.model.cell import Cell
from cobot_safety.model.expr import evaluate
from cobot_safety.model.names import SAFETY_MODE


class _Baseline:
    """What both baselines share: they know every observation and keep the last one."""

    def __init__(self, cell: Cell) -> None:
        self.cell = cell
        self._view: dict[str, int] = {}
        self._phases = {f.phase: int(FactorPhase.INACT) for f in cell.factors}
        self._failsafe: str | None = None

    @property
    def view(self) -> dict[str, int]:
        return self._view

    @property
    def phases(self) -> dict[str, int]:
        return self._phases

    @property
    def failsafe(self) -> str | None:
        return self._failsafe

    @property
    def unknowns(self) -> int:
        return 0  # a baseline knows every observation

    def start(self, view: Mapping[str, int]) -> None:
        self._view = dict(view)


class NoController(_Baseline):
    """Never acts; its risk state stays inactive."""

    def respond(self, now: float, observed: dict[str, int], lost: frozenset[str], reset: bool,
                response: Response) -> None:
        self._view = observed


class AlwaysStop(_Baseline):
    """Stops on any trip; the tripped factors' phases go active, then mitigated once the robot stopped."""

    def respond(self, now: float, observed: dict[str, int], lost: frozenset[str], reset: bool,
                response: Response) -> None:
        env = {**self.cell.process.enum_values, **observed}
        predicates = self.cell.risk.interface.sensor_predicates
        tripped = {f.phase for f in self.cell.factors if bool(evaluate(predicates[f.causal_factor].tree, env))}
        stopped = observed.get(SAFETY_MODE) == SafetyMode.STOPPED
        if tripped and self._failsafe is None:
            self._failsafe = "a sensor tripped"
            response.events.append("protective stop: a sensor tripped")
            response.commands.append((SAFETY_MODE, int(SafetyMode.STOPPED)))
            for phase in tripped:
                self._phases[phase] = int(FactorPhase.ACT)
        elif self._failsafe is not None and stopped:
            for phase, value in self._phases.items():
                if value == FactorPhase.ACT:
                    self._phases[phase] = int(FactorPhase.MIT)
        if self._failsafe is not None and reset and not tripped and not lost:
            self._failsafe = None
            response.events.append("reset: the cell is clear")
            response.commands.append((SAFETY_MODE, int(SafetyMode.NORMAL)))
            self._phases = {p: int(FactorPhase.INACT) for p in self._phases}
        self._view = observed
