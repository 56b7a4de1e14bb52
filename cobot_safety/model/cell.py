"""The work cell model: a risk model together with its process model, checked as one.

Names flow both ways between the two files (the process refers to factor
phases and mishap probabilities, the risk model to process variables), so the
cross-checks live here, and so does the check that the names the generator
makes up from both (:mod:`cobot_safety.model.names`) do not clash.
``load_cell`` is the one entry point the rest of the tool chain uses.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

from cobot_safety.model import names
from cobot_safety.model.code import Origin
from cobot_safety.model.process import CONTROLLER_TURN, Actor, ProcessModel, load_process
from cobot_safety.model.risk import PHASES, Factor, Option, RiskModel
from cobot_safety.model.risk_loader import load_risk

TURN_VARIABLE = "turn"
TOKEN_VARIABLE = "token"
CONTROLLER_ENABLE = "dpSC"

ActivityTuple = tuple[str, ...]  # one activity per controllable actor
OCCURRED = ("act", "mit1", "mit2", "mit", "res")  # the phases in which a factor counts as having occurred


def phase_in(factor: Factor, phases: Sequence[str]) -> str:
    """The PRISM condition that ``factor`` is in one of ``phases``."""
    if len(phases) == 1:
        return f"{factor.phase}={phases[0]}"
    return "(" + "|".join(f"{factor.phase}={p}" for p in phases) + ")"


@dataclass(frozen=True)
class Cell:
    risk: RiskModel
    process: ProcessModel

    # -- derived structure ---------------------------------------------------
    @property
    def factors(self) -> tuple[Factor, ...]:
        return self.risk.factors

    @property
    def controllable(self) -> list[Actor]:
        return self.process.controllable_actors

    def activity_tuples(self) -> list[ActivityTuple]:
        """All combinations of activities the controllable actors can be in (T_Sa)."""
        return list(itertools.product(*(a.valid_activities for a in self.controllable)))

    def expand_relevance(self, given: tuple[str, ...]) -> set[str]:
        """Activities named directly or through one of their groups."""
        return {a.name for a in self.risk.activities if a.name in given or set(a.groups) & set(given)}

    def tuples_for(self, factor: Factor) -> list[ActivityTuple]:
        """Activity tuples in which ``factor`` is relevant: some actor is in a relevant activity."""
        relevant = self.expand_relevance(factor.relevant_in)
        return [t for t in self.activity_tuples() if relevant & set(t)]

    def prevented_terms(self, factor: Factor) -> list[str]:
        """Conditions under which no other active factor prevents ``factor``."""
        return [f"({g.phase}!=act)" for g in self.factors if factor.name in g.prevents]

    def detection_terms(self, factor: Factor) -> list[str]:
        """The controller's detection condition CE_f, as conjuncts: the detector's guard, the factors
        it requires to have occurred, and no active factor that prevents it.  The generated model
        and the trace checker both take it from here."""
        terms = [f"({factor.detector.guard.text})"]
        terms += [phase_in(self.risk.factor(g), OCCURRED) for g in factor.requires_occ]
        return terms + self.prevented_terms(factor)

    def truth_terms(self, factor: Factor) -> list[str]:
        """The ground-truth condition RCE_f, as conjuncts: the factor's guard, not prevented."""
        return [f"({factor.guard.text})", *self.prevented_terms(factor)]

    def decisions(self) -> dict[str, tuple[str, ...]]:
        """Decision parameter -> option ids, in encoding order."""
        result: dict[str, tuple[str, ...]] = {}
        for f in self.factors:
            result[names.decision(f, names.MITIGATION)] = tuple(names.option_id(f, o) for o in f.mitigations)
            result[names.decision(f, names.RESUMPTION)] = tuple(names.option_id(f, o) for o in f.resumptions)
        return result

    def variable_values(self) -> dict[str, tuple[str, ...]]:
        """The value names of every enumerated state variable (index = value): safety mode,
        activities, factor phases and the process's enumerated variables.  The one home of
        these names; the policy table and the message bindings take them from here."""
        result: dict[str, tuple[str, ...]] = {names.SAFETY_MODE: tuple(self.risk.safety_modes)}
        for actor in self.process.actors.values():
            result[actor.activity_variable] = self.risk.activity_names
        for var in self.process.variables.values():
            if var.enum:
                result[var.name] = self.process.enums[var.enum]
        for f in self.factors:
            result[f.phase] = tuple(PHASES)
        return result

    def generated_formulas(self) -> set[str]:
        return names.formulas(self.factors, self.process.domains)

    def state_variables(self) -> set[str]:
        found = {TURN_VARIABLE, TOKEN_VARIABLE, names.SAFETY_MODE}
        found |= {a.activity_variable for a in self.process.actors.values()}
        found |= {f.phase for f in self.factors}
        return found | set(self.process.variables)

    def value_names(self) -> set[str]:
        """Constants of the generated model: enumerations, encodings and parameters."""
        found = set(self.risk.activity_names) | set(self.risk.safety_modes) | set(PHASES)
        found |= {"ag", CONTROLLER_TURN, *self.process.domains, *self.process.actors}
        found |= set(self.risk.rewards.levels) | set(self.process.enum_values)
        found |= set(self.process.constants) | set(self.process.parameters)
        found |= {CONTROLLER_ENABLE, *self.decisions()}
        found |= {oid for ids in self.decisions().values() for oid in ids}
        return found

    def scope(self) -> set[str]:
        return self.state_variables() | self.value_names() | set(self.risk.predicates) | self.generated_formulas()


