"""A warm campaign worker: `python -m cobot_safety.campaign.worker`, started by the local pool.

Reads one test per line on stdin (a TestJob as JSON), runs it in this process
(``runner.run_one``: a fresh node graph on a fresh leased domain) and answers
its result record as one JSON line; ends at the end of its input.  The
imports and the set-up (rclpy, the nodes' modules, the cell, the verifier)
are paid once, not once per test.  The answers go on a private copy of
stdout: the process's own stdout is pointed at stderr, so that whatever a
library prints cannot corrupt them.
"""

from __future__ import annotations

import json
import os
import sys
from functools import cache

from cobot_safety.campaign.runner import TestJob, run_one
from cobot_safety.config.folder import ConfigFolder
from cobot_safety.model.cell import Cell, load_cell


@cache
def warm_cell() -> Cell:
    """The cell (for the timelines), loaded once per process, with the modules every test imports."""
    import cobot_safety.run_graph  # noqa: F401  (rclpy, the twin, the recorder)
    import cobot_safety.verify.run  # noqa: F401

    return load_cell(ConfigFolder.installed().risk_model)


def main() -> int:
    answers = os.fdopen(os.dup(1), "w", buffering=1)
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    cell = warm_cell()
    for line in sys.stdin:
        if line.strip():
            result = run_one(TestJob.from_json(json.loads(line)), cell)
            answers.write(json.dumps(result) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
