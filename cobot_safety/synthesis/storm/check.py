"""Well-formedness and correctness of the design space (paper Table 3).

Well-formedness establishes that the model is worth verifying: the cycle can
finish, every factor can occur (and is not inevitable), nothing deadlocks
early, and no initial state is already final.  Correctness asks what a safety
engineer asks of the controller: it detects critical events in time, it
responds while the belief lasts, it handles each factor to the mitigated phase
and back to inactive, it lets the cycle finish afterwards, and mishaps are
unlikely, also in the long run.

Universally quantified properties (``AG(premise -> ...)``) are evaluated as the
worst value over all reachable states of the premise, so the report says how
far from the threshold the worst state is, and how many states violate it.
"""

from __future__ import annotations

import operator
from dataclasses import dataclass, field
from typing import Callable, Mapping, Sequence

import numpy as np

from cobot_safety.model import names
from cobot_safety.model.cell import Cell
from cobot_safety.synthesis.generation.design_space import describe, label
from cobot_safety.synthesis.generation.generator import Configuration, Setting
from cobot_safety.synthesis.storm.family import FamilyModel

_COMPARE: dict[str, Callable[[float, float], bool]] = {
    ">": operator.gt, ">=": operator.ge, "<": operator.lt, "<=": operator.le, "=": lambda a, b: abs(a - b) <= 1e-9,
}


@dataclass(frozen=True)
class Thresholds:
    """Probability bounds and step bounds of the correctness requirements."""

    detect_steps: int = 4
    p_handle: float = 0.9
    p_resume: float = 0.9
    p_mishap_free: float = 0.9
    p_longrun_mishap: float = 0.1


@dataclass(frozen=True)
class Requirement:
    id: str
    group: str  # "well-formedness" or "correctness"
    text: str
    paper: str  # the property in the paper's notation (Table 3)
    formula: str  # the PCTL query Storm evaluates
    compare: str
    threshold: float
    premise: str | None = None  # label of the states a universal property ranges over
    initial_label: str | None = None  # read this label at the initial state instead of asking Storm


@dataclass
class Result:
    requirement: Requirement
    value: float | None
    holds: bool
    premise_states: int | None = None
    violating_states: int | None = None

    def to_json(self) -> dict[str, object]:
        r = self.requirement
        data: dict[str, object] = {
            "id": r.id, "group": r.group, "text": r.text, "paper": r.paper, "property": r.formula,
            "premise": r.premise, "value": self.value, "compare": r.compare, "threshold": r.threshold, "holds": self.holds,
        }
        if r.premise is not None:
            data.update(premise_states=self.premise_states, violating_states=self.violating_states)
        return data


@dataclass
class Report:
    controller: dict[str, str] | None
    label: str
    results: list[Result] = field(default_factory=list)

    @property
    def passed(self) -> bool:
        return all(r.holds for r in self.results)

    def to_json(self) -> dict[str, object]:
        return {"controller": self.controller, "passed": self.passed, "requirements": [r.to_json() for r in self.results]}


