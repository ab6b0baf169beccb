"""A run on contact.model: climb that derailed, in the report's words (both languages): the
wheel derailed, a violation; not "the model left its range of validity" nor "the small-
displacement model is not valid" (docs/climb.md 7.1: the climb contact follows the wheel to
its derailment, the derailed wheel decides its criteria as violated). The texts are tested on
a summary written by hand, as tests/test_report_verdict.py does."""

from __future__ import annotations

import pytest

from railforce.report.i18n import Lang
from railforce.report.simulate import _events, event_text, run_verdict, verdict_texts

DROP = {"kind": "derailed", "x_m": 38.24, "t_s": 4.78, "wheelset": "ws1", "wheel": "left",
        "mode": "wheel drop",
        "message": "derailed (wheel drop: the wheel fell off its rail) at x = 38.24 m"}
CLIMB = dict(DROP, mode="flange climb",
             message="derailed (flange climb: the flange tip passed the rail's crown)")

#: what a derailment must not be called, per language (the small-displacement model's words)
NOT_SAID = {"en": ("left its range", "small-displacement", "NOT valid"),
            "uk": ("вийшла за межі", "малих переміщень", "НЕ застосовна")}
VIOLATION = {"en": "violation", "uk": "порушення"}


def _summary(event):
    crit = {"name": "derailment_yq_2m.ws1.left", "value": float("inf"), "limit": 0.94,
            "margin": -1.0, "passed": False, "comparison": "<=", "unit": "-",
            "confirmed": True, "details": {},
            "source": [{"standard": "EN 14363", "edition": "2016", "confirmed": True}]}
    return {"criteria": [crit], "wheelsets": [{"name": "ws1"}, {"name": "ws2"}],
            "evaluation": {"from_x_m": 20.0, "from_t_s": 2.5, "to_t_s": 4.78},
            "verdict_creep_check": [], "events": [event]}


@pytest.mark.parametrize("code", ["en", "uk"])
def test_a_derailment_reads_as_the_wheel_derailed_a_violation(code):
    lang = Lang(code)
    summary = _summary(DROP)
    block = run_verdict(summary, counts=(3, 10), lag=[0.0, 2.5], to_x=38.24)
    assert block["status"] == "violated"
    texts = verdict_texts(block, lang, n_criteria=1)
    reasons = " ".join(texts["reasons"])
    facts = {f["label"]: f["value"] for f in texts["facts"]}
    section = _events(summary, lang)
    for text in (reasons, facts[lang.t("v_validity")], section["text"]):
        assert VIOLATION[code] in text, text
        for words in NOT_SAID[code]:
            assert words not in text, text
    assert section["state"] == "invalid"  # drawn as an alert
    assert lang.qty(38.24, "m", 2) in reasons


def test_the_derailment_is_named_by_its_mode_in_each_language():
    """The event says how the wheel derailed, in the report's language (the Ukrainian report
    said the English kind, 'derailed')."""
    en, uk = Lang("en"), Lang("uk")
    assert event_text(DROP, en).startswith("derailment by wheel drop")
    assert event_text(CLIMB, en).startswith("derailment by flange climb")
    assert event_text(DROP, uk).startswith("схід з рейки провалом колеса")
    assert event_text(CLIMB, uk).startswith("схід з рейки вкочуванням гребеня")
    assert "derail" not in event_text(DROP, uk)
    older = {k: v for k, v in DROP.items() if k != "mode"}   # no mode: the kind in words
    assert event_text(older, uk).startswith("схід колеса з рейки")


def test_other_events_keep_the_models_range():
    """A wheel lift of the small-displacement model still says that the model left its range."""
    lift = {"kind": "wheel_lift", "x_m": 30.0, "t_s": 1.0, "wheelset": "ws1", "wheel": "left",
            "message": "wheel lift"}
    summary = _summary(lift)
    block = run_verdict(summary, counts=(3, 10), lag=[0.0, 2.5], to_x=90.0)
    for code in ("en", "uk"):
        lang = Lang(code)
        reasons = " ".join(verdict_texts(block, lang, n_criteria=1)["reasons"])
        assert lang.t("v_reason_event", event=event_text(lift, lang)) in reasons
        assert any(w in _events(summary, lang)["text"] for w in NOT_SAID[code])


def test_the_recorded_verdict_reason_of_a_derailment():
    """summary.json's verdict.reasons (which the report quotes as recorded) say the wheel
    derailed, a violation, not that the model left its range; a wheel lift still does."""
    from railforce.verdict import Verdict

    reasons = Verdict([], [], {}, DROP).block()["reasons"]
    assert reasons[0].startswith("the wheel derailed in the simulation (a violation): ")
    assert "left its range" not in reasons[0] and DROP["message"] in reasons[0]
    lift = dict(DROP, kind="wheel_lift", message="wheel lift")
    assert Verdict([], [], {}, lift).block()["reasons"][0].startswith(
        "the model left its range")


@pytest.mark.parametrize("code", ["en", "uk"])
def test_a_batch_report_row_of_a_derailed_case(code):
    """The batch report's reason for a case whose run derailed."""
    from railforce.report.batch import _Case

    lang = Lang(code)
    case = _Case({"index": 0, "status": "done"}, {}, [], lang)
    case.event, case.state = DROP, "violated"
    text = case.reason_text([], lang)
    assert VIOLATION[code] in text
    assert not any(w in text for w in NOT_SAID[code])
