"""A stress family beyond the paper: the case study's cell with more maintenance workers.

Member ``n`` of the family is the work cell of ``config/workcell`` plus ``n``
maintenance workers.  Each one enters the cell, may approach the weld spot,
and leaves, exactly as the operator's maintenance task does, with its own
location, intent and task flag, in a turn of its own.  The factors see every
person: a factor that asks where the operator is (``hloc=...``) holds when
anyone is there, so HS and HC guard all of them with the one range finder
and the one cell notification.  The operator's workbench task stays the
operator's.  The state space grows by roughly one order of magnitude per
worker, which is what the family is for: sizes the sparse engine handles,
and sizes where it stops fitting.

The member is written as a risk model and a process model in the project's
own format, so the generator, the checks and Storm read it like any other
cell.
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import yaml

from cobot_safety.config.folder import RISK_MODEL
from cobot_safety.model import expr
from cobot_safety.model.source import read_plain

PERSON = "hloc"  # the operator's location in the process model
WORKER_VARIABLES = ("hloc", "dntFlg", "mntDone", "hact")  # what each worker has of its own
MAINTENANCE = ("hi_mayEnterCell", "h_enterCell", "hi_mayApproachWeldSpot", "h_approachWeldSpot",
               "hi_mayExitPlant", "h_exitPlant", "hi_mayApproachOrExit")
OPERATOR_ACTOR = "humanOp"


def worker_name(name: str, k: int) -> str:
    """The name of the operator's ``name`` (variable or action) for worker ``k``."""
    return f"{name}_w{k}"


def _rename(text: str, mapping: dict[str, str]) -> str:
    return expr.render(_map(expr.parse(text), lambda n: expr.Name(mapping.get(n.name, n.name))))


def _anyone(text: str, workers: int) -> str:
    """``hloc=v`` becomes "the operator or any worker at v" (also for !=, as "not all away")."""
    def person(node: expr.Expr) -> expr.Expr:
        if isinstance(node, expr.Binary) and node.op in ("=", "!=") and PERSON in (_name(node.left), _name(node.right)):
            copies = [node] + [_map(node, lambda n, k=k: expr.Name(worker_name(n.name, k) if n.name == PERSON else n.name))
                               for k in range(1, workers + 1)]
            out = copies[0]
            for c in copies[1:]:
                out = expr.Binary("|" if node.op == "=" else "&", out, c)
            return out
        return node
    return expr.render(_walk(expr.parse(text), person))


def _name(node: expr.Expr) -> str | None:
    return node.name if isinstance(node, expr.Name) else None


def _map(node: expr.Expr, rename: Any) -> expr.Expr:
    """A copy of ``node`` with every name replaced by ``rename(name)``."""
    return _walk(node, lambda n: rename(n) if isinstance(n, expr.Name) else n)


def _walk(node: expr.Expr, visit: Any) -> expr.Expr:
    """Rebuild ``node`` bottom-up, letting ``visit`` replace each rebuilt node."""
    if isinstance(node, expr.Unary):
        node = expr.Unary(node.op, _walk(node.arg, visit))
    elif isinstance(node, expr.Binary):
        node = expr.Binary(node.op, _walk(node.left, visit), _walk(node.right, visit))
    elif isinstance(node, expr.Ite):
        node = expr.Ite(_walk(node.cond, visit), _walk(node.then, visit), _walk(node.other, visit))
    elif isinstance(node, expr.Call):
        node = expr.Call(node.func, tuple(_walk(a, visit) for a in node.args))
    return visit(node)


