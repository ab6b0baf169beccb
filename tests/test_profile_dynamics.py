"""Profile contact in the dynamics (contact.model: profile; railforce/contact/tables.py).

Checks against what railforce's tables did not produce: Klingel's wavelength of a pure cone
through the table path, the table's flange penetration against the profiles' geometry, and the
conicity model as the special case of a cone wheel; and the case rules."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import DATA, SAMPLES, paper_case
from test_physics import kinematic_wavelength

from railforce.case import resolve_case
from railforce.contact.profile_geometry import ContactSetup, wheel_on_rail
from railforce.contact.profiles import cone_wheel, rounded_rail, shipped_profile
from railforce.contact.tables import (
    T_CX,
    T_DR,
    T_PEN,
    T_TAN,
    T_TANF,
    W_RANGE,
    W_STEP,
    wheel_table,
)
from railforce.errors import CaseError
from railforce.simulation import build_model
from railforce.solver import integrate


def _write(profile, path, kind):
    lines = [f"# kind: {kind}", "# status: synthetic", "y_mm,z_mm"]
    lines += [f"{y * 1e3:.6f},{z * 1e3:.6f}" for y, z in zip(profile.y, profile.z, strict=True)]
    path.write_text("\n".join(lines) + "\n")
    return path


def _grid():
    return -W_RANGE + W_STEP * np.arange(int(round(2 * W_RANGE / W_STEP)) + 1)


def test_a_cone_on_a_rounded_rail_gives_the_cone_and_the_flange_where_the_profiles_meet():
    """A 1:20 cone (flange flank 70 deg) over a 300 mm crown: the table's rolling radius grows
    as 0.05 w and its contact angle is atan 0.05 on the tread; past the flange's touch the
    penetration grows one to one with w and the flange's angle is the flank's."""
    wheel, rail = cone_wheel(0.05), rounded_rail(0.3)
    setup = ContactSetup(wheel_left=wheel, wheel_right=wheel, rail_left=rail, rail_right=rail,
                         gauge=1.435, back_to_back=1.360, inclination=0.0, radius_left=0.46,
                         radius_right=0.46)
    t = wheel_table(wheel_on_rail(setup, "left"), 0.46, 210e9, 0.28)
    w = _grid()
    tread = (np.abs(w) < 3e-3)
    slope = np.polyfit(w[tread], t[tread, T_DR], 1)[0]
    assert slope == pytest.approx(0.05, rel=1e-3)
    np.testing.assert_allclose(t[tread, T_TAN], 0.05, rtol=1e-6)
    touch = w[np.argmax(t[:, T_PEN] >= 0.0)]
    beyond = w > touch + 1e-3
    np.testing.assert_allclose(t[beyond, T_PEN], w[beyond] - touch, atol=W_STEP)
    assert t[beyond, T_TANF] == pytest.approx(math.tan(math.radians(70.0)), rel=0.02)
    assert (t[:, T_CX] > 0).all()


def test_the_shipped_1520_pair_touches_its_flange_where_its_clearance_says():
    """GOST 10791 on R65 1:20, gauge 1520, back-to-back 1440: the flange touches (upright
    wheel) between the clearance of the nominal dimensions and it plus the flange root's
    width, and the tread's contact angle is the 1:20 cone's."""
    w_p, r_p = shipped_profile("GOST-10791-new"), shipped_profile("R65")
    setup = ContactSetup(wheel_left=w_p, wheel_right=w_p, rail_left=r_p, rail_right=r_p,
                         gauge=1.520, back_to_back=1.440, inclination=1 / 20,
                         radius_left=0.475, radius_right=0.475)
    t = wheel_table(wheel_on_rail(setup, "right"), 0.475, 210e9, 0.28)
    w = _grid()
    touch = w[np.argmax(t[:, T_PEN] >= 0.0)]
    assert 7.0e-3 < touch < 9.3e-3  # docs/contact-geometry.md: rigid contact 8.2 mm
    centre = np.abs(w) < 4e-3
    np.testing.assert_allclose(t[centre, T_TAN], 0.05, rtol=1e-3)


def _cone_case(tmp_path, speed, t_end, model="profile"):
    wheel = _write(cone_wheel(0.05), tmp_path / "cone.csv", "wheel")
    rail = _write(rounded_rail(0.3), tmp_path / "rail.csv", "rail")
    vehicle = tmp_path / "free_wheelset.yaml"
    vehicle.write_text((DATA / "vehicles" / "free_wheelset.yaml").read_text())
    case = {
        "title": "free wheelset on cone profiles",
        "vehicle": {"preset": str(vehicle)},
        "track": {"flange_clearance": {"left": "7 mm", "right": "7 mm"}, "irregularities": [],
                  "rail_lateral_stiffness": "30 MN/m", "rail_lateral_damping": "30 kN s/m"},
        "speed": f"{speed} m/s", "duration": f"{t_end} s",
        "contact": {"model": "conicity", "creep_law": "kalker", "saturation": "none"},
        "solver": {"method": "dopri5", "rtol": 1e-8, "atol": 1e-12, "output_step": "5 ms"},
    }
    if model == "profile":
        case["contact"].update(model="profile", profiles={
            "wheel": str(wheel), "rail": str(rail), "inclination": 0,
            "gauge": "1435 mm", "back_to_back": "1360 mm"})
    return resolve_case(case, base_dir=tmp_path)


def cone_on_crown_conicity(lam, crown, l0, r0):
    """Effective conicity of a rigid wheelset of cones (conicity ``lam``) on rails with a
    circular crown of radius ``crown``, with the wheelset's roll: derived by hand, to first
    order in the shift y. The wheel's surface touches the crown where their slopes agree; a
    roll phi turns the wheel's slope, so the contact moves over the crown by crown phi cos(a)
    (a = atan lam) and over the wheel, whose lowest point swings by r0 phi, by y + (crown cos a +
    r0) phi: Delta r = 2 lam (y + (crown cos a + r0) phi). Equal heights of the two contacts give
    phi (l0 - lam r0) = lam y (the crown's own sin a - lam cos a cancels). Hence
    lam_e = lam (1 + lam (crown cos a + r0) / (l0 - lam r0))."""
    a = math.atan(lam)
    return lam * (1.0 + lam * (crown * math.cos(a) + r0) / (l0 - lam * r0))


def test_a_free_wheelset_on_cone_profiles_has_klingels_wavelength(tmp_path):
    """Klingel (1883): L = 2 pi sqrt(r0 S / lambda), with S the half distance of the contact
    points, here from the profiles (the cone's contact points on the crowns), and lambda the
    effective conicity of cones on 300 mm crowns with the wheelset's roll, derived by hand
    (cone_on_crown_conicity: 0.05271 for the 0.05 cone; the roll raises it by 5.4 %), through
    the table path of the dynamics."""
    case = _cone_case(tmp_path, 5.0, 14.0)
    model = build_model([case])
    veh = model.vehicle
    X0 = np.zeros((1, 2 * model.nf))
    X0[0, veh.free_index("ws1.y")] = 1e-3
    t = np.arange(0.0, 14.0, 0.005)
    res = integrate(model.rhs, X0, t, rtol=1e-8, atol=1e-12, max_step=5e-3)
    y = res.X[:, 0, veh.free_index("ws1.y")]
    assert np.abs(y).max() < 3e-3
    # the cone touches the 300 mm crown where the crown's slope is the cone's, R sin(atan 0.05)
    # = 15.0 mm from the rail's centre line toward the gauge; the centre line lies gauge / 2
    # from the track's centre plus the gauge point's distance (14 mm below the top) from it
    rail = rounded_rail(0.3)
    gauge_side = rail.y < 0
    y_gp = float(np.interp(-0.014, rail.z[gauge_side], rail.y[gauge_side]))
    l0 = 1.435 / 2 - y_gp - 0.3 * math.sin(math.atan(0.05))
    assert l0 == pytest.approx(0.7385, abs=1e-3)
    lam_e = cone_on_crown_conicity(0.05, 0.3, l0, 0.475)
    assert lam_e == pytest.approx(0.05271, abs=1e-5)
    klingel = 2 * np.pi * np.sqrt(0.475 * l0 / lam_e)
    measured = kinematic_wavelength(t, y, 5.0)
    assert measured == pytest.approx(klingel, rel=0.01)
    assert abs(measured - klingel) < 0.5 * abs(  # and not the vehicle file's l0 (0.79 m)
        2 * np.pi * np.sqrt(0.475 * veh.contact_half_distance / lam_e) - klingel)


def test_the_tables_roll_is_the_rigid_contacts(tmp_path):
    """The per-wheel tables carry the wheelset's roll: their Delta r of the cone on 300 mm
    crowns is the hand-derived effective conicity's (cone_on_crown_conicity), not the cone's
    0.05, which an upright wheel would give."""
    from railforce.contact.tables import table_grid, tables_for_cases

    tables = tables_for_cases([_cone_case(tmp_path, 5.0, 1.0)])
    w = table_grid()
    left, right = (tables.data[tables.index[0, 0, j]][:, 0] for j in (0, 1))
    y = np.array([1e-3, 2e-3, 3e-3])
    delta_r = np.interp(y, w, left) - np.interp(-y, w, right)
    l0 = float(tables.half_distance[0, 0])
    assert delta_r / (2 * y) == pytest.approx(
        np.full(3, cone_on_crown_conicity(0.05, 0.3, l0, 0.475)), rel=2e-3)


def test_profile_contact_needs_profiles_and_kalker():
    base = paper_case(distance="80 m")
    base["contact"] = {"model": "profile", "creep_law": "paper"}
    with pytest.raises(CaseError) as err:
        resolve_case(base, base_dir=SAMPLES)
    text = str(err.value)
    assert "creep_law must be kalker" in text and "contact.profiles" in text.replace(
        "contact.profiles:", "contact.profiles")


def test_a_conicity_case_keeps_its_hash_and_its_numbers():
    """contact.model defaults to conicity and is not written into the resolved case: a case
    without it hashes as before, and the same field given explicitly changes nothing."""
    a = resolve_case(paper_case(distance="80 m"), base_dir=SAMPLES)
    explicit = paper_case(distance="80 m")
    explicit.setdefault("contact", {})["model"] = "conicity"
    b = resolve_case(explicit, base_dir=SAMPLES)
    assert "model" not in a.model_dump()["contact"]
    assert a.model_dump() == b.model_dump()


def test_nadal_limit_takes_the_profiles_flange_angle():
    """With profile contact the criteria's flange angle is the profiles' (S1002's flank is
    about 70 deg, not the vehicle file's 60): Nadal's limit rises accordingly; on the conicity
    model it stays the vehicle file's."""
    from railforce.contact.tables import flange_angle
    from railforce.criteria import nadal_limit
    from railforce.simulation import simulate

    case = paper_case(distance="80 m")
    case["track"]["gauge"] = "1435 mm"
    case["contact"] = {"model": "profile", "creep_law": "kalker", "saturation": "polach",
                       "profiles": {"wheel": "S1002", "rail": "60E1", "inclination": "1:40"}}
    profile = resolve_case(case, base_dir=SAMPLES)
    conicity = resolve_case(paper_case(distance="80 m"), base_dir=SAMPLES)
    g_profile, g_nominal = flange_angle(profile), flange_angle(conicity)
    assert g_nominal == pytest.approx(float(conicity.vehicle.wheel.flange_angle.value))
    assert math.degrees(g_profile) == pytest.approx(70.0, abs=1.5)
    result = simulate(profile)
    yq = next(c for c in result.summary["criteria"] if c["name"].startswith("derailment_yq_2m"))
    assert yq["limit"] == pytest.approx(nadal_limit(g_profile, 0.30), rel=1e-9)


def test_newton_holds_in_a_curve_with_profile_contact():
    """In a steady 600 m curve with 150 mm cant at a_u = 0.7 m/s^2 the rails hold the whole
    car whatever the contact model: the sum over all wheels of Y is the car's mass times a_u
    (flange contact and its friction included)."""
    from test_curves import curve_alignment, run

    from railforce.vehicle import GRAVITY

    speed = math.sqrt(600.0 * (0.7 + GRAVITY * 0.15 / 1.6))
    case = paper_case(speed=f"{speed} m/s", distance="300 m", track_irregularities=[])
    case["track"]["alignment"] = curve_alignment()
    case["contact"] = {"model": "profile", "creep_law": "kalker", "saturation": "polach",
                       "profiles": {"wheel": "GOST-10791-new", "rail": "R65",
                                    "inclination": "1:20"}}
    model, t, X, h = run(resolve_case(case, base_dir=SAMPLES))
    last = t > t[-1] - 2.0
    mass = model.vehicle.total_mass
    assert h["unbalanced_acceleration"][last].mean() == pytest.approx(0.7, abs=1e-6)
    assert h["sum_y"][last].sum(axis=1).mean() == pytest.approx(mass * 0.7, rel=0.003)


def test_the_flange_overrun_event_uses_the_profiles_flange():
    """With profile contact a wheel has overrun its flange once it has moved past where its
    flange touches by its profile's flange height (28 mm): not at the case's nominal clearance
    (7 mm). GOST 10791 on R65 1:20: the rigid contact of the wheelset with its roll (railforce
    contact, which solves both wheels' contacts together) jumps to the flange between 8.18 and
    8.20 mm; the table's touch must lie there."""
    from types import SimpleNamespace

    import yaml

    from railforce.contact.tables import flange_reach
    from railforce.events import detect_events

    case = resolve_case(yaml.safe_load((SAMPLES / "dpkr2-profiles.yaml").read_text()),
                        base_dir=SAMPLES)
    clearance, height = flange_reach(case)
    assert clearance == pytest.approx(np.full((4, 2), 8.19e-3), abs=0.03e-3)
    assert height == pytest.approx(np.full((4, 2), 0.028), abs=1e-5)
    n = 5
    outward = np.zeros((n, 4, 2))
    # 7 + 28 + 1 mm: past the nominal clearance's overrun, inside the profiles'
    outward[1:, 0, 0] = 0.036
    outward[3:, 0, 0] = clearance[0, 0] + height[0, 0] + 1e-4
    h = {"outward": outward, "tread_load": np.ones((n, 4, 2)),
         "flange_contact": np.zeros((n, 4, 2)), "y_q": np.zeros((n, 4, 2))}
    result = SimpleNamespace(case=case, histories=h, wheelsets=["ws1", "ws2", "ws3", "ws4"],
                             x=np.arange(n, dtype=float), t=np.arange(n, dtype=float),
                             wheelset_lag=np.zeros(4))
    events = detect_events(result, nadal_limit=0.9)
    # 36 mm - 8.19 mm = 27.8 mm of penetration from t = 1 is also a rail head pushed past the
    # 16 mm the model covers (railforce/events.py, rail_deflection)
    assert [(e["kind"], e["wheelset"], e["wheel"], e["t_s"]) for e in events] == [
        ("rail_deflection", "ws1", "left", 1.0), ("flange_overrun", "ws1", "left", 3.0)]


def test_the_flange_ellipse_takes_the_wheels_curvature_along_its_normal():
    """The wheel's curvature in the rolling direction at a flange point is the rolling circle's
    1/r seen along the surface's normal (Meusnier), cos(delta) / r: measured here on the wheel
    as a surface of revolution (finite differences of its points around the axle against its
    normal), and the table's flange coefficients are Kalker's of the Hertz ellipse with it."""
    from railforce.contact.hertz import hertz_ellipse
    from railforce.contact.kalker import kalker_coefficients
    from railforce.contact.profile_geometry import distance_minima
    from railforce.contact.tables import _touch

    wheel, rail = shipped_profile("GOST-10791-new"), shipped_profile("R65")
    setup = ContactSetup(wheel_left=wheel, wheel_right=wheel, rail_left=rail, rail_right=rail,
                         gauge=1.52, back_to_back=1.44, inclination=1 / 20, radius_left=0.475,
                         radius_right=0.475)
    side = wheel_on_rail(setup, "left")
    table = wheel_table(side, 0.475, 210e9, 0.28)
    w_fc, _ = _touch(table)
    points = distance_minima(side, w_fc + 1e-5)
    flange = max(points, key=lambda p: p["contact_angle"])
    r, delta = flange["rolling_radius"], flange["contact_angle"]
    # the wheel as a surface: point (rho(y) sin th, y, -rho(y) cos th), rho the radius along
    # the profile; its normal curvature along th at th = 0 from the second derivative
    yw = flange["y_wheel"]
    h = 1e-4
    rho = lambda y: 0.475 - float(wheel_profile_z(wheel, y))  # noqa: E731
    slope = (rho(yw + h) - rho(yw - h)) / (2 * h)
    normal = np.array([0.0, slope, 1.0]) / math.hypot(1.0, slope)  # toward the axle side
    th = 1e-3
    pts = [np.array([rho(yw) * math.sin(a), yw, -rho(yw) * math.cos(a)]) for a in (-th, 0, th)]
    second = (pts[0] - 2 * pts[1] + pts[2]) / (rho(yw) * th) ** 2
    kappa = float(second @ normal)
    assert kappa == pytest.approx(math.cos(delta) / r, rel=2e-3)
    assert math.cos(delta) / r < 0.6 / r  # a flank of 60 deg: half the rolling circle's
    lateral = max(flange["curvature_wheel"] + flange["curvature_rail"], 0.5)
    e = hertz_ellipse(1.0, kappa, lateral, 210e9, 0.28)
    assert e.a_over_b > 10.0  # beyond Kalker's table (with 1/r it would be 9.3)
    c11, _, _ = kalker_coefficients(10.0, 0.28)
    at_table_end = e.shear_modulus * e.a * e.b * c11
    k = int(np.flatnonzero(table[:, 4] >= 0.0)[0])
    # Kalker's C11 grows with a/b, slower than a/b itself (g C11 falls from 1.28 to 1.18
    # between a/b = 8 and 10): the extended value lies between the table's end and that growth
    assert at_table_end < table[k, 8] < at_table_end * e.a_over_b / 10.0


def wheel_profile_z(profile, y):
    """The wheel profile's height at its lateral coordinate y (linear between its points)."""
    return np.interp(y, profile.y, profile.z)


def test_a_free_rolling_wheelset_on_profiles_transmits_no_longitudinal_force():
    """On straight, perfect track a centred car on profile contact rolls freely: no wheel
    transmits a longitudinal creep force (the wheelset is neither braked nor driven, so it
    turns at v over its rolling radius). The shipped GOST 10791 wheel on R65 1:20 rolls 0.26 mm
    below the nominal r0 when centred; against r0 each wheel was braked by ~5 kN (7a0e07f),
    which also took that share of the friction from the lateral creep forces."""
    from test_curves import run

    case = paper_case(speed="30 m/s", distance="40 m", track_irregularities=[])
    case["contact"] = {"model": "profile", "creep_law": "kalker", "saturation": "polach",
                       "profiles": {"wheel": "GOST-10791-new", "rail": "R65",
                                    "inclination": "1:20"}}
    model, t, X, h = run(resolve_case(case, base_dir=SAMPLES), out_step=0.05)
    static = model.vehicle.static_wheel_load.min()
    assert np.abs(h["creep_longitudinal"]).max() < 1e-6 * static
    assert np.abs(X).max() < 1e-9  # and it stays centred
