"""The atomic writer: a file is there whole or not at all, and a failed group leaves nothing behind."""

from __future__ import annotations

from pathlib import Path

import pytest

from cobot_safety.files import write_all_atomic, write_atomic


def test_a_file_replaces_the_old_one_whole(tmp_path: Path) -> None:
    target = tmp_path / "table.json"
    target.write_text("old")
    write_atomic(target, "new")
    write_atomic(tmp_path / "image.png", b"\x89PNG")
    assert target.read_text() == "new" and (tmp_path / "image.png").read_bytes() == b"\x89PNG"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["image.png", "table.json"]


def test_a_failing_writer_leaves_every_file_of_its_group_as_it_was(tmp_path: Path) -> None:
    first, second = tmp_path / "a.csv", tmp_path / "b.json"
    first.write_text("old a")

    def fails(tmp: Path) -> None:
        tmp.write_text("half")
        raise RuntimeError("disk full")

    with pytest.raises(RuntimeError, match="disk full"):
        write_all_atomic({first: lambda tmp: tmp.write_text("new a"), second: fails})
    assert first.read_text() == "old a" and not second.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.csv"]  # no temporary file left


def test_the_temporary_keeps_the_suffix_for_writers_that_go_by_it(tmp_path: Path) -> None:
    seen: list[str] = []
    write_all_atomic({tmp_path / "pareto.png": lambda tmp: (seen.append(tmp.suffix), tmp.write_bytes(b"x"))})
    assert seen == [".png"]
