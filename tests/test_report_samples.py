"""railforce report for every shipped sample: every irregularity type, both languages.

Each sample of ``samples/*.yaml`` is simulated as shipped (creep law, vehicle, track) with a
shorter ``distance`` where that keeps its irregularities inside the run (and an output step of
5 ms), by ``railforce simulate CASE --out DIR --report en.pdf``; ``railforce report DIR --lang
uk`` renders the Ukrainian one. The PDF text is read back with pypdf: the irregularities are
described by type with what defines them (a defect's shape, signed amplitude, length and
position; a random track's spectrum, grade and seed; a measured file's name, sha256 and rows),
and page 1 states the run verdict with what it rests on.

In the default run the random track renders here in English (in Ukrainian with -m slow), and
measured geometry with defects renders in both languages in test_sample_matrix.py (the
investigation sample); every sample is a ``slow`` test here. On 4a6a0fe every report here
but a plain sinusoid's crashed with ``KeyError: 'type_defect'`` (``'type_psd'``,
``'type_measured'``).
"""

from __future__ import annotations

import hashlib
import re
import shutil
from pathlib import Path
from types import SimpleNamespace

import pytest
import yaml
from conftest import SAMPLES
from pypdf import PdfReader
from test_report import LazyPages, _report_uk, _simulate_and_report
from typer.testing import CliRunner

from railforce.report.i18n import Lang
from railforce.track.measured import DEFAULT_BAND

runner = CliRunner()

#: sample -> distance of the test run (the irregularities stay inside it)
DISTANCE = {
    "criteria-safe.yaml": "80 m", "criteria-violation.yaml": "80 m",
    "dpkr2-kalker.yaml": "80 m", "dpkr2-straight.yaml": "80 m",
    "dpkr2-profiles.yaml": "80 m",
    # the climb contact's wide-gauge pair: as shipped (the spread must reach every wheelset)
    "dpkr2-spread-worn.yaml": "72 m", "dpkr2-spread-new.yaml": "72 m",
    # the defect spans 34-46 m; the last wheelset must pass it
    "dpkr2-defect-new.yaml": "70 m", "dpkr2-defect-worn.yaml": "70 m",
    "dpkr2-vertical-lateral.yaml": "80 m", "manchester-1435.yaml": "80 m",
    "track-defect.yaml": "120 m",  # the twist ends at 91 m; the trailing wheelset must pass it
    "track-measured.yaml": "80 m",
    "track-measured-plus-defect.yaml": "130 m",  # the extra kink spans 96-104 m
    "track-psd.yaml": "60 m",
}
#: the default run (with the investigation in test_sample_matrix.py: every track type)
DEFAULT = ("track-psd.yaml",)


def _flat(text: str) -> str:
    return re.sub(r"\s+", " ", text)


def _pages(pdf: Path) -> list[str]:
    return [_flat(p.extract_text()) for p in PdfReader(pdf).pages]


def _report(tmp: Path, name: str, uk: bool = True) -> SimpleNamespace:
    """The sample's run and its PDFs' pages; with ``uk=False`` the Ukrainian PDF is rendered
    when a test first reads its pages."""
    data = yaml.safe_load((SAMPLES / name).read_text())
    data["distance"] = DISTANCE[name]
    data.setdefault("solver", {})["output_step"] = "5 ms"
    data.setdefault("output", {})["histories"] = True
    for irr in data["track"]["irregularities"]:
        if irr.get("type") == "measured":
            shutil.copy(SAMPLES / irr["file"], tmp / irr["file"])
    if (data.get("contact") or {}).get("profiles"):  # profile files named from the case
        shutil.copytree(SAMPLES / "profiles", tmp / "profiles")
    _, folder, en, uk_pdf, summary = _simulate_and_report(tmp, data, name, uk=uk)
    def read(lang):
        assert lang == "uk", lang
        return _pages(_report_uk(folder, uk_pdf))

    pages = LazyPages(read, en=_pages(en))
    if uk:
        pages["uk"] = _pages(uk_pdf)
    return SimpleNamespace(name=name, data=data, tmp=tmp, folder=folder, summary=summary,
                           pages=pages)


def _mm(lang: Lang, value: str) -> str:
    """A written length (``"-5 mm"``) as the report writes an amplitude: signed, in mm."""
    number, unit = value.split()
    mm = float(number) * {"mm": 1.0, "m": 1e3, "cm": 10.0}[unit]
    return f"{lang.num(mm, 2, sign=True)}\u00a0{lang.unit('mm')}"


def _m(lang: Lang, value: str | float, decimals: int = 1) -> str:
    if isinstance(value, str):
        number, unit = value.split()
        value = float(number) * {"m": 1.0, "mm": 1e-3}[unit]
    return lang.qty(value, "m", decimals)


