"""`railforce critical` with several criteria: one pool of runs answers each, and with
`derailed` among them the search says how conservative every other criterion was
(issue 15, item 4; docs/batch.md section 6).

The bracketing and the comparison are checked on synthetic responses and on a search whose
runs are replaced by summaries written as a climb run writes them (a derailed event, the
criteria the derailment decided); the command line and the report on a short table-model
case (two runs), where `derailed` cannot be judged.
"""

from __future__ import annotations

import csv
import json
import re
from datetime import date

import pytest
import yaml
from conftest import lateral_sinusoid, paper_case
from typer.testing import CliRunner

from railforce.batch import BatchError, bracket_first_crossing, compact_summary, find_critical
from railforce.batch import search as search_module
from railforce.batch.search import bracket_first_crossings, compare_to_derailed
from railforce.batch.states import DERAILED, evaluation_state
from railforce.cli import app
from railforce.report.batch import build_search_context, quantity
from railforce.report.i18n import Lang
from railforce.report.render import render_html

runner = CliRunner()
WHY = "the wheel derailed in the simulation at x = 38.20 m (wheel drop)"
EVENT = {"kind": "derailed", "x_m": 38.2, "t_s": 4.8, "wheelset": "ws1", "wheel": "left",
         "mode": "wheel drop", "message": "derailed (wheel drop: the wheel fell off its rail) "
                                           "at x = 38.20 m, wheelset ws1, left wheel"}


# -- what a batch keeps of a run for the derailed criterion ----------------------------------

def test_a_batch_keeps_what_the_derailed_criterion_reads():
    """A search judges runs by their compact summary. On a9f4173 it kept only the first
    event and no contact block: a run whose other wheel lifted before the derailment was
    'satisfied' for derailed (a derailment reported as safe), and a climb run that reached
    its end 'undetermined' (never satisfied, so no derailment search could bracket)."""
    lift = {"kind": "wheel_lift", "x_m": 37.9, "wheelset": "ws1", "wheel": "right",
            "message": "wheel lift"}
    full = {"contact": {"contact_model": "climb", "creep_law": "kalker"},
            "events": [lift, EVENT],
            "verdict": {"status": "violated", "first_event": lift, "model_valid": False},
            "criteria": [], "criteria_all": []}
    st = evaluation_state(compact_summary(full), DERAILED)
    assert st["state"] == "violated" and st["governing"] == "derailed.ws1.left"
    held = {"contact": {"contact_model": "climb"}, "events": [],
            "verdict": {"status": "satisfied", "model_valid": True}, "criteria": []}
    assert evaluation_state(compact_summary(held), DERAILED)["state"] == "satisfied"
    other = {**held, "contact": {"contact_model": "profile"}}
    st = evaluation_state(compact_summary(other), DERAILED)
    assert st["state"] == "undetermined" and "this run is on profile" in st["reason"]


# -- one pool of evaluations --------------------------------------------------------------

def _pool(crossings: dict[str, float], calls: list):
    """value -> {criterion: violated at or above its crossing}; records every batch."""
    def evaluate(values, iteration):
        calls.append((iteration, list(values)))
        return {v: {c: v >= x for c, x in crossings.items()} for v in values}
    return evaluate


def test_the_scan_is_common_and_each_k_section_adds_only_what_it_needs():
    crossings = {"yq": 62.4, DERAILED: 74.3}
    calls = []
    got = bracket_first_crossings(_pool(crossings, calls), 50.0, 100.0, list(crossings),
                                  tolerance=1.0, scan=6, per_iteration=3)
    for c, x in crossings.items():
        b = got[c]
        assert b.status == "bracketed" and b.passing < x <= b.violating
        assert b.violating - b.passing <= 1.0
    values = [v for _, vs in calls for v in vs]
    assert len(values) == len(set(values))          # nothing evaluated twice
    assert calls[0] == (0, [50.0, 60.0, 70.0, 80.0, 90.0, 100.0])  # one scan for both
    # each criterion alone: the same scan and its own k-section
    alone = {c: [] for c in crossings}
    for c, x in crossings.items():
        bracket_first_crossing(lambda vs, it, x=x, c=c: (alone[c].append(vs), {
            v: v >= x for v in vs})[1], 50.0, 100.0, tolerance=1.0, scan=6, per_iteration=3)
    separate = sum(len(v) for c in alone for v in alone[c])
    assert len(values) == separate - 6               # the scan is paid once


