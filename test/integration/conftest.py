"""Twin runs that tests in more than one module read (the domain fixtures are in test/conftest.py)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from twin_run import run_graph

HELPERS = Path(__file__).resolve().parent / "helpers"


@pytest.fixture(scope="session")
def run_without_controller(tmp_path_factory) -> tuple[subprocess.CompletedProcess[str], dict[str, Any] | None, Path]:
    """Use case U composed with no safety controller, verified, the whole cycle: accidents, failed
    properties and people near the welder.  The twin graph's test reads the run, the time base's
    tests its bag; one run serves both."""
    from cobot_safety.launch.child_env import child_environment
    from cobot_safety.launch.domain import lease_domain_id

    bag = tmp_path_factory.mktemp("without_controller") / "bag"
    with lease_domain_id() as lease:
        env = child_environment(sys.executable, lease.domain_id)
        env["PYTHONPATH"] = str(HELPERS) + (":" + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
        done, summary = run_graph("--compose", "--controller", "none", "--verify", "--bag", str(bag), "--domain-id",
                                  str(lease.domain_id), env=env)
    return done, summary, bag
