"""Table 4 of the paper, computed: the seven risk-model increments in the MDP setting (RQ3).

For each increment the source gives the PRISM text of its MDP and a
description (the factors F, the number of mitigation and resumption options,
of constraints, and |R(F)|).  ``table(source)`` times, per increment:

* the generation of the text (``source.generate``);
* Storm's parse and build (``storm_mdp.build_text``);
* the model's figures (``storm_mdp.figures``): states, transitions, the
  F-unsafe region Xi and mishap freedom [min, mean, max] over Xi without a
  controller (the MDP's minimum over its choices);
* for each optimisation query (a) max-ASC, (b) max-prod, (c) opt-ASC
  (``storm_mdp.QUERIES``), ``storm_mdp.synthesise``: the Pareto curve and a
  policy with its mishap freedom, |Xi| and size on the model it induces.
  The query's time covers all of that (the curve, the policy, its figures),
  as PRISM's t_P in the paper covers the query and the adversary.

Which point of each curve the policy realises: the end where the *second*
objective is best, i.e. the largest probability of finishing the cycle for
(a) and (b), the largest nuisance reward for (c), and among those the best
first objective.  ``storm_mdp.synthesise`` builds it lexicographically
(Storm gives no scheduler for a numerical multi-objective query): it keeps
the choices optimal for the second objective, then those that keep the first
objective's optimum, then takes Storm's scheduler for reaching the states
where no more of the first can be earned.  ``point`` is that end of Storm's
curve, ``achieved`` what the policy gives, checked on its induced model.

Every figure is computed here; nothing is copied from the paper.  Two
sources: ``project`` (the default) generates the project's own increments
(``cobot_safety.synthesis.study.increments``, from ``config/workcell/increments/NN/``);
``reference`` reads the files the paper's author generated with YAP 0.7.1
(``<checkout>/../shared/reference/hrc-increments/generated/NN-mdp.pm``),
a comparison and an oracle, absent from a plain clone.
"""

from __future__ import annotations

import dataclasses
import re
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable

from cobot_safety.synthesis.storm import mdp as storm_mdp
from cobot_safety.synthesis.study import increments

NUMBERS = (1, 2, 3, 4, 5, 6, 7)
QUERY_NAMES = {"a": "max-ASC", "b": "max-prod", "c": "opt-ASC"}
REFERENCE = Path(__file__).resolve().parents[3].parent / "shared" / "reference" / "hrc-increments"


class SourceUnavailable(ValueError):
    """A source of increments that cannot be used here; the message says why."""


@dataclass(frozen=True)
class Description:
    """The risk-model side of a row; ``None`` where the source cannot tell."""

    factors: tuple[str, ...]
    options: int | None  # mitigation + resumption options (mr)
    constraints: int | None  # c
    risk_states: int | None  # |R(F)|


@dataclass(frozen=True)
class Source:
    name: str
    numbers: tuple[int, ...]
    generate: Callable[[int], str]  # the PRISM text of increment n
    describe: Callable[[int], Description]
    note: str  # what "generation" means for this source


@dataclass(frozen=True)
class QueryResult:
    query: str  # "a", "b" or "c"
    pareto: tuple[tuple[float, float], ...]
    point: tuple[float, float]  # the end of the curve the policy is for
    achieved: tuple[float, float]  # what the policy gives on its induced model
    mishap_freedom: storm_mdp.Spread | None
    unsafe_region: int  # |Xi| of the induced model
    states: int
    transitions: int
    seconds: float


@dataclass(frozen=True)
class Row:
    number: int
    description: Description
    generation_seconds: float
    build_seconds: float
    figures_seconds: float
    figures: storm_mdp.ModelFigures
    queries: tuple[QueryResult, ...]

    @property
    def seconds(self) -> float:
        return self.generation_seconds + self.build_seconds + self.figures_seconds + sum(q.seconds for q in self.queries)


# --- sources ------------------------------------------------------------------------------------


def describe_increment(number: int) -> Description:
    """The row's risk-model side from the project's own model (``increments.describe``)."""
    d = increments.describe(number)
    return Description(tuple(d.factors), d.mitigations + d.resumptions, d.constraints, d.risk_states)


def project_source() -> Source:
    """The project's increments, generated from ``config/workcell/increments/NN/``."""
    return Source("project", tuple(increments.NUMBERS), increments.generate, describe_increment,
                  "the project's generator, from config/workcell/increments/NN/")


