"""A use case's campaign (config/campaigns/<name>.yaml): its scenarios, test vectors and situations.

The test vector is the scenario's named waits, drawn uniformly with their sum
fixed (paper Sec. 6.3: the operator completes the use case in under 20 s),
each wait optionally bounded.  A use case may come in variants, scenarios
with the same named waits in which the operator makes another of the choices
the process model leaves open (when to visit the weld spot, say); each test
then draws its variant, with the given weights, from the campaign seed.  The
situations are the value combinations the coverage is measured over: pairs
of variables and single variables, in named groups (walking to the welder,
reaching across the workbench), plus every phase of every factor.

``fail_on`` says which classes of the twin's events fail a test: ``[accident]``
(the default: an incident is counted and its rate shown, the test passes) or
``[accident, incident]``.  A passive contact fails nothing.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from cobot_safety.encodings import EventClass
from cobot_safety.model.cell import Cell
from cobot_safety.model.source import Src, load_yaml, resolve, shipped_or_file

FORMAT = "cobot-campaign"
FAIL_ON = (EventClass.ACCIDENT.value, EventClass.INCIDENT.value)  # the classes a campaign may fail its tests on
PERSON_REGION = "hloc"  # the process model's operator location; each person of the twin is one


@dataclass(frozen=True)
class Group:
    name: str
    combos: tuple[tuple[str, ...], ...]  # the variables of each combination (a pair, or one variable)


@dataclass(frozen=True)
class Campaign:
    file: str
    name: str
    scenarios: tuple[Path, ...]  # the use case's variants (one, or several with the same waits)
    weights: tuple[float, ...]  # how often each variant is drawn, summing to 1
    wait_names: tuple[str, ...]  # the scenario's waits, in its order: the vector's order
    total: float
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    groups: tuple[Group, ...]
    fail_on: tuple[str, ...] = (EventClass.ACCIDENT.value,)

    def combos(self) -> list[tuple[str, ...]]:
        return list(dict.fromkeys(c for g in self.groups for c in g.combos))


def campaign_path(name_or_file: str, folder: Path) -> Path:
    """'U' and 'MU' are the shipped campaigns; anything else is a file."""
    return shipped_or_file(name_or_file, folder, "--use-case", "use case", "campaign")


def load_campaign(path: Path, cell: Cell, scenario_waits: dict[str, float] | None = None) -> Campaign:
    """Load and check a campaign file; ``scenario_waits`` are the named waits of its scenario, in order."""
    doc = load_yaml(path)
    doc.header(FORMAT, "name", "description", "scenario", "vector", "situations", "fail_on")
    items = _items(doc["scenario"])
    scenarios, weights = _scenarios(doc["scenario"], items)
    if scenario_waits is None:
        waits = _waits(scenarios, cell)
        scenario_waits = waits[0]
        for item, other, names in zip(items[1:], scenarios[1:], waits[1:], strict=True):
            if tuple(names) != tuple(scenario_waits):
                raise item.fail(f"a variant with the named waits of {scenarios[0].name} ({', '.join(scenario_waits)})",
                                f"{other.name} with {', '.join(names) or 'none'}")
    names = tuple(scenario_waits)
    if not names:
        raise doc["scenario"].fail("a scenario with named waits (the test vector)", "none")
    vector = doc["vector"].only("total", "lower", "upper")
    total = vector["total"].number()
    if total <= 0:
        raise vector["total"].fail("seconds > 0", repr(total))
    lower, upper = _bounds(vector, "lower", names, 0.0), _bounds(vector, "upper", names, total)
    if sum(lower) > total + 1e-9 or sum(upper) < total - 1e-9 or any(lo > hi for lo, hi in zip(lower, upper, strict=True)):
        raise vector.fail(f"bounds that admit a vector summing to {total:g}",
                          f"lower {list(lower)} and upper {list(upper)}")
    situations = doc["situations"]
    if isinstance(situations.value, str):  # a file of situations shared by campaigns
        shared = resolve(situations, situations.text())
        if not shared.is_file():
            raise situations.fail("a situations file, relative to this file", f"{situations.value!r}: no such file")
        other = load_yaml(shared)
        other.header("cobot-situations", "groups")
        situations = other["groups"]
    groups = _groups(situations, set(cell.state_variables()))
    fail_on = _fail_on(doc["fail_on"]) if doc.has("fail_on") else (EventClass.ACCIDENT.value,)
    return Campaign(str(path), doc["name"].name(), scenarios, weights, names, total, lower, upper, groups, fail_on)


def _fail_on(doc: Src) -> tuple[str, ...]:
    """``fail_on: [accident]`` or ``[accident, incident]``: accidents always fail (no_accident is required)."""
    given = []
    for item in doc.seq(f"a list of event classes ({', '.join(FAIL_ON)})"):
        if item.value not in FAIL_ON:
            raise item.fail(f"an event class a test can fail on ({', '.join(FAIL_ON)}; a passive contact fails nothing)",
                            repr(item.value))
        given.append(item.value)
    if EventClass.ACCIDENT.value not in given:
        raise doc.fail("a list that includes accident (an accident always fails a test)", repr(doc.value))
    return tuple(c for c in FAIL_ON if c in given)


def _items(doc: Src) -> list[Src]:
    return doc.seq("a scenario file or a list of variants") if isinstance(doc.value, list) else [doc]


def _scenarios(doc: Src, items: list[Src]) -> tuple[tuple[Path, ...], tuple[float, ...]]:
    """``scenario: FILE``, or ``scenario: [{file: FILE, weight: W}, ...]`` for a use case's variants."""
    files, weights = [], []
    for item in items:
        if isinstance(item.value, dict):
            item.only("file", "weight")
            weight = item["weight"].number() if item.has("weight") else 1.0
            if weight <= 0:
                raise item["weight"].fail("a weight > 0", repr(item["weight"].value))
            item = item["file"]
        else:
            weight = 1.0
        scenario = resolve(item, item.text("a scenario file, relative to this file"))
        if not scenario.is_file():
            raise item.fail("a scenario file, relative to this file", f"{item.value!r}: no such file")
        if scenario in files:
            raise item.fail("each variant once", f"{item.value!r} again")
        files.append(scenario)
        weights.append(weight)
    if not files:
        raise doc.fail("a scenario file or a list of variants", "an empty list")
    return tuple(files), tuple(w / sum(weights) for w in weights)


