"""The run's options checked against each other before anything starts, and the engine they name.

Kept apart from run_graph's plan so that the rules of what contradicts what read in one place."""

from __future__ import annotations

import argparse

from cobot_safety.run.plan import Engine


def refused(args: argparse.Namespace) -> str | None:
    """Options that contradict each other, or a value out of range."""
    if args.rate is not None and args.live:
        return "--rate: a live run runs in real time; expected no --rate with --live"
    if args.live and args.fault:
        return "--fault: expected no planned faults with --live (a live run's faults come from outside: kill, SIGSTOP)"
    if args.rate is not None and args.rate < 0:
        return f"--rate: expected >= 0, found {args.rate}"
    if args.compose and args.engine not in (None, Engine.COMPOSE):
        return f"--compose: short for --engine compose; expected no --engine {args.engine} with it"
    if engine(args) is Engine.DIRECT:
        return _refused_direct(args)
    return None


def _refused_direct(args: argparse.Namespace) -> str | None:
    """What means nothing in memory: a direct run has no DDS, so nothing outside can take part."""
    pointless = [("--live", args.live, "a live run is a deployment's shape; run it over DDS"),
                 ("--domain-id", args.domain_id is not None, "a direct run uses no ROS domain"),
                 ("--member", args.member, "a node outside this process cannot join a run in memory"),
                 ("--discovery-timeout", args.discovery_timeout is not None, "nothing is discovered in memory"),
                 ("--robot ur", args.robot == "ur", "the UR face serves ROS services, which need DDS")]
    for flag, given, why in pointless:
        if given:
            return f"{flag}: expected no {flag} with --engine direct ({why})"
    from cobot_safety.sim.direct_bus import RemapError, parse_remaps

    try:
        parse_remaps(tuple(args.remap))
    except RemapError as exc:
        return f"{exc} (with --engine direct)"
    return None


def engine(args: argparse.Namespace) -> Engine:
    """--engine, or --compose (its short form); separate processes by default."""
    if args.engine is not None:
        return Engine(args.engine)
    return Engine.COMPOSE if args.compose else Engine.PROCESSES
