"""Reading a turn-based risk model file into the types of :mod:`cobot_safety.model.risk`.

Every field is checked where it is read, so an error names the file, line
and field; references into the process model are checked in
:mod:`cobot_safety.model.cell`, once both files are read.
"""

from __future__ import annotations

from pathlib import Path

from cobot_safety.model.code import Code, origin_of, parse_code
from cobot_safety.model.extends import load_extending
from cobot_safety.model.names import REWARD_KINDS
from cobot_safety.model.risk import (
    ActionWeights,
    Activity,
    Detector,
    Escalation,
    Factor,
    Gradient,
    Interface,
    Mishap,
    Option,
    Rewards,
    RiskModel,
    Target,
    VariableMessages,
)
from cobot_safety.model.source import Src, resolve

FORMAT = "cobot-risk-model"


def _gradient(src: Src, values: tuple[str, ...], what: str) -> Gradient:
    """Complete a triangular gradient to a skew-symmetric one; every pair must be given once."""
    table: dict[tuple[str, str], float] = {(v, v): 0.0 for v in values}
    for row, cols in src.items():
        if row not in values:
            raise cols.fail(f"one of the {what} " + ", ".join(values), repr(row))
        for col, value in cols.mapping("a mapping of target: risk reduction").items():
            if col not in values:
                raise value.fail(f"one of the {what} " + ", ".join(values), repr(col))
            if col == row:
                raise value.fail("entries between different values (the diagonal is 0)", f"{row} -> {col}")
            if (row, col) in table:
                raise value.fail(f"each pair of {what} given once", f"{row} -> {col} given twice (or both ways)")
            table[(row, col)] = value.number()
            table[(col, row)] = -value.number()
    missing = [f"{a} -> {b}" for i, a in enumerate(values) for b in values[i + 1:] if (a, b) not in table]
    if missing:
        raise src.fail(f"an entry for every pair of {what}", "no entry for " + ", ".join(missing))
    return Gradient(values, table)


def _option(src: Src, activities: tuple[str, ...], modes: tuple[str, ...]) -> Option:
    src.only("name", "description", "event", "target", "safety_function", "rewards")
    target_src = src["target"].only("activity", "safety_mode")
    activity = target_src["activity"].name() if target_src.has("activity") else None
    mode = target_src["safety_mode"].name() if target_src.has("safety_mode") else None
    if activity is not None and activity not in activities:
        raise target_src["activity"].fail("one of the activities " + ", ".join(activities), repr(activity))
    if mode is not None and mode not in modes:
        raise target_src["safety_mode"].fail("one of the safety modes " + ", ".join(modes), repr(mode))
    if activity is None and mode is None:
        raise target_src.fail("a target activity, safety mode or both", "neither")
    sf = src.get("safety_function", {}).mapping("a mapping of variable: value")
    assignments = tuple((var, parse_code(value, "a value")) for var, value in sf.items())
    rewards: dict[str, Code] = {}
    for kind, value in src.get("rewards", {}).only(*REWARD_KINDS).items():
        rewards[kind] = parse_code(value, "a reward expression")
    if "nuisance" in rewards and not assignments and rewards["nuisance"].text not in ("0", "0.0"):
        raise src["rewards"]["nuisance"].fail(
            "a safety function for a nuisance reward (nuisance is earned when the safety function acts)",
            "no safety_function",
        )
    event = src["event"].name() if src.has("event") else None
    return Option(src["name"].name(), src.get("description", "").text(), event, Target(activity, mode), assignments, rewards, origin_of(src))


def _names_in(src: Src, allowed: set[str] | tuple[str, ...], what: str) -> tuple[str, ...]:
    result = tuple(src.names())
    for i, name in enumerate(result):
        if name not in allowed:
            raise src.seq()[i].fail(f"one of the {what} " + ", ".join(sorted(allowed)), repr(name))
    return result


