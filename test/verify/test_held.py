"""A mitigation must hold, not only begin: a device's departure from a request it took up, planted with rosbags
into a real twin bag, fails its ``*_held`` property at that time, in the verifier and in the monitor.

The bag: use case U, seed 1, the direct engine, the shipped controller.  In it, HS is mitigated with pflim
from 9.1 s; HC from 26.6 s with srmst and the welder idle (both reported at 26.7 s) until HC resumes at 28.8 s.
The fixture checks those facts first, so a change of the twin that moves them fails here, not silently.
"""

from __future__ import annotations

import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import pytest

from cobot_safety.encodings import Activity, SafetyMode
from cobot_safety.interface.topics import Channel
from cobot_safety.monitor.replay import replay
from cobot_safety.record.bags import log_origin
from cobot_safety.verify.run import verify

from .bag_rewrite import NS, copied


@pytest.fixture(scope="module")
def u_bag(tmp_path_factory, shipped) -> Path:
    bag = tmp_path_factory.mktemp("u") / "bag"
    done = subprocess.run([sys.executable, "-m", "cobot_safety.run_graph", "--engine", "direct", "--seed", "1",
                           "--bag", str(bag)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-3000:]
    result = verify(bag, shipped)
    assert result.verdict == "PASS", [v.name for v in result.verdicts if v.verdict != "PASS"]
    from cobot_safety.campaign.runner import trace_of

    values = trace_of(bag).values
    assert (27.5, 1) in _spans(values["taken_wact"]) and (27.5, 1) in _spans(values["taken_safmod"])
    assert (20.0, 1) in _spans(values["taken_safmod"])  # pflim, for HS
    return bag


def _spans(points: list[tuple[float, int]]) -> set[tuple[float, int]]:
    """The probe times 20.0 and 27.5 s with the value the timeline has there."""
    out = set()
    for probe in (20.0, 27.5):
        value = [v for t, v in points if t <= probe][-1]
        out.add((probe, value))
    return out


def plant(src: Path, dst: Path, channel: Channel, at: float, **fields: object) -> Path:
    """The bag again, with one more message on ``channel``'s topic at ``at`` seconds: the topic's last
    message before ``at`` with ``fields`` changed and its stamp moved there (rosbags alone)."""
    from cobot_safety.verify.run import shipped_plan

    topic = shipped_plan().topics[channel].absolute
    with copied(src, dst) as (reader, writer, connections, store):
        when = log_origin(reader) + round(at * NS)
        template, planted, types = None, False, {c.id: c.msgtype for c in reader.connections}
        for c, log_ns, raw in reader.messages():
            if not planted and log_ns > when and template is not None:
                msg, conn = template
                stamp = replace(msg.header.stamp, sec=when // NS, nanosec=when % NS)
                changed = replace(msg, header=replace(msg.header, stamp=stamp), **fields)
                writer.write(connections[conn], when, store.serialize_cdr(changed, types[conn]))
                planted = True
            if c.topic == topic and log_ns <= when:
                template = (store.deserialize_cdr(raw, c.msgtype), c.id)
            writer.write(connections[c.id], log_ns, raw)
    assert planted, f"nothing on {topic} before {at} s"
    return dst


DEPARTURES = {
    # what the device reports, planted at 27.5 s (HC mitigated) or 20.0 s (HS mitigated): the property that fails
    "a welder that welds during the monitored stop": (Channel.WELDER_STATUS, 27.5, {"activity": int(Activity.WELDING)},
                                                      "welder_held"),
    "a robot that leaves its monitored stop": (Channel.MODE_STATUS, 27.5, {"mode": int(SafetyMode.NORMAL)},
                                               "mode_held"),
    "a safety mode in force that departs from pflim": (Channel.MODE_STATUS, 20.0, {"mode": int(SafetyMode.SSMON)},
                                                       "mode_held"),
}


@pytest.mark.parametrize("case", DEPARTURES)
def test_a_departure_fails_its_held_property_at_its_time_offline_and_online(case, u_bag, shipped, tmp_path) -> None:
    channel, at, fields, name = DEPARTURES[case]
    bag = plant(u_bag, tmp_path / "planted", channel, at, **fields)
    offline = verify(bag, shipped)
    held = {v.name: v for v in offline.verdicts if v.name.endswith("_held")}
    assert {n for n, v in held.items() if v.verdict != "PASS"} == {name}
    assert held[name].verdict == "FAIL" and held[name].first_violation == pytest.approx(at, abs=1e-3)
    assert offline.verdict == "FAIL"
    online, monitor = replay(bag, shipped)
    same = next(v for v in online.verdicts if v.name == name)
    assert (same.verdict, same.first_violation) == ("FAIL", held[name].first_violation)
    status = next(p.status for p in monitor.properties if p.online.prop.name == name)
    assert status.state == "FAIL" and status.known_at == pytest.approx(at, abs=0.11)


def test_the_robots_own_protective_stop_is_no_departure(u_bag, shipped, tmp_path) -> None:
    bag = plant(u_bag, tmp_path / "planted", Channel.MODE_STATUS, 27.5, mode=int(SafetyMode.STOPPED))
    held = {v.name: v.verdict for v in verify(bag, shipped).verdicts if v.name.endswith("_held")}
    assert held == {"mode_held": "PASS", "robot_held": "PASS", "welder_held": "PASS"}


def test_after_a_resumption_the_process_drives_the_welder_again(u_bag, shipped, tmp_path) -> None:
    """HC resumes at 28.8 s and asks the welder to weld; it stops by itself when the weld is done (34.4 s), and
    a welder that idles at 30 s departs from no mitigation either."""
    bag = plant(u_bag, tmp_path / "planted", Channel.WELDER_STATUS, 30.0, activity=int(Activity.IDLE))
    held = {v.name: v.verdict for v in verify(bag, shipped).verdicts if v.name.endswith("_held")}
    assert held["welder_held"] == "PASS"


@pytest.mark.parametrize(("works_at", "verdict"), [(None, "PASS"), (4.2, "FAIL"), (5.5, "PASS")])
def test_a_robot_that_works_again_during_the_mitigation_fails_robot_held(story_bag, shipped, works_at, verdict) -> None:
    """The story's HRW mitigation (3.4 to 5.2 s) asks the robot to idle; it works again at 4.2 s (a departure)
    or at 5.5 s, once HRW is inactive again (none)."""
    bag = story_bag(robot_idle=True, robot_works_at=works_at)
    offline = {v.name: v for v in verify(bag, shipped).verdicts}
    assert offline["robot_held"].verdict == verdict and offline["robot_compliance"].verdict == "PASS"
    if verdict == "FAIL":
        assert offline["robot_held"].first_violation == pytest.approx(works_at, abs=1e-3)
    online, _ = replay(bag, shipped)
    assert next(v for v in online.verdicts if v.name == "robot_held").verdict == verdict
