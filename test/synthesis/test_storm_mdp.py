"""Storm's figures of an MDP whose controller is a nondeterministic choice (Table 4's setting).

A five-state MDP, small enough to work out by hand: from the start the
process enters the risk region (0.9) or skips it (0.1); in the region the
controller goes fast (reward 5, an accident with 0.2) or slow (reward 1,
safe); then the cycle finishes.  And the models the paper's author generated
with YAP for Table 4, where they are present.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from cobot_safety.synthesis.storm import mdp as storm_mdp
from cobot_safety.synthesis.storm.engine import StormError

TOY = """mdp
module m
  s : [0..4] init 0;
  [go]   s=0 -> 0.9:(s'=1) + 0.1:(s'=2);
  [fast] s=1 -> 0.8:(s'=4) + 0.2:(s'=3);
  [slow] s=1 -> (s'=2);
  [fin]  s=2 -> (s'=4);
  [stay] s=3 -> true;
  [done] s=4 -> true;
endmodule
label "ANYREC" = s=1;
label "MISHAP" = s=3;
label "ACCIDENT" = s=3;
label "SAFE" = s=2 | s=4;
label "hFINAL_CUSTOM" = s=4;
rewards "potential"
  [fast] true : 5;
  [slow] true : 1;
  [fin] true : 1;
endrewards
"""

REFERENCE = Path(__file__).resolve().parents[2].parent / "shared" / "reference" / "hrc-increments" / "generated"
# states / transitions of each increment as PRISM 4.8.1 builds it (the reference's README)
SIZES = {"01": (338, 1084), "02": (1034, 3781), "03": (1207, 4197), "04": (7605, 35573),
         "05": (21001, 105498), "06": (21685, 106937), "07": (17149, 86847)}


@pytest.fixture(scope="module")
def toy(tmp_path_factory: pytest.TempPathFactory) -> storm_mdp.Mdp:
    path = tmp_path_factory.mktemp("mdp") / "toy.pm"
    path.write_text(TOY)
    return storm_mdp.build_file(str(path))


def test_figures_of_the_model(toy: storm_mdp.Mdp) -> None:
    f = storm_mdp.figures(toy)
    assert (f.states, f.transitions, f.unsafe_region) == (5, 8, 1)
    assert f.mishap_freedom is not None
    assert f.mishap_freedom.min == pytest.approx(0.8) and f.mishap_freedom.max == pytest.approx(0.8)
    assert (f.finish_min, f.finish_max) == (pytest.approx(0.82), pytest.approx(1.0))


def test_pareto_curve_and_lexicographic_policy(toy: storm_mdp.Mdp) -> None:
    result = storm_mdp.synthesise(toy, storm_mdp.QUERIES["a"])
    assert [tuple(round(x, 3) for x in p) for p in result.pareto] == [(1.9, 1.0), (4.6, 0.82)]
    assert result.achieved == (pytest.approx(1.9), pytest.approx(1.0))  # slow: finishing first, then the reward
    assert result.point == pytest.approx((1.9, 1.0), abs=1e-3)
    assert result.figures.mishap_freedom is not None and result.figures.mishap_freedom.min == pytest.approx(1.0)
    assert result.figures.states == 4  # the accident state is unreachable under the policy


def test_query_of_one_objective_is_refused(toy: storm_mdp.Mdp) -> None:
    with pytest.raises(ValueError, match="multi"):
        storm_mdp.synthesise(toy, 'R{"potential"}max=? [ C ]')


@pytest.mark.skipif(not REFERENCE.is_dir(), reason=f"the Table 4 reference models are not at {REFERENCE}")
@pytest.mark.parametrize("increment", ["01", "04", "07"])
def test_reference_increments(increment: str, tmp_path: Path) -> None:
    """Storm builds the author's models at PRISM's sizes; each policy reaches its curve's end."""
    path = tmp_path / f"{increment}.pm"
    path.write_text(storm_mdp.storm_readable((REFERENCE / f"{increment}-mdp.pm").read_text()))
    mdp = storm_mdp.build_file(str(path))
    f = storm_mdp.figures(mdp)
    assert (f.states, f.transitions) == SIZES[increment]
    assert 0 < f.unsafe_region < f.states and f.mishap_freedom is not None
    for query in storm_mdp.QUERIES.values():
        result = storm_mdp.synthesise(mdp, query)
        assert result.pareto, query
        assert result.achieved == pytest.approx(result.point, rel=1e-3), query
        assert not any(q[0] > result.achieved[0] * 1.001 and q[1] > result.achieved[1] * 1.001 for q in result.pareto)


def test_storm_readable_negation() -> None:
    assert storm_mdp.storm_readable("a & !rloc=sharedTbl | !(x=1)") == "a & !(rloc=sharedTbl) | !(x=1)"
    assert re.fullmatch(r"[^!]*", storm_mdp.storm_readable("x != y")) is None  # != is left alone
    assert storm_mdp.storm_readable("x != y") == "x != y"


def test_pareto_of_one_objective_is_refused(toy: storm_mdp.Mdp) -> None:
    with pytest.raises(ValueError, match="two objectives"):
        storm_mdp.pareto(toy, 'Pmax=? [ F "hFINAL_CUSTOM" ]')


def test_a_model_without_the_region_labels_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "unlabelled.pm"
    path.write_text(TOY.replace('label "ANYREC" = s=1;\n', ""))
    with pytest.raises(StormError, match="ANYREC"):
        storm_mdp.figures(storm_mdp.build_file(str(path)))
