"""Constants, formulas and labels of the concurrent design.

A factor's detection ``CE_F`` is its detector's guard and its ground truth
``RCE_F`` its own guard, each conjoined with what its dependencies demand:
``requires`` and ``requires_n_of`` ask for the other factor's *phase* in the
detection (what the controller knows) and for its *ground truth* in
``RCE_F``; ``prevents`` and ``excludes`` rule ``F`` out while the other is
active.  ``MCE_F`` records the mitigation constraints; it is generated for
the record and, as in the original tool, used by no command.
"""

from __future__ import annotations

from cobot_safety.model import names
from cobot_safety.model.concurrent.types import ConcurrentRiskModel, Factor
from cobot_safety.model.risk import PHASES
from cobot_safety.synthesis.generation.writer import fmt


def paren(text: str) -> str:
    """``text`` as an operand of ``&``: in parentheses unless it is a single name."""
    return text if text.isidentifier() else f"({text})"


def disj(parts: list[str]) -> str:
    return " | ".join(parts)


def is_(f: Factor, phase: str) -> str:
    return f"{names.phase(f)}={phase}"


def _n_of(items: list[str], n: int) -> str:
    if n == 1:
        return f"({disj(items)})"
    return "((" + " + ".join(f"({i}?1:0)" for i in items) + f") >= {n})"


def _constraints(model: ConcurrentRiskModel, f: Factor, real: bool) -> list[str]:
    """The dependency conjuncts of ``CE_F`` (``real=False``) or ``RCE_F`` (``real=True``)."""
    out = []
    for t in f.dependencies.requires:
        g = model.factor(t)
        out.append(names.truth(g) if real else f"({is_(g, 'act')})")
    if f.dependencies.requires_n_of:
        n_of = f.dependencies.requires_n_of
        items = [names.truth(model.factor(t)) if real else is_(model.factor(t), "act") for t in n_of.of]
        out.append(_n_of(items, n_of.n))
    for other in model.factors:
        deps = other.dependencies
        for _ in range(deps.prevents.count(f.name) + deps.excludes.count(f.name)):
            out.append(f"({names.phase(other)}!=act)")
    return out


def detection(model: ConcurrentRiskModel, f: Factor) -> str:
    base = [paren(f.detector.guard.text)] if f.detector else []
    parts = base + _constraints(model, f, real=False)
    return " & ".join(parts) if parts else "false"


def truth(model: ConcurrentRiskModel, f: Factor) -> str:
    return " & ".join([paren(f.guard.text)] + _constraints(model, f, real=True))


def mitigation_allowed(model: ConcurrentRiskModel, f: Factor) -> str:
    parts = []
    for other in model.factors:
        if f.name in other.dependencies.prevents_mit:
            parts.append(f"({names.phase(other)}!=act)")
        if f.name in other.dependencies.mit_prevents_mit:
            parts.append(f"{names.phase(other)}!=mit")
    return " & ".join(parts) if parts else "true"


def with_options(model: ConcurrentRiskModel) -> list[Factor]:
    """The factors the controller handles: those with mitigation options."""
    return [f for f in model.factors if f.mitigations]


def constants(model: ConcurrentRiskModel) -> list[str]:
    """The process's enumerations, then activities, safety modes, phases and reward weights."""
    lines = []
    for name, values in model.process.enums.items():
        lines.append(f"// {name}")
        lines.append(" ".join(f"const int {v} = {i};" for i, v in enumerate(values)))
    for what, values in (("activities", [a.name for a in model.activities]),
                         ("safety modes", [m.name for m in model.safety_modes]), ("factor phases", list(PHASES))):
        lines.append(f"// {what}")
        lines.append(" ".join(f"const int {v} = {i};" for i, v in enumerate(values)))
    lines.append("// reward weights and durations")
    lines.append(" ".join(f"const {'int' if float(v).is_integer() else 'double'} {n} = {fmt(v)};"
                          for n, v in model.reward_constants.items()))
    return lines


def formulas(model: ConcurrentRiskModel) -> list[str]:
    lines = [f"formula {n} = {c.text};" for n, c in model.predicates.items()]
    lines += [f"formula {n} = {c.text};" for n, c in model.process.formulas.items()]
    lines.append("// critical events: detected (CE_F), mitigation constraints (MCE_F), ground truth (RCE_F)")
    for f in model.factors:
        lines.append(f"formula {names.detected(f)} = {detection(model, f)};")
        lines.append(f"formula {names.mitigation_allowed(f)} = {mitigation_allowed(model, f)};")
        lines.append(f"formula {names.truth(f)} = {truth(model, f)};")
    lines.append(f"formula {names.OCCURRENCE} = {disj([names.truth(f) for f in model.factors])};")
    lines.append(f"formula {names.DETECTION} = {disj([names.detected(f) for f in model.factors])};")
    lines.append(f"formula {names.CRITICAL} = {names.OCCURRENCE} | {names.DETECTION};")
    mishap = []
    for f in model.factors:
        mishap.append(is_(f, "mis"))
        if f.mishap:
            mishap.append(is_(f, "act"))
    accident = [is_(f, "mis") for f in with_options(model)] or ["false"]
    lines.append(f"formula {names.MISHAP_FORMULA} = {disj(mishap)};")
    lines.append(f"formula {names.ACCIDENT_FORMULA} = {disj(accident)};")
    lines.append(f"formula {names.CYCLE_OVER_FORMULA} = {names.MISHAP_FORMULA} | (!{names.CRITICAL} & {model.final});")
    for f in model.factors:
        lines.append(f"formula {names.reward_guard(f)} = {names.phase(f)}!=inact & {names.phase(f)}!=mis;")
    return lines


def labels(model: ConcurrentRiskModel) -> list[str]:
    lines = [f'label "{n}" = {n};' for n in model.predicates]
    for f in model.factors:
        lines.append(f'label "{names.factor_label(f)}" = {names.detected(f)};')
        lines.append(f'label "{names.truth(f)}" = {names.truth(f)};')
    lines += [
        f'label "{names.ANY_OCCURRENCE}" = {names.OCCURRENCE};',
        f'label "{names.ANY_DETECTION}" = {names.DETECTION};',
        f'label "{names.ANY_CRITICAL}" = {names.CRITICAL};',
        f'label "{names.CYCLE_OVER}" = {names.CYCLE_OVER_FORMULA};',
        f'label "{names.SAFE}" = !{names.CRITICAL} & !{names.MISHAP_FORMULA};',
        f'label "{names.MISHAP}" = {names.MISHAP_FORMULA};',
        f'label "{names.ACCIDENT}" = {names.ACCIDENT_FORMULA};',
    ]
    return lines
