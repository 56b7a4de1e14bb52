"""`make setup` on a tree that is already set up does nothing at all."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
VENV = REPO / ".venv"


def _make_env() -> dict[str, str]:
    """The user's environment, minus what this test's own interpreter added
    (the ROS bootstrap) and the outer make's jobserver; command-line variables
    such as PYTHON=... given to the outer make are kept."""
    env = dict(os.environ)
    for key in ("_ROS_WHEELS_BOOTSTRAP_COMPLETE", "LD_LIBRARY_PATH", "MAKELEVEL", "MFLAGS"):
        env.pop(key, None)
    flags = [w for w in env.pop("MAKEFLAGS", "").split() if not w.startswith("--jobserver")]
    if flags:
        env["MAKEFLAGS"] = " ".join(flags)
    return env


def _snapshot(root: Path) -> dict[str, tuple[int, int]]:
    out = {}
    for dirpath, dirnames, filenames in os.walk(root):
        for name in filenames + dirnames:
            path = Path(dirpath, name)
            st = path.lstat()
            out[str(path.relative_to(root))] = (st.st_mtime_ns, st.st_size)
    return out


@pytest.fixture(scope="module")
def set_up_tree() -> Path:
    if not (VENV / ".stamp-project").exists():
        pytest.skip(
            "no .venv made by `make setup` in this checkout (run the tests with `make test`)"
        )
    return REPO


def test_make_q_setup_reports_up_to_date(set_up_tree: Path) -> None:
    done = subprocess.run(
        ["make", "-q", "setup"],
        cwd=set_up_tree,
        env=_make_env(),
        capture_output=True,
        text=True,
        timeout=60,
    )
    if done.returncode != 0:
        plan = subprocess.run(
            ["make", "-n", "setup"],
            cwd=set_up_tree,
            env=_make_env(),
            capture_output=True,
            text=True,
            timeout=60,
        ).stdout
        pytest.fail(
            f"expected `make -q setup` to exit 0, found {done.returncode}; make would run:\n{plan}"
        )


def test_second_make_setup_modifies_nothing_in_the_venv(set_up_tree: Path) -> None:
    before = _snapshot(VENV)
    done = subprocess.run(
        ["make", "setup"],
        cwd=set_up_tree,
        env=_make_env(),
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    after = _snapshot(VENV)
    changed = sorted(p for p in before.keys() | after.keys() if before.get(p) != after.get(p))
    assert not changed, f"make setup changed {len(changed)} paths in .venv, e.g. {changed[:10]}"
    assert "Nothing to be done" in done.stdout or done.stdout.strip() == "", done.stdout
