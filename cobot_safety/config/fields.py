"""Field checks that the configuration loaders share: positive numbers, vectors (the format/version
header is ``Src.header``, which every loader of the project uses).

A mistake names the file, the line and the field (cobot_safety.model.source).
"""

from __future__ import annotations

from cobot_safety.model.source import Src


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
