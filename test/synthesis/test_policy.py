"""Policy tables: extraction from Storm's scheduler, the observation check, and replay by the Controller."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Callable

import pytest

from cobot_safety.controller.core import Controller, Move, Unknown
from cobot_safety.controller.provenance import check_model, model_files
from cobot_safety.controller.table import PolicyTable, TableError
from cobot_safety.model.cell import TURN_VARIABLE, Cell, load_cell
from cobot_safety.synthesis.generation.design_space import parse_controller
from cobot_safety.synthesis.search.policy import PolicyConflict, extract

CONTROLLERS = ["HC=HCSrmstIdleVis,HCres=HCres2,HRW=HRWmit2,HS=ssmon", "HC=HCStOffVis,HCres=HCres,HRW=HRWmit3,HS=pflim"]


@pytest.fixture(scope="module", params=CONTROLLERS)
def extraction(request: pytest.FixtureRequest, cell: Cell):
    return extract(cell, parse_controller(cell, request.param), {})


def _successor(extraction, row: int) -> int:
    entries = list(extraction.built.model.transition_matrix.get_row(row))
    assert len(entries) == 1
    return entries[0].column


def test_replay_takes_the_models_actions_in_every_reachable_controller_state(extraction, tmp_path: Path) -> None:
    path = tmp_path / "policy.json"
    extraction.table.write(path)
    table = PolicyTable.load(path)  # through the file, as the deployed controller reads it
    vals = {n: extraction.built.variable(n) for n in (*table.key_names, TURN_VARIABLE)}
    labeling = extraction.built.model.choice_labeling
    replayed = 0
    for state in extraction.choice_of_state:
        observation = {n: int(vals[n][state]) for n in table.key_names}
        controller = Controller(table, observation, risk={p: observation[p] for p in table.phases})
        steps = controller.take_turn()
        # follow the model under the extracted policy until the controller's turn ends
        s, expected = state, []
        while s in extraction.choice_of_state and (not expected or vals[TURN_VARIABLE][s] == 0):
            row = extraction.choice_of_state[s]
            expected.append(next(iter(labeling.get_labels_of_choice(row))))
            s = _successor(extraction, row)
            if vals[TURN_VARIABLE][s] != 0:
                break
        assert [st.action for st in steps if isinstance(st, Move)] == expected, state
        if vals[TURN_VARIABLE][s] != 0:
            assert controller.observation() == {n: int(vals[n][s]) for n in table.key_names}, state
        replayed += 1
    assert replayed == len(extraction.choice_of_state) > 100


def test_the_table_is_versioned_and_names_its_model(extraction, cell: Cell) -> None:
    data = extraction.table.to_json()
    assert check_model(data, model_files(cell)) == []  # the hashes of the files it was synthesised from
    assert data["format"] == "cobot-policy-table" and data["version"] == 1
    assert data["model"]["sha256"] == extraction.model.sha256 and len(data["model"]["sha256"]) == 64
    assert data["scheduler"]["objective"] == "mishap"
    assert data["entries"][0]["observation"]["safmod"] in ("normal", "hguid", "ssmon", "pflim", "srmst", "stopped")


def test_an_unobservable_distinction_is_a_conflict_naming_both_states(broken: Callable[[str, str, str], Path]) -> None:
    path = broken("risk-model.yaml", "monitored: [ract, wact, safmod, rloc, lgtBar, rngDet,", "monitored: [ract, wact, safmod, rloc, rngDet,")
    text = path.read_text().replace('hST_HOatShTbl: "lgtBar=1"', 'hST_HOatShTbl: "rloc=sharedTbl"')
    path.write_text(text.replace("    lgtBar: {channel: lightTriggerStatusChannel, message: LightGateTrigger}\n", ""))
    cell = load_cell(path)
    with pytest.raises(PolicyConflict) as err:
        extract(cell, parse_controller(cell, CONTROLLERS[0]), {})
    message = str(err.value)
    assert message.count("state {") == 2 and "lgtBar=0" in message and "lgtBar=1" in message


def test_an_unknown_observation_is_reported_not_guessed(extraction) -> None:
    table = extraction.table
    observation = {n: 0 for n in table.key_names}
    observation["safmod"] = 5  # stopped while nothing is active: never reached
    steps = Controller(table, observation).take_turn()
    assert len(steps) == 1 and isinstance(steps[0], Unknown)


@pytest.mark.parametrize("mutate, message", [
    (lambda d: d.update(format="other"), "format: expected 'cobot-policy-table'"),
    (lambda d: d.update(version=2), "version: expected 1, found 2"),
    (lambda d: d["entries"][0]["observation"].update(safmod="turbo"), r"entries\[0\]: safmod: expected one of"),
    (lambda d: d["entries"][0].pop("action"), r"entries\[0\]: expected observation, action"),
    (lambda d: d["entries"][0]["set"].update(hloc=1), r"set: expected controlled variables"),
])
def test_bad_tables_are_rejected(extraction, tmp_path: Path, mutate, message: str) -> None:
    data = json.loads(json.dumps(extraction.table.to_json()))
    mutate(data)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(data))
    with pytest.raises(TableError, match=message):
        PolicyTable.load(path)


def test_none_has_no_controller(cell: Cell) -> None:
    with pytest.raises(ValueError, match="no controller"):
        extract(cell, parse_controller(cell, "none"), {})
