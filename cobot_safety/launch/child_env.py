"""The environment a child process starts with.

The ROS wheels' bootstrapper (a .pth file) re-executes every Python of the venv
once with LD_LIBRARY_PATH extended, and marks that with
_ROS_WHEELS_BOOTSTRAP_COMPLETE=1. A child of our own interpreter can inherit
both and skip the re-exec. Any other program must not: a Python from another
venv would skip its own bootstrap and load our libraries.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Mapping
from pathlib import Path

BOOTSTRAP_MARKER = "_ROS_WHEELS_BOOTSTRAP_COMPLETE"
DISCOVERY_RANGE = "ROS_AUTOMATIC_DISCOVERY_RANGE"
DDS_PROFILES = "FASTRTPS_DEFAULT_PROFILES_FILE"


def runs_in_this_prefix(executable: str) -> bool:
    """True if `executable` is this interpreter or a script of this venv."""
    path = Path(executable)
    if not path.is_absolute():
        return False
    try:
        resolved = path.resolve()
        if resolved == Path(sys.executable).resolve():
            return True
        return path.parent == Path(sys.prefix) / "bin"
    except OSError:
        return False


def ros_isolation(domain_id: int, base: Mapping[str, str]) -> dict[str, str]:
    """The variables that put a process on our domain, keep discovery on this
    host unless the user chose otherwise (multicast to the LAN is neither
    needed nor polite for a simulation), and give its DDS participant the
    short lease of config/dds/fastdds.xml, so a killed node leaves the graph
    in 2 s rather than 20 (unless the user has a profile of their own)."""
    from cobot_safety.config.folder import ConfigFolder

    return {
        "ROS_DOMAIN_ID": str(domain_id),
        DISCOVERY_RANGE: base.get(DISCOVERY_RANGE, "LOCALHOST"),
        DDS_PROFILES: base.get(DDS_PROFILES, str(ConfigFolder.installed().dds_profile)),
    }


def child_environment(
    argv0: str,
    domain_id: int,
    extra: Mapping[str, str] | None = None,
    base: Mapping[str, str] | None = None,
) -> dict[str, str]:
    """Environment for a child running argv0 on domain_id."""
    env = dict(os.environ if base is None else base)
    if not runs_in_this_prefix(argv0):
        env.pop(BOOTSTRAP_MARKER, None)
        env.pop("LD_LIBRARY_PATH", None)
    env.update(ros_isolation(domain_id, env))
    # ament_index_python looks packages up here; the wheels install into the venv.
    env.setdefault("AMENT_PREFIX_PATH", sys.prefix)
    # Line-buffered output, so that prefixed log lines arrive as they happen.
    env["PYTHONUNBUFFERED"] = "1"
    env.update(extra or {})
    return env
