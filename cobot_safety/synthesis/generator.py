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
reward sections (:mod:`cobot_safety.synthesis.rewards`), evaluation, the
checks and policy extraction use too.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from typing import Literal, Mapping, Sequence

from cobot_safety.model import names
from cobot_safety.model.cell import (
    CONTROLLER_ENABLE,
    SAFETY_MODE_VARIABLE,
    TOKEN_VARIABLE,
    TURN_VARIABLE,
    Cell,
    phase_in,
)
from cobot_safety.model.process import CONTROLLER_TURN, Branch, Command
from cobot_safety.model.risk import PHASES, Factor, Option
from cobot_safety.synthesis.gradient import (
    fit_to_actor,
    mitigation_update,
    most_permissive,
    resumption_target,
)
from cobot_safety.synthesis.rewards import has_function_step, write_rewards
from cobot_safety.synthesis.writer import Writer, assign, conj, fmt

Setting = Literal["mdp", "dtmc"]
GROUP_ACTIVE = ("act", "mit1", "mit2")
GROUP_MITIGATED = ("mit", "res")
PASS_TOKEN = "(token'=mod(token+1,ag))&(turn'=token+1)"


@dataclass(frozen=True)
class Configuration:
    """One controller from the design space: enabled or not, and an option per decision parameter."""

    enabled: bool
    choices: tuple[tuple[str, int], ...] = ()

    def value(self, name: str) -> int:
        if name == CONTROLLER_ENABLE:
            return int(self.enabled)
        return dict(self.choices).get(name, 0)

    def key(self) -> tuple[int, ...]:
        return (int(self.enabled), *(v for _, v in self.choices))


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


