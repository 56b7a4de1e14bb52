"""The adapter against a UR driver stand-in written here (ur_standin.py, plain rclpy), over real
DDS between real processes: what it sends the driver, and what it makes of the driver's reports."""

from __future__ import annotations

import json
import math
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from cobot_msgs.msg import DistanceMeasurement, LightGateTrigger, SafetyModeRequest

from cobot_safety.encodings import SafetyMode
from cobot_safety.qos import STATUS_QOS

from .conftest import CONFIG

HERE = Path(__file__).resolve().parent
ADAPTER = [sys.executable, "-m", "cobot_safety.ur_adapter", "--live"]
WAIT_S = 30.0  # discovery and start of a child on a slow machine
DELAY_S = 1.6  # the stand-in's late answer, past the adapter's service_timeout (1.0)
SAFEGUARD_PIN, REDUCED_PIN = 0, 1  # config/ur.yaml


def wait_until(condition: Callable[[], Any], what: str, timeout_s: float = WAIT_S) -> Any:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = condition()
        if value:
            return value
        time.sleep(0.02)
    raise AssertionError(f"expected {what} within {timeout_s:g} s")


class Lines:
    """A child's stdout (or stderr), line by line, as it comes."""

    def __init__(self, process: subprocess.Popen, stream: str = "stdout") -> None:
        self.lines: list[str] = []
        self.thread = threading.Thread(target=self._read, args=(getattr(process, stream),), daemon=True)
        self.thread.start()

    def _read(self, stream: Any) -> None:
        for line in stream:
            self.lines.append(line.strip())

    def events(self) -> list[dict[str, Any]]:
        return [json.loads(line) for line in list(self.lines) if line.startswith("{")]

    def calls(self, name: str) -> list[dict[str, Any]]:
        return [e for e in self.events() if e.get("call") == name]


class Cell:
    """The safety controller's side of the adapter, in this process on the test's domain."""

    def __init__(self, domain: int) -> None:
        import rclpy
        from rclpy.executors import SingleThreadedExecutor
        from std_msgs.msg import String

        self.context = rclpy.Context()
        rclpy.init(context=self.context, domain_id=domain)
        self.node = rclpy.create_node("cell_side", context=self.context)
        self.requests = self.node.create_publisher(SafetyModeRequest, "safety/mode_request", 10)
        self.distance = self.node.create_publisher(DistanceMeasurement, "cell/distance", 10)
        self.order = self.node.create_publisher(String, "ur_standin/order", 10)
        self.String = String
        self.status: list[SafetyModeRequest] = []
        self.gate: list[LightGateTrigger] = []
        # latched as the adapter publishes it: the status sent before the adapter's writer matched this
        # reader (discovery is not symmetric) still arrives
        self.status_sub = self.node.create_subscription(SafetyModeRequest, "safety/mode_status", self.status.append,
                                                        STATUS_QOS)
        self.node.create_subscription(LightGateTrigger, "cell/light_barrier", self.gate.append, 50)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.thread = threading.Thread(target=self.executor.spin, daemon=True)
        self.thread.start()

    def request(self, mode: SafetyMode) -> None:
        self.requests.publish(SafetyModeRequest(mode=int(mode), requester="safety_controller"))

    def tell(self, order: str) -> None:
        self.order.publish(self.String(data=order))

    def close(self) -> None:
        self.executor.shutdown()
        self.node.destroy_node()
        self.context.try_shutdown()


def _ur_yaml(tmp_path: Path, startup_wait: float = 10.0) -> Path:
    path = tmp_path / "ur.yaml"
    path.write_text((CONFIG / "ur.yaml").read_text().replace("startup_wait: 10.0", f"startup_wait: {startup_wait}"))
    return path


def _stop(process: subprocess.Popen) -> int:
    if process.poll() is None:
        process.send_signal(signal.SIGINT)
    try:
        return process.wait(timeout=10)
    except subprocess.TimeoutExpired:
        process.kill()
        return process.wait()


