"""Files written whole or not at all.

A reader of a policy table, a campaign's results, a node's summary or a
report must never see half a file: a run killed mid-write (a campaign is
resumed after exactly that) would otherwise leave a truncated file that the
next reader takes for data.  Everything the project writes for others goes
through here: the text lands in a temporary file beside the target (same
file system, so the rename is atomic) and is renamed over it.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from pathlib import Path


def temporary_beside(path: Path) -> Path:
    """The temporary name a file is written under before it is renamed to ``path``
    (its suffix kept, so that writers that go by the suffix, like matplotlib, still work)."""
    return path.with_name(f".{path.stem}.tmp{path.suffix}")


def write_atomic(path: Path, content: str | bytes) -> None:
    """Write ``content`` to ``path`` whole or not at all."""
    write_all_atomic({path: lambda tmp: _write(tmp, content)})


def write_all_atomic(writers: Mapping[Path, Callable[[Path], object]]) -> None:
    """Write several files, each by its writer into a temporary file, and rename them only once
    every writer has succeeded: a failure leaves none of them half-written or mixed with old ones."""
    with _temporaries(list(writers)) as temps:
        for path, write in writers.items():
            write(temps[path])
        for path, tmp in temps.items():
            os.replace(tmp, path)


def _write(path: Path, content: str | bytes) -> None:
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content)


@contextmanager
def _temporaries(paths: list[Path]) -> Iterator[dict[Path, Path]]:
    temps = {path: temporary_beside(path) for path in paths}
    try:
        yield temps
    finally:
        for tmp in temps.values():
            tmp.unlink(missing_ok=True)  # after the renames: nothing; after a failure: the leftovers
