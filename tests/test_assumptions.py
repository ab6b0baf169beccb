"""Modelling choices that change a number are case fields, recorded and printed (issue 12,
item 5): xi and b3 of Eq. (20) (docs/criteria.md, "Directing force"), and the friction
coefficients beside the creep law and saturation.

The reference: Eq. (20) of the reference article ("Improving a methodology of theoretical
determination of the frame and directing forces in modern diesel trains", Eastern-European
Journal of Enterprise Technologies, 2018), written out here from the histories of a run, with
the symbols of its Fig. 5, independently of railforce.verdict.
"""

from __future__ import annotations

import copy

import numpy as np
import pytest
import yaml
from conftest import SAMPLES
from typer.testing import CliRunner

from railforce.cli import app
from railforce.report.i18n import Lang
from railforce.report.simulate import verdict_texts
from railforce.simulation import simulate
from railforce.vehicle import GRAVITY

runner = CliRunner()
VIOLATION = SAMPLES / "criteria-violation.yaml"


def _violation(**criteria) -> dict:
    data = copy.deepcopy(yaml.safe_load(VIOLATION.read_text()))
    data["distance"] = "80 m"  # the leading wheelset flanges within it
    data["criteria"] = {**data["criteria"], **criteria}
    return data


def _eq20_by_hand(result, wheelset: int, xi: float, b3: float) -> float:
    """max N_d by (20) over the contact samples of the evaluated window [N].

    N_d = [Y_fr + (P1 + P2) tan g2 - (P1 b1 - P2 b2 + Y_fr b3) tan g2 / S2]
          / [sin g1 + (1 - xi) cos g1 tan g2],
    wheel 1 the flanging one, Y_fr the frame force towards its rail, P the wheel load less
    half the wheelset's weight (the frame's share), b1, b2 the arms of P1, P2 about the tread
    contact of wheel 2 (axle boxes at +-e, contacts at +-S: b1 = e + S, b2 = e - S), S2 = 2 S.
    """
    v = result.case.vehicle
    name = result.wheelsets[wheelset]
    g1 = v.wheel.flange_angle.value
    t2 = v.wheel.tread_conicity.value  # tan g2: the 1:20 tread
    s = v.wheel.contact_half_distance.value
    e = max(abs(c.at.y.value) for c in v.connections if name in c.bodies)
    half_weight = 0.5 * v.bodies[name].mass.value * GRAVITY
    h = result.histories
    w = result.window
    left = h["flange_contact"][w, wheelset, 0] > 0.5
    right = h["flange_contact"][w, wheelset, 1] > 0.5
    assert not (left & right).any()  # this case never closes both gaps at once
    side = np.where(left, 1.0, np.where(right, -1.0, 0.0))
    q = h["wheel_load"][w, wheelset]
    q1 = np.where(right, q[:, 1], q[:, 0]) - half_weight
    q2 = np.where(right, q[:, 0], q[:, 1]) - half_weight
    y_fr = side * h["frame_force"][w, wheelset]
    num = y_fr + (q1 + q2) * t2 - (q1 * (e + s) - q2 * (e - s) + y_fr * b3) * t2 / (2 * s)
    nd = num / (np.sin(g1) + (1 - xi) * np.cos(g1) * t2)
    return float(nd[side != 0].max())


def test_eq20_uses_the_cases_xi_and_b3_and_records_them(resolve):
    """xi = 0.6 and b3 = 300 mm from the case enter (20) as the article writes it, and the
    summary's assumptions say so (before, (20) had xi = 1 and b3 = r0 fixed in the code)."""
    r = simulate(resolve(_violation(eq20={"xi": 0.6, "frame_force_arm": "300 mm"})))
    got = r.summary["directing_force"][0]["formulas"]["eq20"]["maximum_kN"]
    assert got == pytest.approx(_eq20_by_hand(r, 0, 0.6, 0.3) * 1e-3, rel=1e-9)
    # the defaults give another number (tan g2 = 0.05 keeps the difference small, 0.6 %)
    assert abs(got - _eq20_by_hand(r, 0, 1.0, 0.475) * 1e-3) > 0.1
    a = r.summary["verdict"]["assumptions"]
    assert a["eq20"]["xi"] == 0.6 and a["eq20"]["xi_basis"] == "case"
    assert a["eq20"]["frame_force_arm_m"] == pytest.approx(0.3)
    assert a["eq20"]["frame_force_arm_basis"] == "case"
    assert (a["friction_tread"], a["friction_flange"]) == (0.25, 0.30)


