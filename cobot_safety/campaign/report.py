"""The campaign's report: one HTML file, styles inline, opened offline.

Failed tests come first, with the property, the time and where everybody was;
then the twin's events by class (accidents, incidents, passive contacts: each
counted, and as a rate per 1,000 tests with its 95 % interval, and each
listed); then the coverage matrices with the combinations no test showed; then every
test with its timeline and snapshots.

A campaign of up to EMBED_ALL_UP_TO tests embeds every picture: the report is
one self-contained file.  A larger one embeds the failed tests' pictures and
links the passing tests' timelines, which stay in the campaign's folder
(``tests/NNN/timeline.png``, loaded as the page is scrolled): embedded, 1,000
timelines made a 20 MB page.
"""

from __future__ import annotations

import base64
from collections.abc import Sequence
from html import escape
from pathlib import Path
from typing import Any

from cobot_safety.campaign.coverage import Cover, Coverage, names
from cobot_safety.campaign.rates import FIGURE, event_rates
from cobot_safety.campaign.store import TIMELINE, folder_of
from cobot_safety.campaign.timeline import png, timeline_label
from cobot_safety.files import write_atomic
from cobot_safety.model.cell import Cell

EMBED_ALL_UP_TO = 100  # tests; beyond, only the failed tests' pictures are embedded

STYLE = """
body{font-family:sans-serif;margin:1.5em;max-width:1100px;color:#222}
table{border-collapse:collapse;margin:.4em 0 1em}td,th{border:1px solid #bbb;padding:2px 6px;font-size:13px}
th{background:#eee}.ok{background:#cfc}.miss{background:#f99}.na{background:#eee;color:#999}.odd{background:#fc6}
.failed{color:#b00;font-weight:bold}.passed{color:#070}.error{color:#a50;font-weight:bold}
code{font-size:12px;background:#f4f4f4;padding:1px 3px}img{max-width:100%}
.test{border-top:1px solid #ccc;padding:.4em 0}.snap{max-width:320px;margin:2px}
"""


def _cell_class(cover: Cover, values: tuple[int, ...]) -> tuple[str, str]:
    tests = cover.hits.get(values, [])
    if values in cover.reachable:
        return ("ok", f"{len(tests)}") if tests else ("miss", "missed")
    return ("odd", f"{len(tests)}, not in the model") if tests else ("na", "—")


def _matrix(cover: Cover, cell: Cell) -> str:
    domain = cell.variable_values()
    seen = cover.reachable | set(cover.hits)
    if len(cover.combo) == 1:
        (var,) = cover.combo
        values = sorted({v[0] for v in seen})
        head = "".join(f"<th>{escape(names(cell, cover.combo, (x,))[0])}</th>" for x in values)
        row = "".join('<td class="{0}">{1}</td>'.format(*_cell_class(cover, (x,))) for x in values)
        return f"<table><tr><th>{escape(var)}</th>{head}</tr><tr><td>tests</td>{row}</tr></table>"
    a, b = cover.combo
    rows = sorted({v[0] for v in seen})
    cols = sorted({v[1] for v in seen})
    label = {a: domain.get(a), b: domain.get(b)}

    def name(var: str, x: int) -> str:
        return escape(label[var][x] if label[var] else str(x))

    out = [f"<table><tr><th>{escape(a)} \\ {escape(b)}</th>" + "".join(f"<th>{name(b, c)}</th>" for c in cols) + "</tr>"]
    for r in rows:
        cells = "".join('<td class="{0}">{1}</td>'.format(*_cell_class(cover, (r, c))) for c in cols)
        out.append(f"<tr><th>{name(a, r)}</th>{cells}</tr>")
    return "".join(out) + "</table>"


def _missing_list(cover: Cover, cell: Cell) -> str:
    if not cover.missing:
        return ""
    items = ", ".join("(" + ", ".join(names(cell, cover.combo, v)) + ")" for v in sorted(cover.missing))
    return f"<p class='failed'>Not shown by any test: {escape(items)}</p>"


def _coverage(coverage: Coverage, cell: Cell, reachable_from: str) -> str:
    covered, total = coverage.situation_totals()
    p_covered, p_total = coverage.phase_totals()
    out = [f"<h2>Coverage</h2><p>Situations: <b>{covered} of {total}</b> reachable combinations shown; phases: "
           f"<b>{p_covered} of {p_total}</b>. Reachable: the model of {escape(reachable_from)}, as Storm builds it, "
           "up to a mishap or the end of the cycle. A cell gives the number of tests that showed the combination; "
           "<span class='miss'>missed</span> is reachable and never shown; — is not reachable.</p>"]
    for group, covers in coverage.situations:
        out.append(f"<h3>{escape(group)}</h3>")
        for cover in covers:
            out.append(f"<h4>{escape(', '.join(cover.combo))}</h4>{_matrix(cover, cell)}{_missing_list(cover, cell)}")
    out.append("<h3>Phases of every factor (the mishap phase is a failure, not a situation)</h3>")
    for cover in coverage.phases:
        out.append(f"{_matrix(cover, cell)}{_missing_list(cover, cell)}")
    return "".join(out)


