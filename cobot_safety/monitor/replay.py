"""A recorded bag through the monitor, message by message in log-time order: the verdicts in the verifier's form.

The bag is refused as the verifier refuses it (BadBag, the same words): not a
bag, a wanted topic of the wrong type, a topic a property needs that the bag
lacks, no messages.
"""

from __future__ import annotations

import time
from pathlib import Path

from cobot_safety.monitor.core import BadType, Monitor
from cobot_safety.verify.check import overall
from cobot_safety.verify.run import BagResult, VerifyPlan
from cobot_safety.verify.trace import BadBag


def _missing(monitor: Monitor, present: set[str], bag: Path) -> None:
    """BadBag if a property needs a variable whose topic the bag has no connection for (as verify.run.load)."""
    signals = monitor.signals
    source = signals.feed.source
    for o in monitor.online:
        for name in o.atoms:
            if name in signals.defs:
                needs = signals.reads[name]
            else:
                needs = {signals.alive.get(name) or signals.requests[name]}
            lacks = [f"{n} (the bag has no topic {source[n]})" for n in sorted(needs) if n in source and source[n] not in present]
            if lacks:
                raise BadBag(f"{bag}: property {o.prop.name}: expected the bag to give signal {name}, "
                             f"but it lacks {', '.join(lacks)}")


def _people(monitor: Monitor, bag: Path) -> None:
    signals = monitor.signals
    if signals.feed.persons:
        return
    for o in monitor.online:
        for name in o.atoms:
            if name in signals.defs and signals.defs[name].per_person:
                raise BadBag(f"{bag}: property {o.prop.name}: expected the true regions of people for signal {name}, "
                             f"found no messages on {signals.feed.region_topic}")


def replay(bag: Path, plan: VerifyPlan, monitor: Monitor | None = None) -> tuple[BagResult, Monitor]:
    """Feed ``bag`` through a monitor (a new one unless given); the verdicts as a BagResult, and the monitor."""
    from rosbags.rosbag2 import Reader

    from cobot_safety.record.bags import log_origin, typestore

    started = time.perf_counter()
    if not Path(bag).is_dir():
        raise BadBag(f"{bag}: expected a rosbag2 folder, found " + ("a file" if Path(bag).exists() else "nothing there"))
    if not (Path(bag) / "metadata.yaml").is_file():
        raise BadBag(f"{bag}: expected a rosbag2 folder with metadata.yaml, found none (a bag still being written?)")
    monitor = monitor or Monitor(plan)
    wanted = monitor.topics
    store = typestore()
    count = 0
    try:
        with Reader(Path(bag)) as reader:
            try:
                for c in reader.connections:
                    monitor.check_type(c.topic, c.msgtype)
            except BadType as exc:
                raise BadBag(f"{bag}: {exc}") from None
            _missing(monitor, {c.topic for c in reader.connections}, bag)
            origin = log_origin(reader)
            for connection, stamp, raw in reader.messages():
                count += 1
                t = (stamp - origin) * 1e-9
                if connection.topic in wanted:
                    monitor.message(connection.topic, t, store.deserialize_cdr(raw, connection.msgtype))
                else:
                    monitor.advance(t)
    except BadBag:
        raise
    except Exception as exc:  # noqa: BLE001 - rosbags and its storage plugins raise many kinds
        raise BadBag(f"{bag}: expected a complete rosbag2 (mcap or sqlite3), found one that cannot be read: "
                     f"{type(exc).__name__}: {exc}") from None
    if not count:
        raise BadBag(f"{bag}: expected a bag with messages, found none")
    _people(monitor, bag)
    verdicts = monitor.finish()
    used = {a for o in monitor.online for a in o.atoms}
    return BagResult(str(bag), overall(verdicts), verdicts, len(used), monitor.change_points(),
                     time.perf_counter() - started, list(monitor.signals.feed.events)), monitor
