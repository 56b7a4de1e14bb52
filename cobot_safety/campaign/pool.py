"""The local pool: ``--jobs`` warm worker processes on this machine, each running test after test.

A worker (``python -m cobot_safety.campaign.worker``) pays for the imports and
the set-up once; each test is still a fresh node graph on a fresh leased
domain.  A worker is its own process group and dies with the campaign
(PR_SET_PDEATHSIG), so an interrupted campaign leaves no run behind to write
into a folder that the restart clears.  A worker that dies mid-test, or a
test that outlasts ``RUN_TIMEOUT_S``, makes that test an error, as a child
run that crashed did; the next test gets a new worker.
"""

from __future__ import annotations

import json
import os
import queue
import select
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ThreadPoolExecutor, wait
from pathlib import Path
from typing import IO, Any

from cobot_safety.campaign.runner import TestJob, record, set_error
from cobot_safety.launch.children import parent_death_hook

RUN_TIMEOUT_S = 900.0
WORKER_MODULE = "cobot_safety.campaign.worker"


_DIE_WITH_CAMPAIGN = parent_death_hook(signal.SIGKILL)


class WarmWorker:
    """One worker process: a job goes in as a JSON line, its result record comes back as one."""

    def __init__(self) -> None:
        self.process = subprocess.Popen([sys.executable, "-m", WORKER_MODULE], stdin=subprocess.PIPE,
                                        stdout=subprocess.PIPE, text=True, start_new_session=True,
                                        preexec_fn=_DIE_WITH_CAMPAIGN)
        self.timed_out = False

    def run(self, job: TestJob, timeout: float) -> dict[str, Any] | None:
        """The record, or None if the worker died or timed out (it is then gone)."""
        stdin, stdout = self._pipes()
        try:
            stdin.write(json.dumps(job.to_json()) + "\n")
            stdin.flush()
        except BrokenPipeError:
            return None
        ready, _, _ = select.select([stdout], [], [], timeout)
        self.timed_out = not ready
        line = stdout.readline() if ready else ""
        if not line:
            self.kill()
            return None
        return json.loads(line)

    def _pipes(self) -> tuple[IO[str], IO[str]]:
        assert self.process.stdin is not None and self.process.stdout is not None
        return self.process.stdin, self.process.stdout

    def exit_code(self) -> int | None:
        return self.process.poll()

    def kill(self) -> None:
        """The worker and whatever it started (its node processes): the whole group."""
        try:
            os.killpg(self.process.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self.process.wait()

    def close(self) -> None:
        """End of input: the worker finishes and exits; killed if it does not."""
        stdin, _ = self._pipes()
        try:
            stdin.close()
            self.process.wait(timeout=10)
        except (BrokenPipeError, subprocess.TimeoutExpired):
            self.kill()


class WarmPool:
    """Idle warm workers, started when a test needs one; all stopped at the end or on an interrupt."""

    def __init__(self, timeout: float = RUN_TIMEOUT_S) -> None:
        self.timeout = timeout
        self.stopping = threading.Event()
        self._idle: queue.SimpleQueue[WarmWorker] = queue.SimpleQueue()
        self._lock = threading.Lock()
        self._all: set[WarmWorker] = set()

    def run(self, job: TestJob) -> dict[str, Any] | None:
        """Run one test on an idle worker; None if the campaign is stopping."""
        worker = self._take()
        started = time.perf_counter()
        result = worker.run(job, self.timeout)
        if self.stopping.is_set():
            return None
        if result is None:
            with self._lock:
                self._all.discard(worker)
            code = worker.exit_code()
            result = record(job, code, time.perf_counter() - started)
            why = f"no result within {self.timeout:g} s" if worker.timed_out else f"the worker died (exit {code})"
            set_error(result, Path(job.folder), why)
            return result
        self._idle.put(worker)
        return result

    def _take(self) -> WarmWorker:
        try:
            return self._idle.get_nowait()
        except queue.Empty:
            worker = WarmWorker()
            with self._lock:
                self._all.add(worker)
            return worker

    def stop(self) -> None:
        self.stopping.set()
        with self._lock:
            for worker in self._all:
                worker.kill()

    def close(self) -> None:
        with self._lock:
            for worker in self._all:
                worker.close()


def run_local(todo: Sequence[TestJob], jobs: int) -> Iterator[dict[str, Any]]:
    """The tests' results as they come, ``jobs`` at a time on warm workers."""
    pending = list(todo)
    pool = WarmPool()
    with ThreadPoolExecutor(max_workers=max(1, jobs)) as threads:
        running: set[Future[dict[str, Any] | None]] = set()
        try:
            while pending or running:
                while pending and len(running) < jobs:
                    running.add(threads.submit(pool.run, pending.pop(0)))
                finished, running = wait(running, return_when=FIRST_COMPLETED)
                for future in finished:
                    result = future.result()
                    if result is not None:
                        yield result
        except BaseException:
            pool.stop()
            raise
        pool.close()
