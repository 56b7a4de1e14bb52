"""The safety controller's commands (Algorithm 1, paper Sec. 4.1): the bulk of the model.

At its turn the controller idles, detects critical events, and walks each
factor through its mitigation (switch the safety mode, switch the
activities, let the safety function act, notice the causal factor is gone)
and its resumption (switch the safety function off, resume the mode and the
activities), every option guarded by its decision parameter.  Mishap
escalation and the end-of-cycle shutdown are written here too, since they
sit between the controller's commands in the model.  It is a module of its
own because it is where the risk model's gradients (Eq. 1 and 2) become
commands, and the order of the commands is the order in which a deployed
policy table breaks ties, so it is worth reading on its own.
"""

from __future__ import annotations

from typing import Sequence

from cobot_safety.model import names
from cobot_safety.model.cell import (
    CONTROLLER_ENABLE,
    TURN_VARIABLE,
    Cell,
    phase_in,
)
from cobot_safety.model.process import CONTROLLER_TURN
from cobot_safety.model.risk import Factor, Option
from cobot_safety.synthesis.generation.gradient import (
    fit_to_actor,
    mitigation_update,
    most_permissive,
    resumption_target,
)
from cobot_safety.synthesis.generation.rewards import has_function_step
from cobot_safety.synthesis.generation.writer import Writer, assign, conj

GROUP_ACTIVE = ("act", "mit1", "mit2")
GROUP_MITIGATED = ("mit", "res")
PASS_TOKEN = "(token'=mod(token+1,ag))&(turn'=token+1)"

RiskState = list[tuple[Factor, tuple[str, ...]]]


def write_controller(w: Writer, cell: Cell) -> None:
    """Every command of the safety controller, in the order the policy tie-breaks rely on."""
    commands = _ControllerCommands(w, cell)
    commands.scheduler()
    commands.escalation()
    commands.detection()
    commands.mitigation()
    commands.resumption()
    commands.end_of_cycle()


def _sf_predicate(option: Option) -> str:
    return " & ".join(f"{var}={code.text}" for var, code in option.safety_function)


def _dp(f: Factor, kind: str, option: Option) -> str:
    return f"{names.decision(f, kind)}={names.option_id(f, option)}"


