"""The report of a case on curved track (issue 14): the track-plan figure, the curve stretches
shaded behind the force plots, and the "Curves" section with summary.json's ``curves`` block,
in English and Ukrainian; a straight case's report has none of them (docs/report.md).

samples/curves/dpkr2-600m-0.7.yaml over 150 m (30 m tangent, an 80 m clothoid, 40 m of the
600 m curve) is simulated once; its English and Ukrainian reports are rendered with every
function that would recompute the curve's numbers made to fail (two PDF renders; the
Ukrainian report is rendered for the ``-m slow`` tests only).
"""

from __future__ import annotations

import base64
import html as html_lib
import json
import re
from datetime import date
from types import SimpleNamespace

import numpy as np
import pytest
import yaml
from conftest import SAMPLES, lateral_sinusoid, paper_case
from pypdf import PdfReader
from test_report import LazyPages
from typer.testing import CliRunner

from railforce.cli import app
from railforce.report import figures
from railforce.report.data import load_stored
from railforce.report.i18n import Lang
from railforce.report.render import render_html, write_pdf

runner = CliRunner()
SVG = re.compile(r'<figure id="([^"]+)">\s*<img src="data:image/svg\+xml;base64,([^"]+)"')
FORCE_FIGURES = ("fig-frame", "fig-creep", "fig-directing", "fig-yq", "fig-yq-formulas")


def _flat(text: str) -> str:
    return re.sub(r"\s+", " ", text)


def _pdf_text(pdf) -> str:
    return _flat("\n".join(page.extract_text() for page in PdfReader(pdf).pages))


def _svg_texts(html: str) -> dict[str, str]:
    """Figure id -> the text of its SVG (labels are text: svg.fonttype none)."""
    return {fid: html_lib.unescape(base64.b64decode(data).decode("utf-8"))
            for fid, data in SVG.findall(html)}


def _simulate(tmp, data, name):
    case = tmp / f"{name}.yaml"
    case.write_text(yaml.safe_dump(data, sort_keys=False))
    folder = tmp / name
    res = runner.invoke(app, ["simulate", str(case), "--out", str(folder), "-q"])
    assert res.exit_code == 0, res.output
    return folder, json.loads((folder / "summary.json").read_text())


def _forbid_recomputation(monkeypatch):
    """Every function that computes the curves block or the design geometry, assembles a
    vehicle or evaluates a run fails: the report must read the files only."""
    import railforce.curving
    import railforce.evaluation
    import railforce.simulation
    import railforce.vehicle

    def forbidden(*args, **kwargs):
        raise AssertionError("the report recomputed something")

    for module, name in ((railforce.curving, "curve_block"),
                         (railforce.simulation, "design_geometry"),
                         (railforce.vehicle, "assemble"),
                         (railforce.evaluation, "evaluate")):
        monkeypatch.setattr(module, name, forbidden)


