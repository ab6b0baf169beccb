"""railforce report: real PDFs in English and Ukrainian, read back with pypdf; the sandbox.

One short case (the paper's sample, 80 m, sinusoid from 5 m faded in over 10 m) is simulated
once per module by ``railforce simulate CASE --out DIR --report en.pdf`` (the one-go path), and
``railforce report DIR --out uk.pdf --lang uk`` renders the Ukrainian report from the folder.
The same short run of samples/dpkr2-kalker.yaml (its contact section unchanged: Kalker's law,
Polach's saturation) checks how the report states the creep law.
"""

from __future__ import annotations

import html as html_lib
import http.server
import json
import re
import shutil
import threading
from datetime import date
from pathlib import Path
from types import SimpleNamespace

import pytest
import yaml
from conftest import SAMPLES, lateral_sinusoid, paper_case
from pypdf import PdfReader
from typer.testing import CliRunner

from railforce.cli import app
from railforce.contact.creep import creep_law_summary
from railforce.outputs import write_manifest
from railforce.report import render_report
from railforce.report.data import dump_sha256, load_stored, read_folder
from railforce.report.fetcher import RefusedURL, SafeFetcher
from railforce.report.i18n import TEXTS, Lang, placeholders
from railforce.report.render import _css_string, environment, render_html, write_pdf
from railforce.report.simulate import (
    _warnings,
    compact_json,
    contact_rows,
    contact_summary,
    creep_law_texts,
    criterion_sentence,
    formula_conclusion,
    overall,
    vehicle_parameters,
)
from railforce.resources import templates_dir

runner = CliRunner()
CYRILLIC = re.compile(r"[А-Яа-яІіЇїЄєҐґ]")
INJECTION = '<img src="file:///etc/passwd">'


#: the page footer (base.html.j2), which lands inside a paragraph that a page break splits
FOOTER = re.compile(r"railforce\s+·\s+sha256\s+[0-9a-f]+…\s+(?:page|сторінка)\s+\d+\s+"
                    r"(?:of|з)\s+\d+")


def _text(pdf: Path) -> str:
    return "\n".join(FOOTER.sub(" ", page.extract_text()) for page in PdfReader(pdf).pages)


def _flat(text: str) -> str:
    """Whitespace (line breaks of the PDF, no-break spaces) as single spaces."""
    return re.sub(r"\s+", " ", text)


def _html_text(html: str) -> str:
    """The text of an HTML report (tags removed, entities resolved), flattened."""
    return _flat(html_lib.unescape(re.sub(r"<[^>]+>", " ", html)))


def _report_uk(folder, uk):
    """``railforce report FOLDER --out UK --lang uk``: the Ukrainian report of a folder."""
    res = runner.invoke(app, ["report", str(folder), "--out", str(uk), "--lang", "uk"])
    assert res.exit_code == 0, res.output
    return uk


def _simulate_and_report(tmp, data, name="case.yaml", uk=True):
    """Write ``data`` as the case ``tmp/name``, simulate it with an English report, then report
    it in Ukrainian from the result folder: (case, folder, en, uk, summary). With ``uk=False``
    the Ukrainian report is left to the caller (:func:`_report_uk`, when a test reads it)."""
    case = tmp / name
    case.write_text(yaml.safe_dump(data, sort_keys=False))
    folder, en, uk_pdf = tmp / "out", tmp / "report-en.pdf", tmp / "report-uk.pdf"
    res = runner.invoke(app, ["simulate", str(case), "--out", str(folder), "--report", str(en),
                              "-q"])
    assert res.exit_code == 0, res.output
    if uk:
        _report_uk(folder, uk_pdf)
    summary = json.loads((folder / "summary.json").read_text())
    return case, folder, en, uk_pdf, summary


class LazyPages(dict):
    """language -> what ``read(lang)`` returns, computed when a test first asks for it: the
    Ukrainian PDF of a module whose Ukrainian tests are ``-m slow`` is rendered by those only."""

    def __init__(self, read, **known):
        super().__init__(**known)
        self._read = read

    def __missing__(self, lang):
        self[lang] = value = self._read(lang)
        return value


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("report")
    data = paper_case(distance="80 m", track_irregularities=[
        lateral_sinusoid(amplitude="6 mm", start="5 m", fade_in="10 m")])
    case, folder, en, uk, summary = _simulate_and_report(tmp, data)
    return SimpleNamespace(tmp=tmp, case=case, folder=folder, en=en, uk=uk, summary=summary,
                           en_text=_text(en), uk_text=_text(uk))


