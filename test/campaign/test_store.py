"""The campaign folder: a restart continues the same campaign and refuses another."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest

from cobot_safety.campaign.store import RESULT, CampaignMismatch, Plan, folder_of, prepare
from cobot_safety.campaign.vectors import draw


def plan(campaign, tests: int = 3, **changes) -> Plan:
    base = Plan("U", campaign.file, "c0ffee", tuple(map(str, campaign.scenarios)), campaign.wait_names, 5, "default", "beef", "f00d",
                "compose", False, tuple(draw(campaign, tests, 5)))
    return replace(base, **changes)


def finish(out, vector) -> None:
    folder = folder_of(out, vector.index)
    folder.mkdir(parents=True)
    (folder / RESULT).write_text(json.dumps({"test": vector.index, "vector": {"index": vector.index, "seed": vector.seed,
                                                                              "waits": list(vector.waits),
                                                                              "variant": vector.variant}}))


def test_a_restart_skips_finished_tests_and_clears_interrupted_ones(tmp_path, campaign_u) -> None:
    p = plan(campaign_u)
    todo, done = prepare(tmp_path, p)
    assert [v.index for v in todo] == [1, 2, 3] and done == []
    finish(tmp_path, p.vectors[0])
    half = folder_of(tmp_path, 2)
    (half / "bag").mkdir(parents=True)  # what an interrupted test leaves
    todo, done = prepare(tmp_path, p)
    assert [v.index for v in todo] == [2, 3] and [d["test"] for d in done] == [1]
    assert not half.exists()


def test_more_tests_extend_the_same_campaign(tmp_path, campaign_u) -> None:
    p = plan(campaign_u)
    prepare(tmp_path, p)
    finish(tmp_path, p.vectors[0])
    todo, done = prepare(tmp_path, plan(campaign_u, tests=5))
    assert [v.index for v in todo] == [2, 3, 4, 5] and len(done) == 1


@pytest.mark.parametrize(("field", "value"), [("seed", 6), ("controller", "none"), ("engine", "processes"),
                                              ("properties_sha256", "other")])
def test_another_campaign_in_the_same_folder_is_refused(tmp_path, campaign_u, field, value) -> None:
    prepare(tmp_path, plan(campaign_u))
    with pytest.raises(CampaignMismatch, match=f"expected the campaign it holds \\({field} = "):
        prepare(tmp_path, plan(campaign_u, **{field: value}))
