"""The generated PRISM model: structure, settings and acceptance by Storm."""

from __future__ import annotations

import collections
import re

import pytest

from cobot_safety.model.cell import Cell
from cobot_safety.synthesis.generation.design_space import all_configurations, parse_controller
from cobot_safety.synthesis.generation.generator import Generator
from cobot_safety.synthesis.storm.engine import build, parse_program

BEST = "HC=HCSrmstIdleVis,HCres=HCres2,HRW=HRWmit2,HS=ssmon"


def actions(text: str) -> collections.Counter[str]:
    module = text[text.index("\nmodule"):text.index("endmodule")]
    return collections.Counter(re.findall(r"^\[(\w*)\]", module, re.M))


def test_command_structure_of_the_design_space(cell: Cell) -> None:
    counts = actions(Generator(cell).generate("mdp", configuration=parse_controller(cell, BEST)).text)
    assert sum(counts.values()) == 540
    # endangerments: one per relevant activity tuple
    assert counts["si_HSact"] == 7 and counts["si_HRWact"] == 3
    # safety-mode switches: modes x options
    assert counts["si_stoppedsafmod"] == 6
    # resumptions: 9 risk states of the other factors x 6 modes
    assert counts["si_HSressafmod"] == 54
    # activity resumption: 9 risk states x 9 activity tuples
    assert counts["s_HCresume2"] == 81
    assert counts["s_noopHSres"] == 1 and counts["s_noopHRWmit"] == 3


def test_resumption_applies_equation_2(cell: Cell) -> None:
    text = Generator(cell).generate("mdp", configuration=parse_controller(cell, BEST)).text
    line = next(ln for ln in text.splitlines() if ln.startswith("[si_HSressafmod]") and "HCp=inact" in ln
                and "(HRWp=mit|HRWp=res)" in ln and "safmod=normal " in ln)
    assert "(safmod'=pflim)" in line
    line = next(ln for ln in text.splitlines() if ln.startswith("[s_HCresume]") and "wact=welding & ract" not in ln)
    assert "(ract'=exchWrkp)&(wact'=idle)" in line


def test_a_mitigation_without_activity_switch_is_reported(cell: Cell) -> None:
    warnings = Generator(cell).warnings
    assert len(warnings) == 1 and "HCHguidAud" in warnings[0] and "mit1" in warnings[0]


def test_settings_differ_only_where_they_should(cell: Cell) -> None:
    gen = Generator(cell)
    mdp = gen.generate("mdp", configuration=parse_controller(cell, BEST)).text
    pdtmc = gen.generate("dtmc", open_parameters=True).text
    assert mdp.startswith("mdp\n") and pdtmc.startswith("dtmc\n")
    assert "const double alarmIntensity1 = 0.5;" in mdp
    assert re.search(r"^const double alarmIntensity1;", pdtmc, re.M)
    assert re.search(r"^const int dpHCmit;", pdtmc, re.M) and "const int dpHCmit = 0;" in mdp
    assert "const int dpHRWres = 0;" in pdtmc  # a single option is no decision


@pytest.mark.parametrize("setting", ["mdp", "dtmc"])
def test_storm_builds_the_generated_model(cell: Cell, setting: str) -> None:
    model = Generator(cell).generate(setting, {"T": 30}, configuration=parse_controller(cell, BEST))
    assert build(model).nr_states == 1461


def test_the_open_pdtmc_parses(cell: Cell) -> None:
    program = parse_program(Generator(cell).generate("dtmc", open_parameters=True))
    open_constants = {c.name for c in program.constants if not c.defined}
    assert open_constants == {"alarmIntensity1", "alarmIntensity2", "dpHCmit", "dpHCres", "dpHRWmit", "dpHSmit"}


def test_a_family_has_one_initial_state_per_configuration(cell: Cell) -> None:
    configs = all_configurations(cell)
    built = build(Generator(cell).generate("mdp", family=configs))
    assert int(built.states_with("init").sum()) == len(configs)
