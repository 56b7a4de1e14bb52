"""rosbag2 files with rosbags: the type store that knows the cell's messages, and bag metadata keys.

The standard messages come from rosbags' Jazzy store; cobot_msgs, and the UR
driver's ur_msgs and ur_dashboard_msgs (run_graph --robot ur records them), are
read from the .msg files that the build installed (share/<package>/msg), so a
bag written here carries the same definitions and type hashes as rosidl's.
"""

from __future__ import annotations

import os
import sys
from functools import lru_cache
from pathlib import Path
from typing import Any

# Custom data the snooper writes into the bag's metadata (one home for the keys).
META_SEED = "cobot_safety.seed"
META_SCENARIO = "cobot_safety.scenario"
META_WAITS = "cobot_safety.waits"
META_CONTROLLER = "cobot_safety.controller"
META_CONTROLLER_SHA256 = "cobot_safety.controller_sha256"
META_MODEL_MISMATCH = "cobot_safety.model_mismatch"  # --allow-model-mismatch: how the table's model differs
META_STEP = "cobot_safety.step"
META_COMMAND = "cobot_safety.command"


MSG_PACKAGES = ("cobot_msgs", "ur_msgs", "ur_dashboard_msgs")  # the interface packages msg_defs/ builds


def msg_folders(package: str = "cobot_msgs") -> list[Path]:
    """Where a package's installed .msg files are: every prefix of AMENT_PREFIX_PATH, and this one."""
    prefixes = [p for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p] + [sys.prefix]
    return [Path(p) / "share" / package / "msg" for p in dict.fromkeys(prefixes)]


@lru_cache(maxsize=1)
def typestore() -> Any:
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    types: dict[str, Any] = {}
    for package in MSG_PACKAGES:
        folder = next((f for f in msg_folders(package) if f.is_dir()), None)
        if folder is None:
            raise FileNotFoundError(f"expected the {package} .msg files in one of "
                                    + ", ".join(map(str, msg_folders(package))) + "; found none (run make setup)")
        for path in sorted(folder.glob("*.msg")):
            types.update(get_types_from_msg(path.read_text(), f"{package}/msg/{path.stem}"))
    store.register(types)
    return store


def log_origin(reader: Any) -> int:
    """A bag's start, the first log time [ns] (0 for a bag without messages), from an open Reader.

    Every time read from a bag is taken relative to it: a lockstep bag's log times are sim
    time from 0, a live bag's ROS time (some 1.8e9 s), and both read the same."""
    return int(reader.start_time) if reader.message_count else 0


def custom_data(bag: Path) -> dict[str, str]:
    """The custom data of a bag's metadata.yaml (rosbags' Reader does not expose it)."""
    import yaml

    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml's, where PyYAML has it: a campaign reads every bag's
    info = yaml.load((Path(bag) / "metadata.yaml").read_text(), Loader=loader).get("rosbag2_bagfile_information", {})  # noqa: S506
    return {str(k): str(v) for k, v in (info.get("custom_data") or {}).items()}