@pytest.fixture(scope="module")
def kalker(tmp_path_factory):
    """samples/dpkr2-kalker.yaml, run over 80 m like ``run``: en and uk PDFs of one simulation."""
    tmp = tmp_path_factory.mktemp("report-kalker")
    data = yaml.safe_load((SAMPLES / "dpkr2-kalker.yaml").read_text())
    assert data["contact"]["creep_law"] == "kalker" and data["contact"]["saturation"] == "polach"
    data["distance"] = "80 m"
    data["track"]["irregularities"][0].update(start="5 m", fade_in="10 m")
    _, folder, en, uk, summary = _simulate_and_report(tmp, data)
    return SimpleNamespace(folder=folder, summary=summary, en_text=_flat(_text(en)),
                           uk_text=_flat(_text(uk)))


# -- the PDFs ------------------------------------------------------------------------------

def test_pdfs_are_written_and_have_pages(run):
    for pdf in (run.en, run.uk):
        assert pdf.read_bytes()[:5] == b"%PDF-"
        assert len(PdfReader(pdf).pages) >= 8


@pytest.mark.parametrize("lang", ["en", "uk"])
def test_verdict_sha256_and_formula_labels_are_in_the_text(run, lang):
    text = run.en_text if lang == "en" else run.uk_text
    L = Lang(lang)
    flat = re.sub(r"\s+", "", text)
    assert run.summary["case"]["sha256"] in flat
    for label in ("(19)", "(21)", "(22)"):
        assert label in text
    # the sentence counts the deciding criteria (the informative ones are named apart)
    criteria = [c for c in run.summary["criteria"] if c.get("decides_verdict") is not False]
    failed = [c for c in criteria if not c["passed"]]
    overall = (L.t("overall_fail", k=len(failed), n=len(criteria), names="")[:25] if failed
               else L.t("overall_pass", n=len(criteria)))
    assert re.sub(r"\s+", " ", overall) in re.sub(r"\s+", " ", text)
    for c in criteria:  # every governing criterion's value, as the verdict table shows it
        shown = (L.num(c["value"] * 1e-3, 2) if c["unit"] == "N" else L.num(c["value"], 3))
        assert shown in text, (c["name"], shown)
    word = L.t("passed") if all(c["passed"] for c in criteria) else L.t("failed")
    assert word in text


@pytest.mark.parametrize("lang", ["en", "uk"])
def test_maxima_from_summary_are_in_the_text(run, lang):
    text = run.en_text if lang == "en" else run.uk_text
    L = Lang(lang)
    for ws in run.summary["wheelsets"]:
        for key in ("frame_force_max_kN", "creep_force_lateral_max_kN",
                    "creep_force_longitudinal_max_kN", "directing_force_max_kN"):
            assert L.num(ws[key], 2) in text, (ws["name"], key)
        assert L.num(ws["y_q_max"], 3) in text
    for d in run.summary["directing_force"]:
        for key in ("eq19", "eq21", "eq22"):
            assert L.num(d["formulas"][key]["maximum_kN"], 2) in text


def test_ukrainian_pdf_holds_cyrillic_and_decimal_commas(run):
    assert len(CYRILLIC.findall(run.uk_text)) > 3000
    assert "Відповідь: висновок за критеріями безпеки" in run.uk_text
    assert "рамна сила" in run.uk_text.lower()
    ff = run.summary["wheelsets"][0]["frame_force_max_kN"]
    assert f"{ff:.2f}".replace(".", ",") in run.uk_text
    assert len(CYRILLIC.findall(run.en_text)) == 0  # no Ukrainian fixed text leaks into en


def test_plot_labels_are_text(run):
    """svg.fonttype none: axis labels of the plots can be read back from the PDF."""
    assert "time t [s]" in run.en_text and "час t [с]" in run.uk_text
    assert "formula (19)" in run.en_text and "формула (19)" in run.uk_text


def test_appendix_has_the_reproducing_commands(run):
    def flat(text):  # long paths wrap anywhere in the PDF
        return re.sub(r"\s+", "", text)

    assert flat(f"railforce simulate {run.case} --out {run.folder} --report {run.en}"
                " --lang en") in flat(run.en_text)
    assert flat(f"railforce report {run.folder} --out {run.uk} --lang uk") in flat(run.uk_text)


def test_existing_pdf_needs_force(run):
    res = runner.invoke(app, ["report", str(run.folder), "--out", str(run.uk)])
    assert res.exit_code == 2 and "--force" in res.output


def test_report_of_a_folder_that_is_not_one_is_a_user_error(tmp_path):
    res = runner.invoke(app, ["report", str(tmp_path), "--out", str(tmp_path / "r.pdf")])
    assert res.exit_code == 1 and "Traceback" not in res.output
    assert "not" in res.output and not (tmp_path / "r.pdf").exists()


# -- the creep law -------------------------------------------------------------------------

