"""--fault's spelling and its targets: a fault acts on a node of this run that it can act on, or the run is refused."""

from __future__ import annotations

import pytest

from cobot_safety.run.faults import check_faults, parse_fault

NAMES = ["clock", "operator", "robot", "laser_scanner", "light_barrier", "safety_controller", "snooper"]


@pytest.mark.parametrize("fault", ["kill:robot@3", "kill:operator@0", "silence:light_barrier@2.5"])
def test_a_fault_on_a_node_it_can_act_on_passes(fault) -> None:
    check_faults([parse_fault(fault)], NAMES)


@pytest.mark.parametrize(("fault", "says"), [
    ("kill:nobody@2", "--fault kill:nobody@2: expected a node of this run (operator, robot, laser_scanner, "
                      "light_barrier, safety_controller), found 'nobody'"),
    ("kill:clock@2", "--fault kill:clock@2: expected a node of the cell, found the clock: it leads the run"),
    ("kill:snooper@1.5", "found the snooper: it writes the bag"),
    ("silence:robot@2", "--fault silence:robot@2: expected a sensor (laser_scanner, light_barrier), found 'robot'"),
])
def test_a_fault_that_could_not_act_is_refused_naming_it(fault, says) -> None:
    with pytest.raises(ValueError, match="^" if says.startswith("--") else "") as caught:
        check_faults([parse_fault(fault)], NAMES)
    assert says in str(caught.value)


def test_a_fault_on_a_node_left_out_is_refused() -> None:
    with pytest.raises(ValueError, match="found 'laser_scanner'"):
        check_faults([parse_fault("silence:laser_scanner@1")], [n for n in NAMES if n != "laser_scanner"])


def test_a_misspelt_fault_says_what_it_expected() -> None:
    with pytest.raises(ValueError, match="expected kill:NODE@SECONDS or silence:NODE@SECONDS, found 'stop:robot@1'"):
        parse_fault("stop:robot@1")
