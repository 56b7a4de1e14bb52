"""Table 4 (``scale``): the writers on hand-made rows, the command's bad input, and increment 01 end to end."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import pytest

from cobot_safety.synthesis.__main__ import main
from cobot_safety.synthesis.storm.mdp import ModelFigures, Spread
from cobot_safety.synthesis.study import scale, scale_report

REFERENCE = Path(__file__).resolve().parents[2].parent / "shared" / "reference" / "hrc-increments"
needs_reference = pytest.mark.skipif(not (REFERENCE / "generated" / "01-mdp.pm").is_file(),
                                     reason=f"the Table 4 reference models are not at {REFERENCE} (development workspace only)")


def query(name: str, xi: int, freedom: Spread | None, seconds: float) -> scale.QueryResult:
    return scale.QueryResult(name, ((1.0, 0.5), (2.0, 0.25)), (1.0, 0.5), (1.0, 0.5), freedom, xi, 40, 50, seconds)


def rows() -> list[scale.Row]:
    one = scale.Row(1, scale.Description(("HC",), 5, 0, 3), 0.002, 0.5, 0.1,
                    ModelFigures(338, 1084, 14, Spread(0.9, 0.9, 0.9), 0.0, 1.0),
                    (query("a", 3, Spread(1.0, 1.0, 1.0), 1.0), query("b", 2, Spread(0.0, 0.875, 1.0), 2.0),
                     query("c", 0, None, 3.0)))
    two = scale.Row(2, scale.Description(("HC", "HS"), 9, None, None), 0.001, 1.0, 0.2,
                    ModelFigures(1034, 3781, 256, Spread(0.92625, 0.9636, 0.975), 0.0, 0.975),
                    (query("a", 24, Spread(0.975, 0.99375, 1.0), 0.5),))
    return [one, two]


def test_probabilities_are_written_as_in_the_paper() -> None:
    assert [scale_report.probability(x) for x in (0.9, 0.92625, 1.0, 0.0, 0.9754, 0.95)] == [".9", ".93", "1", "0", ".98", ".95"]
    assert [scale_report.probability(x) for x in (0.9964, 0.99999, 0.003, 1e-6)] == [".996", ">.999", ".003", "<.001"]
    assert scale_report.spread(Spread(0.0, 0.875, 1.0)) == "[0, .88, 1]" and scale_report.spread(None) == "–"


def test_factor_column_names_what_each_row_adds() -> None:
    assert scale_report.factor_labels(rows()) == ["HC", "+HS"]


def test_csv_has_one_row_per_increment_with_every_figure() -> None:
    table = list(csv.DictReader(io.StringIO(scale_report.csv_text(rows()))))
    assert [r["increment"] for r in table] == ["01", "02"]
    first, second = table
    assert (first["F"], first["mr"], first["c"], first["R_F"]) == ("HC", "5", "0", "3")
    assert (second["F"], second["mr"], second["c"], second["R_F"]) == ("+HS", "9", "", "")
    assert (first["states"], first["transitions"], first["xi"]) == ("338", "1084", "14")
    assert float(first["generation_ms"]) == pytest.approx(2.0) and float(first["mf_mean"]) == 0.9
    assert (first["b_xi"], float(first["b_mf_mean"]), first["c_mf_min"], first["c_xi"]) == ("2", 0.875, "", "0")
    assert first["a_pareto"] == "1.0:0.5;2.0:0.25"
    assert float(first["total_s"]) == pytest.approx(0.002 + 0.5 + 0.1 + 6.0)
    assert second["b_xi"] == "" and second["c_s"] == ""  # queries not run: empty cells


def test_markdown_has_table_4s_columns() -> None:
    text = scale_report.markdown_text(rows(), "hand-made")
    lines = text.splitlines()
    assert "mr/c" in lines[0] and "(a) max-ASC" in lines[0] and "(c) opt-ASC" in lines[0]
    assert lines[2].startswith("| 01 | HC | 5/0 | 3 | 2.0 | 0.50 | [.9, .9, .9] | 14 | 338/1,084 | [1, 1, 1] | 3 | 1.00 |")
    assert lines[2].endswith("| – | 0 | 3.00 |")
    assert lines[3].startswith("| 02 | +HS | 9/– | – |") and lines[3].endswith("| – | – | – |")
    assert "Source: hand-made" in text


def test_write_leaves_three_files_and_no_temporaries(tmp_path: Path) -> None:
    out = tmp_path / "new" / "table"
    paths = scale_report.write(rows(), out, "hand-made")
    assert sorted(p.name for p in out.iterdir()) == sorted(scale_report.FILES)
    assert paths["table4.png"].read_bytes().startswith(b"\x89PNG")


def test_write_fails_before_writing_anything(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    def broken(_rows: object) -> bytes:
        raise RuntimeError("no plot")

    monkeypatch.setattr(scale_report, "png_bytes", broken)
    with pytest.raises(RuntimeError):
        scale_report.write(rows(), tmp_path / "out", "hand-made")
    assert not (tmp_path / "out").exists()


def test_reference_text_tells_factors_and_options_only() -> None:
    text = "formula CE_HC = x;\nformula CE_HS = y;\n// HC-mode: a\n// HC-mode: b\n// HC-mode: a\n// HS-mode: c\n"
    assert scale.describe_reference_text(text) == scale.Description(("HC", "HS"), 3, None, None)


def test_the_project_description_is_the_increments_own() -> None:
    from cobot_safety.synthesis.study import increments

    d = increments.describe(7)
    assert scale.describe_increment(7) == scale.Description(d.factors, d.mitigations + d.resumptions,
                                                            d.constraints, d.risk_states)
    assert scale.describe_increment(1) == scale.Description(("HC",), 5, 0, 1)


def cli(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    code = main(["scale", *args])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


@pytest.mark.parametrize("args, message", [
    (("--source", "yap"), "--source: expected one of project, reference, found 'yap'"),
    (("--source", "reference", "--reference", "{tmp}/nowhere"), "--source reference: expected the reference models in"),
    (("--source", "reference", "--reference", str(REFERENCE), "--out", "{tmp}/file/sub"), "expected a folder to write to"),
    (("--source", "reference", "--reference", str(REFERENCE), "--increments", "1,x"), "--increments: expected numbers"),
    (("--source", "reference", "--reference", str(REFERENCE), "--increments", "8"), "--increments: expected numbers among"),
])
def test_bad_input_is_one_line_exit_2_and_writes_nothing(capsys: pytest.CaptureFixture[str], tmp_path: Path,
                                                         args: tuple[str, ...], message: str) -> None:
    if str(REFERENCE) in args and not REFERENCE.is_dir():
        pytest.skip(f"the Table 4 reference models are not at {REFERENCE}")
    (tmp_path / "file").write_text("a file, not a folder")
    argv = [a.replace("{tmp}", str(tmp_path)) for a in args]
    if "--out" not in argv:
        argv += ["--out", str(tmp_path / "out")]
    code, out, err = cli(capsys, *argv)
    assert (code, out) == (2, "")
    assert err.count("\n") == 1 and err.startswith("error: ") and message in err, err
    assert not (tmp_path / "out").exists()


def check_row_01(row: dict) -> None:
    figures = row["figures"]
    assert row["number"] == 1 and list(row["description"]["factors"]) == ["HC"]
    assert figures["states"] > 0 and 0 < figures["unsafe_region"] <= figures["states"]
    assert [q["query"] for q in row["queries"]] == ["a", "b", "c"]
    for q in row["queries"]:
        assert q["pareto"] and q["states"] <= figures["states"] and q["seconds"] >= 0
        assert q["achieved"][1] == pytest.approx(q["point"][1], rel=1e-3)  # the policy reaches its end of the curve


@needs_reference
def test_reference_increment_01_end_to_end(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code, out, err = cli(capsys, "--source", "reference", "--reference", str(REFERENCE), "--increments", "1",
                         "--out", str(tmp_path), "--json")
    assert code == 0, err
    data = json.loads(out)
    (row,) = data["rows"]
    check_row_01(row)
    f = row["figures"]
    assert (f["states"], f["transitions"], f["unsafe_region"]) == (338, 1084, 14)  # as PRISM 4.8.1 builds the file
    assert f["mishap_freedom"]["mean"] == pytest.approx(0.9) and row["description"]["options"] == 5
    for q in row["queries"]:
        assert q["unsafe_region"] == 3 and q["mishap_freedom"] == {"min": 1.0, "mean": 1.0, "max": 1.0}
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(scale_report.FILES)
    assert "01: 338 states" in err


def test_project_increment_01_end_to_end() -> None:
    (row,) = scale.table(scale.project_source(), [1])
    check_row_01(scale.row_json(row))


def test_out_must_be_or_become_a_folder(tmp_path: Path) -> None:
    (tmp_path / "file").write_text("")
    scale_report.check_out(tmp_path / "a" / "b")  # made when the table is written
    with pytest.raises(ValueError, match="expected a folder to write to, found a file"):
        scale_report.check_out(tmp_path / "file" / "sub")
    assert not (tmp_path / "a").exists()


@needs_reference
def test_project_and_reference_agree_on_increment_01() -> None:
    (project,) = scale.table(scale.project_source(), [1])
    (reference,) = scale.table(scale.reference_source(REFERENCE), [1])
    assert project.figures == reference.figures  # size, |Xi|, mishap freedom, finishing: exactly
    assert project.description.factors == reference.description.factors
    assert project.description.options == reference.description.options
    for p, r in zip(project.queries, reference.queries, strict=True):
        assert len(p.pareto) == len(r.pareto)
        assert p.achieved == pytest.approx(r.achieved, rel=1e-6)
