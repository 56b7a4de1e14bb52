"""The model's value names, the encodings and the message constants are bound, and drift fails."""

from __future__ import annotations

import pytest

from cobot_safety import encodings as enc
from cobot_safety.interface.bindings import BindingError, bind, check_table_encodings, member_name
from cobot_safety.model.cell import load_cell
from cobot_safety.model.source import ModelError


def test_member_names_follow_one_rule() -> None:
    assert [member_name(n) for n in ("off", "exchWrkp", "atWeldSpot", "leaveArea", "srmst")] == [
        "OFF", "EXCH_WRKP", "AT_WELD_SPOT", "LEAVE_AREA", "SRMST"]


def test_every_interface_variable_is_bound_to_its_message(cell) -> None:
    bindings = bind(cell)
    assert set(bindings) == set(cell.risk.interface.monitored)
    assert bindings["rloc"].status.enum is enc.Region
    assert bindings["rngDet"].names == ("far", "near", "close")
    assert bindings["safmod"].command.message == "SafetyModeRequest"
    # the two notifications share a message type and are told apart by its channel constant
    assert bindings["notif"].status.select == (("channel", enc.NotificationChannel.CELL),)
    assert bindings["notif_leaveWrkb"].status.select == (("channel", enc.NotificationChannel.WORKBENCH),)
    for b in bindings.values():
        if b.names:
            assert [b.status.enum(i).name for i in range(len(b.names))] == [member_name(n) for n in b.names]


def test_a_reordered_enumeration_fails_to_bind(edited) -> None:
    root = edited("workcell/process.yaml", "LOC: [atTable, sharedTbl, inCell, atWeldSpot]",
                  "LOC: [sharedTbl, atTable, inCell, atWeldSpot]")
    with pytest.raises(ModelError, match=r"risk-model.yaml:\d+: interface.channels.rloc: expected the values of rloc "
                                          r"\(sharedTbl, atTable, inCell, atWeldSpot\) to be the RegionEvent constants"):
        bind(load_cell(root / "workcell" / "risk-model.yaml"))


def test_a_renamed_activity_fails_to_bind(edited) -> None:
    text = "safety_modes: [normal, hguid, ssmon, pflim, srmst, stopped]"
    root = edited("workcell/risk-model.yaml", text, text.replace("srmst", "msstop"))
    # the model refers to srmst elsewhere; rename it there too so that only the binding can object
    model = root / "workcell" / "risk-model.yaml"
    model.write_text(model.read_text().replace("srmst", "msstop"))
    with pytest.raises(ModelError, match="found 'msstop' = 4, but SafetyModeRequest has SRMST = 4"):
        bind(load_cell(model))


def test_an_unknown_select_constant_fails(edited) -> None:
    root = edited("workcell/risk-model.yaml", "select: {channel: WORKBENCH}", "select: {channel: BENCH}")
    with pytest.raises(ModelError, match=r"interface.channels.notif_leaveWrkb: expected a constant of OperatorNotification"):
        bind(load_cell(root / "workcell" / "risk-model.yaml"))


def test_a_policy_table_of_another_model_is_refused(cell) -> None:
    bindings = bind(cell)
    check_table_encodings(bindings, {"rloc": list(bindings["rloc"].names)}, "table.json")
    with pytest.raises(BindingError, match=r"table.json: encodings.rloc: expected the model's values"):
        check_table_encodings(bindings, {"rloc": ["atTable", "inCell", "sharedTbl", "atWeldSpot"]}, "table.json")