@pytest.fixture(scope="module")
def curve(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("report-curve")
    data = yaml.safe_load((SAMPLES / "curves" / "dpkr2-600m-0.7.yaml").read_text())
    data["distance"] = "150 m"
    folder, summary = _simulate(tmp, data, "curve")
    assert summary["curves"] and summary["curves"][0]["wheelsets"][-1]["samples"] > 0

    def render(lang):  # with every function that would recompute the curve made to fail
        with pytest.MonkeyPatch.context() as mp:
            _forbid_recomputation(mp)
            html, kind, warnings = render_html(folder, lang=lang, report_date=date(2024, 1, 2))
            assert kind == "simulate" and warnings == []
            write_pdf(html, tmp / f"{lang}.pdf")
        return SimpleNamespace(html=html, text=_pdf_text(tmp / f"{lang}.pdf"),
                               svg=_svg_texts(html))

    # the English report at once, the Ukrainian one when a test first reads it
    return SimpleNamespace(folder=folder, summary=summary,
                           reports=LazyPages(render, en=render("en")))


#: the tests of the Ukrainian report (~15 s more: its HTML, its PDF read back) run with
#: -m slow; a Ukrainian PDF renders by default in test_report.py
LANGS = ["en", pytest.param("uk", marks=pytest.mark.slow)]


#: summary.json key of a wheelset's pair -> decimals the report shows (docs/report.md)
PAIRS = {"guiding_force_kN": 2, "outer_y_q": 3, "outer_wheel_load_kN": 2,
         "inner_wheel_load_kN": 2, "inner_unloading": 3, "lateral_shift_outward_mm": 2,
         "angle_of_attack_mrad": 2}


@pytest.mark.parametrize("lang", LANGS)
def test_the_curve_table_shows_the_curves_block_as_summary_json_holds_it(curve, lang):
    L = Lang(lang)
    text = curve.reports[lang].text
    assert L.t("r_curves") in text and L.t("r_histories_curved") in text
    for c in curve.summary["curves"]:
        for value in (L.qty(c["radius_m"], "m", 1), L.qty(c["cant_mm"], "mm", 1),
                      L.qty(c["unbalanced_acceleration_m_s2"], "m/s2", 3),
                      L.qty(c["cant_deficiency_mm"], "mm", 1),
                      f"{L.num(c['from_m'], 2)} – {L.qty(c['to_m'], 'm', 2)}",
                      L.t(f"hand_{c['hand']}")):
            assert _flat(value) in text, value
        limit = c["unbalanced_acceleration_limit_1520"]
        assert _flat(L.qty(limit["limit_m_s2"], "m/s2", 1)) in text
        word = "EXCEEDED" if limit["exceeded"] else "not exceeded"
        assert (word if lang == "en" else {"EXCEEDED": "ПЕРЕВИЩЕНО",
                                           "not exceeded": "не перевищено"}[word]) in text
        # every row of the table: the wheelsets' 50 % and extreme values, in order
        samples = " ".join(L.num(w["samples"], 0) for w in c["wheelsets"])
        assert samples in text
        for key, decimals in PAIRS.items():
            row = " ".join(L.num(w[key][k], decimals) for w in c["wheelsets"]
                           for k in ("quasi_static", "extreme"))
            assert row in text, (key, row)


@pytest.mark.parametrize("lang", LANGS)
def test_the_track_plan_and_the_shading_of_every_force_plot(curve, lang):
    L = Lang(lang)
    report = curve.reports[lang]
    assert 'id="fig-track-plan"' in report.html
    plan = report.svg["fig-track-plan"]
    for key in ("ax_curvature", "ax_cant", "ax_unbalanced", "lg_circular", "lg_transition"):
        assert L.t(key) in plan, key
    assert L.t("lg_unbalanced_limit", value=L.qty(0.7, "m/s2", 1)) in plan
    for fid in FORCE_FIGURES + ("fig-irr",):
        assert L.t("lg_circular") in report.svg[fid], fid
        assert L.t("lg_transition") in report.svg[fid], fid
    assert L.t("al_transition", shape=L.t("al_clothoid")) in report.text  # the sections


def test_the_shaded_stretches_are_those_of_the_stored_files(curve):
    """Circular: where the wheelset's track position lies in the curve of summary.json;
    transition: in the transition of the resolved case's alignment (30 to 110 m), not where
    the stored curvature merely differs from zero (it carries round-off on the tangent)."""
    stored = load_stored(curve.folder)
    c = curve.summary["curves"][0]
    assert (c["from_m"], c["to_m"]) == (110.0, 710.0)
    for i in range(len(stored.wheelsets)):
        circular, transition = figures.curve_masks(stored, i)
        pos = stored.positions[:, i]
        assert np.array_equal(circular, (pos >= 110.0) & (pos < 710.0))
        assert np.array_equal(transition, (pos >= 30.0) & (pos < 110.0))
        assert np.count_nonzero(circular) >= c["wheelsets"][i]["samples"]


def test_a_straight_case_has_no_curve_section_figure_or_shading(curve, tmp_path):
    data = paper_case(distance="40 m", track_irregularities=[
        lateral_sinusoid(amplitude="6 mm", start="5 m", fade_in="10 m")])
    folder, summary = _simulate(tmp_path, data, "straight")
    assert "curves" not in summary
    html, _, _ = render_html(folder, report_date=date(2024, 1, 2))
    L = Lang("en")
    text = _flat(html_lib.unescape(re.sub(r"<[^>]+>", " ", html)))
    assert 'id="fig-track-plan"' not in html and L.t("r_curves") not in text
    assert L.t("in_alignment") not in text and L.t("r_histories") in text
    assert L.t("r_histories_curved") not in text
    svg = _svg_texts(html)
    assert set(FORCE_FIGURES) <= set(svg)
    for fid, content in svg.items():
        assert L.t("lg_circular") not in content and L.t("lg_transition") not in content, fid
    # ... while the curved case has them (this test fails where curves are not reported)
    assert 'id="fig-track-plan"' in curve.reports["en"].html


def test_a_curves_block_without_what_the_report_reads_is_named(curve):
    """A hand-edited curves block: every key the report reads and does not find is named
    (exit 1 through check_summary / FolderError, never a traceback or a blank cell)."""
    from railforce.report.data import check_summary

    summary = json.loads(json.dumps(curve.summary))
    del summary["curves"][0]["radius_m"]
    summary["curves"][0]["wheelsets"][1]["guiding_force_kN"] = 5.0
    del summary["curves"][0]["wheelsets"][2]["angle_of_attack_mrad"]["extreme"]
    found = {p.path: p.message for p in check_summary(summary, "summary.json")}
    assert "missing" in found["curves[0].radius_m"]
    assert "object" in found["curves[0].wheelsets[1].guiding_force_kN"]
    assert "missing" in found["curves[0].wheelsets[2].angle_of_attack_mrad.extreme"]
    assert check_summary(curve.summary, "summary.json") == []


@pytest.mark.parametrize("lang", LANGS)
def test_the_model_section_describes_curved_track(curve, lang):
    # on 1ce1c6b the model section of a curve case said "running at constant speed on
    # straight track" and listed "Curves and cant" first among what the model does not cover
    L = Lang(lang)
    text = curve.reports[lang].text
    straight, curved = L.t("m_scope"), L.t("m_scope_curved")
    d = next(i for i, (a, b) in enumerate(zip(straight, curved, strict=False)) if a != b)
    assert _flat(curved[d:d + 40]) in text
    assert _flat(straight[d:d + 25]) not in text        # "straight track"
    not_covered = L.t("m_not").split("; ")
    assert len(not_covered) == 7
    assert not_covered[0] not in text                   # curves and cant
    assert _flat(not_covered[1]).capitalize() in text   # traction and braking, first now
