"""A controller from the design space, as the generator and its callers pass it around.

It lives apart from the generator because both the generator and the
sections it delegates to (the constants of :mod:`.constants_and_formulas`)
need it, and the design space, evaluation, checks and policy extraction
build and read configurations without writing a model.
"""

from __future__ import annotations

from dataclasses import dataclass

from cobot_safety.model.cell import CONTROLLER_ENABLE


@dataclass(frozen=True)
class Configuration:
    """One controller from the design space: enabled or not, and an option per decision parameter."""

    enabled: bool
    choices: tuple[tuple[str, int], ...] = ()

    def value(self, name: str) -> int:
        if name == CONTROLLER_ENABLE:
            return int(self.enabled)
        return dict(self.choices).get(name, 0)

    def key(self) -> tuple[int, ...]:
        return (int(self.enabled), *(v for _, v in self.choices))
