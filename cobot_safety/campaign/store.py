"""A campaign's folder: what it was asked to do, and one folder per test with its bag and result.

    DIR/campaign.json            the parameters and every test vector
    DIR/tests/007/bag/           the test's rosbag2
    DIR/tests/007/log.txt        run_graph's stderr
    DIR/tests/007/timeline.png   what the report shows of it, drawn by the worker
    DIR/tests/007/result.json    written last, atomically: the test is done

A campaign run again with the same DIR and parameters skips the tests that
have a result and runs the rest afresh (a test folder without a result is
what an interrupted run left: it is cleared).  Other parameters in the same
DIR are refused, naming the one that differs; more or fewer tests are
allowed, since test i has the same vector whatever the number of tests.
"""

from __future__ import annotations

import hashlib
import json
import shutil
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from cobot_safety.campaign.vectors import TestVector
from cobot_safety.files import write_atomic

FORMAT = "cobot-campaign-run"
RESULT = "result.json"
TIMELINE = "timeline.png"
# parameters a restart must share with the campaign it continues
SAME = ("use_case", "campaign_sha256", "seed", "controller", "controller_sha256", "properties_sha256", "engine",
        "snapshots")


class CampaignMismatch(ValueError):
    """The folder holds another campaign."""


@dataclass(frozen=True)
class Plan:
    use_case: str
    campaign_file: str
    campaign_sha256: str
    scenarios: tuple[str, ...]  # the use case's variants; a test vector says which it runs
    wait_names: tuple[str, ...]
    seed: int
    controller: str  # a policy table's path, "none" or "always-stop"
    controller_sha256: str | None
    properties_sha256: str  # the runtime properties the tests are checked against
    engine: str  # run_graph --engine: processes, compose or direct
    snapshots: bool
    vectors: tuple[TestVector, ...]
    fail_on: tuple[str, ...] = ("accident",)  # the event classes that fail a test (the campaign file's, spec.FAIL_ON)

    def to_json(self) -> dict[str, Any]:
        data = asdict(self)
        data["vectors"] = [asdict(v) for v in self.vectors]
        return {"format": FORMAT, **data}


def sha256(path: str | Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def folder_of(out: Path, index: int) -> Path:
    return out / "tests" / f"{index:03d}"


def write_json(path: Path, data: Any) -> None:
    """Write whole or not at all: a campaign killed mid-write is resumed from these files."""
    write_atomic(path, json.dumps(data, indent=1, sort_keys=True))


def prepare(out: Path, plan: Plan) -> tuple[list[TestVector], list[dict[str, Any]]]:
    """Make or check DIR; the vectors still to run, and the results already there."""
    out.mkdir(parents=True, exist_ok=True)
    record = out / "campaign.json"
    if record.exists():
        try:
            old = json.loads(record.read_text())
        except json.JSONDecodeError as exc:
            raise CampaignMismatch(f"{record}: expected a campaign record, found invalid JSON ({exc})") from None
        new = plan.to_json()
        for key in SAME:
            if old.get(key) != new[key]:
                raise CampaignMismatch(f"{out}: expected the campaign it holds ({key} = {old.get(key)!r}), "
                                       f"found {key} = {new[key]!r}; use another --out")
    write_json(record, plan.to_json())
    todo, done = [], []
    for vector in plan.vectors:
        folder = folder_of(out, vector.index)
        result = folder / RESULT
        if result.exists():
            data = json.loads(result.read_text())
            if data.get("vector") == json.loads(json.dumps(asdict(vector))):  # as JSON has it: lists, not tuples
                done.append(data)
                continue
        shutil.rmtree(folder, ignore_errors=True)
        todo.append(vector)
    return todo, done


def forget(out: Path, index: int) -> None:
    """Drop one test's result and bag, so that it runs again."""
    shutil.rmtree(folder_of(out, index), ignore_errors=True)
