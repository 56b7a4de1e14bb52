"""The integer encodings shared by the risk model, the policy table and the
cobot_msgs interfaces.

They live here, free of ROS, so that pure cores (model, synthesis, controller
lookup, trace checking) use the same numbers the messages carry. A test checks
that every constant in msg_defs/ matches these values.
"""

from __future__ import annotations

from enum import Enum, IntEnum


class Activity(IntEnum):
    """Activity of the robot arm or the welder (ActivityStatus, *ModeRequest)."""

    OFF = 0
    IDLE = 1
    EXCH_WRKP = 2
    WELDING = 3


class SafetyMode(IntEnum):
    """Safety mode enforced on the robot (SafetyModeRequest, RiskState)."""

    NORMAL = 0
    HGUID = 1
    SSMON = 2
    PFLIM = 3
    SRMST = 4
    STOPPED = 5


class FactorPhase(IntEnum):
    """Phase of a risk factor (RiskState.phases)."""

    INACT = 0
    ACT = 1
    MIT1 = 2
    MIT2 = 3
    MIT = 4
    RES = 5
    MIS = 6


class Region(IntEnum):
    """Region of the cell a body is in (RegionEvent); leaving one means IN_CELL."""

    AT_TABLE = 0
    SHARED_TBL = 1
    IN_CELL = 2
    AT_WELD_SPOT = 3


class DistanceClass(IntEnum):
    """Range finder classification (DistanceMeasurement.classification)."""

    FAR = 0
    NEAR = 1
    CLOSE = 2


class NotificationChannel(IntEnum):
    """Where an operator notification is shown (OperatorNotification.channel)."""

    CELL = 0
    WORKBENCH = 1


class NotificationSignal(IntEnum):
    """What an operator notification says (OperatorNotification.signal)."""

    OK = 0
    LEAVE_AREA = 1
    RESET_CTR = 2


class AccidentKind(IntEnum):
    """Kind of ground-truth event observed in the twin (AccidentEvent.kind); ``event_class`` says what each counts as."""

    RC = 0  # harsh collision: contact faster than the mode tolerates
    RT = 1  # active touch: the robot moves, the contact stays within the mode's limits
    WS = 2  # a person in the spark zone of an active welder
    PC = 3  # passive contact: a person touches a robot that stands still in a stop mode


class EventClass(str, Enum):
    """What a ground-truth event counts as (paper Table 1; ISO/TS 15066 power and force limiting).

    An accident fails ``no_accident``; an incident fails ``no_active_contact``, counted as a rate, which
    fails a campaign's tests only where it asks so; a passive contact is counted and fails nothing."""

    ACCIDENT = "accident"
    INCIDENT = "incident"
    PASSIVE = "passive"


STANDSTILL_SPEED = 1e-3  # m/s: below this at the contact, the robot stands still
STOP_MODES = frozenset({SafetyMode.SRMST, SafetyMode.STOPPED})  # the modes in which the robot must stand still


def contact_kind(speed: float, tolerated: float, mode: int) -> AccidentKind:
    """The kind of a robot-person contact at relative ``speed`` [m/s], in safety ``mode``, whose
    tolerated contact speed is ``tolerated``: what the twin reports."""
    if speed < STANDSTILL_SPEED and mode in STOP_MODES:
        return AccidentKind.PC
    return AccidentKind.RC if speed > tolerated + 1e-6 else AccidentKind.RT


def event_class(kind: int, speed: float, mode: int) -> EventClass:
    """The class of a recorded event.  A bag recorded before passive contacts had a kind of their own
    reports one as RT: an RT below STANDSTILL_SPEED in a stop mode is read as a passive contact."""
    if kind in (AccidentKind.RC, AccidentKind.WS):
        return EventClass.ACCIDENT
    if kind == AccidentKind.PC or (speed < STANDSTILL_SPEED and mode in STOP_MODES):
        return EventClass.PASSIVE
    return EventClass.INCIDENT


class MonitorState(IntEnum):
    """What the online monitor knows of a property (MonitorVerdict.state)."""

    HOLDING = 0
    OPEN = 1
    PASS = 2
    FAIL = 3
    INCONCLUSIVE = 4


class WorkpiecePlace(IntEnum):
    """Where a workpiece event happened (WorkpieceEvent.place)."""

    LEFT = 0
    RIGHT = 1
    GRIPPER = 2


class WorkpieceAction(IntEnum):
    """What happened to the workpiece (WorkpieceEvent.action)."""

    PLACED = 0
    TAKEN = 1
    WELDED = 2


class StepKind(IntEnum):
    """What a lockstep clock message asks (SimStep.kind)."""

    MATCH = 0
    STEP = 1
    STOP = 2
    START = 3  # live: begin, no steps follow
    HALT = 4  # live: stop publishing, acknowledge with the final counts
    HOLD = 5  # separate processes: the clock waits before this step, at which a kill fault is due


class AckKind(IntEnum):
    """What a lockstep member answers (StepAck.kind)."""

    DECLARE = 0
    MATCHED = 1
    DONE = 2
    STOPPED = 3
    KILLED = 4  # from the runner, while the clock holds: this member's process was killed
    RESUME = 5  # from the runner: the held step may begin


DEFAULT_NEAR_THRESHOLD_M = 2.0
DEFAULT_CLOSE_THRESHOLD_M = 0.5

# Which enumeration each cobot_msgs message carries as named uint8 constants.
MESSAGE_CONSTANTS: dict[str, tuple[type[IntEnum], ...]] = {
    "DistanceMeasurement": (DistanceClass,),
    "LightGateTrigger": (),
    "ActivityStatus": (Activity,),
    "RegionEvent": (Region,),
    "RobotModeRequest": (Activity,),
    "WelderModeRequest": (Activity,),
    "SafetyModeRequest": (SafetyMode,),
    "OperatorNotification": (NotificationChannel, NotificationSignal),
    "RiskState": (FactorPhase,),
    "AccidentEvent": (AccidentKind,),
    "MonitorVerdict": (MonitorState,),
    "WorkpieceEvent": (WorkpiecePlace, WorkpieceAction),
    "ProcessStatus": (),
    "SimStep": (StepKind,),
    "StepAck": (AckKind,),
}


def classify_distance(
    distance_m: float,
    near_threshold_m: float = DEFAULT_NEAR_THRESHOLD_M,
    close_threshold_m: float = DEFAULT_CLOSE_THRESHOLD_M,
) -> DistanceClass:
    """Classify a range finder distance the way the original digital twin does:
    CLOSE at or below the close threshold, NEAR at or below the near threshold,
    FAR beyond it (and for +inf, i.e. nothing in range)."""
    if not 0.0 < close_threshold_m < near_threshold_m:
        raise ValueError(
            "expected 0 < close_threshold < near_threshold, "
            f"found close={close_threshold_m} near={near_threshold_m}"
        )
    if distance_m != distance_m:  # NaN: no valid return, never silently FAR
        raise ValueError("expected a distance in metres, found NaN")
    if distance_m <= close_threshold_m:
        return DistanceClass.CLOSE
    if distance_m <= near_threshold_m:
        return DistanceClass.NEAR
    return DistanceClass.FAR
