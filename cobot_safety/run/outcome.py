"""How the nodes of a run ended, as both hosts (one process, or one process per node) tell it.

The composed host and the separate-process host end a run differently (the
clock's verdict; the launcher's exit code), but the summary needs the same
few facts from either, so both return a ``RunOutcome`` and the summary does
not care which host ran the nodes.
"""

from __future__ import annotations

from dataclasses import dataclass, field

EXIT_FAILED = 1  # a node failed or messages were lost


@dataclass(frozen=True)
class RunOutcome:
    ok: bool
    reason: str
    exit_code: int  # 0 when ok; the launcher's code for separate processes
    processes: int  # how many processes the nodes ran in
    killed: dict[str, float] = field(default_factory=dict)  # node -> sim time a kill fault ended it
    # node -> how it ended, for a node that ended unplanned while the others went on
    # ("killed by SIGKILL", "exit code 1"); the run fails, though it may have completed
    died: dict[str, str] = field(default_factory=dict)
    # nodes whose part of the run was complete but whose teardown hung; reported, not a failure
    teardown_hangs: list[str] = field(default_factory=list)