def _sf_predicate(option: Option) -> str:
    return " & ".join(f"{var}={code.text}" for var, code in option.safety_function)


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
        self._constants(w, constants, configuration, family, open_parameters)
        self._formulas(w)
        if family is not None:
            self._family_variables(w)
        self._module(w, init_inline=family is None)
        self._labels(w, family, extra_labels or {})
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

    # ------------------------------------------------------------ constants
    def _constants(
        self, w: Writer, overrides: dict[str, float | int], configuration: Configuration | None,
        family: Sequence[Configuration] | None, open_parameters: bool,
    ) -> None:
        p, r = self.process, self.risk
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
        decisions = self.cell.decisions()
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

    # ------------------------------------------------------------- formulas
    def _formulas(self, w: Writer) -> None:
        r, p = self.risk, self.process
        w.comment("predicates")
        for name in self._predicate_order():
            w.line(f"formula {name} = {r.predicates[name].text};")
        w.comment("critical events: CE detected (sensor), RCE ground truth")
        for f in self.factors:
            mce = [f"{g.phase}!=mit" for g in self.factors if f.name in g.mit_prevents_mit]
            w.line(f"formula {names.detected(f)} = {conj(*self.cell.detection_terms(f))};")
            w.line(f"formula {names.mitigation_allowed(f)} = {conj(*mce) or 'true'};")
            w.line(f"formula {names.truth(f)} = {conj(*self.cell.truth_terms(f))};")
        w.line("formula OCE = " + " | ".join(names.truth(f) for f in self.factors) + ";")
        w.line("formula RCE = " + " | ".join(names.detected(f) for f in self.factors) + ";")
        w.line("formula CE = OCE | RCE;")
        mishap = " | ".join(f"{f.phase}=mis" for f in self.factors)
        w.line(f"formula MISHAP = {mishap};")
        w.line(f"formula ACCIDENT = {mishap};")
        w.line(f"formula CYCLEEND = MISHAP | (!CE & {r.final});")
        w.line(f"formula TURN_S = {TURN_VARIABLE}={CONTROLLER_TURN} & {CONTROLLER_ENABLE}=1;")
        for d in p.domains:
            w.line(f"formula {names.turn(d)} = {TURN_VARIABLE}={d};")
        w.line("formula OK_S = TURN_S & !CYCLEEND;")
        for d in p.domains:
            w.line(f"formula {names.ok(d)} = {names.turn(d)} & !CYCLEEND;")
        w.comment("mishap probability of each factor in the current safety mode")
        for f in self.factors:
            chain = "0"
            for mode in reversed(r.safety_modes):
                chain = f"({SAFETY_MODE_VARIABLE}={mode} ? {fmt(r.rewards.mode_factors[mode][f.name])} : {chain})"
            w.line(f"formula {names.mishap_probability(f)} = {chain} * {fmt(f.mishap.probability)};")
        for f in self.factors:
            w.line(f"formula {names.reward_guard(f)} = {f.phase}!=inact & {f.phase}!=mis;")
        w.line()

    def _predicate_order(self) -> list[str]:
        """Predicates in an order where each one is defined before it is used."""
        preds = self.risk.predicates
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
        decls.append((SAFETY_MODE_VARIABLE, f"[{r.safety_modes[0]}..{r.safety_modes[-1]}]", r.safety_modes[0]))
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
        self._controller(w)
        w.line("endmodule")
        w.line()

    def _process_command(self, w: Writer, command: Command) -> None:
        prefix = "TURN_S" if command.turn == CONTROLLER_TURN else names.ok(command.turn)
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

    # ----------------------------------------------------------- controller
    def _tuple_guard(self, t: Sequence[str]) -> str:
        return " & ".join(f"{a.activity_variable}={act}" for a, act in zip(self.cell.controllable, t, strict=True))

    def _dp(self, f: Factor, kind: str, option: Option) -> str:
        return f"{names.decision(f, kind)}={names.option_id(f, option)}"

    def _risk_states(self, f: Factor) -> list[list[tuple[Factor, tuple[str, ...]]]]:
        """Every combination of phase groups of the other factors (the relevant risk states)."""
        others = [g for g in self.factors if g is not f]
        states: list[list[tuple[Factor, tuple[str, ...]]]] = [[]]
        for g in others:
            states = [s + [(g, grp)] for s in states for grp in (("inact",), GROUP_ACTIVE, GROUP_MITIGATED)]
        return states

    def _controller(self, w: Writer) -> None:
        f_all = self.factors

        def ctl(action: str, guard: str, updates: str) -> None:
            w.command(action, guard, updates, controller=True)

        inactive = " & ".join(f"{f.phase}=inact" for f in f_all)
        w.comment("turn scheduler: idle when nothing is detected and no factor is being handled")
        ctl(names.IDLE, f"OK_S & !RCE & {inactive}", PASS_TOKEN)
        ctl(names.IDLE, f"{TURN_VARIABLE}={CONTROLLER_TURN} & {CONTROLLER_ENABLE}=0 & !CYCLEEND", PASS_TOKEN)
        esc = self.risk.mishap_escalation
        w.comment("escalation of an unhandled critical event into a mishap")
        for f in f_all:
            guard = f"{names.turn(esc.turn)} & !CYCLEEND & {esc.guard.text} & ({names.detected(f)}|{names.truth(f)})"
            pr = names.mishap_probability(f)
            w.command(names.escalation(f), guard, f"{pr}:({f.phase}'=mis)&(turn'=sc) + (1-{pr}):(turn'=sc)")

        w.comment("endangerments: detection of a critical event")
        for f in f_all:
            for t in self.cell.tuples_for(f):
                guard = conj("OK_S", "!" + phase_in(f, ("act", "mit1", "mit2", "mis")), self._tuple_guard(t), names.detected(f))
                ctl(names.detection(f), guard, f"({f.phase}'=act)")

        w.comment("mitigation, step 1: switch the safety mode (Eq. 1)")
        grad_m = self.risk.mode_gradient
        for mode in self.risk.safety_modes:
            for f in f_all:
                for o in f.mitigations:
                    new = mitigation_update(grad_m, mode, o.target.safety_mode)
                    upd = ([(SAFETY_MODE_VARIABLE, new)] if new != mode else []) + [(f.phase, "mit1")]
                    guard = conj("OK_S", f"{f.phase}=act", self._dp(f, names.MITIGATION, o), f"{SAFETY_MODE_VARIABLE}={mode}")
                    ctl(names.mode_switch(f, o), guard, assign(upd))

        w.comment("mitigation, step 2: switch the activities (Eq. 1)")
        grad_a = self.risk.activity_gradient
        for f in f_all:
            tuples = self.cell.tuples_for(f)
            if not any(o.event for o in f.mitigations):
                for t in tuples:
                    ctl(names.no_activity_switch(f, names.MITIGATION), conj("OK_S", f"{f.phase}=mit1", self._tuple_guard(t)), f"({f.phase}'=mit2)")
                continue
            for t in tuples:
                for o in f.mitigations:
                    if not o.event:
                        continue
                    upd = []
                    for actor, current in zip(self.cell.controllable, t, strict=True):
                        new = mitigation_update(grad_a, current, o.target.activity, actor.valid_activities)
                        if new != current:
                            upd.append((actor.activity_variable, new))
                    guard = conj("OK_S", f"{f.phase}=mit1", self._dp(f, names.MITIGATION, o), self._tuple_guard(t))
                    ctl(names.activity_switch(f, o), guard, assign([*upd, (f.phase, "mit2")]))

        w.comment("mitigation, step 3: the safety function acts while the causal factor persists")
        for f in f_all:
            for o in f.mitigations:
                base = conj("OK_S", f"{f.phase}=mit2", self._dp(f, names.MITIGATION, o), f.causal_factor)
                action = names.safety_function(f, o)
                if o.safety_function:
                    sf = _sf_predicate(o)
                    ctl(action, conj(base, f"!({sf})"), assign((v, c.text) for v, c in o.safety_function) + "&" + PASS_TOKEN)
                    ctl(action, conj(base, f"({sf})"), PASS_TOKEN)
                else:
                    ctl(action, base, PASS_TOKEN)

        w.comment("mitigation, step 4: the causal factor is gone")
        for f in f_all:
            for o in f.mitigations:
                guard = conj("OK_S", f"{f.phase}=mit2", self._dp(f, names.MITIGATION, o), f"!({f.causal_factor})")
                ctl(names.mitigated(f), guard, f"({f.phase}'=mit)")

        w.comment("resumption, step 1: switch the safety function off")
        for f in f_all:
            active = [_sf_predicate(o) for o in f.mitigations if o.safety_function]
            for o in f.resumptions:
                if not has_function_step(f, o, resumption=True):
                    continue
                guard = conj("OK_S", f"{f.phase}=mit", self._dp(f, names.RESUMPTION, o), f"!({f.causal_factor})", "(" + " | ".join(active) + ")")
                ctl(names.safety_function(f, o), guard, assign((v, c.text) for v, c in o.safety_function))

        # Step 3 is written before step 2: the guards of the two exclude each other for one
        # factor, so the order means nothing to the model, but it is the order in which a
        # deployed policy table breaks ties between equally safe actions.  This way the
        # controller finishes one factor's resumption before it starts another's, and the
        # second factor resumes to the mode that the first, now inactive, no longer limits.
        w.comment("resumption, step 3: resume the activities (Eq. 2) and hand the turn on")
        for f in f_all:
            if not any(o.event for o in f.resumptions):
                ctl(names.no_activity_switch(f, names.RESUMPTION), conj("OK_S", f"{f.phase}=res"), f"{PASS_TOKEN}&({f.phase}'=inact)")
                continue
            for rs in self._risk_states(f):
                present = [g for g, grp in rs if grp != ("inact",)]
                rs_guard = [phase_in(g, grp) for g, grp in rs]
                for o in f.resumptions:
                    if not o.event:
                        continue
                    for t in self.cell.activity_tuples():
                        upd = []
                        for actor, current in zip(self.cell.controllable, t, strict=True):
                            own = o.target.activity or current
                            target = resumption_target(grad_a, own, self._constraints(present, "activity"))
                            fitted = fit_to_actor(grad_a, target, actor.valid_activities)
                            if fitted is None:
                                raise o.origin.error(
                                    f"a resumption target that {actor.name} can reach (valid: {', '.join(actor.valid_activities)})",
                                    f"{target!r}, riskier than all of them",
                                )
                            upd.append((actor.activity_variable, fitted))
                        guard = conj(
                            "OK_S", f"{f.phase}=res", self._dp(f, names.RESUMPTION, o), f"!{names.detected(f)}", f"!({f.causal_factor})",
                            *rs_guard, self._tuple_guard(t),
                        )
                        ctl(names.activity_switch(f, o), guard, assign(upd) + "&" + PASS_TOKEN + f"&({f.phase}'=inact)")

        w.comment("resumption, step 2: switch to the most permissive safety mode the risk state allows (Eq. 2)")
        for f in f_all:
            for rs in self._risk_states(f):
                present = [g for g, grp in rs if grp != ("inact",)]
                rs_guard = [phase_in(g, grp) for g, grp in rs]
                for o in f.resumptions:
                    for mode in self.risk.safety_modes:
                        own = o.target.safety_mode or mode
                        new = resumption_target(grad_m, own, self._constraints(present, "safety_mode"))
                        upd = ([(SAFETY_MODE_VARIABLE, new)] if new != mode else []) + [(f.phase, "res")]
                        guard = conj(
                            "OK_S", f"{f.phase}=mit", self._dp(f, names.RESUMPTION, o), f"!{names.detected(f)}", f"!{f.causal_factor}",
                            *rs_guard, f"{SAFETY_MODE_VARIABLE}={mode}", _sf_predicate(o),
                        )
                        ctl(names.mode_switch(f, o), guard, assign(upd))

        w.comment("end of the cycle: switch the controllable actors off (also after a mishap)")
        off = self.risk.shutdown_activity
        vars_ = [a.activity_variable for a in self.cell.controllable]
        all_off = " & ".join(f"{v}={off}" for v in vars_)
        w.command(names.FINAL, f"CYCLEEND & !({all_off})", assign((v, off) for v in vars_))

    def _constraints(self, present: list[Factor], dimension: str) -> list[str]:
        """For each present factor, the most permissive target its mitigations accept in ``dimension``.
        A factor with an option that leaves the dimension alone imposes nothing."""
        grad = self.risk.mode_gradient if dimension == "safety_mode" else self.risk.activity_gradient
        result = []
        for g in present:
            targets = [getattr(o.target, dimension) for o in g.mitigations]
            if targets and all(t is not None for t in targets):
                result.append(most_permissive(grad, targets))
        return result

    # --------------------------------------------------------------- labels
    def _labels(self, w: Writer, family: Sequence[Configuration] | None, extra: Mapping[str, str]) -> None:
        """Labels for properties and for reading results per region of the state space."""
        w.comment("regions of the state space")
        w.line(f'label "{names.MISHAP}" = MISHAP;')
        w.line(f'label "{names.SAFE}" = !CE & !MISHAP;')
        w.line('label "ANYOCC" = OCE; // some critical event occurred (ground truth)')
        w.line('label "ANYREC" = RCE; // some critical event detected')
        w.line('label "ANY" = CE;')
        w.line(f'label "{names.CYCLE_END}" = CYCLEEND;')
        w.line(f'label "{names.FINISHED}" = {self.risk.final}; // all tasks of the cycle done')
        w.line(f'label "{names.HAZARD}" = RCE & !MISHAP; // the non-accident unsafe region')
        for f in self.factors:
            w.line(f'label "{f.name}" = {names.detected(f)};')
            w.line(f'label "{names.truth(f)}" = {names.truth(f)};')
        for name, formula in extra.items():
            w.line(f'label "{name}" = {formula};')
        w.line()

    def _family_values(self, family: Sequence[Configuration]) -> list[tuple[int, ...]]:
        """Distinct decision valuations of a family, in the order of first appearance."""
        decisions = [CONTROLLER_ENABLE, *self.cell.decisions()]
        seen: dict[tuple[int, ...], None] = {}
        for config in family:
            seen.setdefault(tuple(config.value(n) for n in decisions), None)
        return list(seen)

    # --------------------------------------------------------------- family
    def _family_init(self, w: Writer, family: Sequence[Configuration]) -> None:
        decls = [f"{name}={init}" for name, _, init in self._declarations()]
        decisions = [CONTROLLER_ENABLE, *self.cell.decisions()]
        alternatives = ["(" + " & ".join(f"{n}={v}" for n, v in zip(decisions, values, strict=True)) + ")" for values in self._family_values(family)]
        w.line("init")
        w.line("  " + " & ".join(decls))
        w.line("  & (" + "\n   | ".join(alternatives) + ")")
        w.line("endinit")
