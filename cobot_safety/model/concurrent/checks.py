"""The checks of a whole concurrent model, run by its loader once every part is read.

Every name a guard, update or weight uses must exist, named actions must be
the process's, and generated action names must not clash.

PRISM would reject an unknown name too, but against a generated line the
engineer never wrote; this check names the model file, line and field.
"""

from __future__ import annotations

from cobot_safety.model import names
from cobot_safety.model.code import Code
from cobot_safety.model.concurrent.types import ConcurrentRiskModel
from cobot_safety.model.risk import PHASES
from cobot_safety.model.source import Src


def known_names(model: ConcurrentRiskModel) -> set[str]:
    """Constants, variables and formulas of the generated model."""
    known = set(model.process.encodings) | set(model.process.variables) | set(model.process.formulas)
    known |= {a.name for a in model.activities} | {m.name for m in model.safety_modes} | set(PHASES)
    known |= {names.activity_variable(a.module) for a in model.actors} | {names.SAFETY_MODE}
    known |= {v.name for v in model.controller_variables} | set(model.reward_constants) | set(model.predicates)
    known |= {names.OCCURRENCE, names.DETECTION, names.CRITICAL, names.MISHAP_FORMULA, names.ACCIDENT_FORMULA,
              names.CYCLE_OVER_FORMULA}
    for f in model.factors:
        known |= {names.phase(f), names.detected(f), names.truth(f), names.mitigation_allowed(f), names.reward_guard(f)}
    return known


def _codes(model: ConcurrentRiskModel) -> list[Code]:
    codes = [*model.predicates.values(), *model.process.formulas.values()]
    for m in model.process.modules:
        for c in m.commands:
            codes.append(c.guard)
            for b in c.branches:
                codes += [b.probability] if b.probability else []
                codes += [v for _, v in b.assignments]
    for f in model.factors:
        codes.append(f.guard)
        codes += [f.detector.guard] if f.detector else []
        for o in (*f.mitigations, *f.resumptions, *f.alleviations):
            codes += [o.guard] if o.guard else []
            codes += [v for _, v in o.update]
    for w in model.actions.values():
        codes += [w.prod, w.plant_time, *w.risk.values(), *([w.guard] if w.guard else [])]
    return codes


def check_names(model: ConcurrentRiskModel) -> None:
    """Fail at the first expression that uses a name the generated model would not have."""
    known = known_names(model)
    for code in _codes(model):
        code.check_names(known, "names of the model's constants, variables and formulas")
    variables = set(model.process.variables) | {v.name for v in model.controller_variables}
    for f in model.factors:
        for o in (*f.mitigations, *f.resumptions):
            for var, value in o.update:
                if var not in variables:
                    raise value.origin.error("a variable of the process or the controller: " + ", ".join(sorted(variables)),
                                             f"unknown variable {var!r}")


def check_actions(model: ConcurrentRiskModel, escalations: dict[str, Src], weights: dict[str, Src]) -> None:
    """Escalations and action weights must name actions of the process: an escalation on an action
    no plant module has would be an unsynchronised step of its own, a weight would never be earned.

    ``escalations`` and ``weights`` map each named action to the source value that names it."""
    actions = {c.action for m in model.process.modules for c in m.commands if c.action}
    for what, named in (("escalation", escalations), ("weight", weights)):
        for action, src in named.items():
            if action not in actions:
                raise src.fail(f"an action of the process for the {what}: " + ", ".join(sorted(actions)), repr(action))


def check_action_names_distinct(model: ConcurrentRiskModel) -> None:
    """Generated action names must not clash: two options of one factor with the same event would
    share one activity switch, and a process action named like a controller step would synchronise
    with it.  (An option shared by two factors shares its action names on purpose.)"""
    process_actions = {c.action for m in model.process.modules for c in m.commands if c.action}
    for f in model.factors:
        events: dict[str, str] = {}
        for o in (*f.mitigations, *f.resumptions):
            if o.event:
                if o.event in events:
                    raise o.origin.error(f"events distinct among the options of {f.name}",
                                         f"event {o.event!r} for both {events[o.event]} and {o.name}")
                events[o.event] = o.name
        generated = {names.detection(f), names.mitigated(f)}
        for o in (*f.mitigations, *f.resumptions):
            generated |= {names.mode_switch(f, o), names.safety_function(f, o)}
            generated |= {names.activity_switch(f, o)} if o.event else set()
        clash = sorted(generated & process_actions)
        if clash:
            raise f.origin.error(f"process actions other than the controller steps of {f.name}",
                                 "a process action named " + ", ".join(clash))
