"""The one source of every name the generator makes up.

The generated PRISM model names its controller's actions, formulas, decision
constants and reward structures after the factors and options of the risk
model.  The generator writes these names; the reward sections attach rewards
to them; evaluation, the checks and policy extraction look them up.  Were
each of them to build a name by formatting, a change in one would silently
break another: a reward item for an action nobody writes is simply never
earned.  So every such name is made here and nowhere else.

Option-level action names carry the option's name and not its factor's
(``si_<option>safmod``): that is the original tool's naming, and the
case study's models, figures and shipped policy table depend on it.  The
functions take the factor all the same, so qualifying the names is a change
to this module alone.  Two factors with an option of the same name would
therefore share action names and with them each other's rewards;
:func:`check_distinct` makes that, and every other clash between generated
names, a load error instead.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import TYPE_CHECKING

from cobot_safety.model.code import Origin
from cobot_safety.model.risk import REWARD_KINDS, Factor, Option

if TYPE_CHECKING:
    from cobot_safety.model import concurrent_risk as concurrent
    from cobot_safety.model.cell import Cell

    AnyFactor = Factor | concurrent.Factor  # the names below are shared by both controller designs
    AnyOption = Option | concurrent.Option

MITIGATION, RESUMPTION = "mit", "res"  # the two kinds of options, as they appear in names

# ---------------------------------------------------------------- actions
IDLE = "si_idle"  # the controller passes its turn: nothing to handle
FINAL = "p_final"  # the end of the cycle switches the controllable actors off


def escalation(f: Factor) -> str:
    """An unhandled critical event of ``f`` may escalate into a mishap (not a controller action)."""
    return f"{f.name}mishap"


def detection(f: AnyFactor) -> str:
    """The controller detects ``f``: phase inact/mit/res -> act."""
    return f"si_{f.name}act"


def mitigated(f: AnyFactor) -> str:
    """The causal factor of ``f`` is gone: phase mit2 -> mit."""
    return f"si_{f.name}mit"


def mode_switch(f: AnyFactor, o: AnyOption) -> str:
    """An option's safety-mode switch (mitigation step 1, resumption step 2)."""
    return f"si_{o.name}safmod"


def safety_function(f: AnyFactor, o: AnyOption) -> str:
    """An option's safety-function step (mitigation step 3, resumption step 1)."""
    return f"si_{o.name}fun"


def activity_switch(f: AnyFactor, o: AnyOption) -> str:
    """An option's activity switch (mitigation step 2, resumption step 3); only for options with an event."""
    if not o.event:
        raise ValueError(f"option {o.name} of {f.name} has no event and so no activity switch")
    return f"s_{f.name}{o.event}"


def no_activity_switch(f: Factor, kind: str) -> str:
    """The step that stands in for the activity switch when none of ``f``'s options of ``kind`` has an event."""
    return f"s_noop{f.name}{kind}"


def option_actions(f: Factor, o: Option) -> list[str]:
    """The actions that carry an option's disruption and effort: its mode switch and activity switch."""
    return [mode_switch(f, o), *([activity_switch(f, o)] if o.event else [])]


# --------------------------------------------------------------- formulas
GLOBAL_FORMULAS = ("OCE", "RCE", "CE", "MISHAP", "ACCIDENT", "CYCLEEND", "TURN_S", "OK_S")


def detected(f: AnyFactor) -> str:
    """Formula: the controller's detection condition CE_f."""
    return f"CE_{f.name}"


def truth(f: AnyFactor) -> str:
    """Formula: the ground truth RCE_f."""
    return f"RCE_{f.name}"


def mitigation_allowed(f: AnyFactor) -> str:
    """Formula: no factor whose mitigation prevents ``f``'s is mitigated."""
    return f"MCE_{f.name}"


def mishap_probability(f: Factor) -> str:
    """Formula: the probability of a mishap of ``f`` in the current safety mode."""
    return f"prMis{f.name}"


def reward_guard(f: AnyFactor) -> str:
    """Formula: ``f`` is being handled, so its options earn their rewards."""
    return f"REWGUARD_{f.name}"


def turn(domain: str) -> str:
    return f"TURN_{domain}"


def ok(domain: str) -> str:
    return f"OK_{domain}"


def formulas(cell: Cell) -> set[str]:
    """Every formula the generator defines."""
    result = set(GLOBAL_FORMULAS)
    for f in cell.factors:
        result |= {detected(f), truth(f), mitigation_allowed(f), mishap_probability(f), reward_guard(f)}
    for d in cell.process.domains:
        result |= {turn(d), ok(d)}
    return result


# -------------------------------------------------------------- constants
def decision(f: Factor, kind: str) -> str:
    """The decision parameter choosing among a factor's ``mit`` or ``res`` options."""
    return f"dp{f.name}{kind}"


def option_id(f: Factor, o: Option) -> str:
    """The constant that names one option's value of its decision parameter."""
    return f"{f.name}{o.name}"


def choice_key(f: Factor, kind: str) -> str:
    """The key users and tables name a factor's choice by: ``HC`` for its mitigation, ``HCres`` for its resumption."""
    return f.name if kind == MITIGATION else f"{f.name}{kind}"


