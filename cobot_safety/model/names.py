"""The one source of every name the generator makes up.

The generated PRISM model names its controller's actions, formulas, decision
constants and reward structures after the factors and options of the risk
model.  The generator writes these names; the reward sections attach rewards
to them; evaluation, the checks and policy extraction look them up.  Were
each of them to build a name by formatting, a change in one would silently
break another: a reward item for an action nobody writes is simply never
earned.  So every such name is made here and nowhere else.

This module is the vocabulary and depends on nothing: the functions take
anything with a ``name`` (and an option its ``event``), so both controller
designs' factors and options fit.  The checks that the names a model
generates do not clash live beside the models they check
(:func:`cobot_safety.model.cell.check_generated_names_distinct`,
:func:`cobot_safety.model.concurrent.checks.check_action_names_distinct`).

Option-level action names carry the option's name and not its factor's
(``si_<option>safmod``): that is the original tool's naming, and the
case study's models, figures and shipped policy table depend on it.  The
functions take the factor all the same, so qualifying the names is a change
to this module alone.

One concept, the end of the cycle, has three names that are easily confused:
the formula :data:`CYCLE_OVER_FORMULA` and its label :data:`CYCLE_OVER` (the
cycle is over: finished, or a mishap), the label :data:`TASKS_DONE` (every
task of the cycle done, the process's final predicate) and the action
:data:`SHUTDOWN` that, once the cycle is over, switches the controllable
actors off.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Protocol


class Named(Protocol):
    """A factor of either controller design, or anything else named after its ``name``."""

    @property
    def name(self) -> str: ...


class NamedOption(Protocol):
    """A mitigation or resumption option of either design: its name and its activity-switch event."""

    @property
    def name(self) -> str: ...

    @property
    def event(self) -> str | None: ...


MITIGATION, RESUMPTION = "mit", "res"  # the two kinds of options, as they appear in names

# ---------------------------------------------------------------- actions
IDLE = "si_idle"  # the controller passes its turn: nothing to handle
SHUTDOWN = "p_final"  # once the cycle is over, the controllable actors are switched off


def escalation(f: Named) -> str:
    """An unhandled critical event of ``f`` may escalate into a mishap (not a controller action)."""
    return f"{f.name}mishap"


def detection(f: Named) -> str:
    """The controller detects ``f``: phase inact/mit/res -> act."""
    return f"si_{f.name}act"


def mitigated(f: Named) -> str:
    """The causal factor of ``f`` is gone: phase mit2 -> mit."""
    return f"si_{f.name}mit"


def mode_switch(f: Named, o: NamedOption) -> str:
    """An option's safety-mode switch (mitigation step 1, resumption step 2)."""
    return f"si_{o.name}safmod"


def safety_function(f: Named, o: NamedOption) -> str:
    """An option's safety-function step (mitigation step 3, resumption step 1)."""
    return f"si_{o.name}fun"


def activity_switch(f: Named, o: NamedOption) -> str:
    """An option's activity switch (mitigation step 2, resumption step 3); only for options with an event."""
    if not o.event:
        raise ValueError(f"option {o.name} of {f.name} has no event and so no activity switch")
    return f"s_{f.name}{o.event}"


def no_activity_switch(f: Named, kind: str) -> str:
    """The step that stands in for the activity switch when none of ``f``'s options of ``kind`` has an event."""
    return f"s_noop{f.name}{kind}"


def option_actions(f: Named, o: NamedOption) -> list[str]:
    """The actions that carry an option's disruption and effort: its mode switch and activity switch."""
    return [mode_switch(f, o), *([activity_switch(f, o)] if o.event else [])]


# --------------------------------------------------------------- formulas
OCCURRENCE, DETECTION, CRITICAL = "OCE", "RCE", "CE"  # some factor's ground truth holds / is detected / either
MISHAP_FORMULA, ACCIDENT_FORMULA = "MISHAP", "ACCIDENT"  # some factor's mishap / some accident happened
CYCLE_OVER_FORMULA = "CYCLEEND"  # the cycle is over: a mishap, or the tasks done with no critical event
CONTROLLER_TURN_FORMULA = "TURN_S"  # the turn-based design: the controller's turn, and it is enabled
CONTROLLER_OK = "OK_S"  # the controller's turn while the cycle is not over
GLOBAL_FORMULAS = (OCCURRENCE, DETECTION, CRITICAL, MISHAP_FORMULA, ACCIDENT_FORMULA, CYCLE_OVER_FORMULA,
                   CONTROLLER_TURN_FORMULA, CONTROLLER_OK)


