"""Runtime properties (config/properties/runtime.yaml): named MTL formulas over named signals.

A file has parameters (numbers that formulas use as ``{name}``), optional
signals of its own (PRISM expressions over the trace's variables) and the
properties: a name, the factor it belongs to, a description, its severity and the
formula in the syntax of metric-temporal-logic (``G``, ``F``, ``U``, intervals
``[a,b]``, ``~``, ``&``, ``|``, ``->``, parentheses around binary operators).
A property is ``required`` (its FAIL fails the bag) unless its ``severity`` says
``incident``: then its FAIL is reported and counted, and the bag's verdict does
not change (an active touch within the mode's limits, ISO/TS 15066).
Every mistake is reported with the file, the line, the property and what
mtl or the expression parser said.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import Enum
from pathlib import Path
from typing import Any

from cobot_safety.model import expr as ex
from cobot_safety.model.source import Src, load_yaml

FORMAT = "cobot-runtime-properties"
PARAMETER = re.compile(r"\{([A-Za-z_][A-Za-z0-9_]*)\}")
SIGNAL_NAME = re.compile(r"[a-z_][a-z0-9_]*")  # what mtl's grammar reads as an atomic proposition


class Severity(str, Enum):
    """What a property's FAIL means for the bag's verdict."""

    REQUIRED = "required"  # the bag fails
    INCIDENT = "incident"  # reported and counted; the bag's verdict stays (a campaign's fail_on may fail the test)


@dataclass(frozen=True)
class Property:
    name: str
    factor: str | None
    description: str
    text: str  # the formula with the parameters filled in
    formula: Any  # the mtl AST
    line: int | None
    severity: Severity = Severity.REQUIRED


@dataclass(frozen=True)
class PropertyFile:
    file: str
    parameters: dict[str, float]
    signals: dict[str, ex.Expr]
    properties: tuple[Property, ...]

    @property
    def alive_within(self) -> float:
        return self.parameters.get("alive_within", 0.5)


def _fill(src: Src, text: str, parameters: dict[str, float], name: str) -> str:
    def value(m: re.Match[str]) -> str:
        if m.group(1) not in parameters:
            raise src.fail(f"parameters of this file ({', '.join(parameters) or 'none'}) in {name}", f"{{{m.group(1)}}}")
        return f"{parameters[m.group(1)]:g}"

    return PARAMETER.sub(value, text)


def load_properties(path: Path, known_signals: set[str], names: set[str]) -> PropertyFile:
    """Load and check a properties file; ``known_signals`` are the built-in signal names, ``names``
    what the file's own signals may read (the trace's variables, the model's constants and predicates)."""
    import mtl

    doc = load_yaml(path)
    doc.header(FORMAT, "parameters", "signals", "properties")
    parameters = {k: v.number() for k, v in doc["parameters"].items()} if doc.has("parameters") else {}
    signals: dict[str, ex.Expr] = {}
    if doc.has("signals"):
        for name, item in doc["signals"].items():
            if not SIGNAL_NAME.fullmatch(name):
                raise item.fail("a signal name of lower-case letters, digits and '_' (mtl's atomic propositions)",
                                repr(name))
            if name in known_signals:
                raise item.fail("a signal name that is not built in", repr(name))
            text = item.text("a PRISM expression")
            try:
                signals[name] = ex.parse(text)
            except ex.ExprError as err:
                raise item.fail("a PRISM expression", f"{text!r}, with an error at column {err.column}: {err.message}") from None
            unknown = sorted(ex.names(signals[name]) - names)
            if unknown:
                raise item.fail(f"an expression over the trace's variables ({', '.join(sorted(names))})",
                                "unknown name " + ", ".join(unknown))
    names = known_signals | set(signals)
    props: list[Property] = []
    seen: set[str] = set()
    for item in doc["properties"].seq("a list of properties"):
        item.only("name", "factor", "description", "severity", "formula")
        name = item["name"].name()
        if name in seen:
            raise item["name"].fail("a property name of its own", repr(name))
        seen.add(name)
        source = item["formula"]
        text = _fill(source, source.text("an mtl formula"), parameters, name)
        try:
            formula = mtl.parse(text)
        except Exception as err:  # noqa: BLE001 - the parser's errors have no common base
            said = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
            raise source.fail(f"an mtl formula in {name}", f"{text!r}; mtl says: {said}") from None
        from cobot_safety.verify.signals import atoms

        unknown = sorted(atoms(formula) - names)
        if unknown:
            raise source.fail(f"signals of the trace or of this file in {name}", "unknown signal " + ", ".join(unknown))
        factor = item["factor"].name() if item.has("factor") else None
        description = item["description"].text() if item.has("description") else ""
        severity = Severity.REQUIRED
        if item.has("severity"):
            value = item["severity"].text("a severity")
            if value not in {s.value for s in Severity}:
                raise item["severity"].fail(f"a severity of {name}: one of {', '.join(s.value for s in Severity)}",
                                            repr(value))
            severity = Severity(value)
        props.append(Property(name, factor, description, text, formula, source.line, severity))
    if not props:
        raise doc["properties"].fail("at least one property", "none")
    return PropertyFile(str(path), parameters, signals, tuple(props))
