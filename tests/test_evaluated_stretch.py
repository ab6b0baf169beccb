"""What the verdict sees: the stretch after the run-in and before the model leaves its range.

Issue 11 A1/A2: a lifted wheel (Q <= 0) ended the run with "lowpass: the signal contains NaN"
and a search then called the case safe; a defect beyond the run, or half-sines that moved the
start of evaluation past themselves, passed every criterion unseen. The expectations here
follow from the definitions (docs/criteria.md, "Criteria at the edge of the model's range"):
a wheel that has lifted has no Y/Q below any limit (Y/Q -> +inf as Q -> 0+), ΔQ/Q0 = 1 and the
1520 mm coefficient K = 0; nothing after the first event is evaluated.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from railforce.case import resolve_case
from railforce.cli import app
from railforce.errors import CaseError
from railforce.simulation import simulate

runner = CliRunner()

TRACK = {"gauge": "1520 mm", "flange_clearance": {"left": "7 mm", "right": "7 mm"},
         "rail_lateral_stiffness": "30 MN/m", "rail_lateral_damping": "30 kN s/m"}


def _case(irregularities, *, speed="30 m/s", distance="60 m", **extra):
    return {"title": "stretch test", "vehicle": {"preset": "dpkr2"},
            "track": {**TRACK, "irregularities": irregularities}, "speed": speed,
            "distance": distance, "contact": {"creep_law": "paper", "saturation": "none"},
            "solver": {"output_step": "2 ms"}, **extra}


DIP = {"type": "defect", "shape": "cosine", "plane": "vertical", "rail": "both",
       "amplitude": "-20 mm", "length": "2 m", "position": "30 m"}


@pytest.fixture(scope="module")
def lifted():
    return simulate(resolve_case(_case([DIP], speed="40 m/s", distance="60 m")))


def test_a_lifted_wheel_is_a_violation_not_an_error(lifted):
    s = lifted.summary
    first = s["verdict"]["first_event"]
    assert first["kind"] == "wheel_lift"
    assert s["verdict"]["status"] == "violated"
    by = {c["name"]: c for c in s["criteria_all"]}
    wheel = f"{first['wheelset']}.{first['wheel']}"
    yq = by[f"derailment_yq_2m.{wheel}"]
    assert yq["state"] == "violated" and yq["value"] is None and yq["value_text"] == "+inf"
    json.dumps(s, allow_nan=False)  # strict JSON: +inf is written as null with its text
    assert by[f"wheel_unloading.{wheel}"]["value"] == 1.0
    assert by[f"gost1520_stability_coefficient.{wheel}"]["value"] == 0.0
    assert "lifted" in yq["state_reason"]
    assert next(c for c in lifted.verdict.criteria if c.name == yq["name"]).value == np.inf


def test_nothing_after_the_first_event_is_evaluated(lifted):
    s = lifted.summary
    first = s["verdict"]["first_event"]
    stretch = s["verdict"]["evaluated_stretch"]
    assert stretch["to_x_m"] < first["x_m"] + 1e-9
    # the wheels not decided by the event passed before it, so they are undetermined, never
    # satisfied: the run did not show they would pass
    states = {c["state"] for c in s["criteria_all"]}
    assert "satisfied" not in states
    assert s["verdict"]["undetermined"]


def test_only_events_at_the_first_instant_decide(lifted):
    """A lift the model predicts after it left its range (the trailing wheelsets reach the dip
    later) comes from states that describe nothing: it does not decide a criterion."""
    s = lifted.summary
    first = s["verdict"]["first_event"]
    later = [e for e in s["events"] if e["t_s"] > first["t_s"] + 0.01]
    assert later, "the trailing wheelsets also lift in this case"
    by = {c["name"]: c for c in s["criteria_all"]}
    for e in later:
        c = by[f"derailment_yq_2m.{e['wheelset']}.{e['wheel']}"]
        assert "decided_by_event" not in c["details"]


def test_simulate_cli_writes_the_violated_lift_and_exits_4_with_fail_on_violation(tmp_path):
    import yaml

    case = tmp_path / "dip.yaml"
    case.write_text(yaml.safe_dump(_case([DIP], speed="40 m/s")))
    res = runner.invoke(app, ["simulate", str(case), "--out", str(tmp_path / "o"), "-q",
                              "--fail-on-violation"])
    assert res.exit_code == 4, res.output  # violated (docs/outputs.md, exit codes)
    summary = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert summary["verdict"]["status"] == "violated"
    assert "VIOLATED" in res.output and "NaN" not in res.output


def test_a_climb_decides_the_wheels_yq_by_its_mean():
    """criteria-violation.yaml's setting: overspeed on a 10 mm alignment. The flange climbs
    (Y/Q above Nadal over 2 m); the Y/Q criterion of that wheel is the climb's mean Y/Q."""
    from conftest import SAMPLES

    from railforce.case import load_case

    r = simulate(load_case(SAMPLES / "criteria-violation.yaml"))
    first = r.summary["verdict"]["first_event"]
    assert first["kind"] == "wheel_climb"
    c = next(c for c in r.summary["criteria_all"]
             if c["name"] == f"derailment_yq_2m.{first['wheelset']}.{first['wheel']}")
    assert c["state"] == "violated"
    assert c["value"] == pytest.approx(first["y_q_mean"])
    assert c["value"] > r.summary["settings"]["nadal_limit"]


