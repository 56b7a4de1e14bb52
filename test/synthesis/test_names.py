"""Generated names have one source, and names that would clash are load errors.

The reward sections attach rewards to action names; two things sharing a name
would share rewards without anyone noticing, and a reward for an action no
command has would be lost.  These tests modify small copies of the case study.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Callable

import pytest

from cobot_safety.model import names
from cobot_safety.model.cell import Cell, load_cell
from cobot_safety.model.source import ModelError
from cobot_safety.synthesis.generation.design_space import all_configurations
from cobot_safety.synthesis.generation.generator import Generator
from cobot_safety.synthesis.generation.writer import Writer

Broken = Callable[[str, str, str], Path]
REWARD_ITEM = re.compile(r"^\[(\w+)\] .* : .*;$")
COMMAND = re.compile(r"^\[(\w+)\] .* -> .*;$")


def _error(path: Path) -> ModelError:
    with pytest.raises(ModelError) as err:
        load_cell(path)
    return err.value


def _line_of(path: Path, error: ModelError) -> str:
    return path.read_text().splitlines()[error.line - 1]


def _every_action_name(cell: Cell) -> set[str]:
    """Everything names.py can call an action of this cell."""
    result = {names.IDLE, names.SHUTDOWN, *cell.process.actions}
    for f in cell.factors:
        result |= {names.escalation(f), names.detection(f), names.mitigated(f)}
        result |= {names.no_activity_switch(f, kind) for kind in (names.MITIGATION, names.RESUMPTION)}
        for o in (*f.mitigations, *f.resumptions):
            result |= {names.mode_switch(f, o), names.safety_function(f, o), *names.option_actions(f, o)}
    return result


def test_every_action_of_the_generated_model_is_named_by_names(cell: Cell) -> None:
    known = _every_action_name(cell)
    text = Generator(cell).generate("mdp", family=all_configurations(cell)).text
    commands = {m.group(1) for line in text.splitlines() if (m := COMMAND.match(line))}
    rewarded = {m.group(1) for line in text.splitlines() if (m := REWARD_ITEM.match(line))}
    assert commands and rewarded
    assert commands <= known, commands - known
    assert rewarded <= commands, rewarded - commands


def test_the_model_lists_its_actions_in_the_order_of_their_first_command(cell: Cell) -> None:
    model = Generator(cell).generate("mdp")
    first: dict[str, None] = {}
    for line in model.text.splitlines():
        if m := COMMAND.match(line):
            first.setdefault(m.group(1), None)
    assert model.actions == tuple(first)
    assert model.controller_actions <= set(model.actions)


def test_a_reward_for_an_action_without_a_command_is_an_error() -> None:
    w = Writer()
    w.command("a", "true", "true")
    w.reward("a", "true", "1")
    with pytest.raises(ValueError, match="'b', which the generated model has no command for"):
        w.reward("b", "true", "1")


def test_a_reward_for_an_unknown_action_is_a_load_error(broken: Broken) -> None:
    path = broken("risk-model.yaml", "    h_exitPlant: {prod: none,", "    h_exitPlnt: {prod: none,")
    error = _error(path)
    assert Path(error.file).name == "risk-model.yaml"
    assert error.field == "rewards.actions.h_exitPlnt"
    assert "an action of the process model" in str(error) and "'h_exitPlnt'" in str(error)
    assert _line_of(path, error).startswith("    h_exitPlnt:")


def test_a_reward_for_a_controller_action_is_a_load_error(broken: Broken) -> None:
    """Options carry the controller's rewards; a process-action weight for one of its steps is a mistake."""
    path = broken("risk-model.yaml", "    h_exitPlant: {prod: none,", "    si_idle: {prod: none,")
    error = _error(path)
    assert error.field == "rewards.actions.si_idle"
    assert _line_of(path, error).startswith("    si_idle:")


def test_a_mishap_on_an_unknown_action_is_a_load_error(broken: Broken) -> None:
    path = broken("risk-model.yaml", "mishap: {actions: [h_exitPlant], probability: 0.2",
                  "mishap: {actions: [h_exitPlnt], probability: 0.2")
    error = _error(path)
    assert error.field == "factors[0]" and "'h_exitPlnt'" in str(error)
    assert error.line is not None


def test_two_factors_may_not_share_an_option_name(broken: Broken) -> None:
    """HRW's second mitigation renamed to HS's ``pflim``: the two would share si_pflimsafmod and
    si_pflimfun, and with them disruption, effort and nuisance.  The error names the option."""
    path = broken("risk-model.yaml", "      - name: HRWmit2\n", "      - name: pflim\n")
    error = _error(path)
    assert Path(error.file).name == "risk-model.yaml"
    assert error.field == "factors[2].mitigations[1]"  # HS's pflim, the later of the two
    assert _line_of(path, error) == "      - name: pflim"
    assert "'si_pflimsafmod' both for the safety-mode switch of HRW mitigation 'pflim'" in str(error)
    assert "and for the safety-mode switch of HS mitigation 'pflim'" in str(error)


def test_a_mitigation_and_a_resumption_of_one_factor_may_not_share_a_name(broken: Broken) -> None:
    path = broken("risk-model.yaml", "      - name: HSres\n", "      - name: ssmon\n")
    error = _error(path)
    assert error.field == "factors[2].resumptions[0]"
    assert "'si_ssmonsafmod'" in str(error)


def test_two_options_of_one_factor_may_not_share_an_event(broken: Broken) -> None:
    path = broken("risk-model.yaml", "        event: resume\n", "        event: halt\n")
    error = _error(path)
    assert error.field == "factors[0].resumptions[1]"
    assert "'s_HChalt' both for the activity switch of HC mitigation 'HCSrmstIdleVis'" in str(error)


def test_a_process_action_may_not_take_a_controller_name(broken: Broken) -> None:
    path = broken("process.yaml", "  - action: h_start\n", "  - action: si_HCact\n")
    error = _error(path)
    assert Path(error.file).name == "process.yaml"
    assert error.field == "commands[0]"
    assert "'si_HCact' both for the detection of HC and for the process action 'si_HCact'" in str(error)


def test_option_names_of_other_factors_get_their_own_rewards(cell: Cell) -> None:
    """Where names are distinct (the case study), each option's rewards sit on its own actions only."""
    text = Generator(cell).generate("dtmc").text
    section = text[text.index('rewards "disruption"'):]
    section = section[:section.index("endrewards")]
    for f in cell.factors:
        for o in f.mitigations:
            items = [line for line in section.splitlines() if line.startswith(f"[{names.mode_switch(f, o)}]")]
            assert items == [line for line in items if f"{names.reward_guard(f)} :" in line], items
            assert len(items) == 1, (f.name, o.name, items)