def _failures(results: Sequence[dict[str, Any]]) -> str:
    bad = [r for r in results if r["status"] != "passed"]
    if not bad:
        return "<h2>Failed tests</h2><p class='passed'>None: every test passed every property.</p>"
    rows = []
    for r in bad:
        if r["status"] == "error":
            rows.append(f"<tr><td>{r['test']}</td><td class='error'>error</td><td colspan=3><pre>{escape(r['error'] or '')}"
                        f"</pre></td><td><code>{escape(r['rerun'])}</code></td></tr>")
            continue
        for f in r["failures"]:
            time = "" if f["time"] is None else f"{f['time']:.2f} s"
            factor = f" [{escape(f['factor'])}]" if f.get("factor") else ""
            rows.append(f"<tr><td><a href='#test{r['test']}'>{r['test']}</a></td><td class='failed'>{escape(f['verdict'])}</td>"
                        f"<td>{escape(f['property'])}{factor}</td><td>{time}</td><td>{escape(f['situation'])}</td>"
                        f"<td><code>{escape(r['rerun'])}</code></td></tr>")
    return ("<h2>Failed tests</h2><table><tr><th>test</th><th>verdict</th><th>property</th><th>first violation</th>"
            "<th>who was where, what the machines did</th><th>run it again</th></tr>" + "".join(rows) + "</table>")


def _events(results: Sequence[dict[str, Any]]) -> str:
    """The three classes of the twin's events: how often, and each one where it happened."""
    rates = event_rates(results)
    rows = "".join(f"<tr><th>{escape(FIGURE[which].replace('_', ' '))}</th><td>{escape(rate.text())}</td></tr>"
                   for which, rate in rates.items())
    listed = [(r["test"], which, e) for r in results for which, key in FIGURE.items()
              for e in (r.get("summary") or {}).get(key) or []]
    items = "".join(f"<tr><td><a href='#test{test}'>{test}</a></td><td>{escape(which.value)}</td><td>{e['time']:.2f} s</td>"
                    f"<td>{escape(e.get('description', ''))}</td></tr>" for test, which, e in listed)
    table = ("<table><tr><th>test</th><th>class</th><th>time</th><th>what the twin reported</th></tr>"
             f"{items}</table>" if listed else "<p>No test had one.</p>")
    return ("<h2>Accidents, incidents and passive contacts</h2><p>An accident is RC or WS; an incident is RT, an active "
            "touch within the mode's limits; a passive contact is a person touching a robot standing still in a stop "
            f"mode. Rates are per 1,000 tests, with the Wilson 95 % interval.</p><table>{rows}</table>{table}")


def _timeline_png(r: dict[str, Any], cell: Cell, folder: Path) -> bytes:
    """The test's timeline as its worker drew it; drawn here, and kept in the test's folder, when the
    worker's file is not to be had (a worker on another machine without a shared folder)."""
    try:
        return (folder / TIMELINE).read_bytes()
    except OSError:
        data = png(r["timeline"], cell, timeline_label(r["test"]))
        if folder.is_dir():
            write_atomic(folder / TIMELINE, data)
        return data


def _embedded(data: bytes) -> str:
    return "data:image/png;base64," + base64.b64encode(data).decode("ascii")


def test_section(r: dict[str, Any], cell: Cell, folder: Path, report_dir: Path, embed: bool) -> str:
    """One test's part of the report; its pictures embedded, or (``embed`` False) linked to their files,
    relative to the report's folder."""
    waits = ", ".join(f"{k} {v:g} s" for k, v in r["waits"].items())
    s = r.get("summary") or {}
    cycle = f"cycle at {s['cycle_time']:.1f} s" if s.get("cycle_time") else "cycle not completed"
    events = ", ".join(f"{len(s.get(key) or [])} {key.replace('_', ' ')}" for key in FIGURE.values())
    head = (f"<div class='test' id='test{r['test']}'><b>Test {r['test']}</b> <span class='{r['status']}'>{r['status']}</span>"
            f" — {escape(r.get('scenario', ''))}, seed {r['seed']}; waits {escape(waits)}; {cycle}; {events}; "
            f"<code>{escape(r['command'])}</code>")
    body = ""
    if r.get("timeline"):
        picture = folder / TIMELINE
        data = None if not embed and picture.is_file() else _timeline_png(r, cell, folder)  # a linked file is not read
        if data is not None and (embed or not picture.is_file()):
            src = _embedded(data)
        else:
            src = escape(picture.relative_to(report_dir).as_posix())
        body += f"<br><img loading='lazy' alt='timeline of {timeline_label(r['test'])}' src='{src}'>"
    for name in r.get("snapshots", []):
        picture = folder / "snapshots" / name
        src = _embedded(picture.read_bytes()) if embed else escape(picture.relative_to(report_dir).as_posix())
        body += f"<img class='snap' loading='lazy' alt='{escape(name)}' title='{escape(name)}' src='{src}'>"
    return head + body + "</div>"


def write_report(path: Path, title: str, parameters: dict[str, str], results: Sequence[dict[str, Any]],
                 coverage: Coverage, cell: Cell, reachable_from: str, extra: str = "") -> None:
    results = sorted(results, key=lambda r: (r["status"] == "passed", r["test"]))
    passed = sum(r["status"] == "passed" for r in results)
    params = "".join(f"<tr><th>{escape(k)}</th><td>{escape(v)}</td></tr>" for k, v in parameters.items())
    embed_all = len(results) <= EMBED_ALL_UP_TO
    tests = "".join(test_section(r, cell, folder_of(path.parent, r["test"]), path.parent,
                                 embed=embed_all or r["status"] != "passed") for r in results)
    html = (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{escape(title)}</title><style>{STYLE}</style>"
            f"</head><body><h1>{escape(title)}</h1><p>{len(results)} tests: <span class='passed'>{passed} passed</span>, "
            f"<span class='failed'>{len(results) - passed} failed</span>.</p><table>{params}</table>{extra}"
            f"{_failures(results)}{_events(results)}{_coverage(coverage, cell, reachable_from)}<h2>Tests</h2>{tests}</body></html>")
    write_atomic(path, html)
