"""The shipped samples end to end, as CI must run them (issue 11, "a test matrix in CI").

- every shipped case and sweep file validates (``railforce validate``);
- the investigation sample (recorded noisy track, defects, worn flanges) runs as shipped and
  its report renders in English and Ukrainian, page 1 giving the verdict and what it rests on;
- one ``railforce critical`` search per track type (sinusoid, isolated defect, random track,
  measured track): every evaluation is in the answer with a state (none dropped), and a run
  in which a wheel lifted is a violation, never a pass.

Every report of the samples in ``samples/*.yaml`` is rendered by test_report_samples.py; the
paper's sweeps run in test_batch.py and docs/paper-sweeps.md.
"""

from __future__ import annotations

import json
import re
import shutil

import pytest
import yaml
from conftest import SAMPLES
from pypdf import PdfReader
from typer.testing import CliRunner

from railforce.cli import app

runner = CliRunner()
INVESTIGATION = SAMPLES / "investigation" / "investigation.yaml"


def _flat(text: str) -> str:
    return re.sub(r"\s+", " ", text)


def test_every_shipped_case_and_sweep_validates():
    files = sorted(str(p) for p in SAMPLES.rglob("*.yaml"))
    assert len(files) >= 16
    res = runner.invoke(app, ["validate", *files])
    assert res.exit_code == 0, res.output


def _shipped_cases() -> list[str]:
    from railforce.case.sweep import is_sweep_data

    return sorted(str(p.relative_to(SAMPLES)) for p in SAMPLES.rglob("*.yaml")
                  if not is_sweep_data(yaml.safe_load(p.read_text())))


#: the curve samples, shortened so that every wheelset still runs in the (first) circular
#: curve; as shipped they run in test_curve_samples.py (-m slow), against their headers
CURVE_DISTANCE = {
    "curves/dpkr2-600m-balance.yaml": "140 m", "curves/dpkr2-600m-0.7.yaml": "140 m",
    "curves/dpkr2-600m-1.2.yaml": "140 m",    # the curve begins at 110 m
    "curves/dpkr2-300m-twist.yaml": "122 m",  # ws4 (19.56 m behind) past the twist at 102 m
    "curves/dpkr2-s-curve.yaml": "130 m",     # the left curve, 90-210 m (both as shipped: slow)
    "curves/manchester-1200m.yaml": "160 m",  # at 130 m; 21.56 m from ws1 to ws4
}
#: 15 s simulated even shortened (8 m/s), and the climb contact's samples (6-25 min each,
#: docs/climb.md 7.7): -m slow
SLOW_CASES = {"curves/dpkr2-300m-twist.yaml", "dpkr2-spread-worn.yaml",
              "dpkr2-spread-new.yaml"}


@pytest.mark.parametrize("name", [pytest.param(n, marks=pytest.mark.slow) if n in SLOW_CASES
                                  else n for n in _shipped_cases()])
def test_every_shipped_case_simulates_to_a_verdict(name, tmp_path):
    """Every case sample through ``railforce simulate`` (shortened where its irregularities
    allow, test_report_samples.DISTANCE, and the curve samples CURVE_DISTANCE; the report of
    each is rendered there, in both languages, with -m slow): a verdict with its evaluated
    stretch, and a manifest; a curve sample also its curves block, every wheelset in it."""
    from test_report_samples import DISTANCE

    src = SAMPLES / name
    data = yaml.safe_load(src.read_text())
    if src.name in DISTANCE:
        data["distance"] = DISTANCE[src.name]
    if name in CURVE_DISTANCE:
        data["distance"] = CURVE_DISTANCE[name]
    data.setdefault("solver", {})["output_step"] = "5 ms"
    for f in src.parent.glob("*.csv"):
        shutil.copy(f, tmp_path / f.name)
    if (src.parent / "profiles").is_dir():  # profile files a case names (samples/profiles/)
        shutil.copytree(src.parent / "profiles", tmp_path / "profiles")
    case = tmp_path / src.name
    case.write_text(yaml.safe_dump(data, sort_keys=False))
    out = tmp_path / "out"
    res = runner.invoke(app, ["simulate", str(case), "--out", str(out), "-q", "--no-histories"])
    assert res.exit_code == 0, res.output
    summary = json.loads((out / "summary.json").read_text())
    assert summary["verdict"]["status"] in ("satisfied", "violated", "undetermined")
    assert summary["verdict"]["evaluated_stretch"]["to_x_m"] >= \
        summary["verdict"]["evaluated_stretch"]["from_x_m"]
    assert (out / "manifest.json").is_file()
    assert "VERDICT" in res.output.upper() and "(raw)" in res.output
    if name.startswith("curves/"):
        assert name in CURVE_DISTANCE, f"{name}: give it a short distance in CURVE_DISTANCE"
        assert all(w["samples"] > 0 for w in summary["curves"][0]["wheelsets"]), name