def _problems(data) -> list[str]:
    with pytest.raises(CaseError) as exc:
        simulate(resolve_case(data))
    return [f"{p.path}: {p.message}" for p in exc.value.problems]


def test_a_defect_beyond_the_run_is_an_error():
    kink = {"type": "defect", "shape": "kink", "plane": "lateral", "rail": "both",
            "amplitude": "30 mm", "length": "10 m", "position": "500 m"}
    (msg,) = _problems(_case([kink], distance="60 m"))
    assert msg.startswith("track.irregularities.0.position") and "ends at 505 m" in msg


def test_half_sines_have_no_run_in_and_are_evaluated():
    """Two half-sine defects written as sinusoids of finite length without fade-in: they are
    isolated defects, so evaluation starts at 0 m and the wheelsets are assessed on them
    (before, they moved the start of evaluation to 123.6 m, past themselves)."""
    half = {"type": "sinusoid", "plane": "lateral", "rail": "both", "amplitude": "10 mm",
            "wavelength": "16 m", "length": "8 m", "fade_in": "0 m"}
    data = _case([{**half, "start": "96 m"}, {**half, "start": "104 m", "phase": "180 deg"}],
                 distance="140 m")
    r = simulate(resolve_case(data))
    assert r.summary["evaluation"]["from_x_m"] == 0.0
    stretch = r.summary["verdict"]["evaluated_stretch"]
    last = stretch["per_wheelset"][-1]
    assert last["from_x_m"] <= 96.0 and last["to_x_m"] >= 112.0


def test_a_continuing_irregularity_outside_the_evaluated_stretch_is_an_error():
    sine = {"type": "sinusoid", "plane": "lateral", "rail": "both", "amplitude": "6 mm",
            "wavelength": "15 m", "start": "0 m", "length": "30 m", "fade_in": "15 m"}
    msgs = _problems(_case([sine, DIP | {"position": "80 m", "amplitude": "-1 mm"}],
                           distance="90 m"))
    assert any("outside the evaluated stretch" in m for m in msgs)


def test_formula_criteria_with_contact_only_after_the_event_are_undetermined():
    """criteria-violation.yaml climbs before results count: the flange contact lies after the
    event, so the Y/Q criteria of (19), (21), (22) are listed, undetermined, not left out."""
    from conftest import SAMPLES

    from railforce.case import load_case

    r = simulate(load_case(SAMPLES / "criteria-violation.yaml"))
    kinds = {c["name"].split(".")[0]: c for c in r.summary["criteria"]}
    for key in ("eq19", "eq21", "eq22"):
        assert kinds[f"derailment_yq_{key}"]["state"] == "undetermined"
