"""Algorithm 2: the event-driven safety controller, as a pure Python core.

The controller is woken by every change of what it observes.  It then takes
its turn as in the model: it looks up its observation (the monitored
variables, with its own commands applied, and its risk state) in the policy
table, carries out the entry, and repeats until an entry ends its turn.  Its
own change of state wakes it again, so :meth:`Controller.react` takes turns
until one changes nothing.  This class is the only owner of that state: the
fail-safe supervisor reads it and asks for it to change through methods, and
nothing here knows about ROS, lockstep steps or clocks.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import Mapping

from cobot_safety.controller.table import PolicyTable, TableEntry

MAX_TURNS = 20  # more turns without reaching a fixpoint: the table loops


@dataclass(frozen=True)
class Move:
    """One controller action: what it did and the commands it issued."""

    action: str
    commands: tuple[tuple[str, int], ...]  # controlled variable -> value to request
    phases: tuple[tuple[str, int], ...]


@dataclass(frozen=True)
class Unknown:
    """The controller observed something the verified model never reaches."""

    observation: tuple[tuple[str, int], ...]


class Outcome(Enum):
    """How a reaction ended."""

    SETTLED = "settled"  # a turn changed nothing, or the table waits for the cell's next event
    UNKNOWN = "unknown"  # the cell's observation is not in the table: the supervisor must answer it
    LOOPS = "loops"  # MAX_TURNS turns without settling


@dataclass(frozen=True)
class Reaction:
    """What the controller did about one observation.

    ``moves`` were carried out even when the reaction ends in an unknown
    observation (their commands go out); ``trail`` holds the risk state after
    every move that changed a phase, so a trace shows detection as well as
    mitigation; ``known_view`` is the view after the last turn the table knew
    (None when the first turn already met the unknown observation).
    """

    moves: tuple[Move, ...]
    trail: tuple[dict[str, int], ...]
    outcome: Outcome
    unknown: Unknown | None = None
    known_view: dict[str, int] | None = None


class Controller:
    """Runs a policy table (Algorithm 2).

    It keeps three things: the monitored state it sees, its risk state (the
    phases the table is looked up with), and the risk state it stands by (the
    one after its last settled reaction), which is what it reports and what
    the next reaction's trail and fixpoint start from.  The two risk states
    differ only after a turn that met an unknown observation part-way.
    """

    def __init__(self, table: PolicyTable, initial: Mapping[str, int], risk: Mapping[str, int] | None = None) -> None:
        self.table = table
        missing = [n for n in table.variables if n not in initial]
        if missing:
            raise KeyError(f"initial observation lacks {', '.join(missing)}")
        self._view: dict[str, int] = {n: int(initial[n]) for n in table.variables}
        self._risk: dict[str, int] = {p: int(risk[p]) if risk else 0 for p in table.phases}
        self._settled: dict[str, int] = dict(self._risk)

    @property
    def view(self) -> dict[str, int]:
        """The monitored variables as the controller sees them (a copy)."""
        return dict(self._view)

    @property
    def phases(self) -> dict[str, int]:
        """The risk state the controller stands by and reports (a copy)."""
        return dict(self._settled)

    def observation(self) -> dict[str, int]:
        """What the table is looked up with: the view and the risk state."""
        return {**self._view, **self._risk}

    def react(self, observed: Mapping[str, int]) -> Reaction:
        """Take in what the cell reports, then take turns until a turn changes nothing.

        After its own change the model may give the next turn to an actor
        first: where the table has no entry for the controller's new
        situation, it waits for the cell's next event instead.  Only an
        unknown observation in the first turn is the cell's doing.
        """
        phases = dict(self._settled)
        start = {**observed, **phases}
        for name, value in observed.items():
            if name in self._view:
                self._view[name] = int(value)
        turn = self.take_turn()
        moves: list[Move] = []
        trail: list[dict[str, int]] = []
        known: dict[str, int] | None = None
        for count in range(MAX_TURNS):
            if count > 0 and any(isinstance(item, Unknown) for item in turn):
                break
            for item in turn:
                if isinstance(item, Unknown):
                    return Reaction(tuple(moves), tuple(trail), Outcome.UNKNOWN, item, known)
                moves.append(item)
                if item.phases:
                    phases.update(dict(item.phases))
                    trail.append(dict(phases))
            known = dict(self._view)
            now = self.observation()
            if now == start:
                break
            start = now
            turn = self.take_turn()
        else:
            return Reaction(tuple(moves), tuple(trail), Outcome.LOOPS, None, known)
        self._settled = dict(self._risk)
        return Reaction(tuple(moves), tuple(trail), Outcome.SETTLED, None, known)

    def overlook(self, observed: Mapping[str, int]) -> None:
        """Take the cell's observation as the view without acting on it (the supervisor waits)."""
        self._view = {name: int(value) for name, value in observed.items()}

    def take_turn(self) -> list[Move | Unknown]:
        """One turn: look up and carry out entries until one ends the turn."""
        moves: list[Move | Unknown] = []
        for _ in range(len(self.table.entries) + 1):
            entry = self.table.lookup(self.observation())
            if entry is None:
                moves.append(Unknown(tuple(sorted(self.observation().items()))))
                return moves
            moves.append(self._apply(entry))
            if entry.ends_turn:
                return moves
        raise RuntimeError("the policy table loops without ending the controller's turn")

    def _apply(self, entry: TableEntry) -> Move:
        for name, value in entry.set:
            self._view[name] = value
        for name, value in entry.phases:
            self._risk[name] = value
        return Move(entry.action, entry.set, entry.phases)
