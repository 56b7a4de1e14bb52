"""Loading a risk model in the multi-event-concurrent format and the process it names.

The checks that need the whole model (names in expressions, actions, clashes
of generated names) are in :mod:`cobot_safety.model.concurrent.checks`; the
loader runs them last, so that every model it returns has passed them.
"""

from __future__ import annotations

from pathlib import Path

from cobot_safety.model.code import origin_of, parse_code
from cobot_safety.model.concurrent.checks import (
    check_action_names_distinct,
    check_actions,
    check_names,
)
from cobot_safety.model.concurrent.process import load_concurrent_process, value_code, variable
from cobot_safety.model.concurrent.types import (
    ACTOR_KINDS,
    ActionWeights,
    Actor,
    ConcurrentRiskModel,
    Detector,
    Escalation,
    Factor,
    Option,
    Ranked,
)
from cobot_safety.model.dependencies import RiskState, parse_dependencies, parse_risk_states
from cobot_safety.model.extends import load_extending, named_items
from cobot_safety.model.names import REWARD_KINDS, SAFETY_MODE, activity_variable
from cobot_safety.model.source import Src, resolve

FORMAT = "cobot-concurrent-risk-model"


def _ranked(src: Src, what: str, with_graph: bool) -> tuple[Ranked, ...]:
    out = []
    for item in src.seq(f"a list of {what}"):
        item.only("name", "rank", *(("groups", "successors") if with_graph else ()))
        groups = tuple(item.get("groups", []).names()) if with_graph else ()
        successors = tuple(item.get("successors", []).names()) if with_graph else ()
        out.append(Ranked(item["name"].name(), item["rank"].number(), groups, successors))
    names = [r.name for r in out]
    if len(set(names)) != len(names) or not names:
        raise src.fail(f"distinct {what}", ", ".join(names) or "none")
    return tuple(out)


def _option(name: str, src: Src, activities: set[str], modes: set[str]) -> Option:
    src.only("description", "event", "guard", "update", "target", *REWARD_KINDS)
    target = src.get("target", {}).only("activity", "safety_mode")
    activity = target["activity"].name() if target.has("activity") else None
    mode = target["safety_mode"].name() if target.has("safety_mode") else None
    if activity is not None and activity not in activities:
        raise target["activity"].fail("one of the activities " + ", ".join(sorted(activities)), repr(activity))
    if mode is not None and mode not in modes:
        raise target["safety_mode"].fail("one of the safety modes " + ", ".join(sorted(modes)), repr(mode))
    update = tuple((var, value_code(v, "a new value")) for var, v in src.get("update", {}).mapping("a mapping of variable: value").items())
    return Option(
        name, src.get("description", "").text(), src["event"].name() if src.has("event") else None,
        parse_code(src["guard"], "a guard") if src.has("guard") else None, update, activity, mode,
        {k: src[k].number() for k in REWARD_KINDS if src.has(k)}, origin_of(src),
    )


def _option_list(src: Src, options: dict[str, Option], kind: str) -> tuple[Option, ...]:
    names = src.get(kind, []).seq(f"a list of option names ({kind})")
    for item in names:
        if item.name() not in options:
            raise item.fail("the name of an option in options: " + ", ".join(sorted(options)), repr(item.value))
    return tuple(options[item.name()] for item in names)


def _factor(src: Src, names: tuple[str, ...], detectors: dict[str, Detector], options: dict[str, Option],
            places: set[str], accidents: set[str]) -> Factor:
    src.only("name", "description", "relevant_in", "guard", "detector", "mitigations", "resumptions", "alleviations",
             "escalation", "severity", "mishap", "requires", "requires_n_of", "prevents", "prevents_mit", "mit_prevents_mit",
             "excludes", "resumption_risk_states")
    name = src["name"].name()
    others = tuple(n for n in names if n != name)
    detector = None
    if src.has("detector"):
        if src["detector"].name() not in detectors:
            raise src["detector"].fail("the name of a detector in detectors: " + ", ".join(sorted(detectors)), repr(src["detector"].value))
        detector = detectors[src["detector"].name()]
    for item in src["relevant_in"].seq("a list of activities or activity groups"):
        if item.name() not in places:
            raise item.fail("an activity or activity group: " + ", ".join(sorted(places)), repr(item.value))
    escalation = None
    if src.has("escalation"):
        esc = src["escalation"].only("actions", "probability")
        probability = esc["probability"].number()
        if not 0 <= probability <= 1:
            raise esc["probability"].fail("a probability in [0, 1]")
        escalation = Escalation(tuple(esc["actions"].names()), probability)
    mishap = src["mishap"].flag() if src.has("mishap") else False
    resumptions = _option_list(src, options, "resumptions")
    states: tuple[RiskState, ...] = ()
    if src.has("resumption_risk_states"):
        if mishap or not resumptions:
            raise src["resumption_risk_states"].fail("no risk states for an accident or a factor without resumptions",
                                                     "a list")
        states = parse_risk_states(src["resumption_risk_states"], others, accidents)
    elif resumptions and not mishap:
        raise src.fail("resumption_risk_states (the set R(F) the resumptions are generated for)", "none")
    return Factor(
        name, src.get("description", "").text(), tuple(src["relevant_in"].names()),
        parse_code(src["guard"], "a ground-truth guard"), detector, _option_list(src, options, "mitigations"),
        resumptions, _option_list(src, options, "alleviations"), escalation, src["severity"].number(), mishap,
        parse_dependencies(src, set(others)), states, origin_of(src),
    )