def detected(f: Named) -> str:
    """Formula: the controller's detection condition CE_f."""
    return f"CE_{f.name}"


def truth(f: Named) -> str:
    """Formula: the ground truth RCE_f."""
    return f"RCE_{f.name}"


def mitigation_allowed(f: Named) -> str:
    """Formula: no factor whose mitigation prevents ``f``'s is mitigated."""
    return f"MCE_{f.name}"


def mishap_probability(f: Named) -> str:
    """Formula: the probability of a mishap of ``f`` in the current safety mode."""
    return f"prMis{f.name}"


def reward_guard(f: Named) -> str:
    """Formula: ``f`` is being handled, so its options earn their rewards."""
    return f"REWGUARD_{f.name}"


def turn(domain: str) -> str:
    return f"TURN_{domain}"


def ok(domain: str) -> str:
    return f"OK_{domain}"


def formulas(factors: Iterable[Named], domains: Iterable[str]) -> set[str]:
    """Every formula the turn-based generator defines for these factors and process domains."""
    result = set(GLOBAL_FORMULAS)
    for f in factors:
        result |= {detected(f), truth(f), mitigation_allowed(f), mishap_probability(f), reward_guard(f)}
    for d in domains:
        result |= {turn(d), ok(d)}
    return result


# -------------------------------------------------------------- variables
SAFETY_MODE = "safmod"  # the controller's safety-mode variable, in both designs


# -------------------------------------------------------------- constants
def decision(f: Named, kind: str) -> str:
    """The decision parameter choosing among a factor's ``mit`` or ``res`` options."""
    return f"dp{f.name}{kind}"


def option_id(f: Named, o: NamedOption) -> str:
    """The constant that names one option's value of its decision parameter."""
    return f"{f.name}{o.name}"


def choice_key(f: Named, kind: str) -> str:
    """The key users and tables name a factor's choice by: ``HC`` for its mitigation, ``HCres`` for its resumption."""
    return f.name if kind == MITIGATION else f"{f.name}{kind}"


# ------------------------------------------------------ reward structures
PROD = "prod"
RISK_SEVERITY = "risk_sev"
DISRUPTION, NUISANCE, EFFORT = "disruption", "nuisance", "effort"  # an option's rewards, by its risk-model fields
REWARD_KINDS = (DISRUPTION, NUISANCE, EFFORT)
CONTROLLER_TIME = "eff_ctr_time"


def risk(factor: str) -> str:
    """The reward structure of the risk of the factor named ``factor``; evaluation reports it under the same name."""
    return f"risk_{factor}"


# ----------------------------------------------------------------- labels
# regions of the state space that evaluation, the checks and policy extraction read
MISHAP = "MISHAP"  # some factor's mishap happened
SAFE = "SAFE"  # no critical event and no mishap
CYCLE_OVER = "FINAL"  # the cycle is over (finished or a mishap): the formula CYCLE_OVER_FORMULA
TASKS_DONE = "final"  # all tasks of the cycle done
HAZARD = "hazard"  # the non-accident unsafe region
ANY_OCCURRENCE, ANY_DETECTION, ANY_CRITICAL = "ANYOCC", "ANYREC", "ANY"  # labels of OCE, RCE, CE


# ------------------------------------------- the multi-event-concurrent design
# Its controller reuses the action and formula names above (detection, mitigated,
# mode_switch, safety_function, activity_switch; detected, truth, mitigation_allowed,
# reward_guard) and the global formulas and labels.  What only it has is named here.

CONTROLLER_MODULE = "safetyCtr"
ACCIDENT = "ACCIDENT"  # label: some factor with mitigation options reached its mishap
POTENTIAL = "potential"  # reward structures of the concurrent design
PLANT_TIME = "eff_plant_time"
RISK_LEVEL = "risk_level"
DISRUPTION_TIME = "disruption_time"
DISRUPTION_AGENTS = "disruption_ag"


def phase(f: Named) -> str:
    """The variable that holds ``f``'s phase."""
    return f"{f.name}p"


def activity_variable(module: str) -> str:
    """The activity variable of an actor module: its first letter, then ``act`` (the original tool's naming)."""
    return f"{module[0]}act"


def factor_label(f: Named) -> str:
    """The label of the controller's detection of ``f`` (the formula :func:`detected`)."""
    return f.name

