"""The run verdict on page 1 of a simulate report: satisfied, violated or UNDETERMINED, why,
the first validity event, the evaluated stretch, creep above mu Q and the assumptions.

One run makes a wheel lift: the paper's case at 40 m/s over a -20 mm, 1.5 m raised-cosine dip
of the left rail (docs/track.md), 60 m. Its PDFs in both languages (the Ukrainian one with
-m slow) must name the lift with its position, the evaluated stretch that ends before it, and
count the criteria left undetermined by it; the pure functions are tested on summaries
written by hand, including one of an older railforce without the verdict block (the fallback).
"""

from __future__ import annotations

import re
from types import SimpleNamespace

import pytest
from conftest import paper_case
from pypdf import PdfReader
from test_report import LazyPages, _report_uk, _simulate_and_report
from typer.testing import CliRunner

from railforce.report.i18n import Lang
from railforce.report.simulate import (
    criterion_row,
    criterion_sentence,
    overall,
    run_verdict,
    verdict_texts,
)

runner = CliRunner()


def _flat(text: str) -> str:
    return re.sub(r"\s+", " ", text)


@pytest.fixture(scope="module")
def lift(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("report-lift")
    data = paper_case(speed="40 m/s", distance="60 m", track_irregularities=[
        {"type": "defect", "shape": "cosine", "plane": "vertical", "rail": "left",
         "amplitude": "-20 mm", "length": "1.5 m", "position": "30 m"}])
    data["solver"]["output_step"] = "5 ms"
    _, folder, en, uk, summary = _simulate_and_report(tmp, data, "lift.yaml", uk=False)

    def pages(lang):  # the Ukrainian PDF rendered when a test reads it (-m slow)
        pdf = en if lang == "en" else _report_uk(folder, uk)
        return [_flat(p.extract_text()) for p in PdfReader(pdf).pages]

    return SimpleNamespace(summary=summary, pages=LazyPages(pages, en=pages("en")))


# the Ukrainian report (~11 s more): -m slow; test_report.py renders a Ukrainian PDF by default
@pytest.mark.parametrize("lang", ["en", pytest.param("uk", marks=pytest.mark.slow)])
def test_a_lifted_wheel_is_named_on_page_one_with_its_position(lift, lang):
    L = Lang(lang)
    verdict = lift.summary["verdict"]
    event = verdict["first_event"]
    assert event and event["kind"] == "wheel_lift"  # the case does what it is made for
    page1 = lift.pages[lang][0]
    assert _flat(L.t(f"v_{verdict['status']}")) in page1
    assert verdict["status"] != "satisfied"
    assert _flat(L.t("event_wheel_lift")) in page1
    assert _flat(L.qty(event["x_m"], "m", 2)) in page1
    assert _flat(L.t("where_wheel", ws=event["wheelset"], side=L.t(event["wheel"]))) in page1
    stretch = verdict["evaluated_stretch"]
    assert _flat(L.qty(stretch["to_x_m"], "m", 1)) in page1  # the stretch ends before it
    # the deciding criteria (the informative ones are named apart)
    criteria = [c for c in lift.summary["criteria"] if c.get("decides_verdict") is not False]
    open_ = [c for c in criteria if c.get("state") == "undetermined"]
    if open_:
        text = " ".join(lift.pages[lang])
        assert _flat(L.t("overall_undetermined", k=len(open_), n=len(criteria), names=""))[
            :20] in page1
        assert _flat(L.t("undetermined")) in text
    assert _flat(L.t("overall_pass", n=len(criteria))) not in page1


def _c(name, passed=True, state=None, margin=0.3, **kw):
    c = {"name": name, "value": 0.5, "limit": 0.9, "margin": margin, "passed": passed,
         "comparison": "<=", "unit": "-", "confirmed": True,
         "source": [{"standard": "EN 14363", "edition": "2016", "confirmed": True}],
         "details": {}}
    if state:
        c["state"] = state
    c.update(kw)
    return c


def _summary(criteria, events=None, **more):
    s = {"criteria": criteria, "wheelsets": [{"name": "ws1"}, {"name": "ws2"}],
         "evaluation": {"from_x_m": 40.0, "from_t_s": 1.0, "to_t_s": 3.0},
         "verdict_creep_check": []}
    if events is not None:
        s["events"] = events
    s.update(more)
    return s


EVENT = {"kind": "wheel_climb", "x_m": 55.25, "t_s": 1.84, "wheelset": "ws1", "wheel": "right",
         "message": "wheel climb"}


def test_an_older_summary_with_a_validity_event_is_undetermined_not_satisfied():
    """A summary written before the verdict block: every criterion passed, but the model left
    its range: the run verdict is undetermined, and "all satisfied" is not said."""
    summary = _summary([_c("derailment_yq_2m.ws1.left"), _c("wheel_unloading.ws1.left")],
                       events=[EVENT])
    block = run_verdict(summary, counts=(3, 10), lag=[0.0, 2.5], to_x=90.0)
    assert block["status"] == "undetermined" and block["first_event"] == EVENT
    assert block["evaluated_stretch"]["per_wheelset"][1] == {
        "wheelset": "ws2", "from_x_m": 37.5, "to_x_m": 87.5}
    for lang in (Lang("en"), Lang("uk")):
        lines = overall(summary["criteria"], lang, [], block["status"])
        assert lang.t("overall_pass", n=2) not in lines
        texts = verdict_texts(block, lang, n_criteria=2)
        assert texts["headline"] == lang.t("v_undetermined")
        facts = {f["label"]: f["value"] for f in texts["facts"]}
        assert lang.qty(55.25, "m", 2) in facts[lang.t("v_validity")]
        assert "ws2 s = " + lang.num(37.5, 1) in facts[lang.t("v_stretch")]
        assert lang.num(3, 0) in facts[lang.t("v_params")]
    # without events nor the block: satisfied; with a violated criterion: violated
    assert run_verdict(_summary([_c("a.ws1.left")], events=[]))["status"] == "satisfied"
    assert run_verdict(_summary([_c("a.ws1.left", passed=False, margin=-0.1)],
                                events=[]))["status"] == "violated"
    assert run_verdict(_summary([], events=[]))["status"] == "undetermined"


def test_the_stored_verdict_block_is_read_as_written():
    block = {"status": "undetermined", "reasons": ["the stretch evaluated is too short"],
             "violated": [], "undetermined": ["wheel_unloading.ws1.left"],
             "model_valid": True, "first_event": None, "creep_above_friction": True,
             "evaluated_stretch": {"from_x_m": 10.0, "to_x_m": 20.0, "per_wheelset": []},
             "assumptions": {"creep_law": "kalker", "saturation": "polach",
                             "parameters_assumed": 7, "parameters_total": 9}}
    summary = _summary([_c("wheel_unloading.ws1.left", state="undetermined",
                           state_reason="the stretch evaluated is too short")],
                       events=[], verdict=block)
    got = run_verdict(summary, counts=(1, 1))
    assert got["status"] == "undetermined" and got["assumptions"]["parameters_assumed"] == 7
    texts = verdict_texts({**got, "creep_flagged": 0}, Lang("uk"), n_criteria=1)
    facts = {f["label"]: f["value"] for f in texts["facts"]}
    assert "Калкера" in facts[Lang("uk").t("v_law")] and "Полахом" in facts[
        Lang("uk").t("v_law")]
    assert "too short" in texts["recorded"]
    assert facts[Lang("uk").t("v_creep")].startswith("ТАК")


def test_an_undetermined_criterion_is_neither_pass_nor_fail():
    c = _c("wheel_unloading.ws1.left", passed=True, state="undetermined",
           state_reason="satisfied up to x = 29.20 m, where the model left its range")
    for lang in (Lang("en"), Lang("uk")):
        row = criterion_row(c, lang)
        assert row["state"] == "undetermined" and not row["passed"]
        s = criterion_sentence(c, lang)
        assert lang.t("undetermined") in s and "29.20 m" in s
        assert lang.t("s_pass", margin=lang.pct(0.3)) not in s
        lines = overall([c, _c("derailment_yq_2m.ws1.left")], lang)
        assert lang.t("overall_pass", n=2) not in lines
        assert any(lang.t("undetermined") in x for x in lines)


def test_an_exceeded_informative_criterion_does_not_count_as_a_violation():
    """Weinstock, the JNR duration and the climb distance are informative (decides_verdict
    false): exceeded, they are named apart, and the deciding criteria's sentence still says all
    of them are satisfied (before, page one said "1 of 3 criteria are VIOLATED" for a
    satisfied run)."""
    info = {**_c("weinstock_axle_sum_yq.ws1", passed=False, state="violated"),
            "decides_verdict": False}
    crit = [_c("derailment_yq_2m.ws1.left"), _c("wheel_unloading.ws1.left"), info]
    for lang in (Lang("en"), Lang("uk")):
        lines = overall(crit, lang, [], "satisfied")
        assert lang.t("overall_pass", n=2) in lines
        assert not any(x.startswith(lang.t("overall_fail", k=1, n=3, names="")[:6])
                       for x in lines if "VIOLATED" in x or "НЕ ВИКОНАНО" in x)
        informative = [x for x in lines if x.startswith(
            lang.t("overall_informative", k=1, n=1, names="")[:10])]
        assert len(informative) == 1
