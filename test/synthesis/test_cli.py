"""The command line: results on stdout, progress on stderr, clear errors with a non-zero exit."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import stormpy

REPO = Path(__file__).resolve().parents[2]
BEST = "HC=HCSrmstIdleVis,HCres=HCres2,HRW=HRWmit2,HS=ssmon"


def run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "cobot_safety.synthesis", *args], cwd=REPO, text=True,
                          capture_output=True, timeout=600)


def test_evaluate_one_controller_as_json() -> None:
    done = run("evaluate", "--controller", BEST, "--json")
    assert done.returncode == 0, done.stderr
    data = json.loads(done.stdout)
    assert set(data) >= {"controller", "productivity", "risk", "risk_HC", "risk_HRW", "risk_HS", "nuisance", "disruption",
                         "effort", "p_finish", "mishap_freedom", "hazard_states", "states", "transitions"}
    assert round(data["productivity"], 2) == 51.42 and data["states"] == 1461
    assert "evaluating 1 configuration" in done.stderr


def test_evaluate_all_is_a_list_of_37() -> None:
    done = run("evaluate", "--all", "--json", "--setting", "dtmc", "--const", "T=20")
    assert done.returncode == 0, done.stderr
    data = json.loads(done.stdout)
    assert len(data) == 37 and data[0]["controller"] is None


def test_bad_input_exits_2_with_a_clear_message() -> None:
    for args, message in [
        (("evaluate", "--const", "T=-1"), "--const T: expected a value in [1, 100000], found -1"),
        (("evaluate", "--controller", "HC=x"), "--controller: HC expected one of"),
        (("evaluate", "--model", "nowhere.yaml"), "--model: expected a risk model file"),
    ]:
        done = run(*args)
        assert done.returncode == 2 and done.stdout == "", args
        assert message in done.stderr, done.stderr


def test_export_prism_is_accepted_by_storm(tmp_path: Path) -> None:
    mdp, dtmc = tmp_path / "cell-mdp.pm", tmp_path / "cell-pdtmc.pm"
    assert run("export-prism", "--setting", "mdp", "--controller", BEST, "--out", str(mdp)).returncode == 0
    done = run("export-prism", "--setting", "dtmc", "--out", str(dtmc))
    assert done.returncode == 0, done.stderr
    assert set(json.loads(done.stdout)["open_constants"]) == {"alarmIntensity1", "alarmIntensity2", "dpHCmit", "dpHCres", "dpHRWmit", "dpHSmit"}
    program = stormpy.parse_prism_program(str(mdp))
    prop = stormpy.parse_properties('R{"prod"}max=? [C<=T]', program)[0]
    model = stormpy.build_model(program, [prop])
    assert abs(stormpy.model_checking(model, prop).get_value(model.initial_states[0]) - 51.4182276793) < 1e-6
    program, _ = stormpy.instantiate_constants(stormpy.parse_prism_program(str(dtmc)),
                                               {"alarmIntensity1": 0.5, "alarmIntensity2": 0.5, "dpHCmit": 0, "dpHCres": 0, "dpHRWmit": 1, "dpHSmit": 2})
    prop = stormpy.parse_properties('R{"prod"}=? [C<=T]', program)[0]
    model = stormpy.build_model(program, [prop])
    assert abs(stormpy.model_checking(model, prop).get_value(model.initial_states[0]) - 40.5133585434) < 1e-6


def test_export_of_the_mdp_needs_a_controller(tmp_path: Path) -> None:
    done = run("export-prism", "--setting", "mdp", "--out", str(tmp_path / "x.pm"))
    assert done.returncode == 2 and "--controller" in done.stderr and not (tmp_path / "x.pm").exists()


def test_pareto_then_policy(tmp_path: Path) -> None:
    out = tmp_path / "front"
    done = run("pareto", "--const", "T=20", "--population", "6", "--generations", "2", "--seed", "7", "--out", str(out))
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout)
    # Table 3's well-formedness rules out 28 of 36: hand-guided HC deadlocks, HS=stopped makes HC
    # impossible, HRW=HRWmit3 makes HS inevitable.
    assert summary["front"] > 0 and summary["infeasible"] == 28
    for name in ("pareto.csv", "pareto.json", "pareto.png", "chosen.json"):
        assert (out / name).stat().st_size > 0
    front = json.loads((out / "pareto.json").read_text())
    assert front["search"]["seed"] == 7 and front["chosen"] in front["front"]
    assert all("HCHguidAud" not in c["label"] and "HRW=HRWmit2" in c["label"] and "stopped" not in c["label"]
               for c in front["front"])
    table = tmp_path / "policy.json"
    done = run("policy", "--chosen", str(out / "chosen.json"), "--out", str(table))
    assert done.returncode == 0, done.stderr
    data = json.loads(table.read_text())
    assert data["configuration"] == front["chosen"]["controller"]
    assert data["constants"]["T"] == 20 and "alarmIntensity1" in data["constants"]
    assert set(data["verified"]) == {"mdp", "dtmc"} and data["entries"]


def test_check_reports_and_strict_fails_on_violations() -> None:
    done = run("check", "--controller", "HC=HCHguidAud,HCres=HCres2,HRW=HRWmit2,HS=ssmon")
    assert done.returncode == 0, done.stderr
    assert "FAIL  no deadlock before the end of the cycle" in done.stdout
    strict = run("check", "--controller", "HC=HCHguidAud,HCres=HCres2,HRW=HRWmit2,HS=ssmon", "--strict", "--json")
    assert strict.returncode == 1 and json.loads(strict.stdout)[0]["passed"] is False
