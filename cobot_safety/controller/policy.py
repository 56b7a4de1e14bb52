"""What decides in the deployed safety controller: a policy behind one protocol.

The deployed controller runs one of three policies: the verified policy table
under its fail-safe supervisor, or one of the two baselines the evaluation
compares it with (``always-stop``, ``none``).  Which one is chosen once, where
the controller is configured; from then on the safety layer talks to the
``Policy`` protocol only, so a live node and the lockstep node host the same
code.  Time is passed in as seconds; no policy knows about steps.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Protocol


@dataclass
class Response:
    """What the safety controller answers to one round of inputs: what to publish and to log."""

    commands: list[tuple[str, int]] = field(default_factory=list)  # (controlled variable, value), in order
    actions: list[str] = field(default_factory=list)  # the policy's actions, for the record
    events: list[str] = field(default_factory=list)  # faults, unknown observations, resets
    trail: list[dict[str, int]] = field(default_factory=list)  # the phases after each action of the turn


class Policy(Protocol):
    """Answers the cell's observation, after the watchdog counted silent sensors as detections."""

    def start(self, view: Mapping[str, int]) -> None:
        """The first observation: the model's initial state, overridden by what arrived."""

    def respond(self, now: float, observed: dict[str, int], lost: frozenset[str], reset: bool,
                response: Response) -> None:
        """Add to ``response`` what to do about ``observed``; ``reset``: the operator pressed reset."""

    @property
    def view(self) -> Mapping[str, int]:
        """The monitored variables as the policy last saw them (with its own commands applied)."""

    @property
    def phases(self) -> Mapping[str, int]:
        """The risk state to report."""

    @property
    def failsafe(self) -> str | None:
        """Why the cell is held in a protective stop, or None."""

    @property
    def unknowns(self) -> int:
        """How many observations the policy did not know."""