# ------------------------------------------------------ reward structures
PROD = "prod"
RISK_SEVERITY = "risk_sev"
DISRUPTION, NUISANCE, EFFORT = REWARD_KINDS  # an option's rewards, by the names of its risk-model fields
CONTROLLER_TIME = "eff_ctr_time"


def risk(factor: str) -> str:
    """The reward structure of the risk of the factor named ``factor``; evaluation reports it under the same name."""
    return f"risk_{factor}"


# ----------------------------------------------------------------- labels
# regions of the state space that evaluation, the checks and policy extraction read
MISHAP = "MISHAP"  # some factor's mishap happened
SAFE = "SAFE"  # no critical event and no mishap
CYCLE_END = "FINAL"  # the cycle is over (finished or a mishap)
FINISHED = "final"  # all tasks of the cycle done
HAZARD = "hazard"  # the non-accident unsafe region


# ------------------------------------------------------------ uniqueness
def _options(f: Factor) -> Iterator[tuple[str, Option]]:
    """Each option of ``f`` with how an error message calls it."""
    for word, options in (("mitigation", f.mitigations), ("resumption", f.resumptions)):
        for o in options:
            yield f"{f.name} {word} {o.name!r}", o


def _generated(cell: Cell) -> Iterator[tuple[str, str, str, Origin]]:
    """(kind of name, name, what it stands for, where that comes from) of every generated name."""
    interface = cell.risk.interface.origin
    yield "action", IDLE, "the controller's idle step", interface
    yield "action", FINAL, "the end of the cycle", interface
    for f in cell.factors:
        yield "action", escalation(f), f"the escalation of {f.name} into a mishap", f.origin
        yield "action", detection(f), f"the detection of {f.name}", f.origin
        yield "action", mitigated(f), f"the end of {f.name}'s mitigation", f.origin
        yield "action", no_activity_switch(f, MITIGATION), f"{f.name}'s mitigation without an activity switch", f.origin
        yield "action", no_activity_switch(f, RESUMPTION), f"{f.name}'s resumption without an activity switch", f.origin
        for what, o in _options(f):
            yield "action", mode_switch(f, o), f"the safety-mode switch of {what}", o.origin
            yield "action", safety_function(f, o), f"the safety-function step of {what}", o.origin
            if o.event:
                yield "action", activity_switch(f, o), f"the activity switch of {what}", o.origin
            yield "constant", option_id(f, o), f"the value of {what}", o.origin
        for kind, word in ((MITIGATION, "mitigation"), (RESUMPTION, "resumption")):
            yield "constant", decision(f, kind), f"the decision parameter of {f.name}'s {word}", f.origin
            yield "choice key", choice_key(f, kind), f"the choice of {f.name}'s {word}", f.origin
    # last, so that a clash with a generated name is reported at the process command
    for command in cell.process.commands:
        # the process may add its own end-of-cycle steps (the case study switches the operator off)
        meaning = "the end of the cycle" if command.action == FINAL else f"the process action {command.action!r}"
        yield "action", command.action, meaning, command.origin


def check_distinct(cell: Cell) -> None:
    """Fail, at the later of the two in the model files, if two different things would get the
    same generated name: their commands and rewards would be one, silently."""
    seen: dict[tuple[str, str], str] = {}
    for kind, name, meaning, origin in _generated(cell):
        first = seen.setdefault((kind, name), meaning)
        if first != meaning:
            raise origin.error(
                f"a name that gives distinct generated {kind} names (option names must differ across factors "
                "and between a factor's mitigations and resumptions; events within a factor; process actions "
                "from the controller's)",
                f"{name!r} both for {first} and for {meaning}",
            )



# ------------------------------------------- the multi-event-concurrent design
# Its controller reuses the action and formula names above (detection, mitigated,
# mode_switch, safety_function, activity_switch; detected, truth, mitigation_allowed,
# reward_guard).  What only it has is named here.

OCCURRENCE, DETECTION, CRITICAL = "OCE", "RCE", "CE"  # formulas: any factor occurs / is detected / either
MISHAP_FORMULA, ACCIDENT_FORMULA, CYCLE_END_FORMULA = "MISHAP", "ACCIDENT", "CYCLEEND"
SAFETY_MODE = "safmod"  # the controller's safety-mode variable
CONTROLLER_MODULE = "safetyCtr"
ANY_OCCURRENCE, ANY_DETECTION, ANY_CRITICAL = "ANYOCC", "ANYREC", "ANY"  # labels of OCE, RCE, CE
ACCIDENT = "ACCIDENT"  # label: some factor with mitigation options reached its mishap
POTENTIAL = "potential"  # reward structures of the concurrent design
PLANT_TIME = "eff_plant_time"
RISK_LEVEL = "risk_level"
DISRUPTION_TIME = "disruption_time"
DISRUPTION_AGENTS = "disruption_ag"


def phase(f: AnyFactor) -> str:
    """The variable that holds ``f``'s phase."""
    return f"{f.name}p"


def activity_variable(module: str) -> str:
    """The activity variable of an actor module: its first letter, then ``act`` (the original tool's naming)."""
    return f"{module[0]}act"


def factor_label(f: AnyFactor) -> str:
    """The label of the controller's detection of ``f`` (the formula :func:`detected`)."""
    return f.name
