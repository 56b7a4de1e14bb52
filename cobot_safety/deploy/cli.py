"""`python -m cobot_safety.deploy`: start the deployed nodes, spin until a signal, stop, report, verify.

The command line is read and checked by plan.py before anything starts; this
module runs what it planned and says, at the end, what was recorded and, with
--verify, whether the bag holds the properties.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Any

from cobot_safety.controller import node as controller_node
from cobot_safety.deploy import monitor_child
from cobot_safety.deploy.plan import (
    BAD_INPUT,
    EXIT_NOT_VERIFIED,
    EXIT_USAGE,
    PROG,
    Deployment,
    modules,
    monitor_command,
    node_args,
    parser,
    plan,
)
from cobot_safety.interface.topics import Channel, Device
from cobot_safety.node_common import ROS_ARGS, remap_args
from cobot_safety.record import snooper as snooper_node
from cobot_safety.record.stamps import stamp_skew
from cobot_safety.sim.hosting import add_host_options, make_hosted
from cobot_safety.sim.spin import StopFlag, spin
from cobot_safety.ur_adapter import node as ur_adapter_node
from cobot_safety.ur_adapter.calls import DriverMissing
from cobot_safety.verify.run import VerifyPlan


def start(deployment: Deployment) -> list[Any]:
    """The deployed nodes, hosted live and started; if one fails, those made are destroyed and
    no bag is left behind."""
    made: list[Any] = []
    arguments = node_args(deployment)
    try:
        for module in modules(deployment):
            args = add_host_options(module.build_parser()).parse_args(arguments[module.__name__])
            made.append(make_hosted(module.NODE, args))
    except BaseException:
        for host in reversed(made):
            _discard(host)
        raise
    return made


def _discard(host: Any) -> None:
    """Destroy a node that never ran; the recorder's unfinished bag goes with it."""
    host.destroy_node()
    holding = getattr(host.core, "holding", None)
    if isinstance(holding, Path):
        import shutil

        shutil.rmtree(holding, ignore_errors=True)


def stop(hosts: list[Any]) -> dict[str, Any]:
    """Let every core finish (the recorder last: it closes and renames the bag); their summaries."""
    summaries = {}
    for host in hosts:
        host.close()
        summaries[host.get_name()] = host.summary()
        host.destroy_node()
    return summaries


def announce(deployment: Deployment, hosts: list[Any]) -> None:
    """What runs, on which domain, and the topics that matter most when wiring a cell."""
    domain = os.environ.get("ROS_DOMAIN_ID") or "0 (ROS_DOMAIN_ID is not set)"
    names = ", ".join(h.get_name() for h in hosts)
    print(f"[deploy] started {names} live on ROS_DOMAIN_ID={domain}", file=sys.stderr, flush=True)
    print(f"[deploy] policy table {deployment.controller}; recording {deployment.bag}", file=sys.stderr, flush=True)
    shown = (Device.SCAN, Channel.DISTANCE, Channel.LIGHT_BARRIER, Channel.ROBOT_STATUS, Channel.ROBOT_REQUEST,
             Channel.MODE_REQUEST, Device.RISK_STATE)
    print("[deploy] topics: " + ", ".join(f"{k} {deployment.topics[k]}" for k in shown if k in deployment.topics)
          + "; Ctrl-C stops", file=sys.stderr, flush=True)


def report(summaries: dict[str, Any], signal_number: int | None, skew_limit_s: float) -> list[str]:
    """What the operator sees at the end: the bag, the drivers whose stamps are far from this
    computer's clock, and the controller's last events."""
    recorder = summaries.get(snooper_node.NODE.default_name, {})
    recorded = recorder.get("recorded", {})
    why = f"signal {signal_number}" if signal_number is not None else "request"
    lines = [f"[deploy] stopped by {why}; bag {recorder.get('bag')} "
             f"{'complete' if recorder.get('complete') else 'INCOMPLETE'}: "
             f"{sum(recorded.values())} messages on {len(recorded)} topics"]
    if recorder.get("complete"):
        skewed = stamp_skew(Path(recorder["bag"]), skew_limit_s)
        lines += [f"[deploy]   stamp skew: {skew.describe(topic)}" for topic, skew in skewed.items()]
    controller = summaries.get(controller_node.NODE.default_name, {})
    lines += [f"[deploy]   {line}" for line in controller.get("log", [])[-10:]]
    return lines


def verification(bag: Path, checker: VerifyPlan) -> tuple[bool, list[str]]:
    """The verdicts on the complete bag (every property, the failures with their context), and whether all passed."""
    from cobot_safety.verify.run import lines, verify
    from cobot_safety.verify.trace import BadBag

    try:
        result = verify(bag, checker)
    except BadBag as exc:
        return False, [f"[deploy] verification: error: {exc}"]
    return result.verdict == "PASS", lines(result, title="[deploy] verification")


def main(argv: list[str] | None = None) -> int:
    command = list(sys.argv[1:] if argv is None else argv)
    # ours up to --ros-args, the rest for every node (not rclpy's filter: it would take the
    # value of --remap FROM:=TO for a remap rule of its own)
    cut = command.index(ROS_ARGS) if ROS_ARGS in command else len(command)
    args = parser().parse_args(command[:cut])
    try:
        deployment = plan(args, command)
    except BAD_INPUT as exc:
        print(f"deploy: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    return run(deployment, command[cut:])


def run(deployment: Deployment, ros_args: list[str]) -> int:
    """Start, spin until a signal, stop: the bag is complete when this returns."""
    import rclpy
    from rclpy.signals import SignalHandlerOptions

    signals = StopFlag()
    signals.install()
    rclpy.init(args=[PROG, *ros_args, *remap_args(deployment.remaps)], signal_handler_options=SignalHandlerOptions.NO)
    try:
        try:
            deployment.bag.parent.mkdir(parents=True, exist_ok=True)
            hosts = start(deployment)
        except BAD_INPUT as exc:
            print(f"deploy: error: {exc}", file=sys.stderr)
            return EXIT_USAGE
        except DriverMissing as exc:
            print(f"deploy: error: {exc}", file=sys.stderr)
            return ur_adapter_node.EXIT_DRIVER_MISSING
        announce(deployment, hosts)
        child = monitor_child.MonitorChild.start(monitor_command(deployment, ros_args)) if deployment.monitor else None
        if child is not None:
            print(f"[deploy] monitor started in its own process (pid {child.process.pid})", file=sys.stderr, flush=True)
        try:
            spin(hosts, signals, pollers=[child.poll] if child is not None else [])
        finally:
            monitored = child.stop() if child is not None else None
            summaries = stop(hosts)
        lines = report(summaries, signals.signal, deployment.stamp_skew_limit)
        lines += monitor_child.report(child, monitored) if child is not None else []
        print("\n".join(lines), flush=True)
    finally:
        rclpy.try_shutdown()
    recorder = summaries.get(snooper_node.NODE.default_name, {})
    if deployment.checker is None:
        return 0
    if not recorder.get("complete"):
        print("[deploy] verification: not done, the bag is incomplete", flush=True)
        return EXIT_NOT_VERIFIED
    passed, text = verification(Path(recorder["bag"]), deployment.checker)
    print("\n".join(text), flush=True)
    return 0 if passed else EXIT_NOT_VERIFIED
