"""The head of the generated model: its constants and its formulas.

Everything the commands, labels and reward sections refer to by name is
declared here first: the design-space and uncontrollable parameters, the
encodings of activities, safety modes, phases, turns and enumerations, the
decision parameters of the safety controller, and the formulas (the risk
model's predicates, critical events, turns and mishap probabilities).  It is
its own module because it is the one part of the model that depends on the
requested constants and configuration; the commands after it do not.
"""

from __future__ import annotations

from typing import Sequence

from cobot_safety.model import names
from cobot_safety.model.cell import (
    CONTROLLER_ENABLE,
    TURN_VARIABLE,
    Cell,
)
from cobot_safety.model.process import CONTROLLER_TURN
from cobot_safety.model.risk import PHASES, RiskModel
from cobot_safety.synthesis.generation.configuration import Configuration
from cobot_safety.synthesis.generation.writer import Writer, conj, fmt


def write_constants(
    w: Writer, cell: Cell, overrides: dict[str, float | int], configuration: Configuration | None,
    family: Sequence[Configuration] | None, open_parameters: bool,
) -> None:
    """The constants; with a ``family`` the decision parameters are left to state variables."""
    p, r = cell.process, cell.risk
    w.comment("design-space parameters")
    for name, param in p.parameters.items():
        if name in overrides:
            w.line(f"const double {name} = {fmt(overrides[name])};")
        elif open_parameters:
            w.line(f"const double {name}; // range [{fmt(param.low)}, {fmt(param.high)}]")
        else:
            w.line(f"const double {name} = {fmt(param.value)};")
    w.line()
    w.comment("activities, safety modes and factor phases")
    w.line(" ".join(f"const int {a} = {i};" for i, a in enumerate(r.activity_names)))
    w.line(" ".join(f"const int {m} = {i};" for i, m in enumerate(r.safety_modes)))
    w.line(" ".join(f"const int {ph} = {i};" for i, ph in enumerate(PHASES)))
    w.comment("turns: the controller, then one domain of actors at a time")
    w.line(f"const int ag = {len(p.domains)};")
    w.line(" ".join(f"const int {d} = {i};" for i, d in enumerate((CONTROLLER_TURN, *p.domains))))
    w.line(" ".join(f"const int {a} = {i + 1};" for i, a in enumerate(p.actors)))
    w.comment("productivity levels")
    w.line(" ".join(f"const double {k} = {fmt(v)};" for k, v in r.rewards.levels.items()))
    w.line()
    w.comment("uncontrollable parameters")
    for name, const in p.constants.items():
        value = fmt(overrides[name]) if name in overrides else const.value.text
        w.line(f"const {const.type} {name} = {value};" + (f" // {const.doc}" if const.doc else ""))
    w.line()
    w.comment("enumerations")
    for enum, values in p.enums.items():
        w.line(" ".join(f"const int {v} = {i};" for i, v in enumerate(values)) + f" // {enum}")
    w.line()
    w.comment("decision parameters of the safety controller")
    decisions = cell.decisions()
    if family is None:
        enabled = 1 if configuration is None else int(configuration.enabled)
        w.line(f"const int {CONTROLLER_ENABLE} = {enabled};")
        for name, ids in decisions.items():
            if configuration is not None:
                w.line(f"const int {name} = {configuration.value(name)};")
            elif len(ids) == 1:
                w.line(f"const int {name} = 0;")
            else:
                w.line(f"const int {name}; // 0..{len(ids) - 1}")
    for ids in decisions.values():
        w.line(" ".join(f"const int {oid} = {i};" for i, oid in enumerate(ids)))
    w.line()


def write_formulas(w: Writer, cell: Cell) -> None:
    """The predicates, critical events, cycle end, turns and per-factor mishap probabilities."""
    r, p, factors = cell.risk, cell.process, cell.factors
    w.comment("predicates")
    for name in _predicate_order(r):
        w.line(f"formula {name} = {r.predicates[name].text};")
    w.comment("critical events: CE detected (sensor), RCE ground truth")
    for f in factors:
        mce = [f"{g.phase}!=mit" for g in factors if f.name in g.mit_prevents_mit]
        w.line(f"formula {names.detected(f)} = {conj(*cell.detection_terms(f))};")
        w.line(f"formula {names.mitigation_allowed(f)} = {conj(*mce) or 'true'};")
        w.line(f"formula {names.truth(f)} = {conj(*cell.truth_terms(f))};")
    w.line(f"formula {names.OCCURRENCE} = " + " | ".join(names.truth(f) for f in factors) + ";")
    w.line(f"formula {names.DETECTION} = " + " | ".join(names.detected(f) for f in factors) + ";")
    w.line(f"formula {names.CRITICAL} = {names.OCCURRENCE} | {names.DETECTION};")
    mishap = " | ".join(f"{f.phase}=mis" for f in factors)
    w.line(f"formula {names.MISHAP_FORMULA} = {mishap};")
    w.line(f"formula {names.ACCIDENT_FORMULA} = {mishap};")
    w.line(f"formula {names.CYCLE_OVER_FORMULA} = {names.MISHAP_FORMULA} | (!{names.CRITICAL} & {r.final});")
    w.line(f"formula {names.CONTROLLER_TURN_FORMULA} = {TURN_VARIABLE}={CONTROLLER_TURN} & {CONTROLLER_ENABLE}=1;")
    for d in p.domains:
        w.line(f"formula {names.turn(d)} = {TURN_VARIABLE}={d};")
    w.line(f"formula {names.CONTROLLER_OK} = {names.CONTROLLER_TURN_FORMULA} & !{names.CYCLE_OVER_FORMULA};")
    for d in p.domains:
        w.line(f"formula {names.ok(d)} = {names.turn(d)} & !{names.CYCLE_OVER_FORMULA};")
    w.comment("mishap probability of each factor in the current safety mode")
    for f in factors:
        chain = "0"
        for mode in reversed(r.safety_modes):
            chain = f"({names.SAFETY_MODE}={mode} ? {fmt(r.rewards.mode_factors[mode][f.name])} : {chain})"
        w.line(f"formula {names.mishap_probability(f)} = {chain} * {fmt(f.mishap.probability)};")
    for f in factors:
        w.line(f"formula {names.reward_guard(f)} = {f.phase}!=inact & {f.phase}!=mis;")
    w.line()


def _predicate_order(risk: RiskModel) -> list[str]:
    """Predicates in an order where each one is defined before it is used."""
    preds = risk.predicates
    order: list[str] = []
    visiting: set[str] = set()

    def visit(name: str) -> None:
        if name in order:
            return
        if name in visiting:
            raise preds[name].origin.error("predicates that do not depend on themselves", f"a cycle through {name!r}")
        visiting.add(name)
        for dep in sorted(preds[name].names & set(preds)):
            visit(dep)
        visiting.discard(name)
        order.append(name)

    for name in preds:
        visit(name)
    return order
