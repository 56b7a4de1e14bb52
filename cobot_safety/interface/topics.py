"""The topic map of the cell (config/interface.yaml): logical channel or device topic -> name and type.

Code refers to topics only through the keys below; the loader checks that the
file defines exactly these keys, and that its channels are the risk model's,
with the message types the risk model names.  Renaming a channel in one place
and not the other is a load error, not a silent dead topic.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

from cobot_safety.model.cell import Cell
from cobot_safety.model.source import ModelError, Src, load_yaml

FORMAT = "cobot-interface"


class Channel:
    """Keys of the logical channels (the risk model's interface.channels)."""

    DISTANCE = "distanceStatus"
    LIGHT_BARRIER = "lightTriggerStatusChannel"
    ROBOT_STATUS = "robotStatusChannel"
    ROBOT_REQUEST = "robotModeRequestChannel"
    ROBOT_REGION = "robotLocationChannel"
    WELDER_STATUS = "welderStatusChannel"
    WELDER_REQUEST = "welderModeRequestChannel"
    MODE_STATUS = "safetyModeStatusChannel"
    MODE_REQUEST = "safetyModeRequestChannel"
    CELL_NOTIFICATION_STATUS = "operatorFeedbackChannel"
    CELL_NOTIFICATION_REQUEST = "operatorInteractionChannel"
    WORKBENCH_NOTIFICATION_STATUS = "operatorWorkbenchFeedbackChannel"
    WORKBENCH_NOTIFICATION_REQUEST = "operatorWorkbenchInteractionChannel"


class Device:
    """Keys of the device-facing and twin topics."""

    JOINT_STATES = "joint_states"
    JOINT_TRAJECTORY = "joint_trajectory"
    SPEED_SCALING = "speed_scaling"
    SCAN = "scan"
    HUMANS = "humans"
    WORKPIECES = "workpieces"
    SPARKS = "sparks"
    RESET = "reset"
    RISK_STATE = "risk_state"
    PROCESS_STATUS = "process_status"
    OPERATOR_REGION = "operator_region"
    ACCIDENTS = "accidents"
    MONITOR_VERDICTS = "monitor_verdicts"
    DIAGNOSTICS = "diagnostics"


def _keys(cls: type) -> set[str]:
    return {v for k, v in vars(cls).items() if k.isupper()}


@dataclass(frozen=True)
class Topic:
    key: str
    name: str  # the topic name, relative unless the file says otherwise
    type: str  # pkg/msg/Name

    @property
    def message(self) -> str:
        return self.type.rsplit("/", 1)[-1]

    @property
    def absolute(self) -> str:
        """The fully qualified name, as a bag records it (the graph runs in the root namespace)."""
        return absolute_name(self.name)


@dataclass(frozen=True)
class InterfaceMap:
    file: str
    topics: dict[str, Topic]  # channels and device topics by key

    def __getitem__(self, key: str) -> Topic:
        return self.topics[key]

    def by_name(self) -> dict[str, Topic]:
        return {t.name: t for t in self.topics.values()}

    def remapped(self, remaps: list[str]) -> InterfaceMap:
        """The map as nodes see it under ROS topic remaps ``from:=to`` (the graph runs in the root namespace)."""
        rules: dict[str, str] = {}
        for rule in remaps:
            source, sep, target = rule.partition(":=")
            if not sep or not source or not target:
                raise ValueError(f"--remap: expected FROM:=TO, found {rule!r}")
            if not source.startswith("__"):  # __node, __ns: not topics
                rules[absolute_name(source)] = absolute_name(target)
        topics = {k: replace(t, name=rules.get(t.absolute, t.name)) for k, t in self.topics.items()}
        return InterfaceMap(self.file, topics)


def absolute_name(name: str) -> str:
    return "/" + name.lstrip("/")


def _topic(key: str, src: Src) -> Topic:
    src.only("topic", "type")
    name = src["topic"].text("a topic name")
    if not name or any(c.isspace() for c in name) or name.endswith("/"):
        raise src["topic"].fail("a ROS topic name", repr(name))
    type_src = src["type"]
    parts = type_src.text("a message type").split("/")
    if len(parts) != 3 or parts[1] != "msg" or not all(p.isidentifier() for p in parts):
        raise type_src.fail("a message type as package/msg/Name", repr(type_src.value))
    return Topic(key, name, "/".join(parts))


def _section(doc: Src, field: str, keys: set[str]) -> dict[str, Topic]:
    section = doc[field].mapping()
    found = {key: _topic(key, item) for key, item in section.items()}
    unknown = sorted(set(found) - keys)
    if unknown:
        raise section[unknown[0]].fail(f"one of the {field} " + ", ".join(sorted(keys)), f"unknown key {unknown[0]!r}")
    missing = sorted(keys - set(found))
    if missing:
        raise section.fail(f"an entry for every one of the {field}", "none for " + ", ".join(missing))
    return found


def load_interface(path: Path, cell: Cell | None = None) -> InterfaceMap:
    """Load and check the topic map; with ``cell``, check it against the risk model's channels."""
    doc = load_yaml(path)
    doc.header(FORMAT, "channels", "topics")
    topics = {**_section(doc, "channels", _keys(Channel)), **_section(doc, "topics", _keys(Device))}
    names: dict[str, str] = {}
    for topic in topics.values():
        if topic.name in names:
            raise ModelError(str(path), None, f"{topic.key}.topic", "a topic of its own",
                             f"{topic.name!r}, also the topic of {names[topic.name]}")
        names[topic.name] = topic.key
    if cell is not None:
        _check_against(cell, doc, topics)
    return InterfaceMap(str(path), topics)


def _check_against(cell: Cell, doc: Src, topics: dict[str, Topic]) -> None:
    model_channels: dict[str, str] = {}
    for item in cell.risk.interface.channels.values():
        model_channels[item.channel] = item.message
        if item.command_channel and item.command_message:
            model_channels[item.command_channel] = item.command_message
    channels = doc["channels"]
    for key in sorted(set(model_channels) - _keys(Channel)):
        raise cell.risk.interface.origin.error("channels that config/interface.yaml and the nodes know", repr(key))
    for key, message in model_channels.items():
        if topics[key].message != message:
            raise channels[key]["type"].fail(f"cobot_msgs/msg/{message}, the message the risk model names", repr(topics[key].type))
    for key in sorted(_keys(Channel) - set(model_channels)):
        raise channels[key].fail("a channel of the risk model's interface", f"{key!r}, which the risk model does not use")