def load_concurrent_risk(path: Path) -> ConcurrentRiskModel:
    """Read and check a risk model in the concurrent format, and the process it names."""
    doc = load_extending(path)
    doc.header(FORMAT, "name", "description", "process", "start", "activities", "safety_modes", "predicates", "final", "actors", "controller_variables", "reward_constants", "actions", "detectors", "options", "factors")
    activities = _ranked(doc["activities"], "activities", with_graph=True)
    act_names = {a.name for a in activities}
    for a, item in zip(activities, doc["activities"].seq(), strict=True):
        for succ in a.successors:
            if succ not in act_names:
                raise item["successors"].fail("activity names: " + ", ".join(sorted(act_names)), repr(succ))
    modes = _ranked(doc["safety_modes"], "safety modes", with_graph=False)
    mode_names = {m.name for m in modes}
    start = doc["start"].name()
    if start not in act_names:
        raise doc["start"].fail("one of the activities " + ", ".join(sorted(act_names)), repr(start))
    predicates = {n: value_code(c, "a predicate") for n, c in doc["predicates"].items()}
    final = doc["final"].name()
    if final not in predicates:
        raise doc["final"].fail("the name of a predicate", repr(final))

    actors = []
    for item in doc["actors"].seq("a list of actors"):
        item.only("module", "kind", "activities")
        kind = item["kind"].name()
        if kind not in ACTOR_KINDS:
            raise item["kind"].fail("one of " + ", ".join(ACTOR_KINDS), repr(kind))
        acts = tuple(item.get("activities", []).names())
        for a in acts:
            if a not in act_names:
                raise item["activities"].fail("activity names: " + ", ".join(sorted(act_names)), repr(a))
        actors.append(Actor(item["module"].name(), kind, acts))

    process_src = doc["process"]
    generated = {activity_variable(a.module) for a in actors} | {SAFETY_MODE} | set(doc["controller_variables"].value)
    process = load_concurrent_process(resolve(process_src, process_src.text()), extra_variables=generated)
    modules = {m.name for m in process.modules}
    for actor, item in zip(actors, doc["actors"].seq(), strict=True):
        if actor.module not in modules:
            raise item["module"].fail("a module of the process: " + ", ".join(sorted(modules)), repr(actor.module))
    controller_variables = tuple(variable(spec, var, process.enums) for var, spec in doc["controller_variables"].items())
    constants = {n: v.number() for n, v in doc["reward_constants"].items()}

    detectors = {n: Detector(n, value_code(d.only("guard", "description")["guard"], "a detector guard"),
                             d.get("description", "").text()) for n, d in doc.get("detectors", {}).items()}
    options = {n: _option(n, o, act_names, mode_names) for n, o in doc.get("options", {}).items()}
    factor_srcs = named_items(doc["factors"], "a list of factors")
    names = tuple(sorted(f["name"].name() for f in factor_srcs))
    if len(set(names)) != len(names):
        raise doc["factors"].fail("distinct factor names", ", ".join(names))
    accidents = {f["name"].name() for f in factor_srcs if f.has("mishap") and f["mishap"].flag()}
    places = act_names | {g for a in activities for g in a.groups}
    factors = sorted((_factor(f, names, detectors, options, places, accidents) for f in factor_srcs), key=lambda f: f.name)

    actions = {}
    for action, item in doc["actions"].items():
        item.only("guard", "prod", "plant_time", "risk")
        risk = {}
        for factor, value in item.get("risk", {}).items():
            if factor not in names:
                raise value.fail("the name of a factor of the model: " + ", ".join(names), repr(factor))
            risk[factor] = value_code(value, "a risk weight")
        guard = value_code(item["guard"], "a guard") if item.has("guard") else None
        actions[action] = ActionWeights(guard, value_code(item["prod"]), value_code(item["plant_time"]), risk)
    model = ConcurrentRiskModel(
        doc["name"].text(), str(path), process, start, activities, modes, predicates,
        final, tuple(actors), controller_variables, constants, actions, tuple(factors),
    )
    check_names(model)
    escalations = {a.value: a for f in factor_srcs if f.has("escalation") and f["escalation"].has("actions")
                   for a in f["escalation"]["actions"].seq()}
    check_actions(model, escalations, dict(doc["actions"].items()))
    check_action_names_distinct(model)
    return model
