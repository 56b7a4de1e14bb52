"""Where the factors live in the activity graph, and how actors take part in activity switches."""

from __future__ import annotations

import itertools

from cobot_safety.model import names
from cobot_safety.model.concurrent.types import Actor, ConcurrentRiskModel, Factor, Option

Tuple = tuple[tuple[str, str], ...]  # (activity variable, activity) of every agent


def reachable(model: ConcurrentRiskModel) -> set[str]:
    """The activities reachable from the start through successor edges."""
    succ = {a.name: a.successors for a in model.activities}
    seen, todo = {model.start}, [model.start]
    while todo:
        for nxt in succ[todo.pop()]:
            if nxt not in seen:
                seen.add(nxt)
                todo.append(nxt)
    return seen


def domain(model: ConcurrentRiskModel, actor: Actor) -> tuple[str, ...]:
    """The activities an actor can be in during a cycle: its own, restricted to the reachable ones."""
    live = reachable(model)
    return tuple(a for a in actor.activities if a in live)


def home(model: ConcurrentRiskModel, f: Factor) -> set[str]:
    """The activities a factor is relevant in (named directly or through a group)."""
    return {a.name for a in model.activities if a.name in f.relevant_in or set(a.groups) & set(f.relevant_in)}


def tuples(model: ConcurrentRiskModel, f: Factor) -> list[Tuple]:
    """The agents' activity combinations in which ``f`` can be detected: some agent is in one of its activities."""
    where = home(model, f)
    agents = model.agents
    axes = [[(names.activity_variable(a.module), v) for v in domain(model, a)] for a in reversed(agents)]
    return [t for t in itertools.product(*axes) if any(v in where for _, v in t)]


def mitigation_moves(model: ConcurrentRiskModel, actor: Actor, o: Option) -> list[tuple[str, str]]:
    """(from, to) of an agent for a mitigation's activity switch: from every activity riskier than the target.

    An agent for which the target is not an activity of its own takes no part."""
    t = o.activity
    if t is None or t not in actor.activities:
        return []
    return [(v, t) for v in actor.activities if model.rank(v) > model.rank(t)]


def resumption_moves(model: ConcurrentRiskModel, actor: Actor, o: Option) -> list[tuple[str, str]]:
    """(from, to) of an agent for a resumption's activity switch: from every activity to the target or,
    if the target is not one of its own, to its riskiest activity not riskier than the target."""
    t = o.activity
    if t is None:
        return []
    if t not in actor.activities:
        fitting = [v for v in actor.activities if model.rank(v) <= model.rank(t)]
        if not fitting:
            return []
        t = max(fitting, key=model.rank)
    return [(v, t) for v in actor.activities]


def with_commands(model: ConcurrentRiskModel, f: Factor, o: Option, t: Tuple) -> bool:
    """Whether some agent has an activity-switch command of mitigation ``o`` for its value in ``t``."""
    by_var = dict(t)
    for actor in model.agents:
        value = by_var[names.activity_variable(actor.module)]
        if any(v == value for v, _ in mitigation_moves(model, actor, o)):
            return True
    return False
