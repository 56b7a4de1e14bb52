"""Algorithm 1: generate the controller design space as a PRISM-language model.

The generated model is the process (the actors' guarded commands) composed
with a safety controller that holds every mitigation and resumption option of
every factor, selected by decision parameters.  Execution alternates between
the controller and one domain of actors at a time (paper Sec. 4.1.1): the
token passes from the controller to the next domain, and every physical
action of an actor hands the turn back to the controller.

Two settings (paper Sec. 5):

* ``mdp``: the decision parameters are fixed per configuration; choices the
  actors leave open remain nondeterministic.
* ``dtmc``: the pDTMC; decision parameters and alarm intensities may stay
  open (undefined constants), residual choice is resolved uniformly.

For evaluation, ``family`` turns the decision parameters into constant state
variables with one initial state per configuration, so that one model build
covers many configurations (their reachable parts are disjoint).

Every name the model makes up (actions, formulas, decision constants, labels,
reward structures) comes from :mod:`cobot_safety.model.names`, which the
reward sections (:mod:`cobot_safety.synthesis.generation.rewards`), evaluation, the
checks and policy extraction use too.

This module writes the model in order and holds what the sections share (the
module's variable declarations, which the family's initial states repeat);
the sections are their own modules: :mod:`.constants_and_formulas` (the head),
:mod:`.controller_commands` (the safety controller) and
:mod:`.rewards` (the reward structures).
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from typing import Literal, Mapping, Sequence

from cobot_safety.model import names
from cobot_safety.model.cell import (
    CONTROLLER_ENABLE,
    TOKEN_VARIABLE,
    TURN_VARIABLE,
    Cell,
)
from cobot_safety.model.process import CONTROLLER_TURN, Branch, Command
from cobot_safety.model.risk import PHASES
from cobot_safety.synthesis.generation.configuration import Configuration
from cobot_safety.synthesis.generation.constants_and_formulas import write_constants, write_formulas
from cobot_safety.synthesis.generation.controller_commands import write_controller
from cobot_safety.synthesis.generation.rewards import write_rewards
from cobot_safety.synthesis.generation.writer import Writer, assign, conj

__all__ = ["Configuration", "GeneratedModel", "Generator", "Setting"]

Setting = Literal["mdp", "dtmc"]


@dataclass
class GeneratedModel:
    text: str
    setting: Setting
    warnings: list[str] = field(default_factory=list)
    commands: int = 0
    controller_actions: frozenset[str] = frozenset()  # the actions the safety controller takes at its turn
    actions: tuple[str, ...] = ()  # every action, in the order of its first command (policy tie-breaks)

    @property
    def sha256(self) -> str:
        return hashlib.sha256(self.text.encode()).hexdigest()


class Generator:
    """Writes the PRISM model for a cell; one instance per cell, reusable across requests."""

    def __init__(self, cell: Cell) -> None:
        self.cell = cell
        self.risk = cell.risk
        self.process = cell.process
        self.factors = cell.factors
        self.warnings: list[str] = []
        self._check_activity_switches()

    # ------------------------------------------------------------------ api
    def generate(
        self,
        setting: Setting,
        constants: Mapping[str, float | int] | None = None,
        configuration: Configuration | None = None,
        family: Sequence[Configuration] | None = None,
        open_parameters: bool = False,
        extra_labels: Mapping[str, str] | None = None,
    ) -> GeneratedModel:
        """The model text.  ``configuration`` fixes the decision parameters (None with no
        ``family`` leaves them open); ``family`` makes them state variables with one
        initial state per configuration; ``open_parameters`` leaves the design-space
        parameters without values unless ``constants`` gives them.  ``extra_labels``
        adds labels (name -> state formula) for the properties of a caller: Storm
        only knows the labels of the built model when it checks on all states."""
        if configuration is not None and family is not None:
            raise ValueError("give a configuration or a family, not both")
        w = Writer()
        constants = dict(constants or {})
        w.line(setting)
        w.line()
        write_constants(w, self.cell, constants, configuration, family, open_parameters)
        write_formulas(w, self.cell)
        if family is not None:
            self._family_variables(w)
        self._module(w, init_inline=family is None)
        self._labels(w, extra_labels or {})
        write_rewards(w, self.cell)
        if family is not None:
            self._family_init(w, family)
        return GeneratedModel("\n".join(w.lines) + "\n", setting, list(self.warnings), w.commands,
                              frozenset(w.controller_actions), tuple(w.actions))

    # ------------------------------------------------------- sanity warnings
    def _check_activity_switches(self) -> None:
        for f in self.factors:
            for kind, options in (("mitigation", f.mitigations), ("resumption", f.resumptions)):
                evented = [o.name for o in options if o.event]
                silent = [o.name for o in options if not o.event]
                if evented and silent:
                    self.warnings.append(
                        f"factor {f.name}: {kind} option(s) {', '.join(silent)} have no event while "
                        f"{', '.join(evented)} do; the {kind} of {', '.join(silent)} gets no activity switch and "
                        f"stops in phase {'mit1' if kind == 'mitigation' else 'res'} (give them an event)"
                    )

    # --------------------------------------------------------------- module
    def _family_variables(self, w: Writer) -> None:
        w.comment("decision parameters as constant state variables: one initial state per configuration")
        w.line(f"global {CONTROLLER_ENABLE} : [0..1];")
        for name, ids in self.cell.decisions().items():
            w.line(f"global {name} : [0..{len(ids) - 1}];")
        w.line()

    def _declarations(self) -> list[tuple[str, str, str]]:
        """(name, range, initial value) of every module variable, in declaration order."""
        r, p = self.risk, self.process
        first, last = r.activity_names[0], r.activity_names[-1]
        decls = [
            (TURN_VARIABLE, f"[0..{len(p.domains)}]", CONTROLLER_TURN),
            (TOKEN_VARIABLE, f"[0..{len(p.domains) - 1}]", "0"),
        ]
        decls += [(a.activity_variable, f"[{first}..{last}]", a.initial_activity) for a in p.actors.values()]
        decls.append((names.SAFETY_MODE, f"[{r.safety_modes[0]}..{r.safety_modes[-1]}]", r.safety_modes[0]))
        decls += [(f.phase, f"[{PHASES[0]}..{PHASES[-1]}]", PHASES[0]) for f in self.factors]
        decls += [(v.name, f"[{v.low}..{v.high}]", str(v.init)) for v in p.variables.values()]
        return decls

    def _module(self, w: Writer, init_inline: bool) -> None:
        w.line(f"module {self.process.name}")
        for name, rng, init in self._declarations():
            w.line(f"{name} : {rng}" + (f" init {init};" if init_inline else ";"))
        w.line()
        w.comment("---- process: the actors' commands")
        for command in self.process.commands:
            self._process_command(w, command)
        w.line()
        w.comment("---- safety controller")
        write_controller(w, self.cell)
        w.line("endmodule")
        w.line()

    def _process_command(self, w: Writer, command: Command) -> None:
        prefix = names.CONTROLLER_TURN_FORMULA if command.turn == CONTROLLER_TURN else names.ok(command.turn)
        guard = conj(prefix, f"({command.guard.text})")
        branches = [self._branch(b) for b in command.branches]
        if len(command.branches) == 1 and command.branches[0].prob is None:
            updates = branches[0]
        else:
            updates = " + ".join(f"({b.prob.text}):{u}" for b, u in zip(command.branches, branches, strict=True))  # type: ignore[union-attr]
        w.command(command.action, guard, updates)

    @staticmethod
    def _branch(branch: Branch) -> str:
        """An outcome's update; a physical action hands the turn back to the controller."""
        pairs = [(var, code.text) for var, code in branch.assign]
        if branch.ends_turn:
            pairs.append((TURN_VARIABLE, CONTROLLER_TURN))
        return assign(pairs) if pairs else "true"

    # --------------------------------------------------------------- labels
    def _labels(self, w: Writer, extra: Mapping[str, str]) -> None:
        """Labels for properties and for reading results per region of the state space."""
        w.comment("regions of the state space")
        mishap, critical = names.MISHAP_FORMULA, names.CRITICAL
        w.line(f'label "{names.MISHAP}" = {mishap};')
        w.line(f'label "{names.SAFE}" = !{critical} & !{mishap};')
        w.line(f'label "{names.ANY_OCCURRENCE}" = {names.OCCURRENCE}; // some critical event occurred (ground truth)')
        w.line(f'label "{names.ANY_DETECTION}" = {names.DETECTION}; // some critical event detected')
        w.line(f'label "{names.ANY_CRITICAL}" = {critical};')
        w.line(f'label "{names.CYCLE_OVER}" = {names.CYCLE_OVER_FORMULA};')
        w.line(f'label "{names.TASKS_DONE}" = {self.risk.final}; // all tasks of the cycle done')
        w.line(f'label "{names.HAZARD}" = {names.DETECTION} & !{mishap}; // the non-accident unsafe region')
        for f in self.factors:
            w.line(f'label "{f.name}" = {names.detected(f)};')
            w.line(f'label "{names.truth(f)}" = {names.truth(f)};')
        for name, formula in extra.items():
            w.line(f'label "{name}" = {formula};')
        w.line()

    # --------------------------------------------------------------- family
    def _family_init(self, w: Writer, family: Sequence[Configuration]) -> None:
        decls = [f"{name}={init}" for name, _, init in self._declarations()]
        decisions = [CONTROLLER_ENABLE, *self.cell.decisions()]
        alternatives = ["(" + " & ".join(f"{n}={v}" for n, v in zip(decisions, values, strict=True)) + ")" for values in self._family_values(family)]
        w.line("init")
        w.line("  " + " & ".join(decls))
        w.line("  & (" + "\n   | ".join(alternatives) + ")")
        w.line("endinit")

    def _family_values(self, family: Sequence[Configuration]) -> list[tuple[int, ...]]:
        """Distinct decision valuations of a family, in the order of first appearance."""
        decisions = [CONTROLLER_ENABLE, *self.cell.decisions()]
        seen: dict[tuple[int, ...], None] = {}
        for config in family:
            seen.setdefault(tuple(config.value(n) for n in decisions), None)
        return list(seen)
