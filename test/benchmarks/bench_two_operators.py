"""Acceptance of the two-operator cell (issue 19): its Storm figures beside the one-operator model's,
the misuse case MU and the use case U under its controller, and the price of its weaker assumptions.

    .venv/bin/python test/benchmarks/bench_two_operators.py [--tests 100] [--jobs 2] [--regenerate]

Prints, for the case study's model and the two-operator model (the shipped tables' configurations):
the MDP's states and transitions and the wall times of building and evaluating it and of the
Table 3 check; the chosen two-operator controller's Table 3 report; its mishap freedom
(min/mean/max, both settings).  Then runs, into a temporary folder (or --out):

* the MU campaign under the shipped controller (before) and under the two-operator controller
  (direct engine), with the coverage of the MU situations against the two-operator model's
  reachable set, per situation group;
* `campaign compare` on U between the shipped and the two-operator controller: every test's
  verdict, the cycle time and the time in each safety mode side by side.

With --regenerate it also times `pareto` and `policy` on the two-operator model (about ten
minutes here; `make controller`'s smaller search) and checks the result is the shipped table.  It is a benchmark, not a test: the machine
is shared, compare ratios of one run.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
ONE = REPO / "config" / "workcell" / "risk-model.yaml"
TWO = REPO / "config" / "workcell" / "two-operators" / "risk-model.yaml"
TABLES = {ONE: REPO / "config" / "controllers" / "default.json", TWO: REPO / "config" / "controllers" / "two-operators.json"}


def synthesis(*args: str) -> tuple[float, str]:
    started = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "cobot_safety.synthesis", *args], cwd=REPO, capture_output=True,
                          text=True, timeout=7200)
    if done.returncode not in (0, 1):
        raise SystemExit(done.stderr[-3000:])
    return time.perf_counter() - started, done.stdout


def model_figures(model: Path) -> None:
    from cobot_safety.model.cell import load_cell
    from cobot_safety.synthesis.generation.design_space import parse_controller
    from cobot_safety.synthesis.generation.generator import Generator
    from cobot_safety.synthesis.storm.engine import build
    from cobot_safety.synthesis.storm.evaluate import Evaluator

    table = json.loads(TABLES[model].read_text())
    spec = ",".join(f"{k}={v}" for k, v in table["configuration"].items())
    cell = load_cell(model)
    config = parse_controller(cell, spec)
    started = time.perf_counter()
    built = build(Generator(cell).generate("mdp", table["constants"], configuration=config))
    t_build = time.perf_counter() - started
    started = time.perf_counter()
    mdp = Evaluator(cell, "mdp", table["constants"]).evaluate([config])[0]
    t_mdp = time.perf_counter() - started
    started = time.perf_counter()
    dtmc = Evaluator(cell, "dtmc", table["constants"]).evaluate([config])[0]
    t_dtmc = time.perf_counter() - started
    t_check, _ = synthesis("check", "--model", str(model), "--controller", spec, "--json")
    print(f"{cell.risk.name}: {spec}; MDP {built.nr_states} states, {built.model.nr_transitions} transitions, "
          f"{built.model.nr_choices} choices; build {t_build:.1f} s, evaluate mdp {t_mdp:.1f} s, dtmc {t_dtmc:.1f} s, "
          f"Table 3 check {t_check:.1f} s")
    for setting, f in (("mdp", mdp), ("dtmc", dtmc)):
        mf = f.to_json()["mishap_freedom"]
        print(f"  {setting}: mishap freedom min {mf['min']:.4f} mean {mf['mean']:.4f} max {mf['max']:.4f}; "
              f"productivity {f.productivity:.2f}, risk {f.risk:.2f}, nuisance {f.nuisance:.2f}, p_finish {f.p_finish:.4f}")


def table3(model: Path) -> None:
    table = json.loads(TABLES[model].read_text())
    spec = ",".join(f"{k}={v}" for k, v in table["configuration"].items())
    _, text = synthesis("check", "--model", str(model), "--controller", spec)
    print(text)


def campaign(*args: str) -> dict:
    done = subprocess.run([sys.executable, "-m", "cobot_safety.campaign", *args, "--json"], cwd=REPO,
                          capture_output=True, text=True, timeout=4 * 3600)
    if done.returncode == 2 or not done.stdout.strip():
        raise SystemExit(done.stderr[-3000:])
    return json.loads(done.stdout.splitlines()[-1])


def coverage_by_group(out: Path, use_case: str, table: Path) -> None:
    """The campaign's coverage per situation group, against the table's own model (as its report has it)."""
    from cobot_safety.campaign.coverage import all_combos, measure, names
    from cobot_safety.campaign.reachable import reachable_sets
    from cobot_safety.campaign.runner import combo_key
    from cobot_safety.campaign.spec import campaign_path, load_campaign
    from cobot_safety.config.folder import ConfigFolder
    from cobot_safety.controller.provenance import recorded_cell

    folder = ConfigFolder.installed()
    cell = recorded_cell(folder, json.loads(table.read_text()))
    spec = load_campaign(campaign_path(use_case, folder.campaigns), cell)
    combos = all_combos(spec, cell)
    results = [json.loads(p.read_text()) for p in sorted((out / "tests").glob("*/result.json"))]
    shown = {r["test"]: {c: {tuple(v) for v in r["shown"].get(combo_key(c), [])} for c in combos} for r in results}
    coverage = measure(spec, cell, reachable_sets(cell, table, combos), shown)
    print(f"coverage against the {cell.risk.name} model's reachable set:")
    for group, covers in [*coverage.situations, ("factor phases", coverage.phases)]:
        covered, total = coverage.totals(covers)
        print(f"  {group}: {covered}/{total}")
        for c in covers:
            shown_names = sorted("=".join(p) for v in c.covered for p in [names(cell, c.combo, v)])
            missing = sorted("=".join(names(cell, c.combo, v)) for v in c.missing)
            print(f"    {'/'.join(c.combo)}: {len(c.covered)}/{len(c.reachable)}"
                  + (f"; shown {', '.join(shown_names)}" if len(c.combo) == 2 and group == "two people at once" else "")
                  + (f"; missing {', '.join(missing)}" if missing else ""))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tests", type=int, default=100)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", type=Path, default=None, help="keep the campaigns here (default: a temporary folder)")
    parser.add_argument("--regenerate", action="store_true", help="time pareto and policy on the two-operator model too")
    args = parser.parse_args()
    for model in (ONE, TWO):
        model_figures(model)
    print("\nthe two-operator controller's Table 3 report (MDP setting):")
    table3(TWO)
    with tempfile.TemporaryDirectory(prefix="bench-two-") as tmp:
        root = args.out or Path(tmp)
        if args.regenerate:
            front = root / "pareto"
            t_pareto, _ = synthesis("pareto", "--model", str(TWO), "--population", "12", "--generations", "6",
                                    "--out", str(front))  # as make controller has it
            t_policy, _ = synthesis("policy", "--model", str(TWO), "--chosen", str(front / "chosen.json"),
                                    "--out", str(root / "t.json"))
            same = json.loads((root / "t.json").read_text()) == json.loads(TABLES[TWO].read_text())
            print(f"regeneration: pareto {t_pareto:.0f} s, policy {t_policy:.0f} s; the shipped table "
                  f"{'is' if same else 'is NOT'} what they give")
        common = ["--tests", str(args.tests), "--seed", str(args.seed), "--jobs", str(args.jobs), "--engine", "direct"]
        started = time.perf_counter()
        before = campaign("--use-case", "MU", "--out", str(root / "MU-default"), *common)
        failing: dict[str, int] = {}
        for f in before["failed"]:
            failing[f["property"]] = failing.get(f["property"], 0) + 1
        print(f"\nMU, {args.tests} tests, the shipped one-operator controller (before): {before['passed']} passed; "
              f"failed properties {dict(sorted(failing.items()))}; {time.perf_counter() - started:.0f} s")
        started = time.perf_counter()
        mu = campaign("--use-case", "MU", "--controller", str(TABLES[TWO]), "--out", str(root / "MU"), *common)
        print(f"\nMU, {args.tests} tests, two-operator controller: {mu['passed']} passed, failed {mu['failed_tests']}; "
              f"situations {mu['coverage']['situations']}, phases {mu['coverage']['phases']}; "
              f"{time.perf_counter() - started:.0f} s")
        accidents = sum(len((json.loads(p.read_text()).get("summary") or {}).get("accidents") or [])
                        for p in (root / "MU" / "tests").glob("*/result.json"))
        print(f"  accidents: {accidents}")
        coverage_by_group(root / "MU", "MU", TABLES[TWO])
        started = time.perf_counter()
        compared = campaign("compare", "--use-case", "U", "--controllers", f"default,{TABLES[TWO]}",
                            "--out", str(root / "compare-U"), *common)
        print(f"\ncompare on U, {args.tests} tests: {time.perf_counter() - started:.0f} s; checks {compared['checks']}")
        controllers = compared["controllers"]
        modes = sorted({m for c in controllers.values() for m in c["safety_modes"]})
        print(f"  {'':28s}" + "".join(f"{name:>16s}" for name in controllers))
        rows = [("tests passed", lambda c: f"{c['passed']}/{c['tests']}"),
                ("accidents", lambda c: str(c["accidents"])),
                ("cycles completed", lambda c: str(c["cycles_completed"])),
                ("mean cycle time [s]", lambda c: f"{c['cycle_time']:.2f}"),
                *[(f"mean time in {m} [s]", lambda c, m=m: f"{c['safety_modes'].get(m, 0.0):.2f}") for m in modes],
                ("model: productivity", lambda c: f"{c['model']['productivity']:.2f}"),
                ("model: risk", lambda c: f"{c['model']['risk']:.2f}"),
                ("model: states", lambda c: str(c["model"]["states"]))]
        for label, cell in rows:
            print(f"  {label:28s}" + "".join(f"{cell(c):>16s}" for c in controllers.values()))


if __name__ == "__main__":
    main()