@pytest.mark.slow  # ~35 s (two PDFs of a second case); the paper case's PDFs stay in the default
@pytest.mark.parametrize("lang", ["en", "uk"])
def test_kalker_report_states_the_law_its_coefficients_and_saturation(kalker, lang):
    text = kalker.en_text if lang == "en" else kalker.uk_text
    L = Lang(lang)
    c = kalker.summary["contact"]
    assert c["creep_law"] == "kalker" and c["saturation"] == "polach"
    assert _flat(L.t("creep_law_kalker")) in text  # inputs: the law actually used
    assert ("Kalker's linear theory" if lang == "en" else "лінійна теорія Калкера") in text
    assert ("Table E3" if lang == "en" else "таблиця E3") in text
    assert "Kluwer, 1990" in text and "Contact Mechanics, 1985, §4.2" in text
    for key in ("kalker_c11", "kalker_c22"):  # the coefficients, as summary.json has them
        assert f"{key[-3:].upper()} = {L.num(c[key], 3)}" in text, key
    assert f"f11 = {_flat(L.qty(c['k_longitudinal_static_MN'], 'MN', 2))}" in text
    assert f"f22 = {_flat(L.qty(c['k_lateral_static_MN'], 'MN', 2))}" in text
    e = c["ellipse_static"]
    for shown in (L.qty(e["a_mm"], "mm", 2), L.qty(e["b_mm"], "mm", 2), L.num(e["a_over_b"], 3),
                  L.qty(e["max_pressure_MPa"], "MPa", 0)):
        assert _flat(shown) in text, shown
    # K of (18) at the same load, computed as (18) reads: gamma sqrt(R_k[kN] r[m]) kN
    case = read_folder(kalker.folder).case
    k_mn = case.contact.creep_gamma * (c["static_wheel_load_kN"]
                                       * case.vehicle.wheel.radius.value) ** 0.5 * 1e-3
    assert f"K = {_flat(L.qty(k_mn, 'MN', 2))}" in text
    assert f"f22 / K = {L.num(c['k_lateral_static_MN'] / k_mn, 2)}" in text
    # Polach's saturation with its source; the Hertz inputs with their provenance
    assert "Polach" in text and "Vehicle System Dynamics 33 (suppl.), 1999, 728–739" in text
    assert _flat(L.t("m_sat_polach", mu=L.num(0.25, 2)))[:120] in text  # (a page may break it)
    for key in ("kalker_reduction", "hertz_young", "hertz_poisson", "hertz_rail_radius",
                "hertz_wheel_radius", "saturation"):
        assert _flat(L.t(key)) in text, key
    assert _flat(L.t("prov_crown")) in text and _flat(L.t("prov_steel")) in text
    # what belongs to the paper's law is not shown as an input or as the law used
    assert _flat(L.t("creep_gamma")) not in text
    assert _flat(L.t("creep_law_paper")) not in text
    assert _flat(L.t("m_units18", gamma="", rk="", r="", k="")[:40]) not in text
    assert _flat(L.t("m_not"))[:120] in text  # spin creep, no longer "only the paper's law"


@pytest.mark.parametrize("lang", ["en", "uk"])
def test_paper_report_keeps_the_units_of_18_and_shows_no_kalker_rows(run, lang):
    text = _flat(run.en_text if lang == "en" else run.uk_text)
    L = Lang(lang)
    intro = _flat(L.t("m_units18", gamma="", rk="", r="", k="").split("γ =")[0])
    assert intro in text  # "Reading of the units of (18): ... For this case:"
    assert _flat(L.t("creep_law_paper")) in text and _flat(L.t("creep_gamma")) in text
    assert _flat(L.t("m_sat_none", mu=L.num(0.25, 2)))[:150] in text  # above mu Q: flagged
    for key in ("kalker_reduction", "hertz_young", "hertz_poisson", "hertz_rail_radius",
                "hertz_wheel_radius", "creep_law_kalker"):
        assert _flat(L.t(key)) not in text, key
    assert "Table E3" not in text and "таблиця E3" not in text and "C11 =" not in text
    assert "Polach" not in text
    assert "only the paper's linear law" not in text and "лише лінійний закон статті" not in text


@pytest.mark.slow  # ~10 s; the suite's default run stays under CI's 10 minutes
def test_a_summary_without_the_contact_block_still_renders(kalker, run, tmp_path):
    """Folders written before the block: the report says it is not recorded and recomputes
    nothing (no creep coefficient the simulation did not write)."""
    copy = tmp_path / "no-contact"
    shutil.copytree(kalker.folder, copy)
    summary = json.loads((copy / "summary.json").read_text())
    block = summary.pop("contact")
    (copy / "summary.json").write_text(json.dumps(summary))
    write_manifest(copy, kind="simulate")  # as railforce would have written it
    html, _, warnings = render_html(copy, lang="en", report_date=date(2024, 1, 2))
    assert warnings == []
    text = _html_text(html)
    en = Lang("en")
    assert _flat(en.t("m_contact_unavailable", error="")).split(" (")[0] in text
    assert f"C11 = {en.num(block['kalker_c11'], 3)}" not in text  # not recomputed
    assert f"f22 = {_flat(en.qty(block['k_lateral_static_MN'], 'MN', 2))}" not in text
    # an old paper-law folder: no contact block, and a resolved case without the new keys
    old = tmp_path / "old"
    shutil.copytree(run.folder, old)
    dump = json.loads((old / "case.resolved.json").read_text())
    for key in ("saturation", "kalker_reduction", "hertz"):
        dump["contact"].pop(key, None)
    (old / "case.resolved.json").write_text(json.dumps(dump))
    summary = json.loads((old / "summary.json").read_text())
    summary.pop("contact", None)
    summary["case"]["sha256"] = dump_sha256(dump)
    (old / "summary.json").write_text(json.dumps(summary))
    write_manifest(old, kind="simulate")
    pdf = tmp_path / "old.pdf"
    info = render_report(old, pdf, lang="uk")
    assert info.warnings == [] and info.refused == []
    text = _flat(_text(pdf))
    uk = Lang("uk")
    assert _flat(uk.t("m_contact_unavailable", error="")).split(" (")[0] in text
    assert _flat(uk.t("m_units18", gamma="", rk="", r="", k="").split("γ =")[0]) not in text
    assert _flat(uk.t("sat_row_none")) in text


