"""The decision on a finite trace: PASS, FAIL only where the trace decides it, INCONCLUSIVE otherwise."""

from __future__ import annotations

import mtl
import pytest

from cobot_safety.verify.check import check
from cobot_safety.verify.properties import Property


def prop(text: str) -> Property:
    return Property("p", None, "", text, mtl.parse(text), None)


RESPONSE = "G(a -> F[0,1](b))"


def test_a_bounded_response_met_in_time_passes() -> None:
    assert check(prop(RESPONSE), {"a": [(0.0, False), (5.0, True)], "b": [(0.0, False), (5.5, True)]}, 10.0).verdict == "PASS"


def test_a_bounded_response_missed_with_the_window_inside_the_trace_fails_where_it_was_asked() -> None:
    v = check(prop(RESPONSE), {"a": [(0.0, False), (5.0, True), (5.1, False)], "b": [(0.0, False)]}, 10.0)
    assert (v.verdict, v.first_violation) == ("FAIL", 5.0)


def test_a_bounded_response_whose_window_outlives_the_trace_is_inconclusive() -> None:
    v = check(prop(RESPONSE), {"a": [(0.0, False), (5.0, True), (5.1, False)], "b": [(0.0, False)]}, 5.5)
    assert v.verdict == "INCONCLUSIVE" and v.first_violation is None and v.open_since == 5.0
    assert "b became 1" in v.obligation and "5.50 s" in v.obligation


@pytest.mark.parametrize(("after", "verdict"), [(0.999, "PASS"), (1.001, "FAIL")])
def test_the_bound_of_a_response_is_its_length(after, verdict) -> None:
    data = {"a": [(0.0, False), (2.0, True), (2.1, False)], "b": [(0.0, False), (2.0 + after, True), (3.5, False)]}
    assert check(prop(RESPONSE), data, 10.0).verdict == verdict


def test_an_eventuality_never_met_is_inconclusive_never_pass() -> None:
    v = check(prop("F(c)"), {"c": [(0.0, False)]}, 10.0)
    assert v.verdict == "INCONCLUSIVE" and "c became 1" in v.obligation
    assert check(prop("F(c)"), {"c": [(0.0, False), (9.0, True)]}, 10.0).verdict == "PASS"


def test_an_until_is_decided_once_its_deadline_came() -> None:
    formula = prop("G(a -> (~c U b))")  # what a asks for must come before c
    asked = [(0.0, False), (1.0, True), (1.1, False)]
    v = check(formula, {"a": asked, "b": [(0.0, False)], "c": [(0.0, False), (3.0, True)]}, 4.0)
    assert (v.verdict, v.first_violation) == ("FAIL", 1.0)
    assert check(formula, {"a": asked, "b": [(0.0, False)], "c": [(0.0, False)]}, 4.0).verdict == "INCONCLUSIVE"
    assert check(formula, {"a": asked, "b": [(0.0, False), (2.0, True)], "c": [(0.0, False), (3.0, True)]},
                 4.0).verdict == "PASS"


def test_a_safety_violation_fails_at_its_time_even_at_the_end() -> None:
    v = check(prop("G(x)"), {"x": [(0.0, True), (9.9, False)]}, 10.0)
    assert (v.verdict, v.first_violation) == ("FAIL", 9.9)


def test_values_a_microsecond_apart_are_all_seen() -> None:
    """A controller turn passes through phases at one sim time; the trace keeps each a microsecond apart."""
    v = check(prop("G(~m)"), {"m": [(0.0, False), (2.0, True), (2.000001, False)]}, 5.0)
    assert (v.verdict, v.first_violation) == ("FAIL", 2.0)
