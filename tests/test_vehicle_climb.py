"""contact.model: climb, the vehicle's wheelsets free vertically and in roll on elastic
profile contact (docs/climb.md, "In the vehicle model (contact.model: climb)").

The cheap checks: the free-wheelset assembly is the same matrix partitioned differently, the
static state carries the vehicle's axle loads (by hand from its masses), the elastic contact's
geometry is the rigid table's, the derailed event, the refusal at rest. The simulations
(the paper's case against the table model, a climb that derails) are marked slow.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from railforce.article import equations_vehicle
from railforce.case import resolve_case
from railforce.errors import CaseError
from railforce.vehicle import assemble

SAMPLES = Path(__file__).resolve().parents[1] / "samples"
G = 9.80665


def _case(sample="dpkr2-profiles.yaml", model="climb", irregularities=None, **changes):
    raw = yaml.safe_load((SAMPLES / sample).read_text())
    raw["contact"]["model"] = model
    raw["distance"] = "70 m"
    if changes.get("speed") == "0 m/s":  # a car at rest has a duration, not a distance
        raw.pop("distance")
        raw["duration"] = "1 s"
    if irregularities is not None:
        raw["track"]["irregularities"] = irregularities
    for path, value in changes.items():
        node = raw
        keys = path.split(".")
        for k in keys[:-1]:
            node = node[k]
        node[keys[-1]] = value
    return resolve_case(raw, base_dir=SAMPLES)


def test_free_wheelsets_partition_the_same_matrices():
    """With free wheelsets the wheelsets' z and phi move from the prescribed coordinates to
    the free ones: every stiffness and damping entry is the one the prescribed model has, the
    masses are the vehicle file's m_w and J_x, and the static wheel loads are the same."""
    veh = equations_vehicle(_case(irregularities=[]))
    a, b = assemble(veh), assemble(veh, free_wheelsets=True)
    assert b.prescribed_labels == []
    assert set(b.free_labels) == set(a.free_labels) | set(a.prescribed_labels)
    ia = [b.free_labels.index(x) for x in a.free_labels]
    ip = [b.free_labels.index(x) for x in a.prescribed_labels]
    for big, small in (("K", "K"), ("C", "C")):
        full_b = getattr(b, f"{big}_ff")
        np.testing.assert_array_equal(full_b[np.ix_(ia, ia)], getattr(a, f"{small}_ff"))
        np.testing.assert_array_equal(full_b[np.ix_(ia, ip)], getattr(a, f"{small}_fp"))
        np.testing.assert_array_equal(full_b[np.ix_(ip, ip)], getattr(a, f"{small}_pp"))
    assert b.M[b.ws_z] == pytest.approx(a.ws_mass)
    assert b.M[b.ws_phi] == pytest.approx(a.ws_jx)
    np.testing.assert_array_equal(b.static_wheel_load, a.static_wheel_load)


def test_rail_heads_border_the_matrices():
    """with_rail_heads adds two coordinates per wheelset, the rail heads under its wheels,
    each a mass on the track's lateral stiffness and damping to the ground and coupled to
    nothing else: the vehicle's matrices are bordered by a diagonal, every other entry kept."""
    from railforce.vehicle import with_rail_heads

    b = assemble(equations_vehicle(_case(irregularities=[])), free_wheelsets=True)
    r = with_rail_heads(b, 60.0, 30e6, 30e3)
    nf = b.n_free
    assert r.free_labels[:nf] == b.free_labels
    assert r.free_labels[nf:] == [f"ws{i}_rail_{s}.y" for i in range(1, 5)
                                  for s in ("left", "right")]
    np.testing.assert_array_equal(r.ws_rail, nf + np.arange(8).reshape(4, 2))
    for name, diag in (("K_ff", 30e6), ("C_ff", 30e3), ("Kgeo_ff", 0.0)):
        big = getattr(r, name)
        np.testing.assert_array_equal(big[:nf, :nf], getattr(b, name))
        np.testing.assert_array_equal(big[nf:, :nf], 0.0)
        np.testing.assert_array_equal(big[:nf, nf:], 0.0)
        np.testing.assert_array_equal(big[nf:, nf:], np.diag(np.full(8, diag)))
    np.testing.assert_array_equal(r.M, np.concatenate([b.M, np.full(8, 60.0)]))
    np.testing.assert_array_equal(r.frame_force_k[:, :nf], b.frame_force_k[:, :nf])
    np.testing.assert_array_equal(r.frame_force_k[:, nf:], 0.0)
    with pytest.raises(ValueError):
        with_rail_heads(assemble(equations_vehicle(_case(irregularities=[]))), 60.0, 3e7, 0.0)