def test_contact_summary_prefers_the_stored_block(run):
    folder = read_folder(run.folder)
    block, origin = contact_summary(folder.summary, folder.case, 0.475, 67.0)
    assert origin == "summary" and block == folder.summary["contact"]
    block, origin = contact_summary({}, folder.case, 0.475, 67.0)
    assert block is None and "not recorded" in origin  # never recomputed


def test_saturation_and_hertz_inputs_say_their_source_and_status(run):
    contact = read_folder(run.folder).case.contact
    she = contact.model_copy(update={
        "creep_law": "kalker", "saturation": "shen-hedrick-elkins",
        "hertz": contact.hertz.model_copy(update={"young_modulus": 205e9,
                                                  "wheel_tread_radius": 0.5})})
    for code in ("en", "uk"):
        L = Lang(code)
        rows = dict(contact_rows(she, L))
        assert "creep_gamma" not in rows and rows["creep_law"] == L.t("creep_law_kalker")
        assert rows["hertz_young"] == f"{L.qty(205, 'GPa', 0)} ({L.t('prov_case')})"
        assert rows["hertz_poisson"] == f"{L.num(0.28, 2)} ({L.t('prov_steel')})"
        assert rows["hertz_rail_radius"] == f"{L.qty(300, 'mm', 0)} ({L.t('prov_crown')})"
        assert L.qty(500, "mm", 0) in rows["hertz_wheel_radius"]
        assert ("UNCONFIRMED" if code == "en" else "НЕ ПІДТВЕРДЖЕНО") in rows["saturation"]
        block = creep_law_summary(she, 0.475, 67.0e3)  # as the simulation writes it
        texts = creep_law_texts(she, block, "summary", 0.475, 67.0, L)
        assert not texts["saturation_confirmed"]
        assert "Shen, J. K. Hedrick, J. A. Elkins, Proc. 8th IAVSD Symposium, 1983" in (
            texts["saturation"])
        assert ("UNCONFIRMED" if code == "en" else "НЕ ПІДТВЕРДЖЕНО") in texts["saturation"]
        assert f"C11 = {L.num(block['kalker_c11'], 3)}" in texts["law"][0]
        assert len(texts["law"]) == 1
        (warned,) = _warnings({"wheelsets": []}, L, she)  # said in the verdict section too
        assert ("Shen–Hedrick–Elkins" if code == "en" else "Шена–Хедріка–Елкінса") in warned
        assert ("UNCONFIRMED" if code == "en" else "НЕ ПІДТВЕРДЖЕНО") in warned
        paper = dict(contact_rows(contact, L))
        assert "hertz_young" not in paper and paper["creep_gamma"] == L.num(1000, 0)


def test_creep_warning_names_the_law_actually_used(run):
    contact = read_folder(run.folder).case.contact
    summary = {"wheelsets": [{"name": "ws1", "wheels": {
        "left": {"creep_to_friction_max": 1.5, "wheel_load_min_kN": 50.0},
        "right": {"creep_to_friction_max": 1.0 + 1e-12, "wheel_load_min_kN": 50.0}}}]}
    en = Lang("en")
    (paper,) = _warnings(summary, en, contact)  # 1 + 1e-12: a saturated law's limit, no warning
    assert "the paper's linear creep law (6), (7) gives" in paper and "1.50 × μQ" in paper
    (kalk,) = _warnings(summary, en, contact.model_copy(update={"creep_law": "kalker"}))
    assert "Kalker's linear creep law gives" in kalk and "(6), (7)" not in kalk
    (sat,) = _warnings(summary, Lang("uk"), contact.model_copy(update={"saturation": "polach"}))
    assert "за Полахом" in sat and "суперечливий" in sat


# -- the data behind it --------------------------------------------------------------------