@pytest.fixture
def standin(ros_child_env):
    process = subprocess.Popen([sys.executable, str(HERE / "ur_standin.py"), str(SAFEGUARD_PIN)], env=ros_child_env,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    lines = Lines(process)
    try:
        wait_until(lambda: "ready" in lines.lines or process.poll() is not None, "the stand-in ready")
        assert process.poll() is None, process.stderr.read()
        yield lines
    finally:
        _stop(process)


def test_the_adapter_drives_the_standin_as_the_driver_wants(tmp_path, ros_domain, ros_child_env, standin):
    # started after the stand-in published its latched safety mode: a late joiner
    adapter = subprocess.Popen([*ADAPTER, "--ur-config", str(_ur_yaml(tmp_path))], env=ros_child_env,
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    cell = Cell(ros_domain)
    try:
        wait_until(lambda: cell.requests.get_subscription_count() and cell.order.get_subscription_count()
                   and cell.status_sub.get_publisher_count(), "the adapter and the stand-in to discover the cell side")
        # the latched NORMAL (published before the adapter started), the program running, and speed
        # scaling 30.0 (percent, from now on: the status it changes is sent after discovery) read as 0.3
        cell.tell("scaling 30")
        known = "ur NORMAL, speed scaling 0.30, program running"
        first = wait_until(lambda: [s for s in cell.status if s.reason == known], "the robot's status known")[0]
        assert first.mode == SafetyMode.NORMAL
        # the light curtain's input pin as LightGateTrigger
        wait_until(lambda: [g for g in cell.gate if not g.broken], "the curtain clear")
        cell.tell("curtain broken")
        broken = wait_until(lambda: [g for g in cell.gate if g.broken], "the curtain broken")[0]
        assert broken.gate_id == "workbench_curtain"

        cell.request(SafetyMode.NORMAL)
        wait_until(lambda: standin.calls("play"), "play for normal")
        cell.request(SafetyMode.SSMON)
        for d in [0.0, 0.5, 0.62, 0.8, math.inf, 0.3]:
            cell.distance.publish(DistanceMeasurement(distance=d))
        cell.request(SafetyMode.PFLIM)
        wait_until(lambda: [c for c in standin.calls("set_speed_slider") if abs(c["fraction"] - 0.3) < 1e-9],
                   "the pflim slider 0.3")
        assert [c for c in standin.calls("set_io") if c["pin"] == REDUCED_PIN and c["state"] == 1.0], "\n".join(map(str, standin.events()))

        # a refused call is answered with the safeguard stop (output low)
        cell.tell("slider refuse")
        wait_until(lambda: [e for e in standin.events() if e.get("order") == "slider refuse"], "the order taken")
        cell.request(SafetyMode.NORMAL)
        wait_until(lambda: [c for c in standin.calls("set_speed_slider") if c["behaviour"] == "refuse"], "a refused slider")
        wait_until(lambda: _safeguard_stops(standin.events()), "the safeguard stop after the refusal")
        tripped = wait_until(lambda: [s for s in cell.status if "tripped" in s.reason], "the tripped status")[-1]
        assert tripped.mode == SafetyMode.STOPPED

        # a call the driver does not answer within the timeout: the safeguard stop, before the late answer
        cell.tell(f"slider delay {DELAY_S}")
        wait_until(lambda: [e for e in standin.events() if e.get("order", "").startswith("slider delay")], "the order")
        before = len(_safeguard_stops(standin.events()))
        cell.request(SafetyMode.PFLIM)
        wait_until(lambda: _delayed(standin.events()), "the delayed answer")
        events = standin.events()
        delayed_call = next(i for i, e in enumerate(events) if e.get("behaviour", "").startswith("delay"))
        late_answer = next(i for i, e in enumerate(events) if i > delayed_call and e.get("answered"))
        stops_between = [e for e in events[delayed_call:late_answer] if _is_safeguard_stop(e)]
        assert len(_safeguard_stops(events)) > before and stops_between, "no safeguard stop before the late answer"

        sliders = [c["fraction"] for c in standin.calls("set_speed_slider")]
        assert sliders and all(0.01 <= f <= 1.0 for f in sliders), sliders
    finally:
        cell.close()
        _stop(adapter)  # its exit status is the bounded teardown's (spin.teardown), not this test's subject
        stderr = adapter.stderr.read()
    assert "answering with the safeguard stop" in stderr, stderr


def _is_safeguard_stop(event: dict[str, Any]) -> bool:
    return event.get("call") == "set_io" and event["pin"] == SAFEGUARD_PIN and event["state"] == 0.0


def _safeguard_stops(events: list[dict[str, Any]]) -> list[dict[str, Any]]:
    return [e for e in events if _is_safeguard_stop(e)]


def _delayed(events: list[dict[str, Any]]) -> bool:
    """The delayed slider call has been answered."""
    calls = [i for i, e in enumerate(events) if e.get("behaviour", "").startswith("delay")]
    return bool(calls) and any(e.get("answered") for e in events[calls[0]:])


def test_a_missing_driver_is_a_clear_error(tmp_path, ros_child_env):
    adapter = subprocess.run([*ADAPTER, "--ur-config", str(_ur_yaml(tmp_path, startup_wait=1.0))], env=ros_child_env,
                             capture_output=True, text=True, timeout=WAIT_S)
    assert adapter.returncode == 3
    assert "io_and_status_controller/set_speed_slider" in adapter.stderr and "dashboard_client/play" in adapter.stderr
