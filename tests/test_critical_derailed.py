"""`railforce critical --criterion derailed` (docs/batch.md section 6, docs/climb.md 7): the
pseudo-criterion "the wheel actually derailed in the simulation" of contact.model: climb."""

from railforce.batch.states import DERAILED, evaluation_state


def _summary(model="climb", events=()):
    return {"contact": {"contact_model": model}, "events": list(events),
            "verdict": {"status": "satisfied",
                        "evaluated_stretch": {"from_x_m": 0.0, "to_x_m": 50.0}}}


def test_a_derailed_run_violates_and_names_where():
    ev = {"kind": "derailed", "x_m": 41.5, "t_s": 5.2, "wheelset": "ws1", "wheel": "left",
          "mode": "wheel drop", "message": "derailed (wheel drop: ...) at x = 41.50 m"}
    lift = {"kind": "wheel_lift", "x_m": 41.0, "t_s": 5.1, "wheelset": "ws1",
            "wheel": "left", "message": "wheel lift"}
    st = evaluation_state(_summary(events=[lift, ev]), DERAILED)
    assert st["state"] == "violated"
    assert st["governing"] == "derailed.ws1.left"
    assert st["value"] == 41.5
    assert "wheel drop" in st["reason"]


def test_a_climb_run_without_the_event_is_satisfied_even_with_a_lifted_wheel():
    """A wheel that lifts and lands again has not derailed; the criterion asks only that."""
    lift = {"kind": "wheel_lift", "x_m": 41.0, "t_s": 5.1, "wheelset": "ws1",
            "wheel": "left", "message": "wheel lift"}
    st = evaluation_state(_summary(events=[lift]), DERAILED)
    assert st["state"] == "satisfied"


def test_other_models_cannot_say_and_a_failed_run_is_undetermined():
    st = evaluation_state(_summary(model="profile"), DERAILED)
    assert st["state"] == "undetermined"
    assert "contact.model: climb" in st["reason"]
    failed = evaluation_state(None, DERAILED, {"message": "diverged"})
    assert failed["state"] == "undetermined"
    assert "diverged" in failed["reason"]


def test_the_search_accepts_the_criterion():
    """find_critical refuses unknown criteria before any run; 'derailed' is known (the
    refusal of a misspelt one names it)."""
    import pytest

    from railforce.batch import BatchError, find_critical

    with pytest.raises(BatchError, match=r"one of: any, derailed \(contact\.model: climb\)"):
        find_critical("nonexistent.yaml", "speed", "1 m/s", "2 m/s", criterion="derailedd")
