"""Which properties the monitor decides online, and how: checked once, at start, with file:line and why.

The online fragment is what the shipped properties use, in three kinds:

* ``G(body)``, the body a boolean combination of signals and bounded
  ``G[0,b]``/``F[0,b]`` of boolean combinations (``BOUNDED``): a key's verdict
  is known ``b`` (plus two steps) after it, so the monitor decides with that
  delay and keeps only that window;
* ``G(p -> (l U m))`` with p, l, m boolean combinations (``UNTIL``): an open
  obligation since the earliest p that is still waiting; it holds at the first
  m, fails at the first not-l before it;
* ``F(p)`` with p a boolean combination (``EVENTUALLY``): holds at the first p.

Anything else (nested temporal operators, intervals not starting at 0, Next,
a bare formula without G or F) is refused, because it would need the
growing prefix or a semantics the offline verifier does not share.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import Any

from cobot_safety.model.source import ModelError
from cobot_safety.verify.properties import Property, PropertyFile
from cobot_safety.verify.signals import atoms

INF = float("inf")


class Kind(Enum):
    BOUNDED = "bounded"
    UNTIL = "until"
    EVENTUALLY = "eventually"


@dataclass(frozen=True)
class OnlineProperty:
    """A property with what the monitor needs to decide it: its kind and parts."""

    prop: Property
    kind: Kind
    atoms: tuple[str, ...]  # sorted: the verifier's order of signals in a verdict's context
    body: Any  # BOUNDED: the body of G; UNTIL: the body; EVENTUALLY: p
    horizon: float = 0.0  # BOUNDED: the longest window of the body
    trigger: Any = None  # UNTIL: p
    keep: Any = None  # UNTIL: l
    goal: Any = None  # UNTIL: m


class NotOnline(ModelError):
    """A properties file with a property the monitor cannot evaluate online."""


def _is_state(node: Any) -> bool:
    import mtl.ast as m

    if isinstance(node, m.AtomicPred):
        return True
    if isinstance(node, m.Neg):
        return _is_state(node.arg)
    if isinstance(node, m.And):
        return all(_is_state(a) for a in node.args)
    return False


def _window(node: Any) -> float | None:
    """The longest window of a bounded body, None if it is not one."""
    import mtl.ast as m

    if _is_state(node):
        return 0.0
    if isinstance(node, m.Neg):
        return _window(node.arg)
    if isinstance(node, m.And):
        parts = [_window(a) for a in node.args]
        return None if any(p is None for p in parts) else max(parts)  # type: ignore[type-var]
    if isinstance(node, m.G) and node.interval[0] == 0 and 0 < node.interval[1] < INF and _is_state(node.arg):
        return float(node.interval[1])
    return None


def _always(node: Any) -> Any | None:
    import mtl.ast as m

    if isinstance(node, m.G) and node.interval[0] == 0 and node.interval[1] == INF:
        return node.arg
    return None


def _until(body: Any) -> tuple[Any, Any, Any] | None:
    """(p, l, m) if the body is mtl's ``p -> (l U m)``: ~(p... & ~((l W m) & ~G~m))."""
    import mtl.ast as m

    if not (isinstance(body, m.Neg) and isinstance(body.arg, m.And)):
        return None
    parts = list(body.arg.args)
    for i, part in enumerate(parts):
        if not (isinstance(part, m.Neg) and isinstance(part.arg, m.And) and len(part.arg.args) == 2):
            continue
        weak, eventually = part.arg.args
        if not isinstance(weak, m.WeakUntil) or not isinstance(eventually, m.Neg):
            continue
        never = _always(eventually.arg)
        if not (isinstance(never, m.Neg) and never.arg == weak.arg2):
            continue
        rest = parts[:i] + parts[i + 1:]
        trigger = rest[0] if len(rest) == 1 else m.And(tuple(rest))
        if all(_is_state(x) for x in (trigger, weak.arg1, weak.arg2)):
            return trigger, weak.arg1, weak.arg2
    return None


def classify(prop: Property) -> OnlineProperty | str:
    """The property's online form, or why there is none."""
    import mtl.ast as m

    names = tuple(sorted(atoms(prop.formula)))
    if not names:
        return "a property over no signal is decided before the run"
    body = _always(prop.formula)
    if body is not None:
        horizon = _window(body)
        if horizon is not None:
            return OnlineProperty(prop, Kind.BOUNDED, names, body, horizon)
        until = _until(body)
        if until is not None:
            return OnlineProperty(prop, Kind.UNTIL, names, body, 0.0, *until)
        return ("G(...) whose body is a boolean combination of signals and of G[0,b]/F[0,b] over them, "
                "or p -> (l U m) with p, l, m boolean combinations")
    if isinstance(prop.formula, m.Neg):
        inner = _always(prop.formula.arg)
        if isinstance(inner, m.Neg) and _is_state(inner.arg):
            return OnlineProperty(prop, Kind.EVENTUALLY, names, inner.arg)
    return "G(...) or F(p) at the top (a verdict over the whole run), with p a boolean combination of signals"


def online_properties(properties: PropertyFile) -> tuple[OnlineProperty, ...]:
    """Every property in its online form; NotOnline (file:line, the property, why) at the first that has none."""
    out = []
    for prop in properties.properties:
        form = classify(prop)
        if isinstance(form, str):
            raise NotOnline(properties.file, prop.line, f"properties.{prop.name}.formula",
                            f"a formula the monitor can evaluate online: {form}", repr(prop.text))
        out.append(form)
    return tuple(out)
