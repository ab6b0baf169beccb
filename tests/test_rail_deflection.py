"""A rail head pushed far aside by the flange is outside the model's range (docs/criteria.md
§5, railforce/events.py ``rail_deflection``).

On b6a362c a soft rail (track.rail_lateral_stiffness 1 kN/m) let the flange push the rail's
head 23 mm aside on a 30 mm lateral defect, the gauge widened by as much and the other wheel
moved past the contact geometry railforce computes, and the run was judged SATISFIED without
a word. The elastic flange contact makes the flange's penetration the rail head's deflection;
beyond the 16 mm lateral range of the contact geometry (the profile tables' W_RANGE) the run
is undetermined, with its reason, in summary.json, on the command line and in the report.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import yaml
from typer.testing import CliRunner

from railforce.cli import app
from railforce.contact.tables import W_RANGE
from railforce.events import RAIL_DEFLECTION_LIMIT, detect_events

runner = CliRunner()


def _conicity_result(outward):
    n = outward.shape[0]
    case = SimpleNamespace(
        contact=SimpleNamespace(model="conicity"),
        track=SimpleNamespace(flange_clearance=SimpleNamespace(left=0.007, right=0.007),
                              rail_lateral_stiffness=1e3),
        vehicle=SimpleNamespace(wheel=SimpleNamespace(flange_height=SimpleNamespace(
            value=0.028))))
    h = {"outward": outward, "tread_load": np.ones((n, 1, 2)),
         "flange_contact": np.zeros((n, 1, 2)), "y_q": np.zeros((n, 1, 2))}
    return SimpleNamespace(case=case, histories=h, wheelsets=["ws1"],
                           x=np.arange(n, dtype=float), t=np.arange(n, dtype=float),
                           wheelset_lag=np.zeros(1))


def test_the_limit_is_the_contact_geometrys_lateral_range():
    assert RAIL_DEFLECTION_LIMIT == W_RANGE == 0.016


def test_a_deflection_past_16_mm_is_an_event_below_the_flange_height():
    outward = np.zeros((5, 1, 2))
    outward[1:, 0, 1] = 0.007 + 0.0159          # 15.9 mm: inside the range
    outward[3:, 0, 1] = 0.007 + 0.0230          # 23 mm: past it, 5 mm short of the flange
    events = detect_events(_conicity_result(outward), nadal_limit=0.9)
    assert [(e["kind"], e["wheel"], e["t_s"]) for e in events] == [
        ("rail_deflection", "right", 3.0)]
    assert events[0]["deflection_max_m"] == np.float64(0.023).item()
    assert "23.0 mm aside" in events[0]["message"] and "16 mm" in events[0]["message"]
    outward[3:, 0, 1] = 0.007 + 0.0159
    assert detect_events(_conicity_result(outward), nadal_limit=0.9) == []


def _soft_rail_case(tmp_path, stiffness):
    data = {"title": "soft rail", "vehicle": {"preset": "dpkr2"},
            "track": {"gauge": "1520 mm", "flange_clearance": {"left": "7 mm", "right": "7 mm"},
                      "rail_lateral_stiffness": stiffness, "rail_lateral_damping": "30 kN s/m",
                      "irregularities": [{"type": "defect", "shape": "cosine",
                                          "plane": "lateral", "rail": "both",
                                          "amplitude": "30 mm", "length": "10 m",
                                          "position": "20 m"}]},
            "speed": "20 m/s", "distance": "60 m",
            "contact": {"model": "conicity", "creep_law": "paper", "saturation": "polach"},
            "solver": {"max_step": "5 ms", "output_step": "5 ms"}}
    path = tmp_path / "soft.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_a_soft_rail_pushed_aside_is_undetermined_not_satisfied(tmp_path):
    out = tmp_path / "o"
    res = runner.invoke(app, ["simulate", str(_soft_rail_case(tmp_path, "1 kN/m")), "-q",
                              "--out", str(out), "--no-histories", "--fail-on-violation"])
    assert res.exit_code == 3, res.output       # undetermined, not 0 (satisfied)
    assert "UNDETERMINED" in res.output and "rail's head" in res.output
    summary = yaml.safe_load((out / "summary.json").read_text())
    v = summary["verdict"]
    assert v["status"] == "undetermined"
    assert v["first_event"]["kind"] == "rail_deflection"
    assert v["first_event"]["deflection_max_m"] > RAIL_DEFLECTION_LIMIT
    assert any("pushed" in r and "16 mm" in r for r in v["reasons"])
    # the report's texts for it, in both languages
    from railforce.report.i18n import Lang
    from railforce.report.simulate import event_text

    en, uk = (event_text(v["first_event"], Lang(c)) for c in ("en", "uk"))
    assert "rail pushed aside" in en and "відтиснення рейки" in uk


def test_the_same_defect_on_a_stiff_rail_has_no_event(tmp_path):
    from railforce.case import load_case
    from railforce.simulation import simulate

    r = simulate(load_case(_soft_rail_case(tmp_path, "30 MN/m")))
    assert [e["kind"] for e in r.summary["events"]] == []
    assert r.summary["verdict"]["status"] == "satisfied"
