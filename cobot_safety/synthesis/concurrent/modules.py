"""The process's modules as PRISM text, with what the controller needs of the actors.

Each actor gets its activity variable.  Each agent also takes part in the
controller's activity switches: for every option with an event it gets one
command per activity it can switch from, labelled with the switch's action,
so that the switch happens only when the agents can follow it; and at the
end of the cycle every agent switches off.
"""

from __future__ import annotations

from cobot_safety.model import names
from cobot_safety.model.concurrent.process import Command, Module, Variable
from cobot_safety.model.concurrent.types import Actor, ConcurrentRiskModel
from cobot_safety.synthesis.concurrent import plant
from cobot_safety.synthesis.concurrent.formulas import with_options

NOT_END = f"!{names.CYCLE_OVER_FORMULA}"


def declaration(v: Variable) -> str:
    kind = "bool" if v.kind == "bool" else f"[{v.low}..{v.high}]"
    return f"{v.name}: {kind} init {v.init};"


def command(c: Command) -> str:
    def outcome(assignments: tuple) -> str:
        return "&".join(f"({var}'={value.text})" for var, value in assignments) or "true"

    if len(c.branches) == 1 and c.branches[0].probability is None:
        updates = outcome(c.branches[0].assignments)
    else:
        updates = " + ".join(f"({b.probability.text}):{outcome(b.assignments)}" for b in c.branches)
    return f"[{c.action or ''}] {c.guard.text} -> {updates};"


def switches(model: ConcurrentRiskModel, actor: Actor) -> list[str]:
    """The agent's part in the controller's activity switches and in the end of the cycle."""
    var = names.activity_variable(actor.module)
    lines = []
    for f in with_options(model):
        for o in f.mitigations:
            if o.event:
                lines += [f"[{names.activity_switch(f, o)}] {NOT_END} & {var}={v} -> ({var}'={t});"
                          for v, t in plant.mitigation_moves(model, actor, o)]
        if not f.mishap:
            for o in f.resumptions:
                if o.event:
                    lines += [f"[{names.activity_switch(f, o)}] {NOT_END} & {var}={v} -> ({var}'={t});"
                              for v, t in plant.resumption_moves(model, actor, o)]
    stop = model.start
    all_off = " & ".join(f"{names.activity_variable(a.module)}={stop}" for a in model.agents)
    lines.append(f"[{names.SHUTDOWN}] {names.CYCLE_OVER_FORMULA} & !({all_off}) -> ({var}'={stop});")
    return lines


def module(model: ConcurrentRiskModel, m: Module) -> list[str]:
    lines = [f"module {m.name}"]
    lines += [declaration(v) for v in m.variables]
    actor = next((a for a in model.actors if a.module == m.name), None)
    if actor:
        first, last = model.activities[0].name, model.activities[-1].name
        lines.append(f"{names.activity_variable(m.name)}: [{first}..{last}] init {model.start};")
        if actor.kind == "agent":
            lines += switches(model, actor)
    lines += [command(c) for c in m.commands]
    lines.append("endmodule")
    return lines
