"""The stress family: the case study plus n maintenance workers, in the project's own model format."""

from __future__ import annotations

from pathlib import Path

import pytest

from cobot_safety.config.location import config_dir
from cobot_safety.model import expr
from cobot_safety.model.cell import load_cell
from cobot_safety.synthesis.storm import mdp as storm_mdp
from cobot_safety.synthesis.study import stress

CASE_STUDY = config_dir() / "workcell" / "risk-model.yaml"


def test_anyone_means_the_operator_or_a_worker() -> None:
    text = stress._anyone("hSM_PERM & hloc=atWeldSpot & rloc!=inCell", 2)
    assert expr.parse(text) == expr.parse(
        "hSM_PERM & (hloc=atWeldSpot | hloc_w1=atWeldSpot | hloc_w2=atWeldSpot) & rloc!=inCell")
    away = stress._anyone("hloc!=inCell", 1)
    assert expr.parse(away) == expr.parse("hloc!=inCell & hloc_w1!=inCell")


def test_member_zero_is_the_case_study(tmp_path: Path) -> None:
    path = stress.generate(CASE_STUDY, 0, tmp_path / "w0")
    mdp = storm_mdp.build_file(str(path))
    assert (mdp.model.nr_states, mdp.model.nr_transitions) == (1161, 1535)  # the shipped controller's MDP


def test_member_with_two_workers(tmp_path: Path) -> None:
    path = stress.generate(CASE_STUDY, 2, tmp_path / "w2")
    cell = load_cell(tmp_path / "w2" / "risk-model.yaml")
    assert {"hloc_w1", "hloc_w2", "dntFlg_w2", "mntDone_w1"} <= set(cell.state_variables())
    text = path.read_text()
    for k in (1, 2):
        assert f"[h_enterCell_w{k}]" in text and f"[h_idle_w{k}]" in text
    hs = next(f for f in cell.factors if f.name == "HS")
    assert {"hloc", "hloc_w1", "hloc_w2"} <= hs.guard.names
    assert "h_approachWeldSpot_w2" in hs.mishap.actions


@pytest.mark.parametrize("workers", [-1])
def test_negative_worker_count_is_refused(workers: int, tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="workers"):
        stress.member(CASE_STUDY, workers, tmp_path)