def test_stored_formulas_match_the_summary(run):
    """histories.csv carries (19)-(22) as the simulation computed them: their maxima over the
    window are summary.json's."""
    stored = load_stored(run.folder)
    summary = {d["wheelset"]: d for d in run.summary["directing_force"]}
    assert any(f.contact.any() for f in stored.formulas)
    for f in stored.formulas:
        for key in ("eq19", "eq20", "eq21", "eq22"):
            ref = summary[f.wheelset]["formulas"][key]["maximum_kN"]
            assert f.window_maxima[key] * 1e-3 == pytest.approx(ref, rel=1e-8, abs=1e-9)


def test_rail_under_each_wheelset_is_read_as_applied(run):
    """The rails under the trailing wheelsets are those the model applied there (stored per
    wheelset): the leading one's at the same track position."""
    import numpy as np

    stored = load_stored(run.folder)
    lat, pos = stored.histories["rail_lateral"], stored.positions
    i = len(stored.wheelsets) - 1
    assert np.all(np.isfinite(lat))
    k = np.searchsorted(pos[:, 0], pos[-1, i])  # where the leading one was
    assert lat[-1, i, 0] == pytest.approx(lat[k, 0, 0], abs=2e-5)


def test_the_report_recomputes_nothing(run, tmp_path, monkeypatch):
    """With every function that assembles a vehicle, evaluates a formula (19)-(22), the creep
    law or a verdict made to fail, the report of a folder still renders, with the formula
    comparison: it reads the files only (docs/report.md, "Where the numbers come from")."""
    import railforce.contact.creep
    import railforce.evaluation
    import railforce.forces
    import railforce.results
    import railforce.vehicle
    import railforce.verdict

    def forbidden(*args, **kwargs):
        raise AssertionError("the report recomputed something")

    for module, names in (
            (railforce.vehicle, ("assemble",)),
            (railforce.verdict, ("directing_force_by_formulas", "evaluate", "valid_mask",
                                 "validity_end", "flanging_side")),
            (railforce.forces, ("directing_force_eq19", "directing_force_eq20",
                                "directing_force_eq21", "directing_force_eq22",
                                "compare_directing_force", "flange_frame")),
            (railforce.contact.creep, ("creep_law_summary",)),
            (railforce.evaluation, ("evaluate",))):
        for name in names:
            monkeypatch.setattr(module, name, forbidden)
    monkeypatch.setattr(railforce.results.Result, "from_histories", forbidden)
    html, kind, warnings = render_html(run.folder, report_date=date(2024, 1, 2))
    assert kind == "simulate" and warnings == []
    text = _html_text(html)
    assert 'id="fig-yq-formulas"' in html and "(19)" in text


@pytest.mark.slow  # ~12 s (a third PDF); the default run keeps test_the_report_recomputes_nothing
def test_a_report_shows_the_values_summary_json_holds(run, tmp_path):
    """A folder whose summary.json was changed (reported with --allow-modified) shows the
    changed numbers: the creep coefficient of (18) and the static load are read, not
    recomputed from the case."""
    copy = tmp_path / "changed"
    shutil.copytree(run.folder, copy)
    summary = json.loads((copy / "summary.json").read_text())
    assert summary["contact"]["creep_law"] == "paper"
    summary["contact"]["k_longitudinal_static_MN"] = 9.87654
    summary["contact"]["static_wheel_load_kN"] = 55.55
    summary["wheelsets"][0]["frame_force_max_kN"] = 777.77
    (copy / "summary.json").write_text(json.dumps(summary))
    pdf = tmp_path / "changed.pdf"
    res = runner.invoke(app, ["report", str(copy), "--out", str(pdf), "--allow-modified"])
    assert res.exit_code == 0, res.output
    text = _flat(_text(pdf))
    en = Lang("en")
    assert _flat(en.qty(9876.54, "kN", 0)) in text and _flat(en.qty(9.87654, "MN", 2)) in text
    assert _flat(en.qty(55.55, "kN", 2)) in text
    assert "777.77" in text


def test_the_stored_case_hash_is_checked(run, tmp_path):
    folder = read_folder(run.folder)
    assert folder.hash_matches
    assert dump_sha256(folder.case_dump) == run.summary["case"]["sha256"]
    copy = tmp_path / "edited"
    shutil.copytree(run.folder, copy)
    dump = json.loads((copy / "case.resolved.json").read_text())
    dump["speed"] = 31.0
    (copy / "case.resolved.json").write_text(json.dumps(dump))
    write_manifest(copy, kind="simulate")  # the manifest rewritten too: the hash still tells
    html, _, warnings = render_html(copy, report_date=date(2024, 1, 2))
    assert len(warnings) == 1 and dump_sha256(dump) in warnings[0]
    assert "WARNING: case.resolved.json hashes to" in html


