"""The controller module of the concurrent design: one command family per step of a factor's life cycle.

Every command is guarded by the factor's phase, so all options of all active
factors are enabled at once: they are the MDP's nondeterministic choices.
A mitigation switches the safety mode down the risk gradient, switches the
activity (synchronised with the actors, :mod:`.modules`) and the safety
function on; once the detection is gone the factor is mitigated.  A
resumption switches the safety function off and the safety mode back, to
the most restrictive of its own target and of what the other factors of the
current risk state still need (the paper's Eq. 2), then the activity.
"""

from __future__ import annotations

from cobot_safety.model import names
from cobot_safety.model.concurrent.types import ConcurrentRiskModel, Factor, Option
from cobot_safety.model.dependencies import ACT, INACT, RiskState
from cobot_safety.synthesis.concurrent import plant
from cobot_safety.synthesis.concurrent.formulas import disj, is_, with_options
from cobot_safety.synthesis.generation.writer import fmt

NOT_END = f"!{names.CYCLE_OVER_FORMULA}"
SAFMOD = names.SAFETY_MODE


def holds(o: Option) -> str:
    """The predicate that the option's safety function is in the state its update sets."""
    return " & ".join(f"{var}={value.text}" for var, value in o.update)


def assignment(o: Option) -> str:
    return "&".join(f"({var}'={value.text})" for var, value in o.update)


def _state(model: ConcurrentRiskModel, rs: RiskState) -> list[str]:
    out = []
    for name, phase in rs:
        g = model.factor(name)
        out.append(is_(g, phase) if phase in (INACT, ACT) else f"({is_(g, 'mit')}|{is_(g, 'res')})")
    return out


def resumption_mode(model: ConcurrentRiskModel, o: Option, rs: RiskState) -> str | None:
    """The most restrictive of ``o``'s target and, for each other factor still active or mitigated in
    ``rs``, the least restrictive target of its mitigations."""
    candidates = [o.safety_mode] if o.safety_mode else []
    for name, phase in rs:
        targets = [m.safety_mode for m in model.factor(name).mitigations if m.safety_mode]
        if phase != INACT and targets:
            candidates.append(max(targets, key=model.rank))
    return min(candidates, key=model.rank) if candidates else None


def _escalations(f: Factor) -> list[str]:
    if not f.escalation:
        return []
    p = f.escalation.probability
    risky = f"(!({is_(f, 'mis')}) & ({names.detected(f)} | {names.truth(f)}))"
    return [f"[{a}] true -> ({risky}?{fmt(p)}:0):({names.phase(f)}'=mis) + ({risky}?{fmt(1 - p)}:1):true;"
            for a in f.escalation.actions]


def _mitigation(model: ConcurrentRiskModel, f: Factor) -> list[str]:
    phase, active = names.phase(f), is_(f, "act")
    lines = []
    for t in plant.tuples(model, f):
        acts = " & ".join(f"{var}={value}" for var, value in t)
        lines.append(f"[{names.detection(f)}] {NOT_END} & !({active} | {is_(f, 'mis')}) & {acts} & "
                     f"{names.detected(f)} -> ({phase}'=act);")
        for o in f.mitigations:
            if o.event and o.activity and plant.with_commands(model, f, o, t):
                lines.append(f"[{names.activity_switch(f, o)}] {NOT_END} & {acts} & {active} -> true;")
    for o in f.mitigations:
        if o.safety_mode:
            for c in model.safety_modes:
                if c.rank > model.rank(o.safety_mode):
                    lines.append(f"[{names.mode_switch(f, o)}] {NOT_END} & {SAFMOD}={c.name} & {active} -> "
                                 f"({SAFMOD}'={o.safety_mode});")
        if o.update:
            lines.append(f"[{names.safety_function(f, o)}] {NOT_END} & {active} & !({holds(o)}) -> {assignment(o)};")
    on = [f"({holds(o)})" for o in f.mitigations if o.update]
    lines.append(f"[{names.mitigated(f)}] " + " & ".join(
        [NOT_END, active, *([f"({disj(on)})"] if on else []), f"!{names.detected(f)}"]) + f" -> ({phase}'=mit);")
    return lines


def _resumption(model: ConcurrentRiskModel, f: Factor) -> list[str]:
    if f.mishap:
        return []  # an accident's activation ends the cycle: nothing to resume from
    phase, lines = names.phase(f), []
    on = [holds(o) for o in f.mitigations if o.update]
    for o in f.resumptions:
        if o.update:
            lines.append(f"[{names.safety_function(f, o)}] " + " & ".join(
                [NOT_END, is_(f, "mit"), f"!{names.detected(f)}", *([f"({disj(on)})"] if on else []),
                 *([f"({o.guard.text})"] if o.guard else [])]) + f" -> {assignment(o)};")
    for rs in f.resumption_risk_states:
        for o in f.resumptions:
            target = resumption_mode(model, o, rs)
            for c in model.safety_modes:
                guard = " & ".join([NOT_END, f"{SAFMOD}={c.name}", *_state(model, rs), is_(f, "mit"),
                                    *([f"({o.guard.text})"] if o.guard else []), *([f"({holds(o)})"] if o.update else [])])
                update = f"({SAFMOD}'={target})&" if target and target != c.name else ""
                lines.append(f"[{names.mode_switch(f, o)}] {guard} -> {update}({phase}'=res);")
    for o in f.resumptions:
        if o.event:
            lines.append(f"[{names.activity_switch(f, o)}] " + " & ".join(
                [NOT_END, is_(f, "res"), f"!{names.detected(f)}", *([f"({holds(o)})"] if o.update else [])])
                + f" -> ({phase}'=inact);")
    return lines


def controller(model: ConcurrentRiskModel) -> list[str]:
    """The lines of the controller module."""
    lines = [f"module {names.CONTROLLER_MODULE}", f"{SAFMOD}: [{model.safety_modes[0].name}..{model.safety_modes[-1].name}]"
             f" init {model.safety_modes[0].name};", "// risk state space"]
    lines += [f"{names.phase(f)}: [inact..mis] init inact;" for f in model.factors]
    lines.append("// safety-related effectors")
    for v in model.controller_variables:
        kind = "bool" if v.kind == "bool" else f"[{v.low}..{v.high}]"
        lines.append(f"{v.name}: {kind} init {v.init};")
    lines.append("// escalation of an unhandled occurrence into a mishap (for analysis)")
    for f in model.factors:
        lines += _escalations(f)
    for f in with_options(model):
        lines.append(f"// {f.name}: detection and mitigation")
        lines += _mitigation(model, f)
        lines.append(f"// {f.name}: resumption")
        lines += _resumption(model, f)
    lines.append("// end of the cycle: an accident manifests, or the cycle is finished")
    for f in model.factors:
        if f.mishap:
            lines.append(f"[{names.SHUTDOWN}] {names.CYCLE_OVER_FORMULA} & {names.truth(f)} -> ({names.phase(f)}'=act);")
    lines.append(f"[{names.SHUTDOWN}] {names.CYCLE_OVER_FORMULA} & !{names.CRITICAL} & {model.final} -> true;")
    lines.append("endmodule")
    return lines
