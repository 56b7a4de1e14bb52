"""PRISM-language expressions: parse, inspect and evaluate.

Guards, probabilities and rewards in the project's model files are written in
the expression syntax of the PRISM language, because that is what the
generated model contains and what engineers who know PRISM or Storm read.  We
parse them ourselves so that a typo is reported against the model file that
contains it (not against a generated line the user never wrote), so that the
generator can ask which names an expression uses, and so that the run-time
controller can evaluate sensor predicates without a model checker.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Callable, Mapping, Union

Value = Union[bool, int, float]


class ExprError(ValueError):
    """A malformed expression; ``column`` is 1-based within the expression."""

    def __init__(self, message: str, column: int) -> None:
        super().__init__(message)
        self.message = message
        self.column = column


@dataclass(frozen=True)
class Num:
    value: int | float


@dataclass(frozen=True)
class Bool:
    value: bool


@dataclass(frozen=True)
class Name:
    name: str


@dataclass(frozen=True)
class Unary:
    op: str  # "!" or "-"
    arg: "Expr"


@dataclass(frozen=True)
class Binary:
    op: str
    left: "Expr"
    right: "Expr"


@dataclass(frozen=True)
class Ite:
    cond: "Expr"
    then: "Expr"
    other: "Expr"


@dataclass(frozen=True)
class Call:
    func: str
    args: tuple["Expr", ...]


Expr = Union[Num, Bool, Name, Unary, Binary, Ite, Call]

FUNCTIONS = {"min", "max", "floor", "ceil", "pow", "mod", "log", "round"}
_TOKEN = re.compile(
    r"\s*(?:(?P<num>\d+\.\d*(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?|\d+(?:[eE][-+]?\d+)?)"
    r"|(?P<name>[A-Za-z_][A-Za-z_0-9]*)"
    r"|(?P<op><=>|=>|<=|>=|!=|[-+*/!&|=<>?:(),]))"
)
# Binary operators by increasing precedence, as in the PRISM manual.
_LEVELS: list[tuple[str, ...]] = [("<=>",), ("=>",), ("|",), ("&",), ("=", "!="), ("<", "<=", ">", ">="), ("+", "-"), ("*", "/")]


def _tokenize(text: str) -> list[tuple[str, str, int]]:
    tokens: list[tuple[str, str, int]] = []
    pos = 0
    while pos < len(text):
        if text[pos:].strip() == "":
            break
        match = _TOKEN.match(text, pos)
        if not match or match.end() == pos:
            col = pos + len(text[pos:]) - len(text[pos:].lstrip()) + 1
            raise ExprError(f"unexpected character {text[col - 1]!r}", col)
        kind = match.lastgroup or ""
        value = match.group(kind)
        tokens.append((kind, value, match.start(kind) + 1))
        pos = match.end()
    tokens.append(("end", "", len(text) + 1))
    return tokens


class _Parser:
    def __init__(self, text: str) -> None:
        self.tokens = _tokenize(text)
        self.i = 0

    def peek(self) -> tuple[str, str, int]:
        return self.tokens[self.i]

    def take(self) -> tuple[str, str, int]:
        tok = self.tokens[self.i]
        self.i += 1
        return tok

    def expect(self, value: str) -> None:
        kind, got, col = self.take()
        if got != value:
            found = "the end" if kind == "end" else repr(got)
            raise ExprError(f"expected {value!r}, found {found}", col)

    def parse(self) -> Expr:
        expr = self.ite()
        kind, got, col = self.peek()
        if kind != "end":
            raise ExprError(f"unexpected {got!r} after a complete expression", col)
        return expr

    def ite(self) -> Expr:
        cond = self.binary(0)
        if self.peek()[1] == "?":
            self.take()
            then = self.ite()
            self.expect(":")
            other = self.ite()
            return Ite(cond, then, other)
        return cond

    def binary(self, level: int) -> Expr:
        if level == len(_LEVELS):
            return self.unary()
        left = self.binary(level + 1)
        while self.peek()[0] == "op" and self.peek()[1] in _LEVELS[level]:
            op = self.take()[1]
            right = self.binary(level + 1)
            left = Binary(op, left, right)
        return left

    def unary(self) -> Expr:
        kind, value, col = self.peek()
        if value in ("!", "-"):
            self.take()
            return Unary(value, self.unary())
        return self.atom()

    def atom(self) -> Expr:
        kind, value, col = self.take()
        if kind == "num":
            return Num(float(value) if any(c in value for c in ".eE") else int(value))
        if kind == "name":
            if value in ("true", "false"):
                return Bool(value == "true")
            if self.peek()[1] == "(" and value in FUNCTIONS:
                self.take()
                args = [self.ite()]
                while self.peek()[1] == ",":
                    self.take()
                    args.append(self.ite())
                self.expect(")")
                return Call(value, tuple(args))
            return Name(value)
        if value == "(":
            inner = self.ite()
            self.expect(")")
            return inner
        found = "the end of the expression" if kind == "end" else repr(value)
        raise ExprError(f"expected a value, a name or '(', found {found}", col)


def parse(text: str) -> Expr:
    """Parse ``text``; raise :class:`ExprError` naming the column on bad syntax."""
    if not isinstance(text, str) or not text.strip():
        raise ExprError("empty expression", 1)
    return _Parser(text).parse()


def names(expr: Expr) -> set[str]:
    """All identifiers an expression refers to."""
    if isinstance(expr, Name):
        return {expr.name}
    if isinstance(expr, Unary):
        return names(expr.arg)
    if isinstance(expr, Binary):
        return names(expr.left) | names(expr.right)
    if isinstance(expr, Ite):
        return names(expr.cond) | names(expr.then) | names(expr.other)
    if isinstance(expr, Call):
        return set().union(*(names(a) for a in expr.args))
    return set()


def render(expr: Expr) -> str:
    """Print ``expr`` in PRISM syntax, fully parenthesised where it matters."""
    if isinstance(expr, Num):
        return repr(expr.value)
    if isinstance(expr, Bool):
        return "true" if expr.value else "false"
    if isinstance(expr, Name):
        return expr.name
    if isinstance(expr, Unary):
        return f"{expr.op}({render(expr.arg)})"
    if isinstance(expr, Binary):
        return f"({render(expr.left)} {expr.op} {render(expr.right)})"
    if isinstance(expr, Ite):
        return f"({render(expr.cond)} ? {render(expr.then)} : {render(expr.other)})"
    return f"{expr.func}({', '.join(render(a) for a in expr.args)})"


_ARITH: dict[str, Callable[[float, float], float]] = {
    "+": lambda a, b: a + b,
    "-": lambda a, b: a - b,
    "*": lambda a, b: a * b,
    "/": lambda a, b: a / b,
}
_COMPARE: dict[str, Callable[[float, float], bool]] = {
    "=": lambda a, b: a == b,
    "!=": lambda a, b: a != b,
    "<": lambda a, b: a < b,
    "<=": lambda a, b: a <= b,
    ">": lambda a, b: a > b,
    ">=": lambda a, b: a >= b,
}
_CALLS: dict[str, Callable[..., float]] = {
    "min": min,
    "max": max,
    "floor": lambda x: math.floor(x),
    "ceil": lambda x: math.ceil(x),
    "round": lambda x: math.floor(x + 0.5),
    "pow": lambda x, y: x**y,
    "mod": lambda x, y: x % y,
    "log": lambda x, b: math.log(x, b),
}


def evaluate(expr: Expr, env: Mapping[str, Value | Expr]) -> Value:
    """Evaluate ``expr``; names map to values, or to expressions (formulas)."""
    if isinstance(expr, (Num, Bool)):
        return expr.value
    if isinstance(expr, Name):
        if expr.name not in env:
            raise KeyError(expr.name)
        value = env[expr.name]
        return evaluate(value, env) if isinstance(value, (Num, Bool, Name, Unary, Binary, Ite, Call)) else value
    if isinstance(expr, Unary):
        arg = evaluate(expr.arg, env)
        return (not arg) if expr.op == "!" else -arg
    if isinstance(expr, Ite):
        return evaluate(expr.then, env) if evaluate(expr.cond, env) else evaluate(expr.other, env)
    if isinstance(expr, Call):
        return _CALLS[expr.func](*(evaluate(a, env) for a in expr.args))
    op = expr.op
    if op == "&":
        return bool(evaluate(expr.left, env)) and bool(evaluate(expr.right, env))
    if op == "|":
        return bool(evaluate(expr.left, env)) or bool(evaluate(expr.right, env))
    if op == "=>":
        return (not evaluate(expr.left, env)) or bool(evaluate(expr.right, env))
    if op == "<=>":
        return bool(evaluate(expr.left, env)) == bool(evaluate(expr.right, env))
    left, right = evaluate(expr.left, env), evaluate(expr.right, env)
    if op in _COMPARE:
        return _COMPARE[op](left, right)
    return _ARITH[op](left, right)