def load_risk(path: Path) -> RiskModel:
    """Read and check a risk model file (references into the process are checked in :mod:`cell`).
    A model may extend another and give only what differs (the two-operator cell extends the
    case study's; :mod:`cobot_safety.model.extends` has the merge rules)."""
    doc = load_extending(path)
    doc.header(FORMAT, "name", "process", "activities", "safety_modes", "shutdown_activity", "predicates", "final",
               "mishap_escalation", "factors", "risk_gradient", "rewards", "interface")

    activities: list[Activity] = []
    for item in doc["activities"].seq("a list of activities"):
        item.only("name", "groups", "successors")
        activities.append(Activity(item["name"].name(), tuple(item.get("groups", []).names()), tuple(item.get("successors", []).names())))
    names = tuple(a.name for a in activities)
    if len(set(names)) != len(names):
        raise doc["activities"].fail("distinct activity names", ", ".join(names))
    for i, activity in enumerate(activities):
        for succ in activity.successors:
            if succ not in names:
                raise doc["activities"].seq()[i]["successors"].fail("activity names", repr(succ))
    groups = {g for a in activities for g in a.groups}
    modes = tuple(doc["safety_modes"].names())
    shutdown = doc.get("shutdown_activity", names[0] if names else "").text()
    if shutdown not in names:
        raise doc["shutdown_activity"].fail("one of the activities " + ", ".join(names), repr(shutdown))

    predicates = {name: parse_code(value, "a predicate") for name, value in doc["predicates"].items()}
    final = doc["final"].name()
    if final not in predicates:
        raise doc["final"].fail("the name of a predicate", repr(final))
    esc = doc["mishap_escalation"].only("turn", "guard")
    escalation = Escalation(esc["turn"].name(), parse_code(esc["guard"]))

    factor_srcs = doc["factors"].seq("a list of factors")
    factor_names = [f["name"].name() for f in factor_srcs]
    if len(set(factor_names)) != len(factor_names):
        raise doc["factors"].fail("distinct factor names", ", ".join(factor_names))
    factors: list[Factor] = []
    for src in factor_srcs:
        src.only(
            "name", "description", "relevant_in", "guard", "detector", "causal_factor", "requires_occ",
            "prevents", "mit_prevents_mit", "mitigations", "resumptions", "mishap",
        )
        name = src["name"].name()
        others = set(factor_names) - {name}
        det = src["detector"].only("name", "guard", "sensor")
        causal = src["causal_factor"].name()
        if causal not in predicates:
            raise src["causal_factor"].fail("the name of a predicate", repr(causal))
        mitigations = tuple(_option(o, names, modes) for o in src["mitigations"].seq("a list of mitigation options"))
        resumptions = tuple(_option(o, names, modes) for o in src["resumptions"].seq("a list of resumption options"))
        for kind, options in (("mitigations", mitigations), ("resumptions", resumptions)):
            if not options:
                raise src[kind].fail("at least one option", "none")
            if len({o.name for o in options}) != len(options):
                raise src[kind].fail("distinct option names", ", ".join(o.name for o in options))
        mis = src["mishap"].only("actions", "probability", "severity")
        probability = mis["probability"].number()
        if not 0 <= probability <= 1:
            raise mis["probability"].fail("a probability in [0, 1]")
        factors.append(Factor(
            name=name,
            description=src.get("description", "").text(),
            relevant_in=_names_in(src["relevant_in"], set(names) | groups, "activities or activity groups"),
            guard=parse_code(src["guard"], "a ground-truth guard"),
            detector=Detector(det["name"].name(), parse_code(det["guard"], "a detector guard"), det["sensor"].name()),
            causal_factor=causal,
            requires_occ=_names_in(src.get("requires_occ", []), others, "other factors"),
            prevents=_names_in(src.get("prevents", []), others, "other factors"),
            mit_prevents_mit=_names_in(src.get("mit_prevents_mit", []), others, "other factors"),
            mitigations=mitigations,
            resumptions=resumptions,
            mishap=Mishap(tuple(mis["actions"].names()), probability, mis["severity"].number()),
            origin=origin_of(src),
        ))

    grad = doc["risk_gradient"].only("activities", "safety_modes")
    activity_gradient = _gradient(grad["activities"], names, "activities")
    mode_gradient = _gradient(grad["safety_modes"], modes, "safety modes")

    rw = doc["rewards"].only("mode_factors", "levels", "actions", "risk_scaling", "controller_step")
    keys = set(factor_names) | {"prod"}
    mode_factors: dict[str, dict[str, float]] = {}
    for mode, row in rw["mode_factors"].items():
        if mode not in modes:
            raise row.fail("one of the safety modes " + ", ".join(modes), repr(mode))
        row.only(*sorted(keys))
        mode_factors[mode] = {k: v.number() for k, v in row.items()}
        missing = keys - set(mode_factors[mode])
        if missing:
            raise row.fail("a factor for " + ", ".join(sorted(keys)), "none for " + ", ".join(sorted(missing)))
    if set(mode_factors) != set(modes):
        raise rw["mode_factors"].fail("a row for every safety mode", "none for " + ", ".join(m for m in modes if m not in mode_factors))
    levels = {k: v.number() for k, v in rw["levels"].items()}
    actions: dict[str, ActionWeights] = {}
    for action, item in rw["actions"].items():
        item.only("prod", "prod_guard", "risk")
        level = item["prod"].name()
        if level not in levels:
            raise item["prod"].fail("one of the levels " + ", ".join(levels), repr(level))
        risk = {k: v.number() for k, v in item.get("risk", {}).only(*factor_names).items()}
        guard = parse_code(item["prod_guard"], "a guard") if item.has("prod_guard") else None
        actions[action] = ActionWeights(level, guard, risk, origin_of(item))
    scaling_src = rw["risk_scaling"].only(*factor_names)
    scaling = {k: v.number() for k, v in scaling_src.items()}
    if set(scaling) != set(factor_names):
        raise scaling_src.fail("a scaling for every factor", "none for " + ", ".join(f for f in factor_names if f not in scaling))
    rewards = Rewards(mode_factors, levels, actions, scaling, rw.get("controller_step", 1).number(), origin_of(rw))

    itf = doc["interface"].only("monitored", "controlled", "sensor_predicates", "channels")
    channels: dict[str, VariableMessages] = {}
    for var, item in itf.get("channels", {}).items():
        item.only("channel", "message", "command_channel", "command_message", "select")
        select = tuple((k, v.name()) for k, v in item["select"].items()) if item.has("select") else ()
        channels[var] = VariableMessages(
            item["channel"].name(), item["message"].name(),
            item["command_channel"].name() if item.has("command_channel") else None,
            item["command_message"].name() if item.has("command_message") else None,
            select, origin_of(item),
        )
    sensor_predicates = {name: parse_code(value, "a sensor predicate") for name, value in itf["sensor_predicates"].items()}
    for name, code in sensor_predicates.items():
        if name not in predicates:
            raise code.origin.error("the name of a predicate (a causal factor)", repr(name))
    missing_sp = sorted({f.causal_factor for f in factors} - set(sensor_predicates))
    if missing_sp:
        raise itf["sensor_predicates"].fail("a sensor predicate for every causal factor", "none for " + ", ".join(missing_sp))
    interface = Interface(tuple(itf["monitored"].names()), tuple(itf["controlled"].names()), sensor_predicates, channels, origin_of(itf))

    process_src = doc["process"]
    return RiskModel(
        name=doc["name"].name(),
        file=str(path),
        process_file=resolve(process_src, process_src.text()),
        activities=tuple(activities),
        safety_modes=modes,
        predicates=predicates,
        final=final,
        mishap_escalation=escalation,
        factors=tuple(factors),
        activity_gradient=activity_gradient,
        mode_gradient=mode_gradient,
        rewards=rewards,
        interface=interface,
        shutdown_activity=shutdown,
    )

