"""The operator twin follows its scenario, obeys with the model's probabilities, and presses reset."""

from __future__ import annotations

from pathlib import Path

import pytest

from cobot_safety.encodings import (
    NotificationChannel,
    NotificationSignal,
    Region,
    SafetyMode,
    WorkpieceAction,
    WorkpiecePlace,
)
from cobot_twin.core.operator import OperatorInputs, OperatorTwin
from cobot_twin.core.scenario import load_scenario

DT = 0.1
LEAVE = ((NotificationChannel.CELL, NotificationSignal.LEAVE_AREA),)


def scenario(tmp_path: Path, cell, steps: str, waits: str = "") -> object:
    path = tmp_path / "s.yaml"
    path.write_text(f"format: cobot-scenario\nversion: 1\nname: T\n{waits}operators:\n  - id: op\n    start: bench_left\n"
                    "    steps:\n" + "".join(f"      - {line}\n" for line in steps.strip().splitlines()))
    return load_scenario(path, cell, {"pf_opExitPlant", "always", "never"})


def operator(tmp_path, cell, twin, rng, steps, waits="", p=None):
    sc = scenario(tmp_path, cell, steps, waits)
    twin_ = OperatorTwin(cell, twin, sc, sc.operators[0], p or {"always": 1.0, "never": 0.0})
    return twin_, twin_.initial(rng)


def run(op, s, rng, n, **inputs):
    outs = []
    for _ in range(n):
        s, out = op.step(s, OperatorInputs(**inputs), DT, rng)
        outs.append(out)
    return s, outs


def test_walking_takes_distance_over_speed(tmp_path, cell_config, twin_config, rng) -> None:
    op, s = operator(tmp_path, cell_config, twin_config, rng, "walk: [aisle_left]")
    distance = abs(cell_config.human.places["aisle_left"][1] - cell_config.human.places["bench_left"][1])
    steps = 0
    while not s.done:
        s, _ = op.step(s, OperatorInputs(), DT, rng)
        steps += 1
    assert steps == pytest.approx(distance / s.speed / DT, abs=1)


def test_reaching_places_the_part_and_crosses_the_bench(tmp_path, cell_config, twin_config, rng) -> None:
    op, s = operator(tmp_path, cell_config, twin_config, rng, "{reach: place_left, place: left}\nwithdraw: true")
    s, outs = run(op, s, rng, 25)
    assert [w for o in outs for w in o.workpieces] == [(WorkpiecePlace.LEFT, WorkpieceAction.PLACED)]
    regions = [o.region for o in outs if o.region is not None]
    assert regions == [Region.SHARED_TBL, Region.AT_TABLE] and s.done


def test_a_person_gives_up_waiting(tmp_path, cell_config, twin_config, rng) -> None:
    op, s = operator(tmp_path, cell_config, twin_config, rng, "{until: welder_sparks, timeout: 2, wait: 0}")
    s, outs = run(op, s, rng, 19)
    assert not s.done
    s, outs = run(op, s, rng, 2)
    assert s.done and any("gives up waiting for welder_sparks after 2 s" in d for o in outs for d in o.decisions)


@pytest.mark.parametrize(("constant", "leaves_early"), [("never", True), ("always", False)])
def test_a_notification_is_obeyed_with_the_models_probability(tmp_path, cell_config, twin_config, rng, constant,
                                                               leaves_early) -> None:
    steps = f"{{wait: 5.0, obey: {{channel: cell, ignore_probability: {constant}}}}}"
    op, s = operator(tmp_path, cell_config, twin_config, rng, steps)
    s, outs = run(op, s, rng, 3, lamps=LEAVE)
    assert s.done is leaves_early
    assert [d.split(":")[1].split()[0] for o in outs for d in o.decisions] == ["obeys" if leaves_early else "ignores"]


def test_outside_with_the_cell_stopped_the_operator_presses_reset_again_and_again(tmp_path, cell_config, twin_config,
                                                                                   rng) -> None:
    op, s = operator(tmp_path, cell_config, twin_config, rng, "wait: 100")
    s, outs = run(op, s, rng, int(2 * twin_config.reset_delay / DT) + 1, mode=SafetyMode.STOPPED)
    assert sum(o.reset for o in outs) == 2


def test_the_true_region_is_where_the_person_is(tmp_path, cell_config, twin_config, rng) -> None:
    from cobot_twin.core.human import Pose

    op, _ = operator(tmp_path, cell_config, twin_config, rng, "wait: 1")
    places = cell_config.human.places
    assert op.region_of(Pose(*places["weld_spot"])) == Region.AT_WELD_SPOT
    assert op.region_of(Pose(*places["cell_inside"])) == Region.IN_CELL
    assert op.region_of(Pose(*places["gate_outside"])) == Region.AT_TABLE
