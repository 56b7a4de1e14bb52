"""Every cobot_msgs type goes from one process to another over real DDS, and
every field arrives as it was sent."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

HELPERS = Path(__file__).resolve().parent / "helpers"
sys.path.insert(0, str(HELPERS))
from message_samples import samples  # noqa: E402
from msgconv import leaf_paths, to_plain  # noqa: E402

MATCH_TIMEOUT_S = 60.0  # generous: a bound against hanging, not a timing claim
MSG_DIR = Path(__file__).resolve().parents[2] / "msg_defs" / "msg"


def test_samples_cover_every_message_type() -> None:
    defined = sorted(p.stem for p in MSG_DIR.glob("*.msg"))
    assert sorted(samples()) == defined


@pytest.mark.parametrize("name", sorted(samples()))
def test_sample_sets_every_field_to_a_non_default(name: str) -> None:
    """Otherwise a field the transport dropped would compare equal by luck."""
    sample = samples()[name]
    sent = leaf_paths(to_plain(sample))
    default = leaf_paths(to_plain(type(sample)()))
    assert set(sent) == set(default)
    same = [path for path in sent if sent[path] == default[path]]
    assert not same, f"{name}: fields left at their default: {same}"


def test_every_message_type_survives_a_round_trip(
    tmp_path: Path, ros_child_env: dict[str, str]
) -> None:
    out = tmp_path / "received.json"
    subscriber = subprocess.Popen(
        [sys.executable, str(HELPERS / "roundtrip_subscriber.py"), str(out), str(MATCH_TIMEOUT_S)],
        env=ros_child_env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    publisher = subprocess.Popen(
        [sys.executable, str(HELPERS / "roundtrip_publisher.py"), str(MATCH_TIMEOUT_S)],
        env=ros_child_env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        sub_out, sub_err = subscriber.communicate(timeout=MATCH_TIMEOUT_S + 30)
        pub_out, pub_err = publisher.communicate(timeout=MATCH_TIMEOUT_S + 30)
    finally:
        for proc in (subscriber, publisher):
            if proc.poll() is None:
                proc.kill()
                proc.wait()
    assert subscriber.returncode == 0, f"subscriber failed:\n{sub_out}\n{sub_err}"
    assert publisher.returncode == 0, f"publisher failed:\n{pub_out}\n{pub_err}"

    received = json.loads(out.read_text(encoding="utf-8"))
    expected = {name: to_plain(msg) for name, msg in samples().items()}
    assert sorted(received) == sorted(expected)
    for name in expected:
        want, got = leaf_paths(expected[name]), leaf_paths(received[name])
        differing = {p: (want[p], got.get(p)) for p in want if got.get(p) != want[p]}
        assert not differing, f"{name}: fields changed in transit (sent, received): {differing}"
        assert set(got) == set(want), f"{name}: unexpected fields {set(got) - set(want)}"
