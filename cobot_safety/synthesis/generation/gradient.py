"""The categorical risk gradient at work: Equations (1) and (2) of the paper.

``Gradient.d(a, b) >= 0`` means that switching from a to b does not increase
risk.  Mitigations only ever switch to a target that does not increase risk
(Eq. 1); resumptions switch to the most permissive combination that the other
factors still present allow (Eq. 2).
"""

from __future__ import annotations

from typing import Iterable, Sequence

from cobot_safety.model.risk import Gradient


def mitigation_update(gradient: Gradient, current: str, target: str | None, valid: Iterable[str] | None = None) -> str:
    """Eq. (1): the target if it is valid here and not riskier than the current value, else the current value."""
    if target is None or (valid is not None and target not in set(valid)):
        return current
    return target if gradient.d(current, target) >= 0 else current


def most_permissive(gradient: Gradient, candidates: Sequence[str]) -> str:
    """The riskiest of ``candidates``; the first one listed wins a tie."""
    best = candidates[0]
    for candidate in candidates[1:]:
        if gradient.d(best, candidate) < 0:
            best = candidate
    return best


def resumption_target(gradient: Gradient, own: str, constraints: Iterable[str]) -> str:
    """Eq. (2): the resumption's own target, restricted by what each other present factor needs.

    Each constraint is the most permissive value a present factor's mitigations
    would accept; the result is the most permissive value that is at least as
    safe as all of them (a constraint replaces the running result only when it
    is strictly safer, so the earlier of two equally safe values stays).
    """
    result = own
    for constraint in constraints:
        if gradient.d(result, constraint) > 0:
            result = constraint
    return result


def fit_to_actor(gradient: Gradient, target: str, valid: Sequence[str]) -> str | None:
    """The activity an actor resumes to: the target if the actor can do it, else
    the most permissive activity it can do that is not riskier than the target.
    None if there is no such activity."""
    if target in valid:
        return target
    allowed = [v for v in valid if gradient.d(target, v) >= 0]
    return most_permissive(gradient, allowed) if allowed else None
