"""Flange climb of a single wheelset (railforce climb, docs/climb.md): the cheap checks.

The experiment itself (Y/Q at climb against Nadal over the angles of attack) is in
tests/test_climb_experiment.py, marked slow.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from fastsim_reference import fastsim
from scipy.special import ellipk
from typer.testing import CliRunner

from railforce.cli import app
from railforce.climb.experiment import (
    RunOptions,
    _accel,
    contact_setup,
    free_run,
    run_climb,
    static_state,
)
from railforce.climb.model import REC, ClimbSetup, creep_polach, prepare
from railforce.contact.fastsim import creep_fastsim
from railforce.contact.hertz import hertz_ellipse
from railforce.contact.kalker import kalker_coefficients
from railforce.contact.profile_geometry import distance_minima, wheel_on_rail
from railforce.contact.profiles import cone_wheel, rounded_rail, shipped_profile

I = {name: k for k, name in enumerate(REC)}
G = 210e9 / (2 * 1.28)


def _flange_contact(a=0.0205, b=0.00108):
    """A slender flange ellipse (a/b 19: Kalker's table ends at 10) and its coefficients."""
    c11, c22, c23 = kalker_coefficients(min(a / b, 10.0), 0.28)
    return a, b, G * a * b * c11, G * a * b * c22, G * (a * b) ** 1.5 * c23, (c11, c22, c23)


@pytest.mark.parametrize("xi,eta,phi", [(-0.015, -0.009, 2.01), (-0.02, 0.027, 2.02),
                                        (0.0, 0.0, 2.0), (1e-5, 1e-5, 1e-3), (0.003, -0.01, 0)])
def test_compiled_fastsim_is_railforce_fastsim(xi, eta, phi):
    """The time loop's compiled FASTSIM gives the numpy reference's forces
    (tests/fastsim_reference.py; three flexibilities, 16 x 16 grid) to round-off, saturated or
    not, with spin."""
    a, b, f11, f22, f23, (c11, c22, c23) = _flange_contact()
    n, mu = 224e3, 0.3
    ref = fastsim(a, b, n, mu, G, c11, c22, c23, xi, eta, phi, strips=16, points=16)
    fx, fy = creep_fastsim(xi, eta, phi, n, mu, a, b, f11, f22, f23, 16)
    assert fx == pytest.approx(float(ref.fx), rel=1e-9, abs=1e-6)
    assert fy == pytest.approx(float(ref.fy), rel=1e-9, abs=1e-6)


def test_polach_linear_limit_and_bound():
    """Polach's method: Kalker's linear theory for each small creepage alone (Kalker's signs:
    F_x = -f11 xi, F_y = -f22 eta, F_y = -f23 phi), never more than mu N, and a spin alone
    that is far in full slip carries less lateral force than mu N."""
    a, b, f11, f22, f23, _ = _flange_contact(0.006, 0.004)
    n, mu = 100e3, 0.3
    fx, fy = creep_polach(2e-6, 0.0, 0.0, n, mu, a, b, f11, f22, f23)
    assert fx == pytest.approx(-f11 * 2e-6, rel=1e-3) and fy == 0.0
    fx, fy = creep_polach(0.0, -3e-6, 0.0, n, mu, a, b, f11, f22, f23)
    assert fy == pytest.approx(f22 * 3e-6, rel=1e-3) and fx == 0.0
    fx, fy = creep_polach(0.0, 0.0, 1e-4, n, mu, a, b, f11, f22, f23)
    assert fy == pytest.approx(-f23 * 1e-4, rel=1e-2)
    for xi, eta, phi in [(0.05, 0.02, 0.0), (-0.02, 0.03, 3.0), (0.0, 0.1, -2.0)]:
        fx, fy = creep_polach(xi, eta, phi, n, mu, a, b, f11, f22, f23)
        assert math.hypot(fx, fy) <= mu * n * (1 + 1e-9)
    _, fy = creep_polach(0.0, 0.0, 50.0, n, mu, a, b, f11, f22, f23)
    assert 0.0 < -fy < 0.9 * mu * n


def test_strip_contact_gives_hertz_on_a_cone():
    """A 1:20 cone wheel on a R300 crown (constant curvatures): at rest under 100 kN per wheel
    the contact's normal force and approach are Hertz's (Johnson 1985, section 4.2:
    approach 3 N K(e) / (2 pi a_long E*)) for those curvatures, within 2 %."""
    contact = contact_setup(cone_wheel(0.05), rounded_rail(0.3), gauge=1.445,
                            gauge_depth=0.005, inclination=0.0)
    setup = ClimbSetup()
    p = prepare(setup, contact)
    x = static_state(p, 0.0, contact)
    _, _, rec = _accel(p, x, 0.0)
    assert np.all(np.sum(rec[:, :, I["active"]] > 0, axis=1) == 1)
    delta = rec[0, 0, I["angle"]]
    normal = rec[0, 0, I["normal"]]
    assert rec[0, 0, I["fz"]] == pytest.approx(setup.wheel_load, rel=1e-3)
    radius = 0.46 - 0.05 * rec[0, 0, I["y_wheel"]]
    e = hertz_ellipse(normal, math.cos(math.atan(0.05)) / radius, 1 / 0.3, setup.young,
                      setup.poisson)
    long_axis, short = max(e.a, e.b), min(e.a, e.b)
    e_star = setup.young / (2 * (1 - setup.poisson ** 2))
    approach = 3 * normal * ellipk(1 - (short / long_axis) ** 2) / (
        2 * math.pi * long_axis * e_star)
    assert rec[0, 0, I["depth"]] * math.cos(delta) == pytest.approx(approach, rel=0.02)


def test_free_run_gains_no_energy():
    """No friction, no damping, no lateral force: released with 0.05 m/s sideways on S1002 /
    60E1, the wheelset's kinetic and potential energy plus the contact's elastic energy stay
    within 5 % of the initial kinetic energy (1.9 J) over 0.1 s, and do not grow."""
    run = free_run(shipped_profile("S1002"), shipped_profile("60E1"), lateral_velocity=0.05,
                   t_end=0.1)
    e = run.energy() - run.energy()[0]
    kinetic = 0.5 * run.setup.mass * 0.05 ** 2
    assert np.max(np.abs(e)) < 0.05 * kinetic
    n = len(e) // 5
    assert np.mean(e[-n:]) < np.mean(e[:n]) + 0.02 * kinetic
    assert np.ptp(run.state[:, 0]) > 1e-4  # it did move: 0.1 mm or more sideways


def test_statics_without_friction():
    """mu = 0, a constant 60 kN toward the right rail: at rest the rails carry the force and
    the load (Y_right - Y_left = 60 kN, Q_left + Q_right = 2 x 100 kN, 0.5 %), and the right
    wheel's Y/Q is the tangent of its contact angle, which profile_geometry's rigid contact
    gives within 1 deg at the same position (the elastic band spreads over the flange root)."""
    w, r = shipped_profile("S1002"), shipped_profile("60E1")
    run = run_climb(w, r, 0.0, 0.0, setup=ClimbSetup(damping=10.0),
                    options=RunOptions(force0=60e3, rate=0.0, t_max=0.25, start_y=-0.0062))
    Y, Q = run.Y[-1], run.Q[-1]
    assert Y[1] - Y[0] == pytest.approx(60e3, rel=5e-3)
    assert Q.sum() == pytest.approx(200e3, rel=5e-3)
    pts = run.points[-1, 1]
    active = pts[:, I["active"]] > 0
    assert active.sum() == 1
    delta = pts[active, I["angle"]][0]
    assert Y[1] / Q[1] == pytest.approx(math.tan(delta), rel=5e-3)
    x = run.state[-1]
    rigid = distance_minima(wheel_on_rail(contact_setup(w, r), "right"), x[0], x[2],
                            centre_height=x[1])
    assert math.degrees(abs(rigid[0]["contact_angle"] - delta)) < 1.0
    assert math.radians(20) < delta < math.radians(60)  # on the flange root


def _climb(*args):
    return CliRunner().invoke(app, ["climb", *map(str, args)])


@pytest.mark.parametrize("args,option,expected", [
    (["--aoa", "0,x"], "--aoa", "not a number"),
    (["--aoa", "45"], "--aoa", "-40 to 40 mrad"),
    (["--friction", "-0.1"], "--friction", "0 to 1"),
    (["--load", "0"], "--load", "10 to 400 kN"),
    (["--creep", "kalker"], "--creep", "fastsim or polach"),
    (["--inclination", "1:x"], "--inclination", "1:n"),
])
def test_climb_bad_options(tmp_path, args, option, expected):
    """A bad option exits 1 naming it and what was expected, and writes no folder."""
    res = _climb("S1002", "60E1", *args, "--out", tmp_path / "c")
    assert res.exit_code == 1
    assert option in res.output and expected in res.output
    assert "Traceback" not in res.output
    assert not (tmp_path / "c").exists()


def test_climb_rail_given_as_wheel(tmp_path):
    res = _climb("60E1", "S1002", "--out", tmp_path / "c")
    assert res.exit_code == 1
    assert "WHEEL" in res.output and "rail profile" in res.output
    assert not (tmp_path / "c").exists()


def test_the_animation_has_a_frame_per_chosen_row(tmp_path):
    """animate() writes one GIF frame per row that animation_rows picks, in time order up to
    the run's end (a short free run: cheap)."""
    from PIL import Image

    from railforce.climb.experiment import animate, animation_rows

    run = free_run(shipped_profile("S1002"), shipped_profile("60E1"), lateral_velocity=0.05,
                   t_end=0.02)
    rows = animation_rows(run, 6)
    assert rows[-1] == len(run.t) - 1 and np.all(np.diff(rows) > 0)
    n = animate(run, tmp_path / "free.gif", frames=6)
    with Image.open(tmp_path / "free.gif") as im:
        assert im.n_frames == n == len(rows)
