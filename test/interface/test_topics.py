"""config/interface.yaml: every channel of the risk model, with its type; bad files say where."""

from __future__ import annotations

import pytest

from cobot_safety.interface.topics import Channel, Device, load_interface
from cobot_safety.model.cell import load_cell
from cobot_safety.model.source import ModelError

from .conftest import CONFIG


def test_the_shipped_map_covers_the_risk_model(cell) -> None:
    topics = load_interface(CONFIG / "interface.yaml", cell)
    assert topics[Channel.DISTANCE].type == "cobot_msgs/msg/DistanceMeasurement"
    assert topics[Device.SCAN].name == "scan"
    assert len(topics.by_name()) == len(topics.topics)


@pytest.mark.parametrize(("old", "new", "message"), [
    ("distanceStatus: {topic", "distanceStatusX: {topic", r"channels.distanceStatusX: expected one of the channels"),
    ("  sparks: {topic: welder/sparks, type: std_msgs/msg/Bool}\n", "", r"topics: expected an entry for every one of the topics, found none for sparks"),
    ("type: sensor_msgs/msg/LaserScan", "type: sensor_msgs/LaserScan", r":\d+: topics.scan.type: expected a message type as package/msg/Name"),
    ("topic: welder/sparks", "topic: scan", r"sparks.topic: expected a topic of its own, found 'scan'"),
])
def test_a_bad_map_names_file_line_and_field(edited, old, new, message) -> None:
    root = edited("interface.yaml", old, new)
    with pytest.raises(ModelError, match=message):
        load_interface(root / "interface.yaml")


def test_a_type_that_differs_from_the_risk_model_is_refused(edited) -> None:
    root = edited("interface.yaml", "cell/light_barrier, type: cobot_msgs/msg/LightGateTrigger",
                  "cell/light_barrier, type: cobot_msgs/msg/DistanceMeasurement")
    cell = load_cell(root / "workcell" / "risk-model.yaml")
    with pytest.raises(ModelError, match=r"channels.lightTriggerStatusChannel.type: expected cobot_msgs/msg/LightGateTrigger"):
        load_interface(root / "interface.yaml", cell)