_FACTOR = re.compile(r"^formula CE_(\w+)\s*=", re.MULTILINE)
_OPTION = re.compile(r"^// (\w+)-mode: (\w+)\s*$", re.MULTILINE)


def describe_reference_text(text: str) -> Description:
    """What a YAP-generated model tells of its risk model: the factors (one ``formula CE_F`` each)
    and the options (YAP heads each option's reward items with ``// F-mode: o``).  It does not
    tell the constraints or |R(F)|."""
    return Description(tuple(_FACTOR.findall(text)), len(set(_OPTION.findall(text))), None, None)


def reference_source(folder: Path | str | None = None) -> Source:
    """The models the paper's author generated with YAP 0.7.1, made readable by Storm."""
    generated = Path(folder if folder is not None else REFERENCE) / "generated"
    files = {n: generated / f"{n:02d}-mdp.pm" for n in NUMBERS}
    missing = [p.name for p in files.values() if not p.is_file()]
    if missing:
        raise SourceUnavailable(f"--source reference: expected the reference models in {generated}, "
                                f"found {'no folder' if not generated.is_dir() else 'no ' + ', '.join(missing)}")

    def generate(n: int) -> str:
        return storm_mdp.storm_readable(files[n].read_text())

    return Source("reference", NUMBERS, generate, lambda n: describe_reference_text(files[n].read_text()),
                  "reading YAP 0.7.1's output and rewriting !x=v for Storm (YAP itself is not run)")


SOURCES = {"project": project_source, "reference": reference_source}


def source_named(name: str, reference: Path | str | None = None) -> Source:
    if name not in SOURCES:
        raise SourceUnavailable(f"--source: expected one of {', '.join(SOURCES)}, found {name!r}")
    return reference_source(reference) if name == "reference" else project_source()


# --- measuring ----------------------------------------------------------------------------------


def _query(mdp: storm_mdp.Mdp, name: str) -> QueryResult:
    started = time.perf_counter()
    s = storm_mdp.synthesise(mdp, storm_mdp.QUERIES[name])
    seconds = time.perf_counter() - started
    f = s.figures
    return QueryResult(name, s.pareto, s.point, s.achieved, f.mishap_freedom, f.unsafe_region, f.states,
                       f.transitions, seconds)


def measure(source: Source, number: int, queries: Iterable[str] = tuple(storm_mdp.QUERIES),
            progress: Callable[[str], None] | None = None) -> Row:
    """One row of Table 4: increment ``number`` of ``source``."""
    say = progress or (lambda _m: None)
    started = time.perf_counter()
    text = source.generate(number)
    generation = time.perf_counter() - started
    description = source.describe(number)
    started = time.perf_counter()
    mdp = storm_mdp.build_text(text)
    build = time.perf_counter() - started
    started = time.perf_counter()
    figures = storm_mdp.figures(mdp)
    figures_seconds = time.perf_counter() - started
    say(f"{number:02d}: {figures.states} states, {figures.transitions} transitions, |Xi| {figures.unsafe_region} "
        f"(generated in {generation:.3f} s, built in {build:.2f} s)")
    results = []
    for name in queries:
        result = _query(mdp, name)
        say(f"{number:02d} ({name}): {result.seconds:.2f} s, policy |Xi| {result.unsafe_region}")
        results.append(result)
    return Row(number, description, generation, build, figures_seconds, figures, tuple(results))


def table(source: Source | None = None, numbers: Iterable[int] | None = None,
          progress: Callable[[str], None] | None = None) -> list[Row]:
    """Table 4 for ``source`` (default: the project's increments), one row per increment."""
    source = project_source() if source is None else source
    return [measure(source, n, progress=progress) for n in chosen_numbers(source, numbers)]


def chosen_numbers(source: Source, numbers: Iterable[int] | None) -> tuple[int, ...]:
    """``numbers`` (default: all of the source's), checked against the source."""
    chosen = tuple(source.numbers if numbers is None else numbers)
    unknown = [n for n in chosen if n not in source.numbers]
    if unknown or not chosen:
        raise SourceUnavailable(f"--increments: expected numbers among {', '.join(map(str, source.numbers))}, "
                                f"found {', '.join(map(str, unknown)) or 'none'}")
    return chosen


def row_json(row: Row) -> dict[str, object]:
    """A row as plain data (the JSON summary and the CSV read this)."""
    data = dataclasses.asdict(row)
    data["seconds"] = row.seconds
    return data
