"""Storm-built models of the Table 4 increments, built once per test session.

Both the reference-free tests and the oracle build the project's increments;
the cache keeps ``make test`` from building each of them twice.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

from cobot_safety.synthesis.storm import mdp as storm_mdp
from cobot_safety.synthesis.study import increments

REFERENCE = Path(__file__).resolve().parents[2].parent / "shared" / "reference" / "hrc-increments"
GENERATED = REFERENCE / "generated"


def text(number: int, source: str) -> str:
    """The MDP of an increment: ``project`` generates it, ``reference`` reads YAP's (Storm-readable)."""
    if source == "project":
        return increments.generate(number)
    return storm_mdp.storm_readable((GENERATED / f"{number:02d}-mdp.pm").read_text())


@cache
def mdp(number: int, source: str) -> storm_mdp.Mdp:
    return storm_mdp.build_text(text(number, source))


@cache
def figures(number: int, source: str) -> storm_mdp.ModelFigures:
    return storm_mdp.figures(mdp(number, source))
