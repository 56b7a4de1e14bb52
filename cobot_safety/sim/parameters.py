"""A node's settings as ROS parameters: declared with the config files' values as defaults.

So a ROS user sets them the usual way (``--ros-args -p name:=value``,
``--params-file FILE``) and sees them with ``ros2 param``, lockstep and live
alike (both hosts are rclpy nodes).  A value the node cannot run with is
refused at start, naming the parameter (:class:`ParameterError`, exit 2).

The parameters are read once, at start, so they are declared read-only: a
``ros2 param set`` while the node runs is refused instead of seeming to work.
They are dynamically typed so that a params file's ``1`` for a number of
seconds is taken as ``1.0``, and a wrong type gets the same clear refusal as a
wrong value, not rclpy's type exception.

A command-line option that a parameter mirrors (``--controller``) and the
parameter must not disagree silently: the option gives the parameter's
default, a parameter given as well must say the same (:class:`Mirrored`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from rcl_interfaces.msg import ParameterDescriptor


class ParameterError(ValueError):
    """A parameter's value refused; ``node`` is the node's name, for the error line."""

    def __init__(self, node: str, name: str, expected: str, found: Any) -> None:
        super().__init__(f"parameter {name}: expected {expected}, found {found!r}")
        self.node = node
        self.name = name


@dataclass(frozen=True)
class Check:
    """What a parameter accepts: ``accept`` returns the value to run with, or None to refuse it."""

    expected: str  # for the error: "a number > 0"
    accept: Callable[[Any], Any]


def _number(value: Any) -> float | None:
    if isinstance(value, bool) or not isinstance(value, int | float):
        return None
    return float(value)


def _at_least(low: float, strict: bool) -> Callable[[Any], float | None]:
    def accept(value: Any) -> float | None:
        x = _number(value)
        return x if x is not None and (x > low if strict else x >= low) else None
    return accept


def _count(value: Any) -> int | None:
    return value if isinstance(value, int) and not isinstance(value, bool) and value >= 1 else None


POSITIVE = Check("a number > 0", _at_least(0.0, strict=True))
NON_NEGATIVE = Check("a number >= 0", _at_least(0.0, strict=False))
COUNT = Check("an integer >= 1", _count)
SWITCH = Check("true or false", lambda v: v if isinstance(v, bool) else None)


def one_of(*choices: str) -> Check:
    return Check(f"one of {', '.join(choices)}", lambda v: v if v in choices else None)


def text(expected: str) -> Check:
    """A text that must not be empty (a file, a folder)."""
    return Check(expected, lambda v: v if isinstance(v, str) and v else None)


@dataclass(frozen=True)
class Mirrored:
    """A command-line option that a parameter mirrors: its flag and its value (None: not given)."""

    flag: str
    given: Any | None


def declare(node: Any, name: str, default: Any, check: Check, description: str,
            mirrors: Mirrored | None = None) -> Any:
    """Declare ``name`` on the rclpy ``node`` and return its checked value.  The default is
    ``default`` (the config file's value), or the value of the option it ``mirrors`` if that
    was given; a parameter given as well must then say the same."""
    given = mirrors.given if mirrors is not None else None
    descriptor = ParameterDescriptor(description=description, read_only=True, dynamic_typing=True)
    value = node.declare_parameter(name, default if given is None else given, descriptor).value
    accepted = check.accept(value)
    if accepted is None:
        raise ParameterError(node.get_name(), name, check.expected, value)
    if mirrors is not None and given is not None and accepted != given:
        raise ParameterError(node.get_name(), name, f"{given!r} as {mirrors.flag} says (or give only one of them)",
                             value)
    return accepted
