"""The reward sections of the generated model (paper Sec. 4.6 and Formula 6).

Process actions earn productivity and, while a factor is present, risk;
options earn disruption and effort on their mode and activity switches,
nuisance on their safety-function step, and controller up-time on every
step.  Every action a reward item names comes from :mod:`cobot_safety.model.names`,
as the commands do; an item for an action the model has no command for is
an error (:meth:`Writer.reward`), so a reward cannot be lost quietly.  The
load-time checks of the cell make that error unreachable from a model file.
"""

from __future__ import annotations

from typing import Iterator

from cobot_safety.model import names
from cobot_safety.model.cell import Cell
from cobot_safety.model.risk import Factor, Option
from cobot_safety.synthesis.generation.writer import Writer, conj, fmt


def has_function_step(f: Factor, o: Option, resumption: bool) -> bool:
    """Mitigations always have a safety-function step; a resumption has one if it switches a
    safety function off that some mitigation of the factor switches on."""
    return not resumption or bool(o.safety_function and any(m.safety_function for m in f.mitigations))


def write_rewards(w: Writer, cell: Cell) -> None:
    """All reward structures, after the module (they refer to its actions)."""
    _risk_and_productivity(w, cell)
    _option_rewards(w, cell, names.DISRUPTION, "disruption of the process by an option")
    _controller_time(w, cell)
    _option_rewards(w, cell, names.EFFORT, "wear and tear, energy and maintenance effort of an option")
    _nuisance(w, cell)


def _section(w: Writer, name: str) -> None:
    w.line(f'rewards "{name}"')


def _end(w: Writer) -> None:
    w.line("endrewards")
    w.line()


def _present(f: Factor) -> str:
    return f"({names.truth(f)} | {names.detected(f)})"


def _risk_and_productivity(w: Writer, cell: Cell) -> None:
    rw = cell.risk.rewards
    modes = cell.risk.safety_modes
    for f in cell.factors:
        w.comment(f"risk of a {f.name} mishap when an action is performed while {f.name} is present")
        _section(w, names.risk(f.name))
        for action, weights in rw.actions.items():
            exposure = weights.risk.get(f.name, 0)
            if exposure == 0:
                continue
            for mode in modes:
                factor = rw.mode_factors[mode][f.name]
                if factor == 0:
                    continue
                guard = f"!{names.CYCLE_OVER_FORMULA} & {_present(f)} & {names.SAFETY_MODE}={mode}"
                w.reward(action, guard, f"{fmt(factor)} * {fmt(exposure)} * {fmt(f.mishap.severity)}")
        _end(w)
    w.comment("productivity of the process actions in the current safety mode")
    _section(w, names.PROD)
    for action, weights in rw.actions.items():
        if rw.levels[weights.prod] == 0:
            continue
        for mode in modes:
            guard = conj(f"!{names.CYCLE_OVER_FORMULA}", f"{weights.prod_guard.text}" if weights.prod_guard else "", f"{names.SAFETY_MODE}={mode}")
            w.reward(action, guard, f"{fmt(rw.mode_factors[mode]['prod'])} * {weights.prod}")
    _end(w)
    w.comment("expected severity of mishaps")
    _section(w, names.RISK_SEVERITY)
    for f in cell.factors:
        for action in f.mishap.actions:
            w.reward(action, f"{f.phase}!=mis & ({names.detected(f)} | {names.truth(f)})", fmt(f.mishap.severity))
    _end(w)


def _options(cell: Cell) -> Iterator[tuple[Factor, Option, bool]]:
    for f in cell.factors:
        for resumption, options in ((False, f.mitigations), (True, f.resumptions)):
            for o in options:
                yield f, o, resumption


def _option_rewards(w: Writer, cell: Cell, kind: str, title: str) -> None:
    """An option's reward of ``kind``, split over the switches it has (a mitigation of a factor
    that is relevant in no activity tuple has no activity switch)."""
    w.comment(title)
    _section(w, kind)
    for f, o, _ in _options(cell):
        if kind not in o.rewards:
            continue
        actions = w.written(names.option_actions(f, o))
        for action in actions:
            w.reward(action, names.reward_guard(f), f"({o.rewards[kind].text}) / {len(actions)}")
    _end(w)


def _nuisance(w: Writer, cell: Cell) -> None:
    w.comment("nuisance to the operator, earned when an option's safety function acts")
    _section(w, names.NUISANCE)
    for f, o, resumption in _options(cell):
        if names.NUISANCE in o.rewards and has_function_step(f, o, resumption):
            w.reward(names.safety_function(f, o), names.reward_guard(f), f"({o.rewards[names.NUISANCE].text}) / 1")
    _end(w)


def _controller_time(w: Writer, cell: Cell) -> None:
    """One step per controller action of each option.  A factor relevant in no activity tuple has
    no detection step, hence :meth:`Writer.written`."""
    w.comment("up-time of the controller: one step per controller action of each option")
    _section(w, names.CONTROLLER_TIME)
    step = fmt(cell.risk.rewards.controller_step)
    for f, o, resumption in _options(cell):
        actions = [names.detection(f), names.mitigated(f), *names.option_actions(f, o)]
        if has_function_step(f, o, resumption):
            actions.append(names.safety_function(f, o))
        for action in w.written(actions):
            w.reward(action, "true", step)
    _end(w)
