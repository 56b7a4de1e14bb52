"""A bag written again with rosbags, its times moved: what a live recording (ROS time) or a device
with a wrong clock would have made of the same messages.  ``copied`` is the copy itself, for a test
that writes something else into it (test_held plants a message).

Log times move by ``log_shift_s``; the ``header.stamp`` of every message that has one moves by
``stamp_shift_s`` (a number for every topic, or per topic).  Connections, their QoS and the
custom metadata are kept, so the copy reads as the original does.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import replace
from pathlib import Path
from typing import Any

from cobot_safety.record.bags import custom_data, typestore

NS = 1_000_000_000


@contextmanager
def copied(src: Path, dst: Path) -> Iterator[tuple[Any, Any, dict[int, Any], Any]]:
    """``src`` open for reading and ``dst`` for writing, with src's custom metadata and every connection
    (its QoS kept): (reader, writer, src connection id -> dst connection, typestore)."""
    from rosbags.rosbag2 import Reader, StoragePlugin, Writer

    store = typestore()
    with Reader(src) as reader, Writer(dst, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        for key, value in custom_data(src).items():
            writer.set_custom_data(key, value)
        connections = {c.id: writer.add_connection(c.topic, c.msgtype, typestore=store,
                                                   offered_qos_profiles=c.ext.offered_qos_profiles)
                       for c in reader.connections}
        yield reader, writer, connections, store


def rewrite(src: Path, dst: Path, log_shift_s: float = 0.0, stamp_shift_s: float | dict[str, float] = 0.0) -> Path:
    log_shift = round(log_shift_s * NS)
    with copied(src, dst) as (reader, writer, connections, store):
        for c, log_ns, raw in reader.messages():
            shift = stamp_shift_s.get(c.topic, 0.0) if isinstance(stamp_shift_s, dict) else stamp_shift_s
            fields = [name for name, _ in store.fielddefs[c.msgtype][1]]
            if shift and "header" in fields:
                msg = store.deserialize_cdr(raw, c.msgtype)
                stamp = msg.header.stamp
                total = stamp.sec * NS + stamp.nanosec + round(shift * NS)
                moved = replace(stamp, sec=total // NS, nanosec=total % NS)
                raw = store.serialize_cdr(replace(msg, header=replace(msg.header, stamp=moved)), c.msgtype)
            writer.write(connections[c.id], log_ns + log_shift, raw)
    return dst
