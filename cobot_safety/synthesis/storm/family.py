"""Many configurations, one model build.

Building a model costs Storm far more than checking it, and most of that cost
is per build, not per state.  So configurations are evaluated together: the
decision parameters become state variables that never change, with one initial
state per configuration.  Their reachable parts are disjoint, so every value
in a configuration's part equals the value in that configuration's own model.
"""

from __future__ import annotations

import multiprocessing
import os
from typing import Callable, Mapping, Sequence, TypeVar

import numpy as np

from cobot_safety.model.cell import CONTROLLER_ENABLE, Cell
from cobot_safety.synthesis.generation.generator import (
    Configuration,
    GeneratedModel,
    Generator,
    Setting,
)
from cobot_safety.synthesis.storm.engine import Built, build, check_all, parse_properties

T = TypeVar("T")
R = TypeVar("R")


def available_cores() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


def map_chunks(function: Callable[[list[T]], list[R]], items: Sequence[T], jobs: int) -> list[R]:
    """``function`` over interleaved chunks of ``items`` in ``jobs`` forked processes; results in item order.

    Each chunk is its own family, so the builds run side by side on the cores.
    """
    jobs = max(1, min(jobs, len(items)))
    if jobs == 1:
        return function(list(items))
    chunks = [list(items[i::jobs]) for i in range(jobs)]
    with multiprocessing.get_context("fork").Pool(jobs) as pool:
        results = pool.map(function, chunks)
    merged: list[R] = [None] * len(items)  # type: ignore[list-item]
    for i, chunk_results in enumerate(results):
        merged[i::jobs] = chunk_results
    return merged


def config_key(config: Configuration) -> tuple[int, ...]:
    """Configurations with the controller off are all the same model."""
    return (0,) if not config.enabled else config.key()


class FamilyModel:
    """The built model of a family of configurations, read per configuration."""

    def __init__(
        self, cell: Cell, setting: Setting, constants: Mapping[str, float | int] | None,
        configurations: Sequence[Configuration], extra_labels: Mapping[str, str] | None = None,
        generator: Generator | None = None,
    ) -> None:
        unique: dict[tuple[int, ...], Configuration] = {}
        for config in configurations:
            unique.setdefault(config_key(config), config)
        self.cell = cell
        self.setting = setting
        self.configurations = list(unique.values())
        self._index = {key: i for i, key in enumerate(unique)}
        generator = generator or Generator(cell)
        self.generated: GeneratedModel = generator.generate(
            setting, constants, family=self.configurations, extra_labels=extra_labels
        )
        self.built: Built = build(self.generated)
        self._initial = self.built.states_with("init")
        self._decisions = {name: self.built.variable(name) for name in (CONTROLLER_ENABLE, *cell.decisions())}
        self._parts: dict[tuple[int, ...], np.ndarray] = {}
        self._labels: dict[str, np.ndarray] = {}

    def part(self, config: Configuration) -> np.ndarray:
        """Mask of the states of one configuration (read from the decision variables)."""
        key = config_key(config)
        if key not in self._index:
            raise KeyError(f"configuration {config} is not in this family")
        if key not in self._parts:
            mask = np.ones(self.built.nr_states, dtype=bool)
            for name, values in self._decisions.items():
                mask &= values == config.value(name)
            self._parts[key] = mask
        return self._parts[key]

    def initial(self, config: Configuration) -> int:
        starts = np.flatnonzero(self.part(config) & self._initial)
        if starts.size != 1:
            raise RuntimeError(f"expected one initial state per configuration, found {starts.size}")
        return int(starts[0])

    def label(self, name: str) -> np.ndarray:
        if name not in self._labels:
            self._labels[name] = self.built.states_with(name)
        return self._labels[name]

    def check(self, formulas: Mapping[str, str]) -> dict[str, np.ndarray]:
        """Value of each formula in every state."""
        props = parse_properties(self.built, formulas.values())
        return dict(zip(formulas, check_all(self.built, props), strict=True))
