"""ur_msgs and ur_dashboard_msgs as built here are the driver's: the same fields, constants
and RIHS01 type hashes (pinned in ur_types, where the upstream sources are named)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from rosidl_generator_type_description import calculate_type_hash

from .rosidl_hash import SHARE, hashes_of
from .ur_types import CONSTANTS, FIELDS, INTERFACE_FILES, UPSTREAM_HASHES, python_class

MSG_DEFS = Path(__file__).resolve().parents[2] / "msg_defs"


def _installed_description(package: str, kind: str, stem: str) -> dict:
    """The type description JSON that the build generated and installed into the venv, as rosidl wrote it."""
    path = SHARE / package / kind / f"{stem}.json"
    return json.loads(path.read_text(encoding="utf-8"))


def _sources(package: str) -> dict[str, str]:
    """The package's interface files in msg_defs/, as {"msg/X.msg": text}."""
    return {
        f"{kind}/{stem}.{kind}": (MSG_DEFS / package / kind / f"{stem}.{kind}").read_text(encoding="utf-8")
        for pkg, kind, stem in INTERFACE_FILES if pkg == package
    }


@pytest.mark.parametrize("type_name", sorted(FIELDS))
def test_fields_are_the_drivers_in_order(type_name: str) -> None:
    fields = python_class(type_name).get_fields_and_field_types()
    assert list(fields.items()) == list(FIELDS[type_name].items())


@pytest.mark.parametrize("type_name", sorted(FIELDS))
def test_constants_are_the_drivers(type_name: str) -> None:
    cls = python_class(type_name)
    meta = type(cls)
    constants = getattr(meta, f"_{meta.__name__}__constants")
    assert constants == CONSTANTS.get(type_name, {})


def test_the_packages_define_exactly_the_pinned_types() -> None:
    defined = set()
    for package, kind, stem in INTERFACE_FILES:
        defined.update(e["type_name"] for e in _installed_description(package, kind, stem)["type_hashes"])
    ours = {name for name in defined if name.split("/")[0] in ("ur_msgs", "ur_dashboard_msgs")}
    assert ours == set(UPSTREAM_HASHES)
    for package in ("ur_msgs", "ur_dashboard_msgs"):
        on_disk = {(p.parent.name, p.stem) for p in (MSG_DEFS / package).glob("*/*") if p.suffix in (".msg", ".srv")}
        assert on_disk == {(k, s) for pkg, k, s in INTERFACE_FILES if pkg == package}


@pytest.mark.parametrize("package,kind,stem", INTERFACE_FILES)
def test_the_built_hashes_are_the_upstream_ones(package: str, kind: str, stem: str) -> None:
    description = _installed_description(package, kind, stem)
    listed = {e["type_name"]: e["hash_string"] for e in description["type_hashes"]}
    top = f"{package}/{kind}/{stem}"
    # the hash the build wrote is rosidl's hash of the description it wrote next to it
    assert calculate_type_hash(description["type_description_msg"]) == listed[top]
    for type_name, upstream in UPSTREAM_HASHES.items():
        if type_name in listed:
            assert listed[type_name] == upstream, type_name


@pytest.mark.parametrize("package", ["ur_msgs", "ur_dashboard_msgs"])
def test_the_sources_hash_to_the_pins_outside_the_build(tmp_path: Path, package: str) -> None:
    computed = hashes_of(tmp_path, package, _sources(package))
    ours = {name: value for name, value in computed.items() if name.startswith(f"{package}/")}
    assert ours == {name: value for name, value in UPSTREAM_HASHES.items() if name.startswith(f"{package}/")}


@pytest.mark.parametrize("file,old,new,changed", [
    ("msg/Digital.msg", "bool state", "uint8 state", "ur_msgs/msg/Digital"),
    ("msg/Analog.msg", "uint8 domain", "uint8 range", "ur_msgs/msg/Analog"),
    ("msg/IOStates.msg", "Digital[] flag_states", "Digital[<=18] flag_states", "ur_msgs/msg/IOStates"),
    ("srv/SetSpeedSliderFraction.srv", "float64 speed_slider_fraction", "float32 speed_slider_fraction",
     "ur_msgs/srv/SetSpeedSliderFraction_Request"),
    ("srv/SetIO.srv", "int8 pin\n", "uint8 pin\n", "ur_msgs/srv/SetIO_Request"),
])
def test_a_changed_field_changes_the_hash(tmp_path: Path, file: str, old: str, new: str, changed: str) -> None:
    sources = _sources("ur_msgs")
    assert old in sources[file], f"test setup: {old!r} not in {file}"
    sources[file] = sources[file].replace(old, new, 1)
    computed = hashes_of(tmp_path, "ur_msgs", sources)
    assert computed[changed] != UPSTREAM_HASHES[changed]
    if changed in ("ur_msgs/msg/Digital", "ur_msgs/msg/Analog"):  # and every type that holds it
        assert computed["ur_msgs/msg/IOStates"] != UPSTREAM_HASHES["ur_msgs/msg/IOStates"]


def test_a_changed_constant_keeps_the_hash(tmp_path: Path) -> None:
    """Why the constants are pinned on their own: RIHS01 does not see them."""
    sources = _sources("ur_dashboard_msgs")
    sources["msg/SafetyMode.msg"] = sources["msg/SafetyMode.msg"].replace("REDUCED=2", "REDUCED=20")
    computed = hashes_of(tmp_path, "ur_dashboard_msgs", sources)
    assert computed["ur_dashboard_msgs/msg/SafetyMode"] == UPSTREAM_HASHES["ur_dashboard_msgs/msg/SafetyMode"]


def test_the_projects_safety_mode_codes_are_the_messages() -> None:
    """UrSafety, which the adapter reads and the twin's UR face reports, is SafetyMode's constants, all of them."""
    from cobot_safety.ur_adapter.status import UrSafety

    assert {m.name: m.value for m in UrSafety} == CONSTANTS["ur_dashboard_msgs/msg/SafetyMode"]