def test_rail_head_mass_default_and_field():
    """The rail head's mass: track.rail_lateral_mass when given (written into the resolved
    case only then, so no earlier case's hash moves), else RAIL_HEAD_MASS; a mass outside
    1 kg .. 1 t is refused naming the field."""
    from railforce.climb.vehicle import RAIL_HEAD_MASS, rail_head

    case = _case(irregularities=[])
    assert rail_head(case.track) == (RAIL_HEAD_MASS, 30e6, 30e3)
    assert "rail_lateral_mass" not in case.model_dump(mode="json")["track"]
    heavy = _case(irregularities=[], **{"track.rail_lateral_mass": "66 kg"})
    assert rail_head(heavy.track)[0] == pytest.approx(66.0)
    assert heavy.model_dump(mode="json")["track"]["rail_lateral_mass"] == pytest.approx(66.0)
    with pytest.raises(CaseError, match="rail_lateral_mass"):
        _case(irregularities=[], **{"track.rail_lateral_mass": "2 t"})


@pytest.fixture(scope="module")
def straight():
    """The paper's vehicle on straight ideal track with profile contact, both models."""
    from railforce.simulation import build_model

    return {m: build_model([_case(model=m, irregularities=[])]) for m in ("profile", "climb")}


def test_static_state_carries_the_axle_loads(straight):
    """At rest on straight ideal track (the state X = 0) each wheel carries the static load:
    by hand, a quarter of the car body, half a bogie frame and the wheelset,
    (39.65 / 4 + 4.6 / 2 + 1.52) t g = 134.67 kN per axle, half per wheel; nothing
    accelerates, and the centred wheelset's lateral forces cancel."""
    model = straight["climb"]
    X = np.zeros((1, 2 * model.nf))
    h = model.evaluate(0.0, X, full=True)
    axle = (39.65e3 / 4 + 4.6e3 / 2 + 1.52e3) * G
    np.testing.assert_allclose(h["wheel_load"][0], axle / 2, rtol=1e-5)
    np.testing.assert_allclose(h["lateral_force"][0, :, 0], -h["lateral_force"][0, :, 1],
                               atol=1e-6 * axle)
    acc = model.evaluate(0.0, X)[0]
    labels = model.vehicle.free_labels
    z = [labels.index(f"ws{i}.z") for i in range(1, 5)]
    # 1e-4 of g: the Newton of the static state stops at ~1e-5 of the load (the grid's noise)
    assert np.max(np.abs(acc[z])) < 1e-3
    # the rail heads at their static place carry their wheels' static lateral forces
    rails = [labels.index(f"ws{i}_rail_{s}.y") for i in range(1, 5) for s in ("left", "right")]
    assert np.max(np.abs(acc[rails])) < 1e-6
    assert np.all(h["lift"][0] == 0.0)
    assert np.all(h["rail_shift"][0] == 0.0)
    assert not np.any(h["flange_contact"][0])


