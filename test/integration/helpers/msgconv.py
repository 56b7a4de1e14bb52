"""Turn a ROS 2 message (rclpy's generated classes) into plain Python data.

rosidl_runtime_py, which has message_to_ordereddict, is not on PyPI; this is
the small part of it the message tests need: JSON-ready dicts for comparing what
one process sent with what another received. Field order follows the message
definition.
"""

from __future__ import annotations

import array
from typing import Any


def is_message(value: object) -> bool:
    """True for instances of rosidl-generated message classes."""
    return hasattr(type(value), "get_fields_and_field_types")


def to_plain(value: Any) -> Any:
    """Messages become dicts, sequences lists, bytes lists of ints; numbers,
    bools and strings stay as they are."""
    if is_message(value):
        return {name: to_plain(getattr(value, name)) for name in value.get_fields_and_field_types()}
    if isinstance(value, (bytes, bytearray)):
        return list(value)
    if isinstance(value, (list, tuple, array.array)):
        return [to_plain(v) for v in value]
    if hasattr(value, "tolist"):  # numpy arrays of fixed-size array fields
        return value.tolist()
    return value


def leaf_paths(plain: Any, prefix: str = "") -> dict[str, Any]:
    """Flatten a to_plain() result into {'header.stamp.sec': 3, ...}. Lists are
    leaves: a sequence field is one value."""
    if isinstance(plain, dict):
        out: dict[str, Any] = {}
        for key, value in plain.items():
            out.update(leaf_paths(value, f"{prefix}{key}."))
        return out
    return {prefix.rstrip("."): plain}
