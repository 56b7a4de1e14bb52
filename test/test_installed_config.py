"""`pip install .` outside the checkout installs config/ as share files, and the package finds them."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def test_a_wheel_installed_into_another_prefix_finds_its_config(tmp_path: Path) -> None:
    # Build from a copy, so that the build leaves nothing in the checkout.
    source = tmp_path / "source"
    shutil.copytree(REPO, source, ignore=shutil.ignore_patterns(".git", ".venv", "build", "*.egg-info", "__pycache__"))
    wheels = tmp_path / "wheels"
    build = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w", str(wheels), str(source)],
        capture_output=True, text=True, timeout=300)
    assert build.returncode == 0, build.stderr
    prefix = tmp_path / "prefix"
    install = subprocess.run(
        # --ignore-installed: never uninstall the venv's own (editable) cobot_safety on the way
        [sys.executable, "-m", "pip", "install", "--no-deps", "--ignore-installed", "-q", "--prefix", str(prefix),
         *map(str, wheels.glob("*.whl"))],
        capture_output=True, text=True, timeout=300)
    assert install.returncode == 0, install.stderr
    site = next(prefix.glob("lib/python3*/site-packages"))
    # -S: no site hooks, so neither the venv's editable install nor the checkout is on the path.
    probe = ("import sys; sys.path.insert(0, sys.argv[1]); import cobot_safety.config.location as p; "
             "print(p.__file__); print(p.config_dir())")
    done = subprocess.run([sys.executable, "-S", "-c", probe, str(site)], cwd=tmp_path,
                          capture_output=True, text=True, timeout=60, env={"PATH": "/usr/bin:/bin"})
    assert done.returncode == 0, done.stderr
    module, config = done.stdout.split()
    assert Path(module).is_relative_to(site)
    assert Path(config) == prefix / "share" / "cobot_safety" / "config"
    assert (Path(config) / "workcell" / "risk-model.yaml").read_text() == (REPO / "config" / "workcell" / "risk-model.yaml").read_text()
    assert (Path(config) / "interface.yaml").is_file()