def test_elastic_contact_has_the_tables_geometry(straight):
    """The elastic contact's tread point, shifted laterally with the wheelset resting on its
    rails (height and roll where the contact carries the load), has the rolling radius and
    contact angle of the rigid contact table (railforce.contact.tables) within 2 um and
    0.02 deg up to 8 mm, where the table's flange first touches at 8.19 mm."""
    from railforce.climb.vehicle import _eval, static_position
    from railforce.contact.wheel import W_CONTACT_ANGLE, W_RADIUS_INCREMENT

    ca = straight["climb"].params.climb
    tb = straight["profile"].params.contact_tables
    prm = ca.params[0]
    om = prm[3] / ca.r_static[0, 0]
    z = ca.z0[0, 0]
    for y in (0.0, 0.003, 0.006, 0.008):
        z, phi, _ = static_position(ca, 0, prm, ca.fz0[0, 0], 0.0, z, y=y, om=om)
        _, out, _ = _eval(ca, 0, prm, z, phi, om, full=True, y=y)
        left, right = tb.row(tb.index[0, 0, 0], y), tb.row(tb.index[0, 0, 1], -y)
        assert out[W_RADIUS_INCREMENT] == pytest.approx([left[0], right[0]], abs=2e-6)
        assert np.degrees(out[W_CONTACT_ANGLE]) == pytest.approx(
            np.degrees(np.arctan([left[1], right[1]])), abs=0.02)


def test_derailed_event_from_the_run():
    """A run that stopped because a flange tip passed its rail's crown carries the event
    'derailed' with where and when, first in time among the events."""
    from types import SimpleNamespace

    from railforce.events import detect_events

    t = np.linspace(0.0, 1.0, 6)
    z = np.zeros((6, 1, 2))
    h = {"tread_load": z + 1e4, "outward": z, "flange_contact": z, "y_q": z}
    case = _case(model="conicity", irregularities=[], **{"contact.creep_law": "kalker"})
    run = SimpleNamespace(histories=h, wheelsets=["ws1"], x=30.0 * t,
                          wheelset_lag=np.zeros(1), t=t, case=case,
                          solver={"derailed": {"t_s": 0.9, "x_m": 27.0, "wheelset": "ws1",
                                               "wheel": "right", "mode": "wheel drop"}})
    events = detect_events(run, 1.0)
    assert [(e["kind"], e["wheelset"], e["wheel"], e["x_m"], e["mode"]) for e in events] == [
        ("derailed", "ws1", "right", 27.0, "wheel drop")]
    assert "fell off its rail" in events[0]["message"]


def test_climb_at_rest_is_refused():
    from railforce.simulation import simulate

    with pytest.raises(CaseError, match="climb simulates a running vehicle"):
        simulate(_case(irregularities=[], speed="0 m/s"))


# ----------------------------------------------------------------------------------------
# simulations
# ----------------------------------------------------------------------------------------
def _paper(model, amplitude):
    irr = [{"type": "sinusoid", "plane": "lateral", "rail": "both", "amplitude": amplitude,
            "wavelength": "15 m", "phase": "0 deg", "start": "5 m", "fade_in": "10 m"}]
    return _case(model=model, irregularities=irr)


@pytest.mark.slow
@pytest.mark.parametrize("amplitude", ["3 mm", "6 mm"])
def test_paper_case_frame_force_agrees_with_the_table_model(amplitude, monkeypatch):
    """The paper's case with profiles (30 m/s, 70 m): the frame force of ws1 agrees with
    contact.model: profile within 12 %, at 3 mm (light or no flange contact; sum(Y) of ws1
    too) and at the paper's 6 mm. The two share the profiles' geometry (test above); the
    tolerance is FASTSIM's saturation against Polach's (a few %) and the contact angle at
    which the flange's normal force is taken. At 3 mm the comparison is like with like: the
    climb contact without the tread's spin, which the tables leave out (with it the climb
    model's ws1 frame force is 14 % lower, docs/climb.md 7.3; at 6 mm the flange bounds the
    excursion in both models and the spin is kept)."""
    import dataclasses

    import railforce.climb.vehicle as cv
    from railforce.simulation import simulate

    if amplitude == "3 mm":
        orig = cv._setup_of
        monkeypatch.setattr(cv, "_setup_of",
                            lambda case: dataclasses.replace(orig(case), spin=False))
    peaks = {}
    for model in ("profile", "climb"):
        r = simulate(_paper(model, amplitude))
        w = r.window
        h = r.histories
        peaks[model] = (np.abs(h["frame_force"][w, 0]).max(),
                        np.abs(h["lateral_force"][w, 0].sum(axis=1)).max())
    assert peaks["climb"][0] == pytest.approx(peaks["profile"][0], rel=0.12)
    if amplitude == "3 mm":
        assert peaks["climb"][1] == pytest.approx(peaks["profile"][1], rel=0.12)


