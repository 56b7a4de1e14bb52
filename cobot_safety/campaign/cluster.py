"""Dask distributed: `campaign --cluster local:N` (an embedded LocalCluster) or `--cluster tcp://HOST:PORT`.

Each test is one task that runs it on a warm Dask worker (``run_task``) and
returns its result record; the client hears of the tasks as they complete
and hands the records on, so the campaign's folder is written on this machine
alone, atomically, and the store, the resume rule and the report stay as
they are.  The run leases its ROS_DOMAIN_ID inside the task, so a DDS engine
leases it on the worker's own machine, among that machine's own runs.

A worker lost mid-test (killed, its machine gone) is the scheduler's to
handle: it gives the task to another worker.  The task's first act is a start
event on the scheduler; the client counts the starts of each test of this
run, so a test that ran more than once is recorded once, with its
``attempts``.  Its folder is cleared by the attempt that succeeds
(``run_one`` starts from an empty folder).
"""

from __future__ import annotations

import logging
import os
import threading
import uuid
from collections import Counter
from collections.abc import Iterator, Sequence
from contextlib import ExitStack
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cobot_safety.campaign.runner import TestJob, record, run_one, set_error
from cobot_safety.campaign.worker import warm_cell

START_TOPIC = "cobot-campaign-start"
# Two tests in one process would share rclpy's default context and the process's stderr: a
# worker started with more than one thread still runs one test at a time.
_ONE_TEST_AT_A_TIME = threading.Lock()


def run_task(job: TestJob, run_id: str) -> dict[str, Any]:
    """The task: on a Dask worker, tell the scheduler the test starts, run it, return its record."""
    from distributed import get_worker

    with _ONE_TEST_AT_A_TIME:
        worker = get_worker()
        worker.log_event(START_TOPIC, {"run": run_id, "test": job.vector.index, "worker": worker.address,
                                       "pid": os.getpid()})
        return run_one(job, warm_cell())


@dataclass(frozen=True)
class Cluster:
    """Where the tests run: an existing scheduler's address, or an embedded cluster of ``workers`` processes."""

    address: str | None
    workers: int = 0

    @classmethod
    def parse(cls, text: str) -> Cluster:
        """``local:N`` or ``tcp://HOST:PORT`` (ValueError otherwise)."""
        if text.startswith("local:"):
            count = text.removeprefix("local:")
            if not count.isdigit() or int(count) < 1:
                raise ValueError(f"--cluster: expected local:N with N at least 1, found {text!r}")
            return cls(None, int(count))
        if "://" not in text:
            raise ValueError(f"--cluster: expected local:N or a scheduler's address (tcp://HOST:PORT), found {text!r}")
        return cls(text)

    def describe(self) -> str:
        return f"a local Dask cluster of {self.workers} workers" if self.address is None else f"the Dask scheduler {self.address}"

    def run(self, todo: Sequence[TestJob], _jobs: int) -> Iterator[dict[str, Any]]:
        """The tests' results as the cluster completes them (its workers decide how many run at once)."""
        from distributed import Client, LocalCluster, as_completed

        with ExitStack() as stack:
            if self.address is None:
                cluster = stack.enter_context(LocalCluster(n_workers=self.workers, threads_per_worker=1, processes=True,
                                                           dashboard_address=None, silence_logs=logging.ERROR))
                client = stack.enter_context(Client(cluster))
            else:
                client = stack.enter_context(Client(self.address))
            run_id = uuid.uuid4().hex
            starts: Counter[int] = Counter()

            def heard(event: tuple[float, dict[str, Any]]) -> None:
                _, start = event
                if start.get("run") == run_id:
                    starts[start["test"]] += 1

            client.subscribe_topic(START_TOPIC, heard)
            futures = {client.submit(run_task, job, run_id, key=f"cobot-test-{job.vector.index:03d}-{run_id}", pure=False): job
                       for job in todo}
            try:
                for future in as_completed(futures):
                    yield self._result(future, futures[future], starts)
            finally:
                client.unsubscribe_topic(START_TOPIC)
                client.cancel(list(futures))

    @staticmethod
    def _result(future: Any, job: TestJob, starts: Counter[int]) -> dict[str, Any]:
        try:
            result = future.result()
        except Exception as exc:  # the scheduler gave up on it (every worker it tried was lost)
            result = record(job, None, 0.0)
            set_error(result, Path(job.folder), f"the cluster could not run the test: {type(exc).__name__}: {exc}")
        result["attempts"] = max(1, starts[job.vector.index])
        return result
