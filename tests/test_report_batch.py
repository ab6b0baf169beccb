"""railforce report on a batch folder (a sweep) and on a search folder (railforce critical).

One tiny sweep is run once per module: the paper's case over 60 m at 30 m/s, the sinusoid from
5 m faded in over 10 m, at three amplitudes (2 mm passes every criterion, 12 mm violates
some) and one point whose run is made to fail (a failed case: undetermined, never safe). A
search for the critical amplitude of criterion (23) with formula (19) runs on the same base
case (4 evaluations). The PDFs are rendered in English (through the command line) and in
Ukrainian and read back with pypdf.
"""

from __future__ import annotations

import base64
import csv
import hashlib
import json
import re
import shutil
from datetime import date
from pathlib import Path
from types import SimpleNamespace

import pytest
import yaml
from conftest import SAMPLES, lateral_sinusoid, paper_case
from pypdf import PdfReader
from typer.testing import CliRunner

from railforce.batch import InProcessExecutor, find_critical, run_batch
from railforce.case.sweep import load_sweep
from railforce.cli import app
from railforce.report import render_report
from railforce.report.batch import (
    build_context,
    build_search_context,
    number,
    quantity,
    written,
)
from railforce.report.data import ReportError, folder_kind
from railforce.report.i18n import Lang
from railforce.report.render import render_html

runner = CliRunner()
CYRILLIC = re.compile(r"[А-Яа-яІіЇїЄєҐґ]")
INJECTION = '<img src="file:///etc/passwd">'
AMPLITUDES = ["2 mm", "6 mm", "12 mm"]
DAY = date(2026, 1, 15)


def _text(pdf: Path) -> str:
    return "\n".join(page.extract_text() for page in PdfReader(pdf).pages)


def _flat(text: str) -> str:
    """Whitespace (line breaks, no-break spaces) as single spaces."""
    return re.sub(r"\s+", " ", text)


def _signed(folder: Path) -> None:
    """The manifest of a folder edited by a test rewritten over the same files, as railforce
    would have written it: the report then reads the edit instead of refusing the folder."""
    from railforce.outputs import write_manifest

    if (folder / "manifest.json").is_file():
        old = json.loads((folder / "manifest.json").read_text())
        write_manifest(folder, list(old["files"]), kind=old.get("kind"))


FAILURE = "the integration diverged (made to fail by the test)"


def _failing_for(mp, bad_distance: float):
    """simulate_batch raising for every batch that holds a case of ``bad_distance`` [m]."""
    from railforce import simulation

    real = simulation.simulate_batch

    def flaky(cases, progress=None):
        if any(c.distance == bad_distance for c in cases):
            raise FloatingPointError(FAILURE)
        return real(cases, progress=progress)

    mp.setattr(simulation, "simulate_batch", flaky)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("report-batch")
    base = paper_case(distance="60 m", track_irregularities=[
        lateral_sinusoid(amplitude="6 mm", start="5 m", fade_in="10 m")])
    base["output"] = {"histories": False}
    (tmp / "base.yaml").write_text(yaml.safe_dump(base))
    sweep = {
        "title": "Amplitude sweep for the report test",
        "description": "Three amplitudes and one run that is too short.",
        "base": "base.yaml",
        "points": [{"amplitude": a} for a in AMPLITUDES]
        + [{"amplitude": "6 mm", "distance": "61 m"}],
        "plots": {"x": "amplitude", "reference": [
            {"quantity": "frame_force", "wheelset": 1, "at": "12 mm", "value": "7.36 kN",
             "source": "paper §8, conclusion 1"}]},
    }
    (tmp / "sweep.yaml").write_text(yaml.safe_dump(sweep, sort_keys=False))
    folder = tmp / "batch"
    with pytest.MonkeyPatch.context() as mp:  # the 61 m run fails as a diverging one would
        _failing_for(mp, 61.0)
        batch = run_batch(load_sweep(tmp / "sweep.yaml"), folder, executor=InProcessExecutor())
    assert batch.computed == [0, 1, 2] and batch.failed == [3]
    en, uk = tmp / "batch-en.pdf", tmp / "batch-uk.pdf"
    res = runner.invoke(app, ["report", str(folder), "--out", str(en)])
    assert res.exit_code == 0, res.output
    info = render_report(folder, uk, lang="uk")
    with open(folder / "results.csv", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))

    search = tmp / "search"
    found = find_critical(tmp / "base.yaml", "amplitude", "2 mm", "12 mm",
                          criterion="derailment_yq_eq19", tolerance="2.5 mm", scan=3,
                          per_iteration=1, out_dir=search, executor=InProcessExecutor())
    s_en, s_uk = tmp / "search-en.pdf", tmp / "search-uk.pdf"
    s_info = render_report(search, s_en, lang="en")
    render_report(search, s_uk, lang="uk")
    return SimpleNamespace(
        tmp=tmp, folder=folder, en=en, uk=uk, info=info, rows=rows,
        manifest=json.loads((folder / "batch.json").read_text()),
        text={"en": _text(en), "uk": _text(uk)},
        search=search, found=found, s_info=s_info,
        s_text={"en": _text(s_en), "uk": _text(s_uk)})