def test_formula_conclusion_is_data(run):
    fc = formula_conclusion(run.summary)
    assert fc is not None
    d = max(run.summary["directing_force"], key=lambda r: r["simulated_max_kN"])
    maxima = {k: d["formulas"][k]["maximum_kN"] for k in ("eq19", "eq21", "eq22")}
    assert fc.wheelset == d["wheelset"]
    assert fc.lowest == min(maxima, key=maxima.get)
    assert fc.highest == max(maxima, key=maxima.get)
    assert fc.below_eq19_kN == pytest.approx(maxima["eq19"] - maxima[fc.lowest])
    assert fc.below_eq19 == pytest.approx(fc.below_eq19_kN / maxima["eq19"])
    assert set(fc.yq) == {"eq19", "eq21", "eq22"}
    assert fc.verdicts_differ == (bool(fc.passing) and bool(fc.failing))


def test_formula_conclusion_without_contact_is_none():
    assert formula_conclusion({"directing_force": [{"contact_samples": 0}]}) is None


def test_every_vehicle_parameter_is_listed_with_provenance(run):
    folder = read_folder(run.folder)
    rows = vehicle_parameters(folder.case.vehicle.model_dump(mode="json"))
    n = json.dumps(folder.case_dump["vehicle"]).count('"status"')
    assert len(rows) == n > 50
    assert all(r["status"] and r["source"] and r["written"] for r in rows)
    masses = [r for r in rows if r["path"] == "bodies.body.mass"]
    assert masses and masses[0]["written"] == "39.65 t"
    assert "39,65\u00a0т" in run.uk_text and "39.65\u00a0t" in run.en_text


def test_compact_json_is_the_same_json(run):
    dump = read_folder(run.folder).case_dump
    text = compact_json(dump)
    assert json.loads(text) == dump
    assert len(text.splitlines()) < 300


def _criterion(**changes):
    c = {"name": "derailment_yq_2m.ws3.left", "value": 1.117, "limit": 0.942, "margin": -0.186,
         "passed": False, "comparison": "<=", "unit": "-", "confirmed": True,
         "source": [{"standard": "EN 14363", "edition": "2016", "clause": "", "confirmed": True}],
         "unconfirmed_sources": [], "details": {}}
    c.update(changes)
    return c


def test_criterion_sentences_come_from_the_data():
    en, uk = Lang("en"), Lang("uk")
    s = criterion_sentence(_criterion(), en)
    assert "wheelset ws3, left wheel" in s and "1.117" in s and "0.942" in s
    assert "VIOLATED" in s and "18.6\u00a0%" in s and "confirmed: EN 14363, 2016" in s
    s = criterion_sentence(_criterion(), uk)
    assert "колісна пара ws3, ліве колесо" in s and "1,117" in s and "НЕ ВИКОНАНО" in s
    src = {"standard": "1520 mm norms", "edition": "", "clause": "K >= 1.2", "confirmed": False}
    s = criterion_sentence(_criterion(
        name="gost1520_stability_coefficient.ws1.right", value=1.654, limit=1.2, margin=0.378,
        passed=True, comparison=">=", confirmed=False, source=[src],
        unconfirmed_sources=[src]), en)
    assert "lower limit of 1.200" in s and "margin of 37.8\u00a0%" in s
    assert "UNCONFIRMED" in s and "1520 mm norms (K >= 1.2)" in s
    # a lower limit that is not reached is not "exceeded"
    for lang, words in ((en, "falls short of the lower limit by 34.9\u00a0%"),
                        (uk, "нижче за нижню границю на 34,9\u00a0%")):
        s = criterion_sentence(_criterion(
            name="gost1520_stability_coefficient.ws1.right", value=0.781, limit=1.2,
            margin=-0.349, passed=False, comparison=">=", confirmed=False, source=[src],
            unconfirmed_sources=[src]), lang)
        assert words in s and "exceeded" not in s and "перевищено" not in s
    s = criterion_sentence(_criterion(name="track_shift_sum_y_2m.ws1", value=12002.0,
                                      limit=54890.0, margin=0.78, passed=True, unit="N"), en)
    assert "wheelset ws1:" in s and "12.00\u00a0kN" in s and "54.89\u00a0kN" in s


# -- languages -----------------------------------------------------------------------------

def test_every_text_exists_in_both_languages_with_the_same_placeholders():
    for key, texts in TEXTS.items():
        assert set(texts) == {"en", "uk"}, key
        assert texts["en"].strip() and texts["uk"].strip(), key
        assert placeholders(texts["en"]) == placeholders(texts["uk"]), key
    same = [k for k, v in TEXTS.items() if v["en"] == v["uk"]]
    assert set(same) <= {"col_yq", "ax_yq"}, same


def test_number_notation():
    en, uk = Lang("en"), Lang("uk")
    assert en.num(12345.678, 2) == "12,345.68"
    assert uk.num(12345.678, 2) == "12\u202f345,68"
    assert en.num(1000, 0) == uk.num(1000, 0) == "1000"  # four digits stay whole
    assert uk.pct(0.4302) == "43,0\u00a0%" and en.pct(-0.186, sign=True) == "-18.6\u00a0%"
    assert uk.qty(12.75, "kN") == "12,75\u00a0кН" and en.qty(60, "deg", 1) == "60.0°"
    assert en.sig(1e-6, 2) == "1.0·10⁻⁶"
    assert en.num(-0.0001, 2) == "0.00"
    assert uk.date(date(2024, 3, 5)) == "05.03.2024" and en.date(date(2024, 3, 5)) == "2024-03-05"
    with pytest.raises(ValueError):
        Lang("de")


