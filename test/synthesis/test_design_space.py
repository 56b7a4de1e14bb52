"""Naming configurations and constants on the command line."""

from __future__ import annotations

import pytest

from cobot_safety.model.cell import Cell
from cobot_safety.synthesis.generation.design_space import (
    UsageError,
    all_configurations,
    describe,
    label,
    parse_constants,
    parse_controller,
    slots,
)


def test_the_design_space_has_36_controllers_and_none(cell: Cell) -> None:
    assert [s.key for s in slots(cell)] == ["HC", "HCres", "HRW", "HS"]
    configs = all_configurations(cell)
    assert len(configs) == 37 and describe(cell, configs[0]) is None
    assert len({label(cell, c) for c in configs}) == 37


def test_controllers_by_name_or_index(cell: Cell) -> None:
    a = parse_controller(cell, "HC=HCSrmstIdleVis,HCres=HCres2,HRW=HRWmit2,HS=ssmon")
    b = parse_controller(cell, "HC=0,HCres=0,HRW=1,HS=2")
    assert a == b and describe(cell, a) == {"HC": "HCSrmstIdleVis", "HCres": "HCres2", "HRW": "HRWmit2", "HS": "ssmon"}
    assert not parse_controller(cell, "none").enabled


@pytest.mark.parametrize("text, message", [
    ("HC=HCSrmstIdleVis", "missing HCres, HRW, HS"),
    ("HC=bogus,HCres=0,HRW=0,HS=0", "HC expected one of HCSrmstIdleVis"),
    ("XX=1", "KEY one of HC, HCres, HRW, HS"),
    ("HC=0,HC=1,HCres=0,HRW=0,HS=0", "HC given twice"),
])
def test_bad_controllers(cell: Cell, text: str, message: str) -> None:
    with pytest.raises(UsageError, match=message):
        parse_controller(cell, text)


def test_constants(cell: Cell) -> None:
    assert parse_constants(cell, "T=30,alarmIntensity1=0.7,pf_lgtBar=0.05") == {"T": 30, "alarmIntensity1": 0.7, "pf_lgtBar": 0.05}


@pytest.mark.parametrize("text, message", [
    ("T=2.5", "T: expected an integer"),
    ("alarmIntensity1=0.99", r"expected a value in \[0.05, 0.95\]"),
    ("pf_lgtBar=-0.1", r"expected a value in \[0, 1\]"),
    ("pf_unknown=1", "unknown constant 'pf_unknown'"),
    ("T", "expected NAME=VALUE"),
    ("T=abc", "expected a number"),
])
def test_bad_constants(cell: Cell, text: str, message: str) -> None:
    with pytest.raises(UsageError, match=message):
        parse_constants(cell, text)
