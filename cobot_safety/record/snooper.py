"""snooper: records every topic of the run into a rosbag2 (rosbags), losing nothing.

It is the recording member of the lockstep run: it runs last in every step,
once every message that members published has arrived, so the bag holds all
of them, stamped with the sim time they were published at.  Live, it writes
every message as it arrives, stamped with its ROS receive time (as ``ros2 bag
record`` does), and at the end waits for the members' final counts.  Topics of
non-members (a real device on the same domain) are found in the ROS graph
once the run has started and recorded from then on, with the QoS their
publishers offer (as ``ros2 bag record`` does: a best-effort driver is
recorded best-effort); the members' topics are recorded reliably, as the
lockstep counts them.  The bag is written under a temporary name and renamed
when it is complete; the summary compares, topic by topic, what publishers
sent with what the bag holds.

Storage: mcap (default) or sqlite3.  Metadata (custom data): the run's seed,
scenario, waits, controller file and its SHA-256, step and command line.
The bag folder and the storage are also the ROS parameters ``bag`` and
``storage`` (an option and a ``-p`` that disagree are refused).
"""

from __future__ import annotations

import argparse
import shutil
import time
from pathlib import Path
from typing import Any

from rclpy.qos import QoSProfile
from rosgraph_msgs.msg import Clock

from cobot_safety.qos import offered_qos
from cobot_safety.record.bags import typestore
from cobot_safety.sim.core import Inbox, LiveTiming, NodeCore, StepInfo
from cobot_safety.sim.hosting import hosted_process
from cobot_safety.sim.parameters import Mirrored, one_of, text
from cobot_safety.sim.protocol import CLOCK_TOPIC, Phase
from cobot_safety.sim.wire import PAYLOAD_QOS, from_time_msg, sender_key

IGNORED_PREFIXES = ("/twin/", "/rosout", "/parameter_events")
STORAGES = ("mcap", "sqlite3")
# how often the graph is searched for topics that appeared since: as ros2 bag record's default
# polling interval (100 ms), so that a driver that starts after the recorder loses little
GRAPH_SCAN_S = 0.1


