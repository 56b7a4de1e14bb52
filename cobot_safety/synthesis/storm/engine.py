"""One of the two places that talk to Storm (through stormpy); mdp.py beside it is the other, for MDPs without decision constants.

Everything numeric the tool chain reports comes from here: Storm builds the
sparse model from the generated PRISM text and checks PCTL properties on it.
Two stormpy facts shape this module:

* Building with properties lets Storm stop exploring where a property is
  already decided; results for *all* states (mishap freedom over the unsafe
  region, the policy table) need the full state space, so models are always
  built without properties.
* Results are read per state with ``get_value_vector``; state valuations are
  read per variable with ``get_int64_values``.
"""

from __future__ import annotations

import os
import tempfile
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Iterable, Iterator, Mapping

import numpy as np
import stormpy
import stormpy.pars

from cobot_safety.synthesis.generation.generator import GeneratedModel

# Storm warns that the constant name T is also a keyword; the paper's models use
# it anyway, and everything Storm rejects still surfaces as an exception.
stormpy.developer.set_log_level(stormpy.developer.LogLevel.ERR)


class StormError(RuntimeError):
    """Storm rejected a model or a property; the message carries Storm's own words."""


@contextmanager
def model_file(text: str) -> Iterator[str]:
    """The path of a temporary file holding PRISM text, removed afterwards (Storm reads programs from files only)."""
    fd, path = tempfile.mkstemp(suffix=".pm", prefix="cobot-")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as handle:
            handle.write(text)
        yield path
    finally:
        os.unlink(path)


def parse_program(model: GeneratedModel) -> "stormpy.PrismProgram":
    """Parse generated PRISM text."""
    try:
        with model_file(model.text) as path:
            return stormpy.parse_prism_program(path)
    except RuntimeError as exc:
        raise StormError(f"Storm could not parse the generated model: {exc}") from None


def states_with(model: object, label: str) -> np.ndarray:
    """Boolean mask of the states of a sparse model carrying ``label``."""
    if not model.labeling.contains_label(label):  # type: ignore[attr-defined]
        raise StormError(f"expected the model to have the label {label!r}, found none")
    mask = np.zeros(model.nr_states, dtype=bool)  # type: ignore[attr-defined]
    mask[list(model.labeling.get_states(label))] = True  # type: ignore[attr-defined]
    return mask


def builder_options(state_valuations: bool = True, choice_labels: bool = False) -> "stormpy.BuilderOptions":
    """The full reachable state space with every label and reward model."""
    options = stormpy.BuilderOptions()
    options.set_build_all_labels()
    options.set_build_all_reward_models()
    if state_valuations:
        options.set_build_state_valuations()
    if choice_labels:
        options.set_build_choice_labels()
    return options


@dataclass
class Built:
    """A sparse model with the program it came from."""

    program: "stormpy.PrismProgram"
    model: object
    parametric: bool

    @property
    def nr_states(self) -> int:
        return self.model.nr_states  # type: ignore[attr-defined]

    def states_with(self, label: str) -> np.ndarray:
        """Boolean mask of the states carrying ``label``."""
        return states_with(self.model, label)

    def variable(self, name: str) -> np.ndarray:
        """The value of an integer state variable in every state."""
        manager = self.program.expression_manager
        var = manager.get_variable(name)
        return np.asarray(self.model.state_valuations.get_int64_values(var), dtype=np.int64)  # type: ignore[attr-defined]

    def row_counts(self) -> np.ndarray:
        """Number of transitions (matrix entries) leaving each state."""
        matrix = self.model.transition_matrix  # type: ignore[attr-defined]
        counts = np.zeros(self.nr_states, dtype=np.int64)
        for state in range(self.nr_states):
            start, end = matrix.get_row_group_start(state), matrix.get_row_group_end(state)
            counts[state] = sum(len(matrix.get_row(row)) for row in range(start, end))
        return counts


def build(model: GeneratedModel, parametric: bool = False, choice_labels: bool = False) -> Built:
    """Build the full reachable state space with all labels, rewards and state valuations."""
    program = parse_program(model)
    options = builder_options(choice_labels=choice_labels)
    try:
        if parametric:
            sparse = stormpy.build_model[stormpy.RationalFunction](program, options=options)
        else:
            sparse = stormpy.build_model(program, options=options)
    except RuntimeError as exc:
        raise StormError(f"Storm could not build the model: {exc}") from None
    return Built(program, sparse, parametric)


def parse_properties(built: Built, formulas: Iterable[str]) -> list[object]:
    text = ";\n".join(formulas)
    try:
        return stormpy.parse_properties(text, built.program)
    except RuntimeError as exc:
        raise StormError(f"Storm could not parse the properties: {exc}") from None


def check_all(built: Built, properties: list[object], model: object | None = None) -> list[np.ndarray]:
    """The value of each property in every state."""
    target = model if model is not None else built.model
    results = []
    for prop in properties:
        try:
            result = stormpy.model_checking(target, prop)
        except RuntimeError as exc:
            raise StormError(f"Storm could not check {prop}: {exc}") from None
        results.append(np.asarray(result.get_value_vector(), dtype=float))
    return results


class Instantiator:
    """Fast re-evaluation of a parametric DTMC for many parameter values (no rebuild)."""

    def __init__(self, built: Built) -> None:
        if not built.parametric:
            raise ValueError("the model was not built parametric")
        self.built = built
        self._instantiator = stormpy.pars.ModelInstantiator(built.model)
        self.parameters = {p.name: p for p in built.model.collect_all_parameters()}  # type: ignore[attr-defined]

    def instantiate(self, values: Mapping[str, float]) -> object:
        missing = set(self.parameters) - set(values)
        if missing:
            raise ValueError("no value for parameter(s) " + ", ".join(sorted(missing)))
        valuation = {self.parameters[n]: stormpy.RationalFunctionCoefficient(float(values[n])) for n in self.parameters}
        return self._instantiator.instantiate(valuation)