def test_a_value_two_criteria_need_is_run_once_and_narrows_both():
    """Both cross in the same scan interval (70, 80]: their first k-section is the same
    three values, run once, and each bracket is read on every value evaluated inside it."""
    calls = []
    got = bracket_first_crossings(_pool({"a": 72.2, "b": 74.3}, calls), 50.0, 100.0,
                                  ["a", "b"], tolerance=1.0, scan=6, per_iteration=3)
    assert calls[1] == (1, [72.5, 75.0, 77.5])
    assert got["a"].passing < 72.2 <= got["a"].violating
    assert got["b"].passing < 74.3 <= got["b"].violating
    # one criterion alone is unchanged: [5, 3, 3] as before
    calls = []
    b = bracket_first_crossing(lambda vs, it: (calls.append(vs), {v: v >= 38.46 for v in vs})[1],
                               30.0, 50.0, tolerance=0.5, scan=5, per_iteration=3)
    assert [len(v) for v in calls] == [5, 3, 3] and b.status == "bracketed"


# -- the comparison -----------------------------------------------------------------------

def _ans(criterion, status, passing=None, upper=None, upper_state=None, **kw):
    if upper_state is None and upper is not None:
        upper_state = "violated" if status in ("bracketed", "violated_at_low") else \
            "undetermined"
    return {"criterion": criterion, "status": status, "passing": passing, "upper": upper,
            "upper_state": upper_state, "reason": kw.pop("reason", None),
            "decided_by_derailment": kw.pop("decided_by_derailment", None), **kw}


D = _ans(DERAILED, "bracketed", 74.0, 75.0)


def test_a_criterion_exceeded_below_the_derailment_is_conservative_by_so_much():
    """The issue's example: first exceeded at 62-63 mm, derailed at 74-75 mm: 12 mm, 16 %."""
    c = compare_to_derailed(_ans("yq", "bracketed", 62.0, 63.0), D, 50.0, 100.0, "mm")
    assert c["status"] == "conservative" and c["case"] == "below"
    assert c["margin"] == pytest.approx(12.0)
    assert (c["margin_low"], c["margin_high"]) == (11.0, 13.0)
    assert c["margin_percent"] == pytest.approx(100 * 12 / 74.5)
    assert "62-63 mm" in c["text"] and "74-75 mm" in c["text"]
    assert "flagged the danger 12 mm (16.1 %) below the derailment" in c["text"]
    low = compare_to_derailed(_ans("yq", "violated_at_low", None, 50.0), D, 50.0, 100.0, "mm")
    assert low["status"] == "conservative" and low["margin"] is None
    assert low["margin_low"] == 24.0 and "at least 24 mm" in low["text"]


def test_a_criterion_exceeded_only_above_or_never_is_not_conservative():
    above = compare_to_derailed(_ans("yq", "bracketed", 80.0, 81.0), D, 50.0, 100.0, "mm")
    assert above["status"] == "not_conservative" and above["text"].startswith(
        "NOT CONSERVATIVE")
    never = compare_to_derailed(_ans("yq", "not_violated"), D, 50.0, 100.0, "mm")
    assert never["status"] == "not_conservative" and "never" in never["text"]
    # satisfied where the wheel derailed at the lowest value
    at_low = compare_to_derailed(_ans("yq", "bracketed", 60.0, 61.0),
                                 _ans(DERAILED, "violated_at_low", None, 50.0), 50.0, 100.0,
                                 "mm")
    assert at_low["status"] == "not_conservative"


def test_a_criterion_violated_only_by_the_derailment_gave_no_margin():
    """The worn-wheel sample: every criterion that fails fails only because the wheel
    derailed (Y/Q = inf of a wheel off its rail): none of them flagged anything before."""
    own = compare_to_derailed(_ans("wheel_unloading", "bracketed", 74.0, 75.0,
                                   decided_by_derailment=True), D, 50.0, 100.0, "mm")
    assert own["status"] == "no_margin" and own["case"] == "by_derailment"
    assert own["at_derailment"] is True and "derailment's own" in own["text"]
    shift = compare_to_derailed(_ans("track_shift_sum_y_2m", "undetermined", 74.0, 75.0,
                                     reason="the model left its range"), D, 50.0, 100.0, "mm")
    assert shift["status"] == "no_margin" and shift["case"] == "undetermined_at_derailment"


