"""Checks that every configuration loader shares: the format/version header, positive numbers, vectors.

A mistake names the file, the line and the field (cobot_safety.model.source).
"""

from __future__ import annotations

from cobot_safety.model.source import Src


def check_header(doc: Src, fmt: str, *fields: str) -> None:
    """The document is ``fmt`` version 1 and has no keys but the header and ``fields``."""
    doc.only("format", "version", *fields)
    if doc["format"].value != fmt:
        raise doc["format"].fail(repr(fmt))
    if doc["version"].value != 1:
        raise doc["version"].fail("1")


def positive(src: Src) -> float:
    value = src.number()
    if not value > 0:
        raise src.fail("a number > 0", repr(src.value))
    return value


def vec(src: Src, n: int) -> tuple[float, ...]:
    items = src.seq(f"a list of {n} numbers")
    if len(items) != n:
        raise src.fail(f"a list of {n} numbers", f"{len(items)} numbers")
    return tuple(i.number() for i in items)