# -- the batch report ----------------------------------------------------------------------

def test_folder_kinds(run, tmp_path):
    assert folder_kind(run.folder) == "batch"
    assert folder_kind(run.search) == "search"
    case = run.folder / run.manifest["cases"][0]["folder"]
    assert folder_kind(case) == "simulate"  # each case folder is a simulate folder
    with pytest.raises(ReportError, match="railforce batch"):
        folder_kind(tmp_path)
    (tmp_path / "batch.json").write_text(json.dumps({"kind": "something else"}))
    with pytest.raises(ReportError):
        folder_kind(tmp_path)


def test_batch_pdfs_are_written_and_load_nothing_from_outside(run):
    assert run.info.kind == "batch" and run.info.refused == [] and run.info.warnings == []
    for pdf in (run.en, run.uk):
        assert pdf.read_bytes()[:5] == b"%PDF-"
        assert len(PdfReader(pdf).pages) >= 5


@pytest.mark.parametrize("lang", ["en", "uk"])
def test_title_answer_and_swept_values_are_in_the_text(run, lang):
    L = Lang(lang)
    text = _flat(run.text[lang])
    flat = re.sub(r"\s+", "", run.text[lang])
    assert run.manifest["title"] in text
    assert L.t("doc_title_batch") in text
    sha = hashlib.sha256((run.folder / "batch.json").read_bytes()).hexdigest()
    assert sha in flat and run.manifest["sweep"]["sha256"] in flat
    # the answer: one case violates a criterion, two pass, the failed one is undetermined
    done = [r for r in run.rows if r["status"] == "done"]
    bad = [r for r in done if any(r[k] == "false" for k in r if k.endswith(".passed"))]
    counts = L.t("b_answer_counts", n=4, s=len(done) - len(bad), v=len(bad), u=1,
                 failed=L.t("b_answer_failed", f=1), pending="")
    assert (len(done), len(bad)) == (3, 1) and _flat(counts) in text
    assert L.t("passed") in text and L.t("failed") in text
    for a in AMPLITUDES:  # the swept values, in the report's notation
        assert _flat(written(a, L)) in text, a
    # the criteria that fail at 12 mm and pass at 6 mm say so along the amplitude
    by_amp = {r["amplitude"]: r for r in run.rows if r["status"] == "done"}
    kinds = [c[:-len(".passed")] for c in run.rows[0] if c.endswith(".passed")]
    first = [k for k in kinds if by_amp["12 mm"][f"{k}.passed"] == "false"
             and by_amp["6 mm"][f"{k}.passed"] == "true"]
    assert first
    sentence = L.t("b_kind_first", x=L.t("p_every_irr", field=L.t("f_amplitude")),
                   fail=written("12 mm", L),
                   passing=written("6 mm", L))
    assert _flat(sentence) in text


@pytest.mark.parametrize("lang", ["en", "uk"])
def test_maxima_from_results_csv_are_in_the_text(run, lang):
    L = Lang(lang)
    text = run.text[lang]
    for r in run.rows:
        if r["status"] != "done":
            continue
        for ws in ("ws1", "ws2"):
            assert L.num(float(r[f"{ws}.frame_force_max_kN"]), 2) in text, (r["label"], ws)
            assert L.num(float(r[f"{ws}.directing_force_max_kN"]), 2) in text
            assert L.num(float(r[f"{ws}.y_q_max"]), 3) in text