# -- security ------------------------------------------------------------------------------

def test_autoescaping_turns_markup_into_text():
    env = environment()
    assert env.from_string("{{ x }}").render(x=INJECTION) == (
        "&lt;img src=&#34;file:///etc/passwd&#34;&gt;")
    for name in ("base.html.j2", "simulate.html.j2"):  # every template: autoescape on
        assert env.get_template(name).environment.autoescape is True
    css = _css_string('a"; } </style><img src=x> \\')
    assert '"' not in css[1:-1] and "<" not in css and "}" not in css


def test_fetcher_refuses_files_outside_the_templates_and_the_network(tmp_path):
    fetcher = SafeFetcher()
    for url in ("file:///etc/passwd", "http://127.0.0.1:9/x", "https://example.org/a.css",
                "ftp://127.0.0.1/x", "file://otherhost/etc/passwd",
                (Path(str(templates_dir())) / ".." / "railforce" / "cli.py").as_uri(),
                (Path(str(templates_dir())) / "__init__.py").as_uri(),  # not a served type
                "javascript:alert(1)", "relative.css"):
        with pytest.raises(RefusedURL):
            fetcher.fetch(url)
    assert "file:///etc/passwd" in fetcher.refused and "http://127.0.0.1:9/x" in fetcher.refused
    assert issubclass(RefusedURL, Exception)  # weasyprint skips it (not a fatal BaseException)
    # a link inside the served folder that points outside it is refused too
    root = tmp_path / "root"
    root.mkdir()
    (tmp_path / "secret.css").write_text("body { color: red }")
    (root / "evil.css").symlink_to(tmp_path / "secret.css")
    (root / "ok.css").write_text("p { margin: 0 }")
    own = SafeFetcher(root)
    with pytest.raises(RefusedURL):
        own.fetch((root / "evil.css").as_uri())
    ok = own.fetch((root / "ok.css").as_uri())
    assert ok.content_type == "text/css" and ok.read() == b"p { margin: 0 }"


def test_fetcher_serves_the_stylesheet_and_data_uris():
    fetcher = SafeFetcher()
    css = fetcher.fetch((Path(str(templates_dir())) / "report.css").as_uri())
    assert css.content_type == "text/css" and b"@page" in css.read()
    svg = fetcher.fetch("data:image/svg+xml;base64,PHN2Zy8+")
    assert svg.content_type == "image/svg+xml" and svg.read() == b"<svg/>"
    assert fetcher.fetch("data:,a%20b").read() == b"a b"


class _Counter(http.server.BaseHTTPRequestHandler):
    hits: list[str] = []

    def do_GET(self):  # noqa: N802
        _Counter.hits.append(self.path)
        self.send_response(200)
        self.send_header("Content-Type", "text/css")
        self.end_headers()
        self.wfile.write(b"body { color: red }")

    def log_message(self, *args):
        pass


def test_raw_markup_loads_nothing_even_without_autoescaping(tmp_path):
    """The second line: HTML that names local files and a live loopback server."""
    server = http.server.HTTPServer(("127.0.0.1", 0), _Counter)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    port = server.server_address[1]
    try:
        html = (f'<html><head><link rel="stylesheet" href="http://127.0.0.1:{port}/a.css">'
                '<link rel="stylesheet" href="file:///etc/passwd"></head><body><p>x</p>'
                f'<img src="http://127.0.0.1:{port}/i.png"><img src="file:///etc/passwd">'
                '<a rel="attachment" href="file:///etc/passwd">a</a>'
                '<img src="../railforce/cli.py"></body></html>')
        fetcher = SafeFetcher()
        write_pdf(html, tmp_path / "raw.pdf", fetcher=fetcher)
    finally:
        server.shutdown()
    assert _Counter.hits == []
    assert f"http://127.0.0.1:{port}/a.css" in fetcher.refused
    assert "file:///etc/passwd" in fetcher.refused
    reader = PdfReader(tmp_path / "raw.pdf")
    assert not reader.attachments
    assert b"root:" not in (tmp_path / "raw.pdf").read_bytes()