def _waits(scenarios: tuple[Path, ...], cell: Cell) -> list[dict[str, float]]:
    """Each scenario's named waits, read against the cell's geometry (what run_graph will run it in)."""
    from cobot_twin.core.config.folder import TwinFolder
    from cobot_twin.core.scenario import load_scenario

    geometry = TwinFolder.installed().geometry
    return [load_scenario(s, geometry, set(cell.process.constants)).waits for s in scenarios]


def _groups(doc: Src, variables: set[str]) -> tuple[Group, ...]:
    groups = []
    for item in doc.seq("a list of situation groups, or a situations file"):
        item.only("name", "pairs", "values")
        combos: list[tuple[str, ...]] = []
        for key in ("pairs", "values"):
            for entry in item[key].seq(f"a list of {key}") if item.has(key) else []:
                combo = tuple(entry.names()) if key == "pairs" else (entry.name(),)
                if key == "pairs" and len(combo) != 2:
                    raise entry.fail("a pair of variables", repr(entry.value))
                for v in combo:
                    if v not in variables:
                        raise entry.fail(f"variables of the model ({', '.join(sorted(variables))})", repr(v))
                combos.append(combo)
        if not combos:
            raise item.fail("pairs or values", "neither")
        groups.append(Group(item["name"].text("a name"), tuple(combos)))
    if not groups:
        raise doc.fail("at least one group", "none")
    return tuple(groups)


def _bounds(vector: Src, key: str, names: tuple[str, ...], default: float) -> tuple[float, ...]:
    if not vector.has(key):
        return tuple(default for _ in names)
    given = vector[key].mapping()
    for name, item in given.items():
        if name not in names:
            raise item.fail(f"a wait of the scenario ({', '.join(names)})", repr(name))
        if item.number() < 0:
            raise item.fail("seconds >= 0", repr(item.value))
    return tuple(given[n].number() if given.has(n) else default for n in names)
