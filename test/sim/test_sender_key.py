"""sender_key: where several nodes publish one topic, each sender has its own key.

Messages of one step are sorted by it; two senders with one key would stay in
arrival order, which in separate processes is DDS's (the two operators' regions
at 0 s once came out in either order)."""

from __future__ import annotations

from cobot_msgs.msg import AccidentEvent, ActivityStatus, RegionEvent, SafetyModeRequest

from cobot_safety.sim.wire import sender_key


def _at(msg, sec: int = 3):
    msg.header.stamp.sec = sec
    return msg


def test_every_multi_publisher_message_of_the_cell_names_its_sender() -> None:
    pairs = [
        (RegionEvent(body_id="operator2", region=1), RegionEvent(body_id="operator", region=2)),
        (AccidentEvent(bodies=["welder/tip", "operator/hand"]), AccidentEvent(bodies=["robot/wrist_2_link", "operator/pelvis"])),
        (ActivityStatus(actor_id="welder"), ActivityStatus(actor_id="robot")),
        (SafetyModeRequest(requester="safety_controller"), SafetyModeRequest(requester="operator")),
    ]
    for late, early in pairs:
        late, early = _at(late), _at(early)
        assert sender_key(late) != sender_key(early)
        assert sorted([late, early], key=sender_key) == [early, late]


def test_the_step_comes_before_the_sender() -> None:
    first, second = _at(RegionEvent(body_id="z"), sec=1), _at(RegionEvent(body_id="a"), sec=2)
    assert sorted([second, first], key=sender_key) == [first, second]