@pytest.mark.parametrize("lang", ["en", "uk"])
def test_published_values_failed_case_and_appendix(run, lang):
    L = Lang(lang)
    text = _flat(run.text[lang])
    # the published value beside the one computed at 12 mm, with the difference
    row = next(r for r in run.rows if r["amplitude"] == "12 mm" and r["status"] == "done")
    computed = float(row["ws1.frame_force_max_kN"])
    assert "paper §8, conclusion 1" in text
    assert L.num(7.36, 2) in text and L.num(computed, 2) in text
    assert L.num(computed - 7.36, 2, sign=True) in text
    # the failed case with its error as recorded
    assert L.t("b_sec_failed") in text and FAILURE in text
    # appendix: the sweep definition as written, the reproducing commands, the versions
    assert '"points": [' in text and "railforce batch" in text
    assert "railforce report" in text
    assert "weasyprint" in text and "matplotlib" in text
    for case in run.manifest["cases"]:
        assert case["sha256"] in re.sub(r"\s+", "", run.text[lang])


def test_ukrainian_batch_pdf_holds_cyrillic_and_english_none(run):
    assert len(CYRILLIC.findall(run.text["uk"])) > 1500
    assert "Відповідь: висновок за критеріями безпеки для кожного випадку" in \
        _flat(run.text["uk"])
    assert not CYRILLIC.findall(run.text["en"])
    # a decimal comma: 7,36 kN published
    assert "7,36" in run.text["uk"] and "7.36" in run.text["en"]


def test_sweep_plots_are_redrawn_with_text_labels(run):
    """The plots are drawn from results.csv in the report's language (svg.fonttype none:
    their labels are text in the PDF), embedded as data: URIs."""
    # the parameter in words (docs/batch.md: the shortcut sets every irregularity)
    assert "amplitude of every irregularity [mm]" in run.text["en"]
    assert "амплітуда всіх нерівностей [мм]" in run.text["uk"]
    assert "maximum Y_fr [kN]" in run.text["en"] and "максимум Y_fr [кН]" in run.text["uk"]
    assert "published value" in run.text["en"]
    html, kind, _ = render_html(run.folder, lang="en", report_date=DAY)
    sources = re.findall(r'<img src="([^"]*)"', html)
    assert kind == "batch" and len(sources) == 5  # the margins and the four sweep figures
    assert all(s.startswith("data:image/svg+xml;base64,") for s in sources)
    svg = base64.b64decode(sources[1].split(",", 1)[1]).decode()
    assert "<text" in svg and "amplitude of every irregularity [mm]" in svg


def test_context_follows_results_csv(run):
    ctx = build_context(run.folder, Lang("en"), command="railforce report X", report_date=DAY)
    assert ctx["report_warnings"] == []
    # two parameters (amplitude; distance in the failing point): the cases' labels
    assert ctx["answer"]["state"] == "fail" and ctx["answer"]["head"] == ["case"]
    by_amp = {r["amplitude"]: r for r in run.rows if r["status"] == "done"}
    kinds = [c[:-len(".passed")] for c in run.rows[0] if c.endswith(".passed")]
    for value, row in zip(ctx["answer"]["rows"][:3], run.rows[:3], strict=True):
        assert value["values"] == [
            f"amplitude of every irregularity = {written(row['amplitude'], Lang('en'))}"]
        for k, cell in zip(kinds, value["cells"], strict=True):
            want = {"true": "pass", "false": "fail", "": "none"}[row[f"{k}.passed"]]
            assert cell["state"] == want, (row["amplitude"], k)
    assert ctx["answer"]["rows"][3]["all"]["state"] == "undetermined"  # the failed case
    ref = ctx["reference"]["rows"]
    assert len(ref) == 1 and ref[0]["computed"] == Lang("en").num(
        float(by_amp["12 mm"]["ws1.frame_force_max_kN"]), 2)
    assert [p["path"] for p in ctx["appendix"]["plot_files"]][:2] == [
        "plots/frame_force.png", "plots/frame_force.svg"]
    assert all(len(p["sha256"]) == 64 for p in ctx["appendix"]["plot_files"])


