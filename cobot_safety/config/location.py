"""Where the installed configuration is: ``<prefix>/share/cobot_safety/config``.

setup.py installs config/ there, as ament_python packages install their share
files; the Makefile links the checkout's config/ there for the editable
install.  Nothing looks at the checkout's layout, so ``pip install .`` into any
prefix works.  ``COBOT_SAFETY_CONFIG`` points at another folder (a cell of your
own); ``AMENT_PREFIX_PATH`` prefixes are searched too.  What is in the folder
is cobot_safety.config.folder's business.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

PACKAGE = "cobot_safety"
ENV_VARIABLE = "COBOT_SAFETY_CONFIG"
SHARE = Path("share") / PACKAGE / "config"


class ConfigNotFound(FileNotFoundError):
    """No installed configuration; says where it looked."""


def _candidates() -> list[Path]:
    places: list[Path] = []
    package = Path(__file__).resolve().parents[1]  # <...>/cobot_safety
    if package.parent.name in ("site-packages", "dist-packages"):
        places.append(package.parents[3] / SHARE)  # <prefix>/lib/pythonX.Y/site-packages/cobot_safety
    places.append(Path(sys.prefix) / SHARE)
    for prefix in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep):
        if prefix:
            places.append(Path(prefix) / SHARE)
    return places


def config_dir() -> Path:
    """The configuration folder; raises ConfigNotFound naming every place it tried."""
    override = os.environ.get(ENV_VARIABLE)
    if override:
        path = Path(override)
        if not path.is_dir():
            raise ConfigNotFound(f"{ENV_VARIABLE}={override}: expected a configuration folder, found none")
        return path
    tried = _candidates()
    for path in tried:
        if path.is_dir():
            return path
    raise ConfigNotFound(
        "expected the cobot_safety configuration installed in one of "
        + ", ".join(str(p) for p in dict.fromkeys(tried))
        + f", found none (reinstall the package, or set {ENV_VARIABLE})")
