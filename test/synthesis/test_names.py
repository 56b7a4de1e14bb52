"""Generated names have one source: every action of the generated model is named by names.py.

The reward sections attach rewards to action names; a reward for an action no
command has would be lost.  That names which would clash are load errors is
tested in test/model/test_name_clashes.py.
"""

from __future__ import annotations

import re

import pytest

from cobot_safety.model import names
from cobot_safety.model.cell import Cell
from cobot_safety.synthesis.generation.design_space import all_configurations
from cobot_safety.synthesis.generation.generator import Generator
from cobot_safety.synthesis.generation.writer import Writer

REWARD_ITEM = re.compile(r"^\[(\w+)\] .* : .*;$")
COMMAND = re.compile(r"^\[(\w+)\] .* -> .*;$")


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