def test_an_edited_or_incomplete_folder_is_flagged(run, tmp_path):
    copy = tmp_path / "batch"
    shutil.copytree(run.folder, copy)
    lines = (copy / "results.csv").read_text().splitlines(keepends=True)
    (copy / "results.csv").write_text("".join(lines[:-1]))  # the last case's row removed
    manifest = json.loads((copy / "batch.json").read_text())
    manifest["cases"][2]["status"] = "pending"
    manifest["counts"].update(done=2, pending=1)
    (copy / "batch.json").write_text(json.dumps(manifest))
    _signed(copy)
    ctx = build_context(copy, Lang("uk"), command="x", report_date=DAY)
    warnings = " ".join(ctx["report_warnings"])
    assert "results.csv" in warnings and "УВАГА" in warnings
    assert Lang("uk").t("b_incomplete", m=1, n=4)[:30] in warnings
    html, _, listed = render_html(copy, lang="uk", report_date=DAY)
    assert listed == ctx["report_warnings"] and "alert integrity" in html


def test_injected_batch_text_is_text(run, tmp_path):
    copy = tmp_path / "batch"
    shutil.copytree(run.folder, copy)
    manifest = json.loads((copy / "batch.json").read_text())
    manifest["title"] = f"Sweep {INJECTION}"
    manifest["description"] = f"<b>bold</b> {INJECTION}"
    manifest["cases"][3]["error"] = f"boom {INJECTION}"
    (copy / "batch.json").write_text(json.dumps(manifest))
    _signed(copy)
    html, _, _ = render_html(copy, lang="en", report_date=DAY)
    assert INJECTION not in html and "&lt;img src=&#34;file:///etc/passwd&#34;&gt;" in html
    assert "<b>bold</b>" not in html
    assert 'src="file:' not in html


def test_number_notation_of_swept_values():
    en, uk = Lang("en"), Lang("uk")
    assert written("2.5 mm", en) == "2.5\u00a0mm" and written("2.5 mm", uk) == "2,5\u00a0мм"
    assert written("108 km/h", uk) == "108\u00a0км/год" and written(800, uk) == "800"
    assert written("65 deg", en) == "65°" and written(None, en) == "–"
    assert number(0.125, uk) == "0,125" and number(1e-7, en) == "1.000·10⁻⁷"


# -- the search report ---------------------------------------------------------------------

def test_search_report_states_the_bracket_and_the_caveat(run):
    f = run.found
    assert f.status == "bracketed" and run.s_info.kind == "search"
    assert run.s_info.refused == []
    for lang in ("en", "uk"):
        L = Lang(lang)
        text = _flat(run.s_text[lang])
        for v in (f.passing, f.violating, f.tolerance):
            assert _flat(quantity(v, "mm", L)) in text, v
        assert L.t("passed") in text and L.t("failed") in text
        caveat = L.t("sr_caveat", scan=3, step=written("5 mm", L), per=1)
        assert _flat(caveat)[:60] in text
        for e in f.evaluations:  # every evaluated value is listed
            assert _flat(written(f"{e['value']:.12g} mm", L)) in text
        sha = hashlib.sha256((run.search / "search.json").read_bytes()).hexdigest()
        assert sha in re.sub(r"\s+", "", run.s_text[lang])
        assert "railforce critical" in text and "--criterion derailment_yq_eq19" in text
    assert len(CYRILLIC.findall(run.s_text["uk"])) > 500
    assert not CYRILLIC.findall(run.s_text["en"])


def test_search_context_of_a_search_that_found_nothing(run, tmp_path):
    copy = tmp_path / "search"
    shutil.copytree(run.search, copy)
    data = json.loads((copy / "search.json").read_text())
    data.update(status="not_violated", passing=None, violating=None, width=None,
                crossings=[{"from": 1, "to": 2, "change": "pass->violated"},
                           {"from": 2, "to": 3, "change": "violated->pass"}])
    (copy / "search.json").write_text(json.dumps(data))
    _signed(copy)
    ctx = build_search_context(copy, Lang("en"), command="x", report_date=DAY)
    assert ctx["answer"]["state"] == "pass"
    assert ctx["answer"]["text"].startswith("The criterion is satisfied at every")
    assert any("NOT monotonic" in line for line in ctx["answer"]["lines"])
    assert len(ctx["answer"]["crossings"]) == 2


@pytest.mark.parametrize("lang", ["en", "uk"])
def test_cases_whose_verdicts_rest_on_creep_above_friction_are_named(run, lang):
    """results.csv's <kind>.creep_above_friction (summary.json verdict_creep_check) becomes a
    sentence of the batch's answer naming those cases; the paper's linear law at 12 mm puts
    the flanging wheels above mu Q."""
    flagged = [r for r in run.rows if r["status"] == "done" and any(
        r[k] == "true" for k in r if k.endswith(".creep_above_friction"))]
    assert flagged  # the 12 mm case at least
    text = _flat(run.text[lang])
    words = {"en": f"In {len(flagged)} of 3 evaluated cases",
             "uk": f"У {len(flagged)} з 3 оцінених випадків"}[lang]
    assert words in text and "creep_above_friction" in text