def requirements(cell: Cell, setting: Setting, thresholds: Thresholds) -> tuple[list[Requirement], dict[str, str]]:
    """The requirements and the labels they need in the model."""
    mx, mn = ("max", "min") if setting == "mdp" else ("", "")
    labels: dict[str, str] = {}
    done, end = names.TASKS_DONE, names.CYCLE_OVER
    reqs = [
        Requirement("final_reachable", "well-formedness", "the production cycle can finish", "EF final",
                    f'P{mx}=? [F "{done}"]', ">", 0.0),
        Requirement("no_early_deadlock", "well-formedness", "no deadlock before the end of the cycle",
                    "not EF(deadlock & !final)", f'P{mx}=? [F ("deadlock" & !"{end}")]', "=", 0.0),
        Requirement("initial_not_final", "well-formedness", "no initial state is final", "forall s: !final | !init",
                    f'"{end}" at the initial state', "=", 0.0, initial_label=end),
    ]
    for f in cell.factors:
        n, p = f.name, f.phase
        ce, rce = names.detected(f), names.truth(f)
        # this check's own labels, each named once: {role}_{factor}
        lab = {role: f"{role}_{n}" for role in ("occ", "sees", "act", "mit", "inact", "handling", "mitigated", "detect", "respond")}
        labels[lab["occ"]] = f"{rce} | {ce}"
        labels[lab["sees"]] = ce
        labels[lab["act"]] = f"{p}=act"
        labels[lab["mit"]] = f"{p}=mit"
        labels[lab["inact"]] = f"{p}=inact"
        # premises of the handling requirements: after a mishap the cycle is over, nothing is owed
        labels[lab["handling"]] = f"{p}=act & !{names.MISHAP_FORMULA}"
        labels[lab["mitigated"]] = f"{p}=mit & !{names.MISHAP_FORMULA}"
        labels[lab["detect"]] = f"{names.CONTROLLER_TURN_FORMULA} & !{names.MISHAP_FORMULA} & {ce} & ({p}=inact | {p}=mit | {p}=res)"
        labels[lab["respond"]] = f"{names.CONTROLLER_TURN_FORMULA} & !{names.MISHAP_FORMULA} & {ce} & {rce} & ({p}=inact | {p}=mit | {p}=res)"
        reqs += [
            Requirement(f"{n}_can_occur", "well-formedness", f"{n} can occur during a cycle", f"EF({n} & !final)",
                        f'P{mx}=? [F ("{lab["occ"]}" & !"{end}")]', ">", 0.0),
            Requirement(f"{n}_not_inevitable", "well-formedness", f"{n} is not inevitable", f"not AF {n}",
                        f'P{mn}=? [F "{lab["occ"]}"]', "<", 1.0),
            Requirement(f"{n}_detected", "correctness", f"at its turn, the controller detects {n} within {thresholds.detect_steps} steps",
                        f"AG(zeta_{n} -> AF<={thresholds.detect_steps} {n})", f'P{mn}=? [F<={thresholds.detect_steps} "{lab["act"]}"]',
                        ">=", 1.0, premise=lab["detect"]),
            Requirement(f"{n}_responds", "correctness", f"the controller responds to the belief of {n} while it lasts",
                        f"AG(zeta_{n} & chi_{n} -> A(zeta_{n} U {n}))", f'P{mn}=? ["{lab["sees"]}" U "{lab["act"]}"]',
                        ">=", 1.0, premise=lab["respond"]),
            Requirement(f"{n}_mitigated", "correctness", f"once {n} is detected, it is mitigated",
                        f"AG({n} -> P>={thresholds.p_handle} [F mitigated])", f'P{mn}=? [F "{lab["mit"]}"]',
                        ">=", thresholds.p_handle, premise=lab["handling"]),
            Requirement(f"{n}_resumed", "correctness", f"once {n} is mitigated, the controller resumes",
                        f"AG(mitigated -> P>={thresholds.p_handle} [F inactive])", f'P{mn}=? [F "{lab["inact"]}"]',
                        ">=", thresholds.p_handle, premise=lab["mitigated"]),
            Requirement(f"{n}_finishes", "correctness", f"after {n} the cycle can still finish",
                        f"AG({n} -> P>={thresholds.p_resume} [F final])", f'P{mn}=? [F "{done}"]',
                        ">=", thresholds.p_resume, premise=lab["handling"]),
        ]
    reqs += [
        Requirement("mishap_free", "correctness", "mishap freedom is likely", f"P>{thresholds.p_mishap_free} [G !mishap]",
                    f'P{mn}=? [G !"{names.MISHAP}"]', ">", thresholds.p_mishap_free),
        Requirement("longrun_mishap", "correctness", "the long-run probability of a mishap is low",
                    f"S<{thresholds.p_longrun_mishap} [mishap]", f'LRA{mx}=? ["{names.MISHAP}"]', "<", thresholds.p_longrun_mishap),
    ]
    return reqs, labels


class Checker:
    def __init__(self, cell: Cell, setting: Setting, constants: Mapping[str, float | int] | None = None,
                 thresholds: Thresholds | None = None) -> None:
        self.cell, self.setting = cell, setting
        self.constants = dict(constants or {})
        self.thresholds = thresholds or Thresholds()

    def check(self, configurations: Sequence[Configuration]) -> list[Report]:
        reqs, labels = requirements(self.cell, self.setting, self.thresholds)
        family = FamilyModel(self.cell, self.setting, self.constants, configurations, extra_labels=labels)
        values = family.check({r.id: r.formula for r in reqs if r.initial_label is None})
        reports = []
        for config in configurations:
            report = Report(describe(self.cell, config), label(self.cell, config))
            part, s0 = family.part(config), family.initial(config)
            for r in reqs:
                if r.initial_label is not None:
                    value = float(family.label(r.initial_label)[s0])
                    report.results.append(Result(r, value, _COMPARE[r.compare](value, r.threshold)))
                elif r.premise is None:
                    value = float(values[r.id][s0])
                    report.results.append(Result(r, value, _COMPARE[r.compare](value, r.threshold)))
                else:
                    region = part & family.label(r.premise)
                    states = values[r.id][region]
                    if states.size == 0:
                        report.results.append(Result(r, None, True, 0, 0))
                        continue
                    ok = np.array([_COMPARE[r.compare](v, r.threshold) for v in states])
                    worst = float(states.min() if r.compare in (">", ">=") else states.max())
                    report.results.append(Result(r, worst, bool(ok.all()), int(states.size), int((~ok).sum())))
            reports.append(report)
        return reports


def render(reports: Sequence[Report], header: str) -> str:
    """The readable report."""
    lines = [header, ""]
    for report in reports:
        lines.append(f"configuration {report.label}: {'all requirements hold' if report.passed else 'VIOLATED'}")
        for group in ("well-formedness", "correctness"):
            lines.append(f"  {group}")
            for res in (r for r in report.results if r.requirement.group == group):
                req = res.requirement
                verdict = "pass" if res.holds else "FAIL"
                if res.value is None:
                    measured = "vacuous: no reachable state of the premise"
                else:
                    scope = "" if req.premise is None else f" (worst of {res.premise_states} states, {res.violating_states} violate)"
                    measured = f"{res.value:.6g} {req.compare} {req.threshold:g}{scope}"
                lines.append(f"    {verdict:4s}  {req.text}: {req.paper}")
                lines.append(f"          {req.formula}  ->  {measured}")
        lines.append("")
    passed = sum(r.passed for r in reports)
    lines.append(f"summary: {passed} of {len(reports)} configurations satisfy all requirements")
    return "\n".join(lines)
