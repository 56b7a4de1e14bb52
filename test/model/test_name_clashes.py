"""Names that would clash in the generated model are load errors, at the later of the two.

Two things sharing a generated name would share commands and rewards without
anyone noticing, and a reward for an action no command has would be lost.
These tests modify small copies of the case study.
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable

import pytest

from cobot_safety.model.cell import load_cell
from cobot_safety.model.source import ModelError

Broken = Callable[[str, str, str], Path]


def _error(path: Path) -> ModelError:
    with pytest.raises(ModelError) as err:
        load_cell(path)
    return err.value


def _line_of(path: Path, error: ModelError) -> str:
    return path.read_text().splitlines()[error.line - 1]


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
