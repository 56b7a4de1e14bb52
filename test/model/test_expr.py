"""The PRISM expression parser used for validation and run-time predicates."""

from __future__ import annotations

import pytest

from cobot_safety.model import expr as ex


def test_precedence_and_evaluation() -> None:
    tree = ex.parse("a=1 | b=2 & !c")
    assert ex.evaluate(tree, {"a": 0, "b": 2, "c": False}) is True
    assert ex.evaluate(tree, {"a": 0, "b": 2, "c": True}) is False
    assert ex.evaluate(ex.parse("1 + 2 * 3 - 4 / 2"), {}) == 5
    assert ex.evaluate(ex.parse("x=1 ? 0.5 : (y>2 ? 1 : 0)"), {"x": 0, "y": 3}) == 1
    assert ex.evaluate(ex.parse("mod(token+1, ag)"), {"token": 1, "ag": 2}) == 0


def test_formulas_are_expanded_when_evaluating() -> None:
    env = {"inSGA": ex.parse("hloc=2 | hloc=3"), "hloc": 3}
    assert ex.evaluate(ex.parse("!inSGA"), env) is False


def test_names_ignore_keywords_and_functions() -> None:
    assert ex.names(ex.parse("min(a, b) > 0 & true & rngDet!=far")) == {"a", "b", "rngDet", "far"}


def test_render_round_trips() -> None:
    text = "(HSp=act | HSp=mit1) & !(notif=leaveArea) => x <= 2.5"
    tree = ex.parse(text)
    assert ex.parse(ex.render(tree)) == tree


@pytest.mark.parametrize(
    "text, message, column",
    [
        ("a & & b", "expected a value", 5),
        ("(a | b", "expected ')'", 7),
        ("a = 1 )", "unexpected ')'", 7),
        ("a # b", "unexpected character '#'", 3),
        ("x ? 1", "expected ':'", 6),
        ("   ", "empty expression", 1),
    ],
)
def test_errors_name_the_column(text: str, message: str, column: int) -> None:
    with pytest.raises(ex.ExprError) as err:
        ex.parse(text)
    assert message in err.value.message
    assert err.value.column == column