def _options(f: Factor) -> Iterator[tuple[str, Option]]:
    """Each option of ``f`` with how an error message calls it."""
    for word, options in (("mitigation", f.mitigations), ("resumption", f.resumptions)):
        for o in options:
            yield f"{f.name} {word} {o.name!r}", o


def _generated(cell: Cell) -> Iterator[tuple[str, str, str, Origin]]:
    """(kind of name, name, what it stands for, where that comes from) of every generated name."""
    interface = cell.risk.interface.origin
    yield "action", names.IDLE, "the controller's idle step", interface
    yield "action", names.SHUTDOWN, "the end of the cycle", interface
    for f in cell.factors:
        yield "action", names.escalation(f), f"the escalation of {f.name} into a mishap", f.origin
        yield "action", names.detection(f), f"the detection of {f.name}", f.origin
        yield "action", names.mitigated(f), f"the end of {f.name}'s mitigation", f.origin
        for kind, word in ((names.MITIGATION, "mitigation"), (names.RESUMPTION, "resumption")):
            yield "action", names.no_activity_switch(f, kind), f"{f.name}'s {word} without an activity switch", f.origin
        for what, o in _options(f):
            yield "action", names.mode_switch(f, o), f"the safety-mode switch of {what}", o.origin
            yield "action", names.safety_function(f, o), f"the safety-function step of {what}", o.origin
            if o.event:
                yield "action", names.activity_switch(f, o), f"the activity switch of {what}", o.origin
            yield "constant", names.option_id(f, o), f"the value of {what}", o.origin
        for kind, word in ((names.MITIGATION, "mitigation"), (names.RESUMPTION, "resumption")):
            yield "constant", names.decision(f, kind), f"the decision parameter of {f.name}'s {word}", f.origin
            yield "choice key", names.choice_key(f, kind), f"the choice of {f.name}'s {word}", f.origin
    # last, so that a clash with a generated name is reported at the process command
    for command in cell.process.commands:
        # the process may add its own end-of-cycle steps (the case study switches the operator off)
        meaning = "the end of the cycle" if command.action == names.SHUTDOWN else f"the process action {command.action!r}"
        yield "action", command.action, meaning, command.origin


def check_generated_names_distinct(cell: Cell) -> None:
    """Fail, at the later of the two in the model files, if two different things would get the
    same generated name: their commands and rewards would be one, silently.  Two factors with an
    option of the same name would share action names (see :mod:`cobot_safety.model.names`)."""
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


