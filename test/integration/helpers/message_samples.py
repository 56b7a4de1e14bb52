"""One message of every cobot_msgs type, every field set to a value that is
not its default: enumerations to a non-zero constant, floats to values exact
in float32, strings non-empty (one with non-ASCII text), arrays non-empty."""

from __future__ import annotations

from typing import Any


def _header(i: int) -> Any:
    from std_msgs.msg import Header

    header = Header()
    header.stamp.sec = 1_700_000_000 + i
    header.stamp.nanosec = 250_000_000 + i
    header.frame_id = f"frame_{i}"
    return header


def samples() -> dict[str, Any]:
    """{type name: message}."""
    from cobot_msgs import msg as m

    return {
        "DistanceMeasurement": m.DistanceMeasurement(
            header=_header(1),
            sensor_id="range_finder_7",
            distance=1.25,
            bearing=-0.5,
            classification=m.DistanceMeasurement.NEAR,
            near_threshold=2.5,
            close_threshold=0.75,
        ),
        "LightGateTrigger": m.LightGateTrigger(
            header=_header(2),
            gate_id="workbench_gate",
            broken=True,
            beams_broken=3,
            beam_count=8,
        ),
        "ActivityStatus": m.ActivityStatus(
            header=_header(3),
            actor_id="welder",
            activity=m.ActivityStatus.WELDING,
        ),
        "RegionEvent": m.RegionEvent(
            header=_header(4),
            body_id="robot",
            region=m.RegionEvent.AT_WELD_SPOT,
            entered=True,
        ),
        "RobotModeRequest": m.RobotModeRequest(
            header=_header(5),
            requested_activity=m.RobotModeRequest.EXCH_WRKP,
            requester="process_controller",
            reason="next workpiece",
        ),
        "WelderModeRequest": m.WelderModeRequest(
            header=_header(6),
            requested_activity=m.WelderModeRequest.IDLE,
            requester="safety_controller",
            reason="operator in spark zone",
        ),
        "SafetyModeRequest": m.SafetyModeRequest(
            header=_header(7),
            mode=m.SafetyModeRequest.STOPPED,
            requester="safety_controller",
            reason="Schweißer zu nah — stop",
        ),
        "OperatorNotification": m.OperatorNotification(
            header=_header(8),
            channel=m.OperatorNotification.WORKBENCH,
            signal=m.OperatorNotification.RESET_CTR,
            requester="safety_controller",
            text="press reset",
        ),
        "RiskState": m.RiskState(
            header=_header(9),
            factor_names=["HC", "HRW", "HS"],
            phases=[m.RiskState.MIT1, m.RiskState.MIS, m.RiskState.RES],
            safety_mode=m.SafetyModeRequest.PFLIM,
        ),
        "AccidentEvent": m.AccidentEvent(
            header=_header(10),
            kind=m.AccidentEvent.WS,
            factor="HRW",
            bodies=["welder/torch", "operator/head"],
            relative_speed=0.375,
            force=150.5,
            safety_mode=m.SafetyModeRequest.SSMON,
            description="sparks reached the operator",
        ),
        "MonitorVerdict": m.MonitorVerdict(
            header=_header(15),
            property="hrw_detected",
            factor="HRW",
            state=m.MonitorVerdict.FAIL,
            first_violation=3.1,
            known_at=3.625,
            open_since=2.875,
            due=3.5,
            obligation="within 0.5 s",
        ),
        "WorkpieceEvent": m.WorkpieceEvent(
            header=_header(11),
            actor_id="robot",
            place=m.WorkpieceEvent.GRIPPER,
            action=m.WorkpieceEvent.WELDED,
        ),
        "ProcessStatus": m.ProcessStatus(
            header=_header(12),
            action="rw_weldStep",
            waiting_for="the operator to take the welded workpiece",
            cycles_completed=3,
            cycle_completed=True,
        ),
        "SimStep": m.SimStep(
            header=_header(13),
            kind=m.SimStep.STOP,
            step=4242,
            phase=5,
            topics=["/scan", "/joint_states"],
            counts=[17, 18],
            publishers=[1, 2],
            types=["sensor_msgs/msg/LaserScan", "sensor_msgs/msg/JointState"],
        ),
        "StepAck": m.StepAck(
            header=_header(14),
            kind=m.StepAck.DONE,
            member="laser_scanner",
            step=4242,
            phase=2,
            topics=["/scan"],
            types=["sensor_msgs/msg/LaserScan"],
            counts=[4243],
            subscriptions=["/joint_states", "/humans/joint_states"],
        ),
    }


def topic(type_name: str) -> str:
    return f"roundtrip/{type_name}"