def test_eq20_defaults_are_xi_1_and_the_wheel_radius(resolve):
    """No criteria.eq20 in the case: xi = 1, b3 = r0 = 475 mm (DPKr-2), each with its reason,
    and the resolved case writes the default out (it is part of the case hash)."""
    from railforce.verdict import eq20_inputs

    case = resolve(_violation())
    got = eq20_inputs(case)
    assert got["xi"] == 1.0 and got["xi_basis"].startswith("default: S1 = S2")
    assert got["frame_force_arm_m"] == case.vehicle.wheel.radius.value == 0.475
    assert got["frame_force_arm_basis"].startswith("default: the wheel radius")
    dumped = case.model_dump(mode="json")["criteria"]["eq20"]
    assert dumped == {"xi": 1.0, "frame_force_arm": None}


@pytest.mark.parametrize("field, value, message", [
    ("xi", 1.5, "criteria.eq20.xi: must be at most 1"),
    ("xi", -0.1, "criteria.eq20.xi: must be at least 0"),
    ("frame_force_arm", "-5 mm", "criteria.eq20.frame_force_arm: must be at least 0 mm"),
    ("frame_force_arm", 0.3, "criteria.eq20.frame_force_arm: expected a quantity with a unit"),
    ("b3", 0.3, "criteria.eq20.b3"),
])
def test_a_bad_eq20_input_names_its_file_and_field(tmp_path, field, value, message):
    path = tmp_path / "case.yaml"
    data = _violation(eq20={field: value})
    path.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True))
    res = runner.invoke(app, ["validate", str(path)])
    assert res.exit_code == 1, res.output
    assert f"{path}:" in res.stderr and message in res.stderr, res.stderr
    assert "Traceback" not in res.output


def test_the_report_lists_xi_b3_and_the_friction_coefficients():
    """Page 1 of the report, "what the answer rests on", lists them in both languages."""
    block = {"status": "satisfied", "assumptions": {
        "creep_law": "paper", "saturation": "none", "friction_tread": 0.25,
        "friction_flange": 0.3, "parameters_assumed": 1, "parameters_total": 2,
        "eq20": {"xi": 0.6, "xi_basis": "case", "frame_force_arm_m": 0.475,
                 "frame_force_arm_basis": "default: the wheel radius r0"}}}
    en = {f["label"]: f["value"] for f in verdict_texts(block, Lang("en"), n_criteria=1)["facts"]}
    assert "ξ = 0.6 (set in the case file)" in en["ξ and b3 of (20)"]
    assert "b3 = 475\xa0mm (the wheel radius" in en["ξ and b3 of (20)"]
    assert en["Friction coefficients"].startswith("μ = 0.25 on the tread")
    assert "μ = 0.30 on the flange" in en["Friction coefficients"]
    uk = verdict_texts(block, Lang("uk"), n_criteria=1)["facts"]
    assert any("ξ = 0,6" in f["value"] for f in uk)


def test_with_profile_contact_the_flange_friction_also_limits_the_flanges_creep():
    # on 1ce1c6b page 1 said the flange's mu entered Nadal's limit and the 1520 mm
    # coefficient only, while profile contact saturates the flange's creep forces with it
    block = {"status": "satisfied", "assumptions": {
        "creep_law": "kalker", "saturation": "polach", "contact_model": "profile",
        "profiles": {"wheel": "S1002", "rail": "60E1", "inclination": 0.025},
        "friction_tread": 0.25, "friction_flange": 0.3}}
    for lang in ("en", "uk"):
        L = Lang(lang)
        facts = {f["label"]: f["value"]
                 for f in verdict_texts(block, L, n_criteria=1)["facts"]}
        assert facts[L.t("v_friction")] == L.t("v_friction_text_profile",
                                                 tread=L.num(0.25, 2), flange=L.num(0.3, 2))
