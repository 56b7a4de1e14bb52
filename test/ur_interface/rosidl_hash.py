"""RIHS01 hashes computed from .msg/.srv text by rosidl's own code, outside the build.

The same steps `rosidl_generate_interfaces` runs (rosidl_adapter turns the text
into IDL, rosidl_generator_type_description serialises and hashes it), so a test
can hash an edited copy of a definition and see the pin fail.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from rosidl_adapter.msg import convert_msg_to_idl
from rosidl_adapter.srv import convert_srv_to_idl
from rosidl_generator_type_description import generate_type_hash

SHARE = Path(sys.prefix) / "share"
# What a service's implicit Event type refers to, from the installed wheels.
SERVICE_INCLUDES = ("service_msgs", "builtin_interfaces")


def hashes_of(workdir: Path, package: str, sources: dict[str, str]) -> dict[str, str]:
    """Type name -> RIHS01 hash of every type that `sources` ({"msg/X.msg": text, ...}) define."""
    source_dir, idl_dir, json_dir = (workdir / part / package for part in ("src", "idl", "json"))
    idl_tuples = []
    for relative, text in sources.items():
        path = Path(relative)
        (source_dir / path).parent.mkdir(parents=True, exist_ok=True)
        (source_dir / path).write_text(text, encoding="utf-8")
        (idl_dir / path.parent).mkdir(parents=True, exist_ok=True)
        convert = convert_srv_to_idl if path.suffix == ".srv" else convert_msg_to_idl
        convert(source_dir, package, path, idl_dir / path.parent)
        idl_tuples.append(f"{idl_dir}:{path.with_suffix('.idl').as_posix()}")
    arguments = workdir / f"{package}_type_description_args.json"
    arguments.write_text(json.dumps({
        "package_name": package,
        "output_dir": str(json_dir),
        "idl_tuples": idl_tuples,
        "include_paths": [f"{dep}:{SHARE / dep}" for dep in SERVICE_INCLUDES],
    }), encoding="utf-8")
    hashes: dict[str, str] = {}
    for generated in generate_type_hash(str(arguments)):
        for entry in json.loads(Path(generated).read_text(encoding="utf-8"))["type_hashes"]:
            hashes[entry["type_name"]] = entry["hash_string"]
    return hashes