def test_undetermined_when_either_answer_is():
    und = compare_to_derailed(_ans("yq", "bracketed", 62.0, 63.0),
                              _ans(DERAILED, "undetermined", None, 50.0,
                                   reason="needs contact.model: climb"), 50.0, 100.0, "mm")
    assert und["status"] == "undetermined" and "contact.model: climb" in und["text"]
    x_und = compare_to_derailed(_ans("yq", "undetermined", 55.0, 56.0, reason="failed"), D,
                                50.0, 100.0, "mm")
    assert x_und["status"] == "undetermined"
    neither = compare_to_derailed(_ans("yq", "not_violated"), _ans(DERAILED, "not_violated"),
                                  50.0, 100.0, "mm")
    assert neither["status"] == "undetermined" and "widen the range" in neither["text"]
    held = compare_to_derailed(_ans("yq", "bracketed", 62.0, 63.0),
                               _ans(DERAILED, "not_violated"), 50.0, 100.0, "mm")
    assert held["status"] == "conservative" and held["margin_low"] == 37.0


# -- a search with summaries written as a climb run writes them ----------------------------

def _climb_summary(amplitude_mm: float) -> dict:
    """Derailed from 74.3 mm (every wheel criterion then decided by the derailment, Y/Q =
    inf); Nadal's Y/Q exceeded on its own from 62.4 mm; the unloading never on its own."""
    derailed = amplitude_mm >= 74.3

    def crit(kind, crossing):
        if derailed:
            return {"name": f"{kind}.ws1.left", "margin": -1.0, "passed": False,
                    "state": "violated", "state_reason": WHY}
        margin = (crossing - amplitude_mm) / crossing
        return {"name": f"{kind}.ws1.left", "margin": margin, "passed": margin >= 0,
                "state": "satisfied" if margin >= 0 else "violated", "state_reason": None}

    criteria = [crit("derailment_yq_2m", 62.4), crit("wheel_unloading", 1e9)]
    violated = any(c["state"] == "violated" for c in criteria)
    return {"case": {"name": "synthetic climb"}, "contact": {"contact_model": "climb"},
            "criteria": criteria, "criteria_all": criteria,
            "events": [EVENT] if derailed else [], "model_valid": not derailed,
            "verdict": {"status": "violated" if violated else "satisfied",
                        "model_valid": not derailed, "reasons": [],
                        "first_event": EVENT if derailed else None, "undetermined": [],
                        "evaluated_stretch": {"from_x_m": 5.0,
                                              "to_x_m": 38.0 if derailed else 60.0}}}


def _fake_runs(monkeypatch, summary_of) -> list[float]:
    """The search's runs replaced by ``summary_of(amplitude in mm)``; returns the amplitudes
    run, in order."""
    runs = []

    def fake_execute(todo, store, executor, *, on_case, **kw):
        for sc in todo:
            amp = float(str(sc.values["amplitude"]).split()[0])
            runs.append(amp)
            on_case(sc, "done", {"payload": compact_summary(summary_of(amp))})
        return [], 0.0

    monkeypatch.setattr(search_module, "_execute", fake_execute)
    return runs


def _base(tmp_path):
    base = paper_case(distance="60 m", track_irregularities=[lateral_sinusoid(
        amplitude="6 mm")])
    (tmp_path / "base.yaml").write_text(yaml.safe_dump(base))
    return tmp_path / "base.yaml"


CRITERIA = [DERAILED, "derailment_yq_2m", "wheel_unloading"]


@pytest.fixture()
def climb_search(tmp_path, monkeypatch):
    """find_critical over amplitude with the runs replaced by :func:`_climb_summary`."""
    runs = _fake_runs(monkeypatch, _climb_summary)
    out = tmp_path / "s"
    res = find_critical(_base(tmp_path), "amplitude", "50 mm", "100 mm", criterion=CRITERIA,
                        tolerance="1 mm", scan=6, per_iteration=3, out_dir=out)
    return res, runs, out


