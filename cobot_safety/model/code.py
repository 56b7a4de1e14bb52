"""Expressions as written in a model file, with where they were written."""

from __future__ import annotations

from dataclasses import dataclass, field

from cobot_safety.model import expr as ex
from cobot_safety.model.source import ModelError, Src


@dataclass(frozen=True)
class Origin:
    """File, line and field of a value, for error messages and generated comments."""

    file: str
    line: int | None
    field: str

    def error(self, expected: str, found: str) -> ModelError:
        return ModelError(self.file, self.line, self.field, expected, found)

    def __str__(self) -> str:
        return f"{self.file}:{self.line} {self.field}" if self.line else f"{self.file} {self.field}"


def origin_of(src: Src) -> Origin:
    return Origin(src.file, src.line, src.path)


@dataclass(frozen=True)
class Code:
    """A parsed PRISM expression and its origin."""

    text: str
    origin: Origin = field(compare=False)
    tree: ex.Expr = field(compare=False, repr=False)

    @property
    def names(self) -> set[str]:
        return ex.names(self.tree)

    def check_names(self, known: set[str] | frozenset[str], what: str = "a known name") -> None:
        unknown = sorted(self.names - set(known))
        if unknown:
            raise self.origin.error(
                f"only {what} in {self.text!r}",
                "unknown name" + ("s " if len(unknown) > 1 else " ") + ", ".join(repr(n) for n in unknown),
            )


def parse_code(src: Src, expected: str = "a PRISM expression") -> Code:
    """Parse the expression in ``src``; numbers are accepted as expressions too."""
    text = src.text(expected).strip()
    try:
        tree = ex.parse(text)
    except ex.ExprError as err:
        raise src.fail(expected, f"{text!r}, which has a syntax error at column {err.column}: {err.message}") from None
    return Code(text, origin_of(src), tree)