# -- the answer in one paragraph, every case counted, validity with it (issue 11 B6, A3) ----

def _copy(run, tmp_path) -> Path:
    copy = tmp_path / "batch"
    shutil.copytree(run.folder, copy)
    return copy


def _rewrite(folder: Path, manifest: dict, rows: list[dict]) -> None:
    (folder / "batch.json").write_text(json.dumps(manifest))
    with open(folder / "results.csv", "w", encoding="utf-8", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    _signed(folder)


@pytest.mark.parametrize("lang", ["en", "uk"])
def test_the_answer_is_one_paragraph_with_the_governing_case_and_what_it_rests_on(run, lang):
    L = Lang(lang)
    ctx = build_context(run.folder, L, command="x", report_date=DAY)
    answer = ctx["answer"]
    assert len(answer["overall"]) == 1  # one paragraph, not a wall of sentences
    paragraph = answer["overall"][0]
    done = [r for r in run.rows if r["status"] == "done"]
    margins = [(float(r[k]), r) for r in done for k in r
               if k.endswith(".margin") and r[k] not in ("", None)]
    worst, row = min(margins, key=lambda m: m[0])
    assert written(row["amplitude"], L) in paragraph and L.pct(worst, 1, sign=True) in paragraph
    assert L.t("law_short_paper") in paragraph and L.t("sat_name_none") in paragraph
    summary = json.loads((run.folder / "cases" / row["case_id"] / "summary.json").read_text())
    a = summary["verdict"]["assumptions"]
    assert L.t("b_answer_params", a=a["parameters_assumed"], n=a["parameters_total"]) in \
        paragraph
    # the failed case is counted and listed as undetermined with its error, never dropped
    failed = [r for r in answer["not_ok"] if r["state"] == "undetermined"]
    assert len(failed) == 1 and FAILURE in failed[0]["reason"]
    assert answer["rows"][3]["all"]["state"] == "undetermined"


def test_a_failed_case_keeps_a_batch_out_of_the_green_box(run, tmp_path):
    """Every computed case satisfied, one failed: the answer is undetermined, not "all
    satisfied" in a green box (on 4a6a0fe: state "pass")."""
    copy = _copy(run, tmp_path)
    manifest = json.loads((copy / "batch.json").read_text())
    rows = [r for r in run.rows if r["amplitude"] != "12 mm" or r["status"] != "done"]
    manifest["cases"] = [c for c in manifest["cases"]
                         if c["index"] in {int(r["index"]) for r in rows}]
    manifest["counts"].update(total=3, done=2)
    _rewrite(copy, manifest, rows)
    for lang in ("en", "uk"):
        ctx = build_context(copy, Lang(lang), command="x", report_date=DAY)
        assert ctx["answer"]["state"] == "undetermined"
        html, _, _ = render_html(copy, lang=lang, report_date=DAY)
        assert "overall-undetermined" in html and "overall-pass" not in html
        assert Lang(lang).t("b_answer_undetermined", case="", reason="")[:12] in \
            ctx["answer"]["overall"][0]


def test_many_series_give_a_bounded_figure_with_human_titles(run, tmp_path, monkeypatch):
    """A sweep over amplitude and 12 flange angles (36 cases, 12 series): every figure draws
    at most MAX_LINES lines and says how many series it shows; parameters are named in
    words, not by their dotted path (on 4a6a0fe: 84 lines of margins, 48 of maxima)."""
    from railforce.report import batch as report_batch
    from railforce.report import figures

    copy = _copy(run, tmp_path)
    manifest = json.loads((copy / "batch.json").read_text())
    key = "vehicle.overrides.wheel.flange_angle"
    manifest["sweep"]["parameters"].append(
        {"key": key, "path": ["vehicle", "overrides", "wheel.flange_angle"], "kind": "angle",
         "si_unit": "rad"})
    done = [r for r in run.rows if r["status"] == "done"]
    entries, rows = [], []
    for i in range(12):
        for r in done:
            entry = dict(next(c for c in manifest["cases"] if c["index"] == int(r["index"])))
            index = len(entries)
            entry.update(index=index, values={**entry["values"], key: f"{50 + 2 * i} deg"})
            entries.append(entry)
            row = dict(r, index=str(index))
            row["derailment_yq_2m.margin"] = str(float(r["derailment_yq_2m.margin"]) - i / 50)
            rows.append(row)
    manifest["cases"] = entries
    manifest["counts"] = {"total": len(entries), "done": len(entries), "failed": 0,
                          "pending": 0}
    _rewrite(copy, manifest, rows)
    drawn = []
    real = figures.xy

    def spy(series, lang, **kw):
        drawn.append([s["label"] for s in series] + [kw.get("x_label", "")])
        return real(series, lang, **kw)

    monkeypatch.setattr(figures, "xy", spy)
    L = Lang("en")
    ctx = build_context(copy, L, command="x", report_date=DAY)
    assert len(drawn) == 5 and max(len(d) - 1 for d in drawn) <= report_batch.MAX_LINES
    assert not any(key in label for d in drawn for label in d)
    caption = ctx["answer"]["fig"]["caption"]
    assert L.t("b_shown_margin", k=report_batch.MAX_LINES, n=12) in caption
    assert all(L.t("b_shown_max", k=report_batch.MAX_LINES, n=12) in p["caption"]
               for p in ctx["plots"])
    html, _, _ = render_html(copy, lang="en", report_date=DAY)
    answer = html.split('<section id="sweep">')[0]  # the answer: titles, not paths
    plots = html.split('<section id="plots">')[1].split('<section id="appendix">')[0]
    assert key not in answer and key not in plots
    text = re.sub(r"<[^>]+>", " ", answer + plots)
    assert "vehicle: flange angle γ_1 = 72°" in text
    assert "amplitude of every irregularity" in text
    uk = build_context(copy, Lang("uk"), command="x", report_date=DAY)
    assert "екіпаж: кут нахилу гребеня γ_1 = 72°" in uk["answer"]["rows"][-1]["values"][0]


def test_parameter_titles():
    from railforce.report.batch import parameter_title

    en, uk = Lang("en"), Lang("uk")
    assert parameter_title("track.irregularities.1.amplitude", None, en) == \
        "amplitude of irregularity 2"
    assert parameter_title("track.irregularities.1.amplitude", None, uk) == \
        "амплітуда нерівності 2"
    assert parameter_title("track.irregularities.*.phase", None, en) == \
        "phase of every irregularity"
    assert parameter_title("speed", None, uk) == "швидкість руху"
    assert parameter_title("contact.creep_gamma", ["contact", "creep_gamma"], en) == \
        "γ of Eq. (18)"
    assert parameter_title("vehicle.overrides.element_types.primary.stiffness.y", None,
                           en) == "vehicle: element_types.primary.stiffness.y"
    assert parameter_title("solver.rtol", None, en) == "solver: rtol"
    assert parameter_title("x.y", None, en, label="my label") == "my label"


def test_long_notes_are_cut_with_a_pointer_to_the_file(run, tmp_path):
    copy = _copy(run, tmp_path)
    manifest = json.loads((copy / "batch.json").read_text())
    manifest["description"] = "d" * 20000
    manifest["notes"] = ["n" * 20000] + [f"note {i}" for i in range(40)]
    (copy / "batch.json").write_text(json.dumps(manifest))
    _signed(copy)
    for lang in ("en", "uk"):
        html, _, _ = render_html(copy, lang=lang, report_date=DAY)
        assert "d" * 1300 not in html and "n" * 1300 not in html
        assert "batch.json (description)" in html and "batch.json (notes, runs)" in html
        assert "note 10" in html and "note 39" not in html


def test_an_undetermined_search_is_never_in_a_green_box(run, tmp_path):
    """A search that found no violation, but one of whose evaluations failed, is undetermined
    (on 4a6a0fe: "satisfied at every evaluated value", state "pass")."""
    copy = tmp_path / "search"
    shutil.copytree(run.search, copy)
    data = json.loads((copy / "search.json").read_text())
    evaluations = [e for e in data["evaluations"] if e.get("status") == "done"]
    for e in evaluations:
        e.update(violated=False, state="satisfied", margin=abs(e.get("margin") or 0.1))
    evaluations[-1].update(status="failed", state="undetermined", margin=None,
                           error="boom: the integration diverged",
                           reason="the run failed: boom: the integration diverged")
    data.update(status="not_violated", passing=None, violating=None, width=None,
                evaluations=evaluations, crossings=[])
    (copy / "search.json").write_text(json.dumps(data))
    _signed(copy)
    for lang in ("en", "uk"):
        L = Lang(lang)
        ctx = build_search_context(copy, L, command="x", report_date=DAY)
        assert ctx["answer"]["state"] == "undetermined"
        assert ctx["answer"]["text"].startswith(L.t("undetermined"))
        assert "boom" in " ".join(ctx["answer"]["lines"])
        html, _, _ = render_html(copy, lang=lang, report_date=DAY)
        assert "overall-pass" not in html
    # the new form: the upper end of the bracket is an undetermined run
    data["evaluations"][-1].update(status="done", margin=0.05,
                                   reason="the model left its range (wheel_lift at x = 30 m)")
    upper = data["evaluations"][-1]["value"]
    passing = data["evaluations"][-2]["value"]
    data.update(status="undetermined", passing=passing, violating=None, upper=upper,
                upper_state="undetermined", reason="the upper end is undetermined")
    (copy / "search.json").write_text(json.dumps(data))
    _signed(copy)
    ctx = build_search_context(copy, Lang("en"), command="x", report_date=DAY)
    assert ctx["answer"]["state"] == "undetermined" and "wheel_lift" in ctx["answer"]["text"]
    assert "not a proven violation" in ctx["answer"]["text"]


@pytest.mark.slow
def test_the_sensitivity_sweep_reads_as_an_answer(tmp_path):
    """samples/paper/sweep-sensitivity.yaml (creep coefficient and flange angle, 5 points): the
    answer is one paragraph, every figure has at most MAX_LINES lines, no caption or legend
    names a parameter by its dotted path (on 4a6a0fe: 21 margin lines, 12 per maximum figure,
    captions "against contact.creep_gamma")."""
    from railforce.report import batch as report_batch
    from railforce.report import figures

    folder = tmp_path / "s"
    run_batch(load_sweep(SAMPLES / "paper" / "sweep-sensitivity.yaml"), folder,
              executor=InProcessExecutor(), plots=False)
    drawn = []
    real = figures.xy

    def spy(series, lang, **kw):
        drawn.append([s["label"] for s in series] + [kw.get("x_label", ""), kw.get("y_label")])
        return real(series, lang, **kw)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(figures, "xy", spy)
        for lang in ("en", "uk"):
            ctx = build_context(folder, Lang(lang), command="x", report_date=DAY)
            assert len(ctx["answer"]["overall"]) == 1
            captions = [ctx["answer"]["fig"]["caption"]] + [p["caption"] for p in ctx["plots"]]
            assert not any("contact.creep_gamma" in c or "vehicle.overrides" in c
                           for c in captions)
    assert max(len(d) - 2 for d in drawn) <= report_batch.MAX_LINES
    assert not any("contact.creep_gamma" in x or "vehicle.overrides" in x
                   for d in drawn for x in d)
    pdf = tmp_path / "s.pdf"
    info = render_report(folder, pdf, lang="en")
    assert info.pages <= 10 and info.refused == []


def test_a_bracket_end_outside_the_models_range_is_said_on_page_one(run, tmp_path):
    """The command line warns that the answer rests on a run outside the model's range
    (search.json validity); on 1ce1c6b the search report's answer did not say it (only the
    notes at the end)."""
    copy = tmp_path / "search"
    shutil.copytree(run.search, copy)
    data = json.loads((copy / "search.json").read_text())
    upper = data["upper"]
    event = {"kind": "wheel_lift", "x_m": 27.0, "t_s": 0.675, "wheelset": "ws1",
             "wheel": "left", "message": "wheel lift"}
    data["validity"] = {"creep_above_friction": False, "outside_model_range": True,
                        "governing": [{"role": "upper", "value": upper, "state": "violated",
                                       "model_valid": False, "first_event": event}]}
    (copy / "search.json").write_text(json.dumps(data))
    _signed(copy)
    for lang in ("en", "uk"):
        L = Lang(lang)
        ctx = build_search_context(copy, L, command="x", report_date=DAY)
        said = [line for line in ctx["answer"]["lines"] if L.t("ev_short_wheel_lift") in line]
        assert said, ctx["answer"]["lines"]
        assert L.t("sr_role_upper") in said[0] and "ws1" in said[0] and L.t("left") in said[0]
        assert L.qty(27.0, "m", 1) in said[0]