def _worker_commands(commands: list[dict[str, Any]], k: int) -> list[dict[str, Any]]:
    mapping = {v: worker_name(v, k) for v in WORKER_VARIABLES}
    mapping.update({a: worker_name(a, k) for a in MAINTENANCE})
    out = []
    for command in commands:
        if command["action"] not in MAINTENANCE:
            continue
        c = copy.deepcopy(command)
        c["action"] = mapping[c["action"]]
        c["turn"] = worker_name("op", k)
        c["guard"] = _rename(c["guard"], mapping)
        for branch in c.get("branches", []) or [c]:
            if "prob" in branch:
                branch["prob"] = _rename(str(branch["prob"]), mapping)
            branch["do"] = {mapping.get(var, var): value for var, value in (branch.get("do") or {}).items()}
        c.pop("doc", None)
        out.append(c)
    idle = " & ".join(f"!({c['guard']})" for c in out)
    out.insert(0, {"action": worker_name("h_idle", k), "turn": worker_name("op", k), "guard": idle, "do": {}})
    return out


def member(risk_model: Path, workers: int, out: Path) -> Path:
    """Write family member ``workers`` (the case study plus that many maintenance workers) into ``out``."""
    if workers < 0:
        raise ValueError(f"expected a number of maintenance workers >= 0, found {workers}")
    risk = read_plain(risk_model)
    process = read_plain(risk_model.parent / risk["process"])
    out.mkdir(parents=True, exist_ok=True)
    original = list(process["commands"])
    for k in range(1, workers + 1):
        process["domains"].append(worker_name("op", k))
        for var in ("hloc", "dntFlg", "mntDone"):
            process["variables"][worker_name(var, k)] = dict(process["variables"][var])
        process["actors"][worker_name(OPERATOR_ACTOR, k)] = {
            "domain": worker_name("op", k), "activity_variable": worker_name("hact", k), "initial_activity": "idle"}
        process["commands"].extend(_worker_commands(original, k))
    process["name"] = f"{process['name']}_workers{workers}"
    risk["process"] = "process.yaml"
    risk["name"] = f"{risk['name']}_workers{workers}"
    risk["predicates"] = {n: _anyone(t, workers) for n, t in risk["predicates"].items()}
    for factor in risk["factors"]:
        factor["guard"] = _anyone(factor["guard"], workers)
        for option in (*factor.get("mitigations", []), *factor.get("resumptions", [])):
            if "guard" in option:
                option["guard"] = _anyone(option["guard"], workers)
        mishap = factor.get("mishap")
        if mishap:
            mishap["actions"] = [*mishap["actions"],
                                 *(worker_name(a, k) for k in range(1, workers + 1) for a in mishap["actions"] if a in MAINTENANCE)]
    actions = risk["rewards"]["actions"]
    for k in range(1, workers + 1):
        for a in (*MAINTENANCE, "h_idle"):
            if a in actions:
                entry = copy.deepcopy(actions[a])
                if "prod_guard" in entry:
                    entry["prod_guard"] = _rename(entry["prod_guard"], {v: worker_name(v, k) for v in WORKER_VARIABLES})
                actions[worker_name(a, k)] = entry
    (out / "process.yaml").write_text(yaml.safe_dump(process, sort_keys=False))
    path = out / RISK_MODEL
    path.write_text(yaml.safe_dump(risk, sort_keys=False))
    return path


def generate(risk_model: Path, workers: int, out: Path, controller: Path | None = None) -> Path:
    """Member ``workers`` as files in ``out``, and its MDP under the controller configuration of a
    policy table (default: the shipped controller) as ``out/model.pm``."""
    import json

    from cobot_safety.config.folder import ConfigFolder
    from cobot_safety.model.cell import load_cell
    from cobot_safety.synthesis.generation.design_space import parse_controller
    from cobot_safety.synthesis.generation.generator import Generator

    cell = load_cell(member(risk_model, workers, out))
    table = json.loads((controller or ConfigFolder.installed().default_controller).read_text())
    config = parse_controller(cell, ",".join(f"{k}={v}" for k, v in table["configuration"].items()))
    path = out / "model.pm"
    path.write_text(Generator(cell).generate("mdp", {}, configuration=config).text)
    return path