@pytest.mark.slow
def test_paper_case_flange_on_the_rail_heads():
    """The paper's case (6 mm): the flange strikes a rail head on the track's 30 MN/m, as the
    table model's flange acts through it. (1) The directing force of ws1 is the table model's
    within 20 %: the two differ in the contact angle at which the normal force is taken
    (N = H / sin(delta): the table's angle is frozen at first touch, the elastic contact's
    follows the flank, 60-70 deg: up to 8 %) and in the saturation (FASTSIM against Polach,
    the frame force's 12 %). On the rigid rail it was 2.9 times. (2) Hooke: where a rail head
    is deflected most, its deflection is its wheel's lateral force (less the static force)
    over the stiffness within 5 %: at the 2.5 s period of the excitation the head's inertia
    and damping (60 kg, 30 kN s/m on 30 MN/m: 112 Hz) carry almost nothing."""
    from railforce.simulation import simulate

    runs = {m: simulate(_paper(m, "6 mm")) for m in ("profile", "climb")}
    d = {m: np.nanmax(r.histories["directing_force"][r.window, 0], axis=0)
         for m, r in runs.items()}
    np.testing.assert_allclose(d["climb"], d["profile"], rtol=0.20)
    h = runs["climb"].histories
    shift = h["rail_shift"][:, 0]                       # ws1, (T, 2)
    f_out = h["lateral_force"][:, 0] * np.array([-1.0, 1.0])   # toward each field side
    for j in range(2):
        k = int(np.argmax(shift[:, j]))
        assert shift[k, j] > 5e-4                       # the flange's, not the tread's
        assert shift[k, j] == pytest.approx((f_out[k, j] - f_out[0, j]) / 30e6, rel=0.05)


def test_integration_stops_when_a_flange_tip_passes_the_crown(straight):
    """The integrator stops a case whose wheel's flange tip is above its rail's crown after
    a step, as a result (not an error): the time, the wheelset and the side, and the output
    times not reached are NaN. ws2 starts 30 mm above its static height; the new GOST
    flange's tip is 28.8 mm below the rail's crown there (its left wheel is found first)."""
    from railforce.solver.kernel import FastBatchedModel

    model = straight["climb"]
    fast = FastBatchedModel(model.vehicle, model.params)
    X0 = np.zeros((1, 2 * model.nf))
    X0[0, model.vehicle.free_labels.index("ws2.z")] = 0.030
    t_out = np.linspace(0.0, 0.01, 6)
    res = fast.integrate(X0, t_out, method="rk4", fixed_step=1e-4)
    assert res.derailed == {0: dict(t_s=pytest.approx(1e-4), wheelset=1, side=0, outputs=1)}
    assert np.all(np.isnan(res.X[1:]))
    np.testing.assert_array_equal(res.X[0], X0)