def _check_irregularities(r: SimpleNamespace, lang: Lang) -> None:
    """Every irregularity of the case is described in the PDF by what defines it."""
    text = " ".join(r.pages[lang.code])
    t = lang.t
    for irr in r.data["track"]["irregularities"]:
        kind = irr["type"]
        assert _flat(t(f"type_{kind}")) in text, kind
        if kind == "sinusoid":
            amp = float(irr["amplitude"].split()[0])
            assert _flat(f"H = {lang.qty(amp, 'mm', 2)}") in text
            assert _flat(f"L = {_m(lang, irr['wavelength'], 2)}") in text
        elif kind == "defect":
            assert _flat(_mm(lang, irr["amplitude"])) in text, irr
            assert _flat(_m(lang, irr["position"])) in text
            assert _flat(_m(lang, irr["length"])) in text
            negative = irr["amplitude"].startswith("-")
            first = {  # the word that names the shape
                "kink": t("shape_kink").split("(")[0].strip(),
                "cusp": t("shape_cusp").split("(")[0].strip(),
                "twist": t("shape_twist").split(":")[0],
                "cosine": t("sense_dip" if negative else "sense_bump") if irr.get(
                    "plane") == "vertical" else t("sense_right" if negative else "sense_left"),
                "gauge": t("sense_narrowing" if negative else "sense_widening"),
            }[irr["shape"]]
            assert _flat(first) in text, (irr["shape"], first)
            half = float(irr["length"].split()[0]) / 2
            centre = float(irr["position"].split()[0])
            assert _flat(f"s = {_m(lang, centre - half)}") in text  # where it begins
        elif kind == "psd":
            grade = irr.get("fra_class") or irr.get("erri_disturbance")
            words = (t("psd_fra", grade=grade) if irr["spectrum"] == "fra"
                     else t(f"psd_erri_{grade}"))
            assert _flat(words) in text
            assert _flat(f"{irr['seed']}") in text
            assert _flat(_m(lang, irr["shortest_wavelength"], 3)) in text
        elif kind == "measured":
            raw = (SAMPLES / irr["file"]).read_bytes()
            flat = re.sub(r"\s+", "", text)
            assert _flat(irr["file"]) in text and hashlib.sha256(raw).hexdigest() in flat
            rows = len([line for line in raw.decode().splitlines()  # the header, comments
                        if line.strip() and not line.startswith("#")]) - 1
            assert _flat(lang.num(rows, 0)) in text
            band = irr.get("band", DEFAULT_BAND)
            assert (_flat(t("band_none")) in text if band == "none" else
                    f"{band}" in text and "EN 13848-1" in text)


def _check_first_page(r: SimpleNamespace, lang: Lang) -> None:
    """Page 1 states the run verdict, with what it rests on."""
    page1 = r.pages[lang.code][0]
    t = lang.t
    verdict = r.summary["verdict"]
    status = verdict["status"]
    assert _flat(t("v_title")) in page1 and _flat(t(f"v_{status}")) in page1
    for other in {"satisfied", "violated", "undetermined"} - {status}:
        assert _flat(t(f"v_{other}")) not in page1
    if status != "satisfied":
        assert _flat(t("overall_pass", n=len(r.summary["criteria"]))) not in page1
    stretch = verdict["evaluated_stretch"]
    assert _flat(lang.qty(stretch["from_x_m"], "m", 1)) in page1
    assert _flat(lang.qty(stretch["to_x_m"], "m", 1)) in page1
    a = verdict["assumptions"]
    assert _flat(t("v_params_text", a=a["parameters_assumed"], n=a["parameters_total"])) \
        in page1
    assert _flat(t(f"law_short_{a['creep_law']}")) in page1
    assert _flat(t(f"sat_name_{a['saturation']}")) in page1
    creep = t("v_creep_yes", k=len(r.summary.get("verdict_creep_check") or []))
    assert (_flat(creep) in page1) == bool(verdict["creep_above_friction"])
    if verdict["first_event"]:
        assert _flat(lang.qty(verdict["first_event"]["x_m"], "m", 2)) in page1
    else:
        assert _flat(t("v_validity_ok")) in page1


@pytest.fixture(scope="module", params=DEFAULT)
def default_run(request, tmp_path_factory):
    return _report(tmp_path_factory.mktemp(request.param.split(".")[0]), request.param,
                   uk=False)


#: the Ukrainian report of the random track (~17 s more: its PDF, read back) with -m slow; a
#: Ukrainian report renders by default in test_report.py and test_sample_matrix.py
LANGS = ["en", pytest.param("uk", marks=pytest.mark.slow)]


@pytest.mark.parametrize("lang", LANGS)
def test_every_track_type_renders_with_its_description(default_run, lang):
    _check_irregularities(default_run, Lang(lang))


@pytest.mark.parametrize("lang", LANGS)
def test_page_one_states_the_run_verdict_and_what_it_rests_on(default_run, lang):
    _check_first_page(default_run, Lang(lang))


@pytest.mark.slow  # reads the Ukrainian PDF (see LANGS)
def test_ukrainian_report_is_ukrainian(default_run):
    uk = " ".join(default_run.pages["uk"])
    en = " ".join(default_run.pages["en"])
    assert len(re.findall(r"[А-Яа-яІіЇїЄєҐґ]", uk)) > 3000
    assert not re.findall(r"[А-Яа-яІіЇїЄєҐґ]", en)


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(DISTANCE))
def test_every_sample_renders_in_both_languages(name, tmp_path):
    assert (SAMPLES / name).is_file()
    r = _report(tmp_path, name)
    for lang in ("en", "uk"):
        _check_irregularities(r, Lang(lang))
        _check_first_page(r, Lang(lang))


