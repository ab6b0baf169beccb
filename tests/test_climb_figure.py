"""climb-yq.png tells a run that did not derail from a climb: at a negative angle of attack
the flange held S1002 on 60E1 up to 400 kN (mu 0.5, Y/Q 3.6 at the largest angle reached,
derailed 0), and on 1ce1c6b the figure drew it as 'Y/Q at climb' 3.6 like any climb, with
Nadal's single value not drawn at all (a dashed line of one point)."""

from __future__ import annotations

from railforce.climb.experiment import NOT_DERAILED_LABEL, _figure


def _row(aoa, yq, derailed):
    return {"aoa_mrad": aoa, "mu": 0.5, "yq_climb": yq, "nadal": 0.818, "derailed": derailed}


def test_a_run_that_did_not_derail_is_drawn_open_and_said():
    fig = _figure([_row(-10.0, 3.605, 0), _row(10.0, 1.43, 1)], "test")
    ax = fig.axes[0]
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert NOT_DERAILED_LABEL in labels
    held = [ln for ln in ax.get_lines() if ln.get_label() == NOT_DERAILED_LABEL]
    assert held and list(held[0].get_xdata()) == [-10.0]
    assert held[0].get_markerfacecolor() == "white"
    nadal = [ln for ln in ax.get_lines() if ln.get_label().startswith("Nadal")]
    assert nadal and nadal[0].get_marker() != "None"        # a single value shows
    # every run derailed: no open marker, no such legend entry
    fig = _figure([_row(10.0, 1.43, 1)], "test")
    assert NOT_DERAILED_LABEL not in [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