def test_one_search_answers_every_criterion_and_compares(climb_search):
    res, runs, out = climb_search
    assert len(runs) == len(set(runs)) == len(res.evaluations)
    answers = {a["criterion"]: a for a in res.criteria}
    assert list(answers) == [DERAILED, "derailment_yq_2m", "wheel_unloading"]
    d, yq = answers[DERAILED], answers["derailment_yq_2m"]
    assert d["status"] == "bracketed" and d["passing"] < 74.3 <= d["violating"]
    assert yq["status"] == "bracketed" and yq["passing"] < 62.4 <= yq["violating"]
    assert answers["wheel_unloading"]["upper"] == d["upper"]  # violated at the derailment
    assert (res.criterion, res.status, res.passing) == (DERAILED, "bracketed", d["passing"])
    comp = {c["criterion"]: c for c in res.comparison}
    assert comp["derailment_yq_2m"]["status"] == "conservative"
    assert 10.0 < comp["derailment_yq_2m"]["margin"] < 13.0
    assert comp["wheel_unloading"]["status"] == "no_margin"
    assert comp["wheel_unloading"]["case"] == "by_derailment"
    assert any("first crossings at the scan's step (10 mm)" in n for n in res.notes)

    saved = json.loads((out / "search.json").read_text())
    assert saved["complete"] is True and saved["criterion"] == DERAILED
    assert saved["request"]["criteria"] == [DERAILED, "derailment_yq_2m", "wheel_unloading"]
    assert [a["criterion"] for a in saved["criteria"]] == list(answers)
    assert [c["status"] for c in saved["comparison"]] == ["conservative", "no_margin"]
    e = saved["evaluations"][-1]
    assert e["states"]["wheel_unloading"]["decided_by_derailment"] is True
    with open(out / "evaluations.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == len(runs)
    assert {"derailed.state", "derailment_yq_2m.state", "wheel_unloading.margin",
            "wheel_unloading.decided_by_derailment"} <= set(rows[0])


def test_a_derailment_is_the_answer_not_the_model_leaving_its_range(climb_search):
    """On the climb contact the derailed event is what the search looks for: the bracket's
    upper end, a derailed run, is not said to rest on a run outside the model's range (the
    climb contact followed the wheel there), for the derailed answer or any other."""
    res, _, out = climb_search
    saved = json.loads((out / "search.json").read_text())
    said = ("the model left its range (derailed", "left the model's range")
    for answer in [saved, *saved["criteria"]]:
        assert answer["validity"]["outside_model_range"] is False
        assert not any(w in n for n in answer.get("notes", []) for w in said)
    assert not any(w in n for n in res.notes for w in said)


@pytest.mark.parametrize("lang", ["en", "uk"])
def test_the_report_says_how_conservative_each_criterion_was(climb_search, lang):
    res, _, out = climb_search
    L = Lang(lang)
    ctx = build_search_context(out, L, command="railforce report", report_date=date(2026, 12,
                                                                                    18))
    sec = ctx["conservative"]
    assert sec["title"] == L.t("cmp_sec")
    rows = {r["kind"]: r for r in sec["rows"]}
    assert list(rows) == [DERAILED, "derailment_yq_2m", "wheel_unloading"]
    assert rows[DERAILED]["verdict"] == L.t("cmp_reference")
    assert "climb" in rows[DERAILED]["sources"]
    yq, unloading = rows["derailment_yq_2m"], rows["wheel_unloading"]
    assert yq["state"] == "pass" and yq["verdict"] == L.t("cmp_conservative")
    assert unloading["state"] == "fail" and unloading["verdict"] == L.t("cmp_no_margin")
    # the sources as the simulate report lists them: EN 14363 and Nadal; [U] unconfirmed
    assert "EN 14363" in yq["sources"] and "Nadal" in yq["sources"]
    assert "[U]" in unloading["sources"]
    comp = next(c for c in res.comparison if c["criterion"] == "derailment_yq_2m")
    q = (lambda v: quantity(v, "mm", L))  # noqa: E731
    assert q(comp["margin"]) in yq["text"] and q(comp["derailed_upper"]) in yq["text"]
    assert q(comp["criterion_passing"]) in yq["text"]
    assert L.t("cmp_no_margin") in unloading["text"]
    assert unloading["text"] in sec["loud"] and yq["text"] not in sec["loud"]
    # the caveat of first crossings at the scan's step stays visible
    assert L.t("cmp_caveat", step=q(10.0), tol=q(1.0)) in sec["lines"]
    html, kind, _ = render_html(out, lang=lang, report_date=date(2026, 12, 18))
    assert kind == "search" and L.t("cmp_sec") in html
    assert html.count('class="alert"') >= 1 and L.t("cmp_col_sources") in html
    # every criterion's own notes are in the appendix, named
    assert any(n.startswith("wheel_unloading: ") for n in ctx["appendix"]["notes"])
    if lang == "uk":
        assert re.search(r"[А-Яа-яІіЇїЄєҐґ]", yq["text"])


# -- bad input ----------------------------------------------------------------------------

def test_unknown_or_repeated_criteria_are_refused_before_any_run(tmp_path):
    with pytest.raises(BatchError, match="unknown criterion 'nadal'"):
        find_critical(tmp_path / "x.yaml", "speed", "1 m/s", "2 m/s",
                      criterion=["derailment_yq_2m", "nadal"])
    with pytest.raises(BatchError, match="given twice"):
        find_critical(tmp_path / "x.yaml", "speed", "1 m/s", "2 m/s",
                      criterion=[DERAILED, "derailment_yq_2m", DERAILED])
    res = runner.invoke(app, ["critical", str(tmp_path / "x.yaml"), "-c", "derailed",
                              "-c", "yq", "--from", "1 m/s", "--to", "2 m/s"])
    assert res.exit_code == 1 and "unknown criterion 'yq'" in res.output
    assert "Traceback" not in res.output


def _cli(case, out, *criteria, low="50 mm", high="100 mm", tol="1 mm", scan="6"):
    args = ["critical", str(case), "--vary", "amplitude", "--from", low, "--to", high,
            "--tol", tol, "--scan", scan, "-j", "1", "-q", "--out", str(out)]
    for c in criteria:
        args += ["--criterion", c]
    return runner.invoke(app, args)


def test_the_command_line_prints_the_comparison(tmp_path, monkeypatch):
    _fake_runs(monkeypatch, _climb_summary)
    res = _cli(_base(tmp_path), tmp_path / "s", *CRITERIA)
    assert res.exit_code == 0, res.output
    out = re.sub(r"\s+", " ", res.output)
    assert "How conservative each criterion was" in out
    assert "derailment_yq_2m was first exceeded at 61.875-62.5 mm, the wheel derailed at " \
           "73.75-74.375 mm: derailment_yq_2m flagged the danger 11.875 mm (16 %) below " \
           "the derailment" in out
    assert "warning: NO MARGIN: wheel_unloading" in out
    assert "first crossings at the scan's step (10 mm)" in out  # the caveat stays visible


def test_derailed_on_a_case_without_the_climb_contact_is_undetermined(tmp_path,
                                                                      monkeypatch):
    """Not a crash and not an answer: the derailment cannot be judged, so neither can how
    conservative the other criteria were (exit 3); their own answers are still given."""
    def table_model(amp):
        s = _climb_summary(min(amp, 70.0))  # never derails
        return {**s, "contact": {"contact_model": "profile"}}

    _fake_runs(monkeypatch, table_model)
    res = _cli(_base(tmp_path), tmp_path / "s", "derailment_yq_2m", DERAILED, tol="5 mm")
    assert res.exit_code == 3, res.output
    assert "Traceback" not in res.output
    out = re.sub(r"\s+", " ", res.output)
    assert "derailed needs contact.model: climb" in out or "needs contact.model: climb" in out
    saved = json.loads((tmp_path / "s" / "search.json").read_text())
    answers = {a["criterion"]: a for a in saved["criteria"]}
    assert answers[DERAILED]["status"] == "undetermined"
    assert "contact.model: climb" in answers[DERAILED]["reason"]
    assert answers["derailment_yq_2m"]["status"] == "bracketed"
    assert saved["comparison"][0]["status"] == "undetermined"
    assert saved["comparison"][0]["case"] == "derailed_undetermined"


@pytest.mark.slow  # two runs of 45 m on the table model (~20-40 s)
def test_a_real_search_reuses_its_folder_and_reports_in_both_languages(tmp_path):
    """The cheap end-to-end case: a 45 m table-model run at two speeds. A search of one
    criterion, then of three into the same folder: the second runs nothing (the cases are
    reused), answers each, and says derailed is undetermined on this contact model."""
    from test_batch_search import defect_case

    data = defect_case()
    data["solver"] = {"max_step": "5 ms", "output_step": "5 ms"}
    case = tmp_path / "case.yaml"
    case.write_text(yaml.safe_dump(data))
    out = tmp_path / "s"
    opts = ["--from", "30 m/s", "--to", "50 m/s", "--scan", "2", "--tol", "20 m/s", "-j", "1",
            "-q", "--out", str(out)]
    first = runner.invoke(app, ["critical", str(case), "-c", "derailment_yq_2m", *opts])
    assert first.exit_code == 0, first.output
    stamps = {p: p.stat().st_mtime_ns for p in (out / "cases").rglob("summary.json")}
    assert len(stamps) == 2
    both = runner.invoke(app, ["critical", str(case), "-c", "derailment_yq_2m", "-c",
                               "wheel_unloading", "-c", DERAILED, *opts])
    assert both.exit_code == 3, both.output  # derailed: undetermined on this model
    assert {p: p.stat().st_mtime_ns for p in stamps} == stamps
    saved = json.loads((out / "search.json").read_text())
    assert [a["criterion"] for a in saved["criteria"]] == ["derailment_yq_2m",
                                                           "wheel_unloading", DERAILED]
    assert saved["status"] == saved["criteria"][0]["status"] == "bracketed"
    assert {c["status"] for c in saved["comparison"]} == {"undetermined"}
    for lang in ("en", "uk"):
        html, kind, _ = render_html(out, lang=lang, report_date=date(2026, 12, 18))
        L = Lang(lang)
        assert kind == "search" and L.t("cmp_sec") in html
        assert L.t("cmp_undetermined") in html and "EN 14363" in html


def test_a_violation_another_criterion_found_below_the_scan_is_the_first_change():
    """The scan (step 10) misses a violation of `a` in [52, 54); the derailment's k-section
    evaluates 52.5 there. The first change of `a` is taken among every value evaluated,
    so its bracket moves down to it: never 'first exceeded at 80-90' (nor 'not violated')
    with a violation evaluated at 52.5 in the same search."""
    def a(v):
        return 52.0 <= v < 54.0 or v >= 85.0

    def evaluate(values, iteration):
        return {v: {"a": a(v), "b": 52.0 <= v < 54.0, DERAILED: v >= 53.0} for v in values}

    got = bracket_first_crossings(evaluate, 50.0, 100.0, ["a", "b", DERAILED], tolerance=0.5,
                                  scan=6, per_iteration=3)
    assert got[DERAILED].passing < 53.0 <= got[DERAILED].violating
    for c in ("a", "b"):  # b: satisfied at every scanned value
        assert got[c].status == "bracketed", c
        assert got[c].passing < 52.0 <= got[c].violating < 54.0, c
    assert got["b"].crossings == []  # what the scan saw, as before


def test_a_killed_search_of_several_criteria_is_marked_with_them(tmp_path, monkeypatch):
    """The incomplete marker names every criterion; another set of criteria is refused, the
    same set resumes (docs/batch.md, "A killed or failed search")."""
    calls = []

    def killed_after_scan(todo, store, executor, *, on_case, **kw):
        calls.append(len(todo))
        if len(calls) == 2:
            raise KeyboardInterrupt
        for sc in todo:
            amp = float(str(sc.values["amplitude"]).split()[0])
            on_case(sc, "done", {"payload": compact_summary(_climb_summary(amp))})
        return [], 0.0

    monkeypatch.setattr(search_module, "_execute", killed_after_scan)
    base, out = _base(tmp_path), tmp_path / "s"
    opts = dict(tolerance="1 mm", scan=6, per_iteration=3, out_dir=out)
    with pytest.raises(KeyboardInterrupt):
        find_critical(base, "amplitude", "50 mm", "100 mm", criterion=CRITERIA, **opts)
    marker = json.loads((out / "search.json").read_text())
    assert marker["complete"] is False and marker["criteria"] == CRITERIA
    assert marker["request"]["criteria"] == CRITERIA
    with pytest.raises(BatchError, match="--criterion derailed --criterion derailment_yq_2m "
                                         "--criterion wheel_unloading"):
        find_critical(base, "amplitude", "50 mm", "100 mm", criterion="derailment_yq_2m",
                      **opts)
    _fake_runs(monkeypatch, _climb_summary)
    res = find_critical(base, "amplitude", "50 mm", "100 mm", criterion=CRITERIA, **opts)
    assert any("resumed an incomplete search" in n for n in res.notes)
    assert [c["status"] for c in res.comparison] == ["conservative", "no_margin"]