def _check_unique(cell: Cell) -> None:
    seen: dict[str, str] = {}
    groups = [
        ("state variable", cell.state_variables()),
        ("predicate", set(cell.risk.predicates)),
        ("model constant", set(cell.process.constants) | set(cell.process.parameters)),
        ("enumeration value", set(cell.process.enum_values)),
        ("activity", set(cell.risk.activity_names)),
        ("safety mode", set(cell.risk.safety_modes)),
        ("generated formula", cell.generated_formulas()),
    ]
    for kind, found in groups:
        for name in found:
            if name in seen and seen[name] != kind:
                raise cell.risk.interface.origin.error(
                    "distinct names for variables, predicates, constants and values",
                    f"{name!r} is both a {seen[name]} and a {kind}",
                )
            seen[name] = kind


def _check_actors(cell: Cell) -> None:
    activities = set(cell.risk.activity_names)
    for actor in cell.process.actors.values():
        for act in (actor.initial_activity, *actor.valid_activities):
            if act not in activities:
                raise actor.origin.error("activities of the risk model: " + ", ".join(cell.risk.activity_names), repr(act))
        if actor.controllable and actor.initial_activity not in actor.valid_activities:
            raise actor.origin.error("an initial activity among the valid ones", repr(actor.initial_activity))
    if not cell.controllable:
        raise cell.risk.interface.origin.error("at least one controllable actor in the process", "none")


def _check_codes(cell: Cell) -> None:
    scope = cell.scope()
    for name, code in cell.risk.predicates.items():
        code.check_names(scope - {name}, "variables, constants and other predicates")
    cell.risk.mishap_escalation.guard.check_names(scope)
    for f in cell.factors:
        f.guard.check_names(scope)
        f.detector.guard.check_names(scope)
        if f.detector.sensor not in cell.state_variables():
            raise f.origin.error("a state variable as the detector's sensor", repr(f.detector.sensor))
        for option in (*f.mitigations, *f.resumptions):
            for var, value in option.safety_function:
                if var not in cell.process.variables:
                    raise option.origin.error("process variables in the safety function", repr(var))
                value.check_names(cell.value_names())
            for code in option.rewards.values():
                code.check_names(cell.value_names(), "constants and parameters")
    for command in cell.process.commands:
        command.guard.check_names(scope)
        for branch in command.branches:
            if branch.prob is not None:
                branch.prob.check_names(scope)
            for var, value in branch.assign:
                if var not in cell.state_variables() - {TURN_VARIABLE, TOKEN_VARIABLE}:
                    raise branch.origin.error("state variables as update targets", repr(var))
                value.check_names(scope)
    for constant in cell.process.constants.values():
        constant.value.check_names(set(cell.process.constants) | set(cell.process.parameters) - {constant.name}, "other constants")
    for action in cell.risk.rewards.actions.values():
        if action.prod_guard is not None:
            action.prod_guard.check_names(scope)
    for code in cell.risk.interface.sensor_predicates.values():
        code.check_names(set(cell.risk.interface.monitored) | cell.value_names(), "monitored variables and constants")


def _check_references(cell: Cell) -> None:
    actions = set(cell.process.actions)
    origin = cell.risk.rewards.origin
    for name, weights in cell.risk.rewards.actions.items():
        if name not in actions:
            raise weights.origin.error("an action of the process model", f"rewards for unknown action {name!r}")
    for f in cell.factors:
        for name in f.mishap.actions:
            if name not in actions:
                raise f.origin.error("actions of the process model as mishap actions", repr(name))
    if cell.risk.mishap_escalation.turn not in cell.process.domains:
        raise origin.error("a process domain as the mishap escalation turn", repr(cell.risk.mishap_escalation.turn))
    interface = cell.risk.interface
    known = cell.state_variables()
    for var in (*interface.monitored, *interface.controlled, *interface.channels):
        if var not in known:
            raise interface.origin.error("state variables in the interface", repr(var))
    for var in interface.controlled:
        if var not in interface.monitored:
            raise interface.origin.error("controlled variables that are also monitored", repr(var))


def load_cell(risk_model: Path) -> Cell:
    """Load a risk model and the process model it names, and check them together."""
    risk = load_risk(risk_model)
    process = load_process(risk.process_file)
    cell = Cell(risk, process)
    _check_unique(cell)
    check_generated_names_distinct(cell)
    _check_actors(cell)
    _check_references(cell)
    _check_codes(cell)
    return cell


__all__ = ["Cell", "check_generated_names_distinct", "load_cell"]
