"""Dependencies between risk factors, and the risk states a factor may resume in.

A factor's occurrence can depend on others (paper Sec. 4.3): it may need
another to be present (``requires``), need n of several (``requires_n_of``),
or be ruled out while another is active (``prevents``, ``excludes``, written
on the factor that rules the other out).  Mitigations interact too:
``prevents_mit`` and ``mit_prevents_mit`` say that one factor's activity or
mitigation stands in the way of another's mitigation.

Which combinations of the other factors' phases a factor may resume in, its
set R(F), is given as data: no rule over the dependencies reproduces the
sets the original tool generated (see increments/YAP-SEMANTICS.md, 2.9).
Each entry is a product: a phase, or a list of phases, per other factor,
with ``inact`` for the factors it does not name.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

from cobot_safety.model.source import Src

INACT, ACT, MITIGATED = "inact", "act", "mitigated"  # mitigated: phase mit or res
RISK_STATE_PHASES = (INACT, ACT, MITIGATED)
FIELDS = ("requires", "requires_n_of", "prevents", "prevents_mit", "mit_prevents_mit", "excludes")


@dataclass(frozen=True)
class NOf:
    """At least ``n`` of ``of`` are present."""

    n: int
    of: tuple[str, ...]


@dataclass(frozen=True)
class Dependencies:
    requires: tuple[str, ...] = ()  # each of these is present too
    requires_n_of: NOf | None = None
    prevents: tuple[str, ...] = ()  # these cannot occur while this factor is active
    prevents_mit: tuple[str, ...] = ()  # these cannot be mitigated while this factor is active
    mit_prevents_mit: tuple[str, ...] = ()  # these cannot be mitigated while this one is mitigated
    excludes: tuple[str, ...] = ()  # these cannot occur while this factor is active (as prevents)

    def named(self) -> set[str]:
        """Every factor named by these dependencies."""
        n_of = self.requires_n_of.of if self.requires_n_of else ()
        return {*self.requires, *n_of, *self.prevents, *self.prevents_mit, *self.mit_prevents_mit, *self.excludes}


RiskState = tuple[tuple[str, str], ...]  # (other factor, phase), by factor name


def _factor_names(src: Src, others: set[str], field: str) -> tuple[str, ...]:
    items = src.seq(f"a list of the other factors' names for {field}")
    names = tuple(item.name() for item in items)
    for item, name in zip(items, names, strict=True):
        if name not in others:
            raise item.fail("the name of another factor of the model: " + ", ".join(sorted(others)), repr(name))
    if len(set(names)) != len(names):
        raise src.fail(f"each factor named once in {field}", ", ".join(names))
    return names


def parse_dependencies(src: Src, others: set[str]) -> Dependencies:
    """The dependency fields of a factor's entry (the others of ``src`` are checked by its loader)."""
    lists = {f: _factor_names(src[f], others, f) for f in FIELDS if f != "requires_n_of" and src.has(f)}
    n_of = None
    if src.has("requires_n_of"):
        item = src["requires_n_of"].only("n", "of")
        of = _factor_names(item["of"], others, "requires_n_of.of")
        n = item["n"].integer()
        if not 1 <= n <= len(of):
            raise item["n"].fail(f"a number from 1 to {len(of)} (the factors listed in of)", str(n))
        n_of = NOf(n, of)
    return Dependencies(requires_n_of=n_of, **lists)


def parse_risk_states(src: Src, others: tuple[str, ...], always_inact: set[str]) -> tuple[RiskState, ...]:
    """Expand a list of products into the distinct risk states it denotes, in a fixed order.

    ``others`` are the other factors of the model; those in ``always_inact`` (accidents) can
    only be inactive when a factor resumes, since their activation ends the cycle."""
    states: list[RiskState] = []
    where: dict[RiskState, int] = {}
    for i, entry in enumerate(src.seq("a list of risk states (mappings of factor: phase or list of phases)")):
        entry.mapping("a mapping of other factor: phase or list of phases")
        axes = []
        for factor, value in entry.items():
            if factor not in others:
                raise value.fail("the name of another factor of the model: " + ", ".join(others), repr(factor))
        for factor in others:
            if not entry.has(factor):
                axes.append((INACT,))
                continue
            value = entry[factor]
            phases = tuple(value.names()) if isinstance(value.value, list) else (value.name(),)
            for phase in phases:
                if phase not in RISK_STATE_PHASES:
                    raise value.fail("a phase " + ", ".join(RISK_STATE_PHASES), repr(phase))
                if factor in always_inact and phase != INACT:
                    raise value.fail(f"inact for {factor} (an accident: its activation ends the cycle)", repr(phase))
            if not phases or len(set(phases)) != len(phases):
                raise value.fail("distinct phases", repr(value.value))
            axes.append(phases)
        for combo in itertools.product(*axes):
            state = tuple(zip(others, combo, strict=True))
            if state in where:
                raise entry.fail("risk states that no other entry gives too",
                                 f"{dict(state)} also in entry {where[state]}")
            where[state] = i
            states.append(state)
    if not states:
        raise src.fail("at least one risk state", "none")
    return tuple(states)
