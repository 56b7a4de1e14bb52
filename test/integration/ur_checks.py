"""What a --robot ur run must show in its bag, shared by test_robot_ur and bench_ur_face."""

from __future__ import annotations

from pathlib import Path

from twin_run import messages

from cobot_safety.encodings import SafetyMode

SAFEGUARD_PIN = 0  # config/ur.yaml: the safeguard-stop output, active low
SAFEGUARD_STOP = 5  # ur_dashboard_msgs/SafetyMode
IO_STATES = "/io_and_status_controller/io_states"
UR_SAFETY_MODE = "/io_and_status_controller/safety_mode"


def safeguard_low_at(bag: Path, at: float) -> float | None:
    """When the safeguard output first went low after ``at`` (None: never)."""
    return next((t for _, t, m in messages(bag, IO_STATES) if t > at and m.digital_out_states[SAFEGUARD_PIN].state is False),
                None)


def safeguard_stop_problems(bag: Path, at: float, within: float = 1.0, still_after: float = 2.0) -> list[str]:
    """Why the robot did not stop through its safeguard input after a fault at ``at`` (empty: it did):
    the safeguard output low within ``within`` and kept low, the robot's safety mode SAFEGUARD_STOP, the
    cell's mode in force stopped, and no joint moving ``still_after`` the fault."""
    problems = []
    outputs = [(t, m.digital_out_states[SAFEGUARD_PIN].state) for _, t, m in messages(bag, IO_STATES)]
    low = [t for t, state in outputs if t > at and state is False]
    if not low or low[0] > at + within:
        problems.append(f"safeguard output not low within {within:g} s of {at:g} s (first low: {low[:1]})")
    elif any(state is not False for t, state in outputs if t >= low[0]):
        problems.append("safeguard output released again")
    ur_modes = messages(bag, UR_SAFETY_MODE)
    if not ur_modes or ur_modes[-1][2].mode != SAFEGUARD_STOP or not at < ur_modes[-1][1] <= at + within:
        problems.append(f"last UR safety mode {[(round(t, 2), m.mode) for _, t, m in ur_modes[-1:]]}, "
                        f"expected SAFEGUARD_STOP within {within:g} s")
    statuses = messages(bag, "/safety/mode_status")
    if not statuses or SafetyMode(statuses[-1][2].mode) != SafetyMode.STOPPED:
        problems.append("the mode in force is not stopped at the end")
    moving = [t for _, t, m in messages(bag, "/joint_states") if t > at + still_after and any(abs(v) > 1e-9 for v in m.velocity)]
    if moving:
        problems.append(f"joints moving {still_after:g} s after the fault, from {moving[0]:.2f} s")
    return problems