class _ControllerCommands:
    def __init__(self, w: Writer, cell: Cell) -> None:
        self.w = w
        self.cell = cell
        self.risk = cell.risk
        self.factors = cell.factors

    def ctl(self, action: str, guard: str, updates: str) -> None:
        self.w.command(action, guard, updates, controller=True)

    def _tuple_guard(self, t: Sequence[str]) -> str:
        return " & ".join(f"{a.activity_variable}={act}" for a, act in zip(self.cell.controllable, t, strict=True))

    def _risk_states(self, f: Factor) -> list[RiskState]:
        """Every combination of phase groups of the other factors (the relevant risk states)."""
        others = [g for g in self.factors if g is not f]
        states: list[RiskState] = [[]]
        for g in others:
            states = [s + [(g, grp)] for s in states for grp in (("inact",), GROUP_ACTIVE, GROUP_MITIGATED)]
        return states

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

    # ------------------------------------------------------------ the turn
    def scheduler(self) -> None:
        inactive = " & ".join(f"{f.phase}=inact" for f in self.factors)
        self.w.comment("turn scheduler: idle when nothing is detected and no factor is being handled")
        self.ctl(names.IDLE, f"{names.CONTROLLER_OK} & !{names.DETECTION} & {inactive}", PASS_TOKEN)
        self.ctl(names.IDLE, f"{TURN_VARIABLE}={CONTROLLER_TURN} & {CONTROLLER_ENABLE}=0 & !{names.CYCLE_OVER_FORMULA}", PASS_TOKEN)

    def escalation(self) -> None:
        """Not a controller action: it happens at the turn of the domain the risk model names."""
        esc = self.risk.mishap_escalation
        self.w.comment("escalation of an unhandled critical event into a mishap")
        for f in self.factors:
            guard = f"{names.turn(esc.turn)} & !{names.CYCLE_OVER_FORMULA} & {esc.guard.text} & ({names.detected(f)}|{names.truth(f)})"
            pr = names.mishap_probability(f)
            self.w.command(names.escalation(f), guard, f"{pr}:({f.phase}'=mis)&(turn'=sc) + (1-{pr}):(turn'=sc)")

    def detection(self) -> None:
        self.w.comment("endangerments: detection of a critical event")
        for f in self.factors:
            for t in self.cell.tuples_for(f):
                guard = conj(names.CONTROLLER_OK, "!" + phase_in(f, ("act", "mit1", "mit2", "mis")), self._tuple_guard(t), names.detected(f))
                self.ctl(names.detection(f), guard, f"({f.phase}'=act)")

    # ---------------------------------------------------------- mitigation
    def mitigation(self) -> None:
        w, ctl, f_all = self.w, self.ctl, self.factors
        w.comment("mitigation, step 1: switch the safety mode (Eq. 1)")
        grad_m = self.risk.mode_gradient
        for mode in self.risk.safety_modes:
            for f in f_all:
                for o in f.mitigations:
                    new = mitigation_update(grad_m, mode, o.target.safety_mode)
                    upd = ([(names.SAFETY_MODE, new)] if new != mode else []) + [(f.phase, "mit1")]
                    guard = conj(names.CONTROLLER_OK, f"{f.phase}=act", _dp(f, names.MITIGATION, o), f"{names.SAFETY_MODE}={mode}")
                    ctl(names.mode_switch(f, o), guard, assign(upd))

        w.comment("mitigation, step 2: switch the activities (Eq. 1)")
        grad_a = self.risk.activity_gradient
        for f in f_all:
            tuples = self.cell.tuples_for(f)
            if not any(o.event for o in f.mitigations):
                for t in tuples:
                    ctl(names.no_activity_switch(f, names.MITIGATION), conj(names.CONTROLLER_OK, f"{f.phase}=mit1", self._tuple_guard(t)), f"({f.phase}'=mit2)")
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
                    guard = conj(names.CONTROLLER_OK, f"{f.phase}=mit1", _dp(f, names.MITIGATION, o), self._tuple_guard(t))
                    ctl(names.activity_switch(f, o), guard, assign([*upd, (f.phase, "mit2")]))

        w.comment("mitigation, step 3: the safety function acts while the causal factor persists")
        for f in f_all:
            for o in f.mitigations:
                base = conj(names.CONTROLLER_OK, f"{f.phase}=mit2", _dp(f, names.MITIGATION, o), f.causal_factor)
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
                guard = conj(names.CONTROLLER_OK, f"{f.phase}=mit2", _dp(f, names.MITIGATION, o), f"!({f.causal_factor})")
                ctl(names.mitigated(f), guard, f"({f.phase}'=mit)")

    # ---------------------------------------------------------- resumption
    def resumption(self) -> None:
        self.w.comment("resumption, step 1: switch the safety function off")
        for f in self.factors:
            active = [_sf_predicate(o) for o in f.mitigations if o.safety_function]
            for o in f.resumptions:
                if not has_function_step(f, o, resumption=True):
                    continue
                guard = conj(names.CONTROLLER_OK, f"{f.phase}=mit", _dp(f, names.RESUMPTION, o), f"!({f.causal_factor})", "(" + " | ".join(active) + ")")
                self.ctl(names.safety_function(f, o), guard, assign((v, c.text) for v, c in o.safety_function))

        # Step 3 is written before step 2: the guards of the two exclude each other for one
        # factor, so the order means nothing to the model, but it is the order in which a
        # deployed policy table breaks ties between equally safe actions.  This way the
        # controller finishes one factor's resumption before it starts another's, and the
        # second factor resumes to the mode that the first, now inactive, no longer limits.
        self._resume_activities()
        self._resume_mode()

    def _resume_activities(self) -> None:
        self.w.comment("resumption, step 3: resume the activities (Eq. 2) and hand the turn on")
        grad_a = self.risk.activity_gradient
        for f in self.factors:
            if not any(o.event for o in f.resumptions):
                self.ctl(names.no_activity_switch(f, names.RESUMPTION), conj(names.CONTROLLER_OK, f"{f.phase}=res"), f"{PASS_TOKEN}&({f.phase}'=inact)")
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
                            names.CONTROLLER_OK, f"{f.phase}=res", _dp(f, names.RESUMPTION, o), f"!{names.detected(f)}", f"!({f.causal_factor})",
                            *rs_guard, self._tuple_guard(t),
                        )
                        self.ctl(names.activity_switch(f, o), guard, assign(upd) + "&" + PASS_TOKEN + f"&({f.phase}'=inact)")

    def _resume_mode(self) -> None:
        self.w.comment("resumption, step 2: switch to the most permissive safety mode the risk state allows (Eq. 2)")
        grad_m = self.risk.mode_gradient
        for f in self.factors:
            for rs in self._risk_states(f):
                present = [g for g, grp in rs if grp != ("inact",)]
                rs_guard = [phase_in(g, grp) for g, grp in rs]
                for o in f.resumptions:
                    for mode in self.risk.safety_modes:
                        own = o.target.safety_mode or mode
                        new = resumption_target(grad_m, own, self._constraints(present, "safety_mode"))
                        upd = ([(names.SAFETY_MODE, new)] if new != mode else []) + [(f.phase, "res")]
                        guard = conj(
                            names.CONTROLLER_OK, f"{f.phase}=mit", _dp(f, names.RESUMPTION, o), f"!{names.detected(f)}", f"!{f.causal_factor}",
                            *rs_guard, f"{names.SAFETY_MODE}={mode}", _sf_predicate(o),
                        )
                        self.ctl(names.mode_switch(f, o), guard, assign(upd))

    # --------------------------------------------------------- cycle end
    def end_of_cycle(self) -> None:
        """Not a controller action either: the shutdown is guarded by the cycle's end, not by a turn."""
        self.w.comment("end of the cycle: switch the controllable actors off (also after a mishap)")
        off = self.risk.shutdown_activity
        vars_ = [a.activity_variable for a in self.cell.controllable]
        all_off = " & ".join(f"{v}={off}" for v in vars_)
        self.w.command(names.SHUTDOWN, f"{names.CYCLE_OVER_FORMULA} & !({all_off})", assign((v, off) for v in vars_))
