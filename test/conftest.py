"""Shared fixtures. Nothing here is autouse: each test asks for what it needs."""

from __future__ import annotations

import shutil
import sys
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from cobot_safety.model.cell import Cell, load_cell

REPO = Path(__file__).resolve().parents[1]
TESTS = Path(__file__).resolve().parent
HELPERS = TESTS / "integration" / "helpers"
# Folders whose tests run graphs, processes or DDS, and judge them in wall time.
SYSTEM_FOLDERS = frozenset({"integration", "campaign", "launch"})


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line("markers", "system: uses DDS, child processes or wall-time bounds; "
                                       "`make test` runs these one at a time, after the others ran on every core")


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Mark as ``system`` every test of a system folder and every test that leases a ROS domain
    (the ros_* fixtures): a test that measures wall time or waits on DDS must not share the
    cores with other tests, or its bounds measure the load."""
    for item in items:
        folder = item.path.relative_to(TESTS).parts[0] if item.path.is_relative_to(TESTS) else ""
        if folder in SYSTEM_FOLDERS or any(name.startswith("ros_") for name in item.fixturenames):
            item.add_marker(pytest.mark.system)


@pytest.fixture(scope="session")
def cell() -> Cell:
    """The shipped work cell (config/workcell), loaded once for the whole session."""
    return load_cell(REPO / "config" / "workcell" / "risk-model.yaml")


@pytest.fixture
def broken(tmp_path: Path) -> Callable[[str, str, str], Path]:
    """Copy the work cell's model files, replace one text in one of them, return the risk model's path."""

    def make(file: str, old: str, new: str) -> Path:
        for name in ("risk-model.yaml", "process.yaml"):
            shutil.copy(REPO / "config" / "workcell" / name, tmp_path / name)
        target = tmp_path / file
        text = target.read_text()
        assert old in text, f"test setup: {old!r} not in {file}"
        target.write_text(text.replace(old, new, 1))
        return tmp_path / "risk-model.yaml"

    return make


@pytest.fixture
def ros_domain() -> Iterator[int]:
    """A ROS_DOMAIN_ID of this test's own, held until the test ends, so that
    DDS tests never hear each other or any other run on the host."""
    from cobot_safety.launch.domain import lease_domain_id

    with lease_domain_id() as lease:
        yield lease.domain_id


@pytest.fixture
def ros_child_env(ros_domain: int) -> dict[str, str]:
    """Environment for a child Python of this venv on the test's domain, with
    the test helper modules importable."""
    from cobot_safety.launch.child_env import child_environment

    env = child_environment(sys.executable, ros_domain)
    env["PYTHONPATH"] = str(HELPERS) + (":" + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    return env


@pytest.fixture(scope="module")
def ros_domain_module() -> Iterator[int]:
    """A ROS_DOMAIN_ID for a module's shared run (a module-scoped fixture cannot use ros_domain)."""
    from cobot_safety.launch.domain import lease_domain_id

    with lease_domain_id() as lease:
        yield lease.domain_id


@pytest.fixture(scope="module")
def ros_child_env_module(ros_domain_module: int) -> dict[str, str]:
    from cobot_safety.launch.child_env import child_environment

    env = child_environment(sys.executable, ros_domain_module)
    env["PYTHONPATH"] = str(HELPERS) + (":" + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    return env