def test_every_sample_is_in_the_list():
    assert sorted(DISTANCE) == sorted(p.name for p in SAMPLES.glob("*.yaml"))
    assert set(DEFAULT) <= set(DISTANCE)


def test_every_irregularity_type_and_shape_is_described_in_both_languages(resolve):
    """The rows of the irregularity table, generated from the case's models: every defect
    shape, a sinusoid with a finite length, an ERRI random track and a measured file."""
    from railforce.case.models import Defect, RandomTrack, Sinusoid
    from railforce.report.simulate import irregularity_row

    defects = {
        "kink": {"plane": "lateral", "amplitude": "12 mm", "length": "10 m"},
        "cusp": {"plane": "lateral", "rail": "left", "amplitude": "-8 mm", "length": "4 m"},
        "cosine": {"plane": "vertical", "rail": "right", "amplitude": "-20 mm",
                   "length": "6 m", "base": "2 m"},
        "twist": {"amplitude": "15 mm", "length": "12 m", "base": "3 m"},
        "gauge": {"rail": "both", "amplitude": "10 mm", "length": "16 m", "base": "4 m"},
    }
    sinusoid = Sinusoid.model_validate({
        "type": "sinusoid", "plane": "vertical", "rail": "left", "amplitude": "5 mm",
        "wavelength": "20 m", "start": "10 m", "fade_in": "5 m", "length": "40 m"})
    psd = RandomTrack.model_validate({
        "type": "psd", "spectrum": "erri", "erri_disturbance": "high",
        "components": ["alignment", "gauge"], "shortest_wavelength": "3 m",
        "longest_wavelength": "70 m", "seed": 7, "start": "10 m", "length": "200 m"})
    measured = resolve(yaml.safe_load((SAMPLES / "track-measured.yaml").read_text())
                       ).track.irregularities[0]
    sha = hashlib.sha256((SAMPLES / "track-measured.csv").read_bytes()).hexdigest()
    for lang in (Lang("en"), Lang("uk")):
        t = lang.t
        for shape, fields in defects.items():
            irr = Defect.model_validate({"type": "defect", "shape": shape,
                                         "position": "50 m", **fields})
            row = irregularity_row(irr, lang)
            assert row["type"] == t("type_defect")
            assert _mm(lang, fields["amplitude"]) in row["what"]
            assert f"s = {_m(lang, 50.0)}" in row["what"]
            half = float(fields["length"].split()[0]) / 2
            assert _m(lang, 50 - half) in row["what"] and _m(lang, 50 + half) in row["what"]
            if shape in ("kink", "cusp"):
                assert _m(lang, 0.5, 2) in row["what"]  # the rounding
            else:
                assert _m(lang, float(fields["base"].split()[0]), 2) in row["what"]
        assert t("sense_dip") in irregularity_row(Defect.model_validate({
            "type": "defect", "shape": "cosine", "plane": "vertical", "amplitude": "-20 mm",
            "length": "6 m", "position": "50 m"}), lang)["what"]
        assert t("sense_widening") in irregularity_row(Defect.model_validate({
            "type": "defect", "shape": "gauge", "amplitude": "10 mm", "length": "6 m",
            "position": "50 m"}), lang)["what"]
        assert t("rail_split") == irregularity_row(Defect.model_validate({
            "type": "defect", "shape": "twist", "amplitude": "10 mm", "length": "6 m",
            "base": "2 m", "position": "50 m"}), lang)["rail"]
        row = irregularity_row(sinusoid, lang)
        assert row["plane"] == t("plane_vertical") and row["rail"] == t("rail_left")
        assert t("irr_sinusoid_end", full_to=_m(lang, 50.0), length=_m(lang, 40.0),
                 end=_m(lang, 55.0)) in row["what"]
        row = irregularity_row(psd, lang)
        assert row["type"] == t("type_psd") and row["plane"] == t("plane_lateral")
        assert t("psd_erri_high") in row["what"] and "7" in row["what"]
        assert t("comp_alignment") in row["what"] and t("comp_gauge") in row["what"]
        assert f"{_m(lang, 3.0, 3)}" in row["what"] and _m(lang, 210.0) in row["what"]
        row = irregularity_row(measured, lang)
        assert row["type"] == t("type_measured") and row["plane"] == t("plane_both")
        assert "track-measured.csv" in row["what"] and sha in row["what"]
        assert t("band_en", band=DEFAULT_BAND, lat=f"3{',0' if lang.code == 'uk' else '.0'} "
                 f"… {_m(lang, 70.0)}", ver=f"3{',0' if lang.code == 'uk' else '.0'} … "
                 f"{_m(lang, 70.0)}") in row["what"]
        assert "ALN_L_mm" in row["what"]