def test_injected_case_text_appears_as_text_and_loads_nothing(run, tmp_path):
    folder = tmp_path / "injected"
    shutil.copytree(run.folder, folder)
    dump = json.loads((folder / "case.resolved.json").read_text())
    dump["title"] = f"Case {INJECTION}"
    dump["notes"] = '<link rel="attachment" href="file:///etc/passwd"> <b>bold</b>'
    (folder / "case.resolved.json").write_text(json.dumps(dump))
    summary = json.loads((folder / "summary.json").read_text())
    summary["case"]["name"] = dump["title"]
    summary["case"]["sha256"] = dump_sha256(dump)
    (folder / "summary.json").write_text(json.dumps(summary))
    write_manifest(folder, kind="simulate")  # as railforce writes a case with that text
    pdf = tmp_path / "injected.pdf"
    info = render_report(folder, pdf, lang="uk")
    assert info.refused == [] and info.warnings == []
    text = _text(pdf)
    assert INJECTION in text
    assert '<link rel="attachment" href="file:///etc/passwd">' in text and "<b>bold</b>" in text
    assert not PdfReader(pdf).attachments
    assert "root:x" not in text


def test_formula_disagreement_is_stated_from_the_data():
    """The violation sample's numbers: (21) passes criterion (23) where (19) and (22) fail."""
    from railforce.forces import FORMULA_TERMS
    from railforce.report.simulate import conclusion_text

    summary = {
        "directing_force": [{"wheelset": "ws3", "contact_samples": 946, "simulated_max_kN": 125.84,
                             "formulas": {"eq19": {"maximum_kN": 118.81},
                                          "eq20": {"maximum_kN": 45.29},
                                          "eq21": {"maximum_kN": 43.17},
                                          "eq22": {"maximum_kN": 102.89}}}],
        "criteria_all": [
            {"name": "derailment_yq_eq19.ws3", "value": 1.522, "limit": 0.942, "passed": False},
            {"name": "derailment_yq_eq21.ws3", "value": 0.537, "limit": 0.942, "passed": True},
            {"name": "derailment_yq_eq22.ws3", "value": 1.318, "limit": 0.942, "passed": False}],
    }
    terms = {k: {"neglects": list(v.neglects)} for k, v in FORMULA_TERMS.items()}
    fc = formula_conclusion(summary)
    assert (fc.lowest, fc.highest) == ("eq21", "eq19")
    assert fc.below_eq19_kN == pytest.approx(75.64)
    assert fc.below_eq19 == pytest.approx(75.64 / 118.81)
    assert fc.below_simulated_kN == pytest.approx(82.67)
    assert fc.passing == ["eq21"] and fc.failing == ["eq19", "eq22"] and fc.verdicts_differ
    text = " ".join(conclusion_text(fc, Lang("en"), terms))
    assert "formula (21) gives the lowest maximum, 43.17\u00a0kN" in text
    assert "75.64\u00a0kN (63.7\u00a0%) below formula (19)" in text
    assert "DISAGREE" in text and "satisfied with (21) and violated with (19) and (22)" in text
    assert "neglects the lateral creep forces" in text
    uk = " ".join(conclusion_text(fc, Lang("uk"), terms))
    assert "43,17\u00a0кН" in uk and "РІЗНІ" in uk


def test_verdicts_on_unsaturated_creep_are_said_on_the_first_page_and_in_the_warnings():
    """summary.json's verdict_creep_check (criteria whose wheels carried a linear creep force
    above mu Q) becomes a sentence of the answer and the first warning, in both languages."""
    from types import SimpleNamespace as NS

    crit = [_criterion(), _criterion(name="wheel_unloading.ws1.right", value=0.2, limit=0.6,
                                     margin=0.67, passed=True)]
    flagged = [{"criterion": crit[0]["name"], "creep_to_friction_max": 8.063}]
    summary = {"wheelsets": [], "verdict_creep_check": flagged}
    contact = NS(friction_tread=0.25, saturation="none", creep_law="paper")
    for lang, words in ((Lang("en"), "1 of the 2 verdicts rest on creep forces above the "
                                     "friction limit"),
                        (Lang("uk"), "1 з 2 висновків ґрунтуються на силах крипу")):
        assert words in " ".join(overall(crit, lang, flagged))
        assert not any("friction" in x or "тертя" in x for x in overall(crit, lang, []))
        first = _warnings(summary, lang, contact)[0]
        assert "8.06" in first.replace(",", ".") and "polach" in first


def test_a_default_value_written_in_the_case_is_the_case_files_not_the_defaults():
    """300 mm written for a UIC60 rail is not 'the R65 crown radius': the provenance follows
    what the case file wrote (summary.json contact.hertz_given_in_case), and only for older
    folders without it the value's equality with the default."""
    from railforce.case.models import Contact

    contact = Contact.model_validate({"creep_law": "kalker", "hertz": {
        "rail_crown_radius": "300 mm"}}, context=None)
    L = Lang("en")
    written = dict(contact_rows(contact, L, {"hertz_given_in_case": ["rail_crown_radius"]}))
    assert L.t("prov_case") in written["hertz_rail_radius"]
    assert L.t("prov_steel") in written["hertz_young"]
    old = dict(contact_rows(contact, L, {}))
    assert L.t("prov_crown") in old["hertz_rail_radius"]

