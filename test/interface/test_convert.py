"""Messages to observations and steps to messages, through the bindings only."""

from __future__ import annotations

from types import SimpleNamespace as Msg

from cobot_safety import encodings as enc
from cobot_safety.interface.bindings import bind
from cobot_safety.interface.convert import (
    commands_to_messages,
    model_initial,
    observation_changes,
    risk_state_fields,
)
from cobot_safety.interface.topics import Channel


def test_status_messages_become_observation_changes(cell) -> None:
    b = bind(cell)
    assert observation_changes(b, Channel.DISTANCE, Msg(classification=enc.DistanceClass.NEAR)) == {"rngDet": 1}
    assert observation_changes(b, Channel.LIGHT_BARRIER, Msg(broken=True)) == {"lgtBar": 1}
    assert observation_changes(b, Channel.ROBOT_REGION, Msg(region=enc.Region.SHARED_TBL, entered=True)) == {"rloc": 1}
    # leaving a region puts the robot back in the cell
    assert observation_changes(b, Channel.ROBOT_REGION, Msg(region=enc.Region.SHARED_TBL, entered=False)) == {"rloc": 2}
    cell_note = Msg(channel=enc.NotificationChannel.CELL, signal=enc.NotificationSignal.LEAVE_AREA)
    bench_note = Msg(channel=enc.NotificationChannel.WORKBENCH, signal=enc.NotificationSignal.LEAVE_AREA)
    assert observation_changes(b, Channel.CELL_NOTIFICATION_STATUS, cell_note) == {"notif": 1}
    assert observation_changes(b, Channel.CELL_NOTIFICATION_STATUS, bench_note) == {}
    assert observation_changes(b, Channel.WORKBENCH_NOTIFICATION_STATUS, bench_note) == {"notif_leaveWrkb": 1}


def test_commands_become_requests_on_the_command_channels(cell) -> None:
    out = commands_to_messages(bind(cell), [("safmod", 3), ("wact", 1), ("notif_leaveWrkb", 1)], "safety_controller", "si_x")
    assert [(o.channel, o.message) for o in out] == [
        (Channel.MODE_REQUEST, "SafetyModeRequest"), (Channel.WELDER_REQUEST, "WelderModeRequest"),
        (Channel.WORKBENCH_NOTIFICATION_REQUEST, "OperatorNotification")]
    assert out[0].fields == {"mode": 3, "requester": "safety_controller", "reason": "si_x"}
    assert out[2].fields == {"channel": enc.NotificationChannel.WORKBENCH, "signal": 1, "requester": "safety_controller", "text": "si_x"}


def test_initial_view_and_risk_state(cell) -> None:
    init = model_initial(cell)
    assert (init["ract"], init["rloc"], init["safmod"]) == (enc.Activity.EXCH_WRKP, enc.Region.IN_CELL, enc.SafetyMode.NORMAL)
    fields = risk_state_fields(cell, {"HSp": enc.FactorPhase.MIT}, enc.SafetyMode.PFLIM)
    assert fields == {"factor_names": ["HC", "HRW", "HS"], "phases": [0, 0, 4], "safety_mode": 3}