class SnooperNode(NodeCore):
    phase = Phase.RECORD
    records_everything = True
    default_name = "snooper"

    def __init__(self, args: argparse.Namespace, host: Any) -> None:
        super().__init__(host)
        from rosbags.rosbag2 import StoragePlugin, Writer

        bag = self.parameter("bag", "", text("the bag folder to write (or --bag)"),
                             "the bag folder to write (must not exist)", Mirrored("--bag", args.bag))
        storage = self.parameter("storage", STORAGES[0], one_of(*STORAGES), "the bag's storage plugin",
                                 Mirrored("--storage", args.storage))
        self.final_path = Path(bag)
        if self.final_path.exists():
            raise FileExistsError(f"--bag: expected a path that does not exist yet, found {self.final_path}")
        # written inside a holding folder, under its final name (rosbags names the
        # storage file after the bag folder), and moved out when complete
        self.holding = self.final_path.with_name(self.final_path.name + ".partial")
        shutil.rmtree(self.holding, ignore_errors=True)
        self.holding.mkdir(parents=True)
        self.partial = self.holding / self.final_path.name
        plugin = StoragePlugin.MCAP if storage == "mcap" else StoragePlugin.SQLITE3
        self.writer = Writer(self.partial, version=9, storage_plugin=plugin)
        for item in args.meta or []:
            key, _, value = item.partition("=")
            self.writer.set_custom_data(key, value)
        self.writer.open()
        self.store = typestore()
        self.connections: dict[str, Any] = {}
        self.types: dict[str, str] = {}
        self.recorded: dict[str, int] = {}
        self.expected: dict[str, int] = {}
        self.closed = False
        self.subscription(Clock, CLOCK_TOPIC, raw=True)
        self._connect(CLOCK_TOPIC, "rosgraph_msgs/msg/Clock")
        self.last_scan = 0.0
        self.last_ns = 0
        self.snapshots = None
        if args.snapshots is not None:
            from cobot_safety.record.snapshots import Snapshots

            self.snapshots = Snapshots(args.snapshots, args.config)

    def live_timing(self) -> LiveTiming:
        return LiveTiming(on_arrival=True)  # written as it arrives, at its receive time

    def on_match(self, topics: list[tuple[str, str, int]]) -> None:
        for topic, kind, publishers in topics:
            self._record(topic, kind, publishers > 1)

    def _record(self, topic: str, kind: str, several: bool = False, qos: QoSProfile = PAYLOAD_QOS) -> None:
        """Subscribe raw; where several members publish, sort each step's messages by sender
        (deserialising just for that), so that the bag's order does not depend on DDS."""
        if topic in self.types or topic.startswith(IGNORED_PREFIXES):
            return
        module, _, name = kind.split("/")
        cls = getattr(__import__(f"{module}.msg", fromlist=[name]), name)
        key = None
        if several and hasattr(cls, "get_fields_and_field_types") and "header" in cls.get_fields_and_field_types():
            from rclpy.serialization import deserialize_message

            def key(raw: bytes, cls: Any = cls) -> Any:
                return sender_key(deserialize_message(raw, cls))
        self.subscription(cls, topic, sort_key=key, raw=True, qos=qos)
        self._connect(topic, kind)

    def _connect(self, topic: str, kind: str) -> None:
        self.types[topic] = kind
        self.connections[topic] = self.writer.add_connection(topic, kind, typestore=self.store)
        self.recorded.setdefault(topic, 0)

    def on_poll(self) -> None:
        """The members' topics come first, from the match; then anything else in the graph."""
        now = time.monotonic()
        if now - self.last_scan < GRAPH_SCAN_S or self.closed:
            return
        self.last_scan = now
        for topic, kinds in self.host.get_topic_names_and_types():
            if topic not in self.types and len(kinds) == 1 and kinds[0].count("/") == 2:
                # not a member's topic: wait for its publishers, then take the QoS they offer
                publishers = self.host.get_publishers_info_by_topic(topic)
                if not publishers:
                    continue
                try:
                    self._record(topic, kinds[0], qos=offered_qos(publishers, PAYLOAD_QOS.depth))
                except (ImportError, AttributeError, KeyError):
                    self.get_logger().warning(f"cannot record {topic}: unknown type {kinds[0]}")

    def on_step(self, step: StepInfo, inbox: Inbox) -> None:
        self.last_ns = round(step.stamp_s * 1e9)
        self._write(inbox, self.last_ns)

    def _write(self, inbox: Inbox, stamp_ns: int) -> None:
        # topic by topic in name order, each in its canonical order: the bag's order is the run's
        for topic, raw in sorted(inbox.everything(), key=lambda item: item[0]):
            if topic not in self.connections:
                continue
            ns = stamp_ns
            if topic == CLOCK_TOPIC:
                from rclpy.serialization import deserialize_message

                ns = round(from_time_msg(deserialize_message(raw, Clock).clock) * 1e9)
            self.writer.write(self.connections[topic], ns, raw)
            self.recorded[topic] += 1
            if self.snapshots is not None:
                self.snapshots.see(topic, self.types[topic], raw, ns)

    def on_stop(self, inbox: Inbox, expected: dict[str, int]) -> None:
        self._write(inbox, self.last_ns)
        self.expected = dict(expected)
        self.close()

    def close(self) -> None:
        if self.closed:
            return
        self.closed = True
        self.writer.close()
        self.partial.rename(self.final_path)
        self.holding.rmdir()

    def lost(self) -> dict[str, int]:
        return {t: n - self.recorded.get(t, 0) for t, n in self.expected.items() if self.recorded.get(t, 0) < n}

    def summary(self) -> dict[str, Any]:
        return {**super().summary(), "bag": str(self.final_path if self.closed else self.partial), "complete": self.closed,
                "recorded": dict(sorted(self.recorded.items())), "published": dict(sorted(self.expected.items())),
                "lost": self.lost(), "snapshots": self.snapshots.written if self.snapshots else []}

    def on_destroy(self) -> None:
        if not self.closed:
            # the run ended without a STOP: keep what was recorded, under the partial name
            self.closed = True
            self.writer.close()


NODE = SnooperNode


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bag", default=None, help="the bag folder to write (must not exist; or the parameter bag)")
    parser.add_argument("--storage", choices=STORAGES, default=None, help="default mcap (or the parameter storage)")
    parser.add_argument("--meta", action="append", help="KEY=VALUE custom data for the bag's metadata")
    parser.add_argument("--snapshots", type=Path, default=None, help="write a PNG of the cell at every change of risk phase")
    parser.add_argument("--config", type=Path, default=None)
    return parser


def main(argv: list[str] | None = None) -> int:
    return hosted_process(build_parser(), SnooperNode, argv)


if __name__ == "__main__":
    raise SystemExit(main())
