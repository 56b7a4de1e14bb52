"""run_graph --engine direct against --compose: the same bag, message for message, and the same summary.

The composed run is the DDS host in one process (real DDS, real executor);
the direct run passes the same CDR in memory.  A handful of cases here (the
suite stays short); test/benchmarks/bench_engines.py runs the whole matrix
(U, MU, the baselines, the kill faults, seeds 1-10, and separate processes); a kill in
separate processes here too.
"""

from __future__ import annotations

import pytest
from twin_run import SIM_FIGURES, canonical_stream, run_graph


def both(tmp_path, env, domain: int, *args: str) -> tuple[dict, dict]:
    """The direct and the composed run of ``args``; both must have run as planned."""
    out = []
    for engine, extra in (("direct", ()), ("compose", ("--domain-id", str(domain)))):
        done, s = run_graph("--engine", engine, "--bag", str(tmp_path / engine), *extra, *args, env=env)
        assert done.returncode == 0 and s is not None, (engine, done.stderr[-3000:])
        out.append(s)
    assert canonical_stream(tmp_path / "direct") == canonical_stream(tmp_path / "compose")
    return out[0], out[1]


@pytest.fixture(scope="module")
def default_pair(tmp_path_factory, ros_child_env_module, ros_domain_module):
    return both(tmp_path_factory.mktemp("default"), ros_child_env_module, ros_domain_module, "--verify")


def test_the_direct_run_of_u_records_the_composed_stream_and_summary(default_pair) -> None:
    direct, composed = default_pair
    assert {k: direct[k] for k in SIM_FIGURES} == {k: composed[k] for k in SIM_FIGURES}
    assert direct["verification"]["properties"] == composed["verification"]["properties"]
    assert direct["verification"]["verdict"] == "PASS" and direct["lost"] == {}
    assert direct["cycle_time"] is not None and direct["processes"] == composed["processes"] == 1
    assert direct["composed"] and composed["composed"]  # one process each


@pytest.mark.parametrize("args", [("--controller", "none", "--sim-limit", "15"),
                                  ("--controller", "always-stop", "--sim-limit", "15"),
                                  ("--fault", "kill:safety_controller@6", "--sim-limit", "10"),
                                  ("--scenario", "MU", "--seed", "3", "--sim-limit", "10")],
                         ids=["none", "always-stop", "kill", "MU"])
def test_the_direct_run_records_the_composed_stream(args, tmp_path, ros_child_env, ros_domain) -> None:
    direct, composed = both(tmp_path, ros_child_env, ros_domain, *args)
    assert {k: direct[k] for k in SIM_FIGURES} == {k: composed[k] for k in SIM_FIGURES}
    if "--fault" in args:
        assert direct["killed"] == {"safety_controller": 6.0} and "safety_controller" in direct["dropped"]


def test_a_kill_in_separate_processes_lands_at_the_step_it_lands_in_memory(tmp_path, ros_child_env, ros_domain) -> None:
    """The clock holds before the fault's step until the runner has killed the process, so the
    processes' stream equals the direct one, not only its first 8 s."""
    args = ("--fault", "kill:laser_scanner@6", "--seed", "3", "--sim-limit", "10")
    runs = {}
    for engine, extra in (("direct", ()), ("processes", ("--domain-id", str(ros_domain)))):
        done, s = run_graph("--engine", engine, "--bag", str(tmp_path / engine), *extra, *args, env=ros_child_env)
        assert done.returncode == 0 and s is not None, (engine, done.stderr[-3000:])
        runs[engine] = s
    assert runs["processes"]["killed"] == {"laser_scanner": 6.0} and runs["processes"]["processes"] > 1
    assert {k: runs["direct"][k] for k in SIM_FIGURES} == {k: runs["processes"][k] for k in SIM_FIGURES}
    assert canonical_stream(tmp_path / "direct") == canonical_stream(tmp_path / "processes")


@pytest.mark.parametrize(("args", "says"), [(("--live",), "--live"), (("--domain-id", "7"), "--domain-id"),
                                            (("--member", "replay"), "--member"),
                                            (("--discovery-timeout", "5"), "--discovery-timeout"),
                                            (("--remap", "robot:scan:=x"), "--remap"),
                                            (("--compose",), "--compose")])
def test_what_means_nothing_in_memory_is_refused(args, says, tmp_path, ros_child_env) -> None:
    done, s = run_graph("--engine", "direct", "--bag", str(tmp_path / "bag"), *args, env=ros_child_env, timeout=60)
    assert done.returncode == 2 and s is None, done.stderr
    assert f"run_graph: error: {says}" in done.stderr and not (tmp_path / "bag").exists()


@pytest.mark.parametrize(("fault", "says"), [("kill:clock@2", "found the clock"), ("kill:nobody@2", "found 'nobody'"),
                                             ("silence:robot@2", "expected a sensor")])
def test_a_fault_that_could_not_act_is_refused_before_anything_is_written(fault, says, tmp_path, ros_child_env) -> None:
    done, s = run_graph("--engine", "direct", "--fault", fault, "--bag", str(tmp_path / "bag"), env=ros_child_env,
                        timeout=60)
    assert done.returncode == 2 and s is None, done.stderr
    assert f"run_graph: error: --fault {fault}: " in done.stderr and says in done.stderr
    assert not (tmp_path / "bag").exists()


def test_a_direct_run_creates_no_ros_context(tmp_path) -> None:
    """In this process: the whole graph runs, and rclpy was never initialised."""
    import rclpy

    from cobot_safety.run.direct import run_direct
    from cobot_safety.run.graph import build
    from cobot_safety.run_graph import _options, parser
    from cobot_safety.sim.spin import StopFlag

    argv = ["--engine", "direct", "--sim-limit", "1", "--bag", str(tmp_path / "bag")]
    plan = _options(parser().parse_args(argv), argv)
    outcome = run_direct(build(plan.graph, tmp_path), plan, StopFlag())
    assert outcome.ok and outcome.processes == 1, outcome.reason
    assert (tmp_path / "bag").is_dir() and (tmp_path / "clock.json").exists()
    assert not rclpy.ok()