@pytest.fixture(scope="module")
def investigation(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("investigation")
    out, en, uk = tmp / "out", tmp / "en.pdf", tmp / "uk.pdf"
    res = runner.invoke(app, ["simulate", str(INVESTIGATION), "--out", str(out), "--report",
                              str(en), "-q"])
    assert res.exit_code == 0, res.output
    res = runner.invoke(app, ["report", str(out), "--out", str(uk), "--lang", "uk"])
    assert res.exit_code == 0, res.output
    return json.loads((out / "summary.json").read_text()), en, uk


def test_the_investigation_sees_both_defects_with_every_wheelset(investigation):
    summary, _, _ = investigation
    case = yaml.safe_load(INVESTIGATION.read_text())
    defects = [i for i in case["track"]["irregularities"] if i["type"] == "defect"]
    stretch = summary["verdict"]["evaluated_stretch"]["per_wheelset"]
    for d in defects:
        centre = float(d["position"].split()[0])
        half = 0.5 * float(d["length"].split()[0])
        for ws in stretch:
            assert ws["from_x_m"] <= centre - half and ws["to_x_m"] >= centre + half, ws
    assert summary["verdict"]["assumptions"]["saturation"] == "polach"
    assert summary["verdict"]["assumptions"]["creep_law"] == "kalker"


@pytest.mark.parametrize("lang", ["en", "uk"])
def test_the_investigation_report_states_verdict_and_assumptions(investigation, lang):
    summary, en, uk = investigation
    first = _flat(PdfReader(en if lang == "en" else uk).pages[0].extract_text())
    a = summary["verdict"]["assumptions"]
    assert str(a["parameters_assumed"]) in first and str(a["parameters_total"]) in first
    assert ("Polach" if lang == "en" else "Полах") in first


SEARCHES = {
    # track type -> (case file, extra --set, --vary, from, to)
    "sinusoid": ("dpkr2-straight.yaml", ["distance=100 m"], "speed", "20 m/s", "50 m/s"),
    "defect": ("track-defect.yaml", ["distance=115 m"], "speed", "20 m/s", "45 m/s"),
    "psd": ("track-psd.yaml", ["distance=60 m"], "speed", "20 m/s", "45 m/s"),
    "measured": ("investigation/investigation.yaml", [], "speed", "120 km/h", "160 km/h"),
}


@pytest.mark.parametrize("kind", sorted(SEARCHES))
def test_one_critical_search_per_track_type(kind, tmp_path):
    name, sets, vary, low, high = SEARCHES[kind]
    src = SAMPLES / name
    case = tmp_path / src.name
    shutil.copy(src, case)
    for data in src.parent.glob("*.csv"):  # measured files, beside the case as shipped
        shutil.copy(data, tmp_path / data.name)
    out = tmp_path / "search"
    args = ["critical", str(case), "--criterion", "any", "--vary", vary, "--from", low,
            "--to", high, "--scan", "3", "--per-iteration", "1", "--out", str(out), "-q"]
    for s in sets:
        args += ["--set", s]
    res = runner.invoke(app, args)
    assert res.exit_code in (0, 3), res.output
    search = json.loads((out / "search.json").read_text())
    evaluations = search["evaluations"]
    assert len(evaluations) >= 3
    assert sum(search["counts"].values()) == len(evaluations)  # nothing dropped
    for e in evaluations:
        assert e["state"] in ("satisfied", "violated", "undetermined")
        if e.get("first_event_kind") in ("wheel_lift", "flange_overrun"):
            assert e["state"] == "violated", e
    if search["status"] == "not_violated":
        assert all(e["state"] == "satisfied" for e in evaluations)
    if kind == "measured":
        # the 15 mm level dip over 3 m lifts a wheel at 160 km/h: a violation
        top = max(evaluations, key=lambda e: e["value"])
        assert top["first_event_kind"] == "wheel_lift" and top["state"] == "violated"
