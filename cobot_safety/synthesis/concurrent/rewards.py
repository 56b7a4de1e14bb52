"""Reward structures of the concurrent design (the objectives of queries (a)-(c) among them).

Action rewards are attached only to actions the generated model has (Storm
rejects the others, and a reward lost without a word would be worse): the
caller passes the set of actions that have commands.
"""

from __future__ import annotations

from cobot_safety.model import names
from cobot_safety.model.concurrent.types import ConcurrentRiskModel, Factor, Option
from cobot_safety.synthesis.concurrent import plant
from cobot_safety.synthesis.concurrent.formulas import is_, with_options
from cobot_safety.synthesis.generation.writer import fmt

NOT_END = f"!{names.CYCLE_OVER_FORMULA}"


def _option_actions(f: Factor, o: Option, have: set[str]) -> list[str]:
    """The actions that carry an option's disruption and effort: its safety-mode and activity switch."""
    acts = [names.mode_switch(f, o)] + ([names.activity_switch(f, o)] if o.event else [])
    return [a for a in acts if a in have]


def _options(f: Factor) -> list[Option]:
    return [*f.mitigations, *f.resumptions]


def _structure(name: str, items: list[str]) -> list[str]:
    """A reward structure; one without items earns nothing but exists, so that queries may name it."""
    return [f'rewards "{name}"', *(items or ["false : 0;"]), "endrewards", ""]


def _scaled(model: ConcurrentRiskModel) -> str:
    top = len(model.safety_modes) - 1  # the most restrictive mode scales productivity and risk to 0
    return f"({top}-{names.SAFETY_MODE})/{top}"


def _plant(model: ConcurrentRiskModel, have: set[str]) -> list[str]:
    out = []
    scaled = _scaled(model)

    def guard(a: str) -> str:
        g = model.actions[a].guard
        return NOT_END + (f" & {g.text}" if g else "")

    with_risk = [f for f in model.factors if any(f.name in w.risk for w in model.actions.values())]
    for f in with_risk:
        items = [f"[{a}] {guard(a)} & ({names.truth(f)} | {names.detected(f)}) : {w.risk[f.name].text} * {scaled} * "
                 f"{fmt(f.severity)};" for a, w in model.actions.items() if f.name in w.risk and a in have]
        out += _structure(names.risk(f.name), items)
    out += _structure(names.PROD, [f"[{a}] {guard(a)} : {w.prod.text} * {scaled};"
                                   for a, w in model.actions.items() if a in have])
    out += _structure(names.PLANT_TIME, [f"[{a}] {guard(a)} : {w.plant_time.text} * {scaled};"
                                         for a, w in model.actions.items() if a in have])
    return out


def _controller(model: ConcurrentRiskModel, have: set[str]) -> list[str]:
    out = []
    sev = []
    for f in model.factors:
        sev.append(f"[] {is_(f, 'mis')} : {fmt(f.severity)};")
        for a in (f.escalation.actions if f.escalation else ()):
            sev.append(f"[{a}] {names.phase(f)}!=mis & ({names.detected(f)} | {names.truth(f)}) : {fmt(f.severity)};")
    out += _structure(names.RISK_SEVERITY, sev)
    for kind in (names.EFFORT, names.DISRUPTION):
        items = []
        for f in with_options(model):
            for o in _options(f):
                acts = _option_actions(f, o, have)
                if kind in o.rewards and acts:
                    items += [f"[{a}] {names.reward_guard(f)} : {fmt(o.rewards[kind])} / {len(acts)};" for a in acts]
        out += _structure(kind, items)
    nuisance = [f"[{names.safety_function(f, o)}] {names.reward_guard(f)} : {fmt(o.rewards[names.NUISANCE])};"
                for f in with_options(model) for o in _options(f)
                if names.NUISANCE in o.rewards and names.safety_function(f, o) in have]
    out += _structure(names.NUISANCE, nuisance)
    potential = []
    for f in with_options(model):
        handled = f"({is_(f, 'act')} | {is_(f, 'mit')} | {is_(f, 'res')})"
        for o in _options(f):
            potential += [f"[{a}] {handled} : {fmt(f.severity / 2)};" for a in _option_actions(f, o, have)]
        potential += [f"[{a}] {names.detected(f)} : {fmt(2 * f.severity)};"
                      for a in (names.detection(f), names.mitigated(f)) if a in have]
    out += _structure(names.POTENTIAL, potential)
    step = "micro" if "micro" in model.reward_constants else "1"
    ctr = []
    for f in with_options(model):
        for o in (*_options(f), *f.alleviations):
            acts = [*_option_actions(f, o, have), names.safety_function(f, o), names.detection(f), names.mitigated(f)]
            ctr += [f"[{a}] true : 1.0 * {step};" for a in acts if a in have]
    out += _structure(names.CONTROLLER_TIME, ctr)
    return out


def _levels(model: ConcurrentRiskModel, have: set[str]) -> list[str]:
    low = min(m.rank for m in model.safety_modes)
    items = [f"[] {names.SAFETY_MODE}={m.name} & {NOT_END} : {fmt(1 + m.rank - low)};" for m in model.safety_modes]
    low = min(a.rank for a in model.activities)
    for agent in model.agents:
        var = names.activity_variable(agent.module)
        items += [f"[] {var}={a.name} & {NOT_END} : {fmt(1 + a.rank - low)};" for a in model.activities]
    out = _structure(names.RISK_LEVEL, items)
    working = sorted({a for f in with_options(model) for a in plant.home(model, f)} & plant.reachable(model))
    time, ag = [], []
    for agent in model.agents:
        var = names.activity_variable(agent.module)
        for f in with_options(model):
            for o in _options(f):
                if o.event and names.activity_switch(f, o) in have:
                    for a in working:
                        time.append(f"[{names.activity_switch(f, o)}] {var}={a} : 1;")
                        ag.append(f"[{names.activity_switch(f, o)}] {var}={a} : {fmt(o.rewards.get(names.DISRUPTION, 0))};")
    return out + _structure(names.DISRUPTION_TIME, time) + _structure(names.DISRUPTION_AGENTS, ag)


def rewards(model: ConcurrentRiskModel, have: set[str]) -> list[str]:
    """Every reward structure; ``have`` are the actions the model has commands for."""
    return _plant(model, have) + _controller(model, have) + _levels(model, have)