@pytest.mark.slow
def test_simulate_ends_with_the_derailed_event(lowered_crown, tmp_path):
    """Through simulate and the CLI: a run whose flange tip passes the crown ends there, with
    the event 'derailed' first (mode flange climb), the verdict violated (the derailed wheel's
    criteria decided by it, as a lifted wheel's), and
    summary.json written even when it happens before the results count. (The rails' crown is
    lowered by 28.5 mm, so the new flange's tip is 0.3 mm below it at rest and the first
    flange contact of the paper's sinusoid lifts it over.)"""
    import json

    from typer.testing import CliRunner

    from railforce.cli import app

    irr = [{"type": "sinusoid", "plane": "lateral", "rail": "both", "amplitude": "6 mm",
            "wavelength": "15 m", "phase": "0 deg", "start": "2 m", "fade_in": "5 m"}]
    raw = yaml.safe_load((SAMPLES / "dpkr2-profiles.yaml").read_text())
    raw["contact"]["model"] = "climb"
    raw["distance"] = "40 m"
    raw["track"]["irregularities"] = irr
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(raw))
    out = tmp_path / "out"
    res = CliRunner().invoke(app, ["simulate", str(path), "--out", str(out)])
    assert res.exit_code == 0, res.output
    summary = json.loads((out / "summary.json").read_text())
    first = summary["events"][0]
    assert (first["kind"], first["wheelset"]) == ("derailed", "ws1")
    assert first["x_m"] < 40.0
    assert first["mode"] == "flange climb"
    # a wheel the simulation saw derail decides its criteria as a lifted wheel does (Y/Q inf)
    assert summary["verdict"]["status"] == "violated"


def test_climb_summary_of_a_derailed_wheel():
    """summary.json's climb block, on histories made by hand: ws1's right wheel loads its
    flange at 50-70 deg from t = 0.2 s, unloads at 0.3 s, loads it again from 0.5 s and
    derails at 0.75 s (between outputs) while its lift rises to 20 mm; the climb is the last
    stretch, 0.5 s to the derailment: 0.25 s, 5 m at 20 m/s, at the angle of attack the
    wheelset's yaw gives the right wheel (-psi: 4 mrad)."""
    from types import SimpleNamespace

    from railforce.climb.vehicle import climb_summary

    t = np.arange(0.0, 0.71, 0.05)                  # 15 outputs, the last at 0.70 s
    n = t.size
    angle = np.full((n, 1, 2), np.radians(3.0))
    lift = np.zeros((n, 1, 2))
    on1 = (t >= 0.2) & (t < 0.3)
    on2 = t >= 0.5
    angle[on1, 0, 1] = np.radians(50.0)
    angle[on2, 0, 1] = np.radians(70.0)
    lift[on2, 0, 1] = np.linspace(0.002, 0.020, on2.sum())
    run = SimpleNamespace(
        t=t, x=20.0 * t, wheelsets=["ws1"], wheelset_lag=np.zeros(1),
        histories={"lift": lift, "contact_angle": angle, "rail_shift": np.zeros((n, 1, 2)),
                   "yaw": np.full((n, 1), -0.004)},
        solver={"derailed": {"t_s": 0.75, "x_m": 15.0, "wheelset": "ws1", "wheel": "right",
                             "mode": "flange climb"}})
    s = climb_summary(run)
    right = s["wheelsets"][0]["wheels"]["right"]
    left = s["wheelsets"][0]["wheels"]["left"]
    assert right["derailed"] and right["derailed_mode"] == "flange climb"
    assert not left["derailed"] and left["climb"] is None
    c = right["climb"]
    assert c["from_t_s"] == pytest.approx(0.5) and c["from_x_m"] == pytest.approx(10.0)
    assert c["to_t_s"] == pytest.approx(0.75) and c["to"] == "derailed"
    assert c["duration_s"] == pytest.approx(0.25) and c["distance_m"] == pytest.approx(5.0)
    assert c["lift_at_end_m"] == pytest.approx(0.020)
    assert c["aoa_mean_mrad"] == pytest.approx(4.0)
    assert right["contact_angle_max_deg"] == pytest.approx(70.0)
    assert right["lift_max_m"] == pytest.approx(0.020)


def test_validity_note_of_a_derailment():
    """A run the climb contact followed to its derailment is not 'outside the small-
    displacement model': the note says the simulation followed the wheel there."""
    from railforce.events import validity_note

    ev = {"kind": "derailed", "message": "derailed (wheel drop: the wheel fell off its rail) "
          "at x = 38.24 m"}
    note = validity_note([ev])
    assert note.startswith("The simulation followed the wheel to its derailment")
    assert "small-displacement" not in note
    lift = {"kind": "wheel_lift", "message": "wheel lift"}
    assert "small-displacement model is not valid" in validity_note([lift])
