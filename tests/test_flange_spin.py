"""The flange contact's creep forces with spin (contact.flange_creep: fastsim, the default since
0.7.0): railforce's tabulated FASTSIM (railforce.contact.fastsim, read by
railforce.contact.wheel.flange_creep) against the tests' own numpy FASTSIM
(tests/fastsim_reference.py), which is checked against Kalker's linear theory and the
simplified theory's strip solution in tests/test_fastsim.py (docs/validation.md §1h)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml
from conftest import SAMPLES
from fastsim_reference import fastsim

from railforce.case import resolve_case
from railforce.contact.fastsim import flange_table
from railforce.contact.hertz import hertz_ellipse
from railforce.contact.tables import kalker_extended, tables_for_cases
from railforce.contact.wheel import flange_creep

YOUNG, POISSON, MU = 210e9, 0.28, 0.3
G = YOUNG / (2.0 * (1.0 + POISSON))
# a flange contact like the shipped GOST 10791 / R65 one: 60 deg flank, rolling radius 0.49 m
# (r0 0.475), lateral curvatures of wheel and rail 60 1/m together: a slender ellipse, a/b ~ 14
DELTA, R_F, R0, LATERAL = math.radians(60.0), 0.49, 0.475, 60.0
SPIN = -math.sin(DELTA) / R0  # Kalker's spin creepage of a left flange (the wheelset's roll 0)


def _ellipse(normal):
    e = hertz_ellipse(normal, math.cos(DELTA) / R_F, LATERAL, YOUNG, POISSON)
    return e.a, e.b, kalker_extended(e.a / e.b, POISSON)


@pytest.fixture(scope="module")
def table():
    a, b, (c11, c22, c23) = _ellipse(1.0)
    f11, f22, f23 = G * a * b * c11, G * a * b * c22, G * (a * b) ** 1.5 * c23
    return np.stack([flange_table(a, b, f11, f22, f23, SPIN, MU)]), f11, f22


@pytest.mark.parametrize("normal", [10e3, 60e3])
def test_the_tabulated_flange_creep_is_fastsims_with_the_flanges_spin(table, normal):
    """At every normal force (the table is normalised by mu N) and over lateral creepages of
    +-20 mrad with the flange's geometric longitudinal creepage or none, the compiled flange
    creep equals the numpy FASTSIM on a 120 x 120 grid within 0.01 mu N (railforce's table:
    FASTSIM on 80 x 80, interpolated); the spin alone pushes the wheel up its flange by about
    half of mu N."""
    tab, c_x, c_y = table
    a, b, c = _ellipse(normal)
    sin_f, cos_f = math.sin(DELTA), math.cos(DELTA)
    worst = 0.0
    for xi_rf in (0.0, (R_F - R0) / R0):
        for s in (-0.02, -0.004, 0.0, 0.004, 0.02):
            ref = fastsim(a, b, normal, MU, G, *c, xi=-xi_rf, eta=s * cos_f, phi=SPIN,
                          strips=120, points=120)
            ft, fx = flange_creep(normal * sin_f, sin_f, s, xi_rf, c_x, c_y, MU, tab, 0, 1.0)
            worst = max(worst, abs(ft - float(ref.fy)), abs(fx - float(ref.fx)))
    assert worst < 0.01 * MU * normal
    ft0, _ = flange_creep(normal * sin_f, sin_f, 0.0, 0.0, c_x, c_y, MU, tab, 0, 1.0)
    assert 0.45 < ft0 / (MU * normal) < 0.65


def test_the_right_flange_is_the_mirror_image_of_the_left(table):
    """A right wheel with the opposite lateral creepage feels the mirrored forces: F_t (along
    the tangent toward +y) reversed, F_x the same; its spin also lifts it up its flange, which
    on the right side is -t."""
    tab, c_x, c_y = table
    h, sin_f = 30e3 * math.sin(DELTA), math.sin(DELTA)
    for s, xi in ((0.0, 0.0), (0.006, 0.03), (-0.011, 0.01)):
        left = flange_creep(h, sin_f, s, xi, c_x, c_y, MU, tab, 0, 1.0)
        right = flange_creep(h, sin_f, -s, xi, c_x, c_y, MU, tab, 0, -1.0)
        assert right[0] == pytest.approx(-left[0], abs=1e-9)
        assert right[1] == pytest.approx(left[1], abs=1e-9)
    assert flange_creep(h, sin_f, 0.0, 0.0, c_x, c_y, MU, tab, 0, -1.0)[0] < 0.0


def test_without_a_table_the_flange_has_polachs_creep_without_spin(table):
    """``contact.flange_creep: polach`` (no table, k = -1): no force at zero creepage, the
    linear theory at small creepage."""
    tab, c_x, c_y = table
    normal, sin_f = 40e3, math.sin(DELTA)
    assert flange_creep(normal * sin_f, sin_f, 0.0, 0.0, c_x, c_y, MU, tab, -1, 1.0) == (0.0,
                                                                                       0.0)
    ft, fx = flange_creep(normal * sin_f, sin_f, 1e-6, 0.0, c_x, c_y, MU, tab, -1, 1.0)
    assert ft == pytest.approx(-c_y * normal ** (2 / 3) * 1e-6 * math.cos(DELTA), rel=1e-4)


def test_each_flange_friction_gets_its_own_table_and_polach_none():
    """The spin's share of the force over mu N depends on mu, so two cases with different
    flange friction get different flange tables; a case with flange_creep: polach none."""
    base = yaml.safe_load((SAMPLES / "dpkr2-profiles.yaml").read_text())
    cases = [resolve_case({**base, "contact": {**base["contact"], **extra}}, base_dir=SAMPLES)
             for extra in ({"friction_flange": 0.3}, {"friction_flange": 0.45},
                           {"friction_flange": 0.3, "flange_creep": "polach"})]
    t = tables_for_cases(cases)
    fi = t.flange_index
    assert (fi[0] >= 0).all() and (fi[1] >= 0).all() and (fi[2] == -1).all()
    assert set(fi[0].ravel()).isdisjoint(set(fi[1].ravel()))
    assert t.flange_friction[fi[0]].tolist() == [[0.3, 0.3]] * fi.shape[1]
    assert t.flange_friction[fi[1]].tolist() == [[0.45, 0.45]] * fi.shape[1]
    assert not np.allclose(t.flange[fi[0, 0, 0]], t.flange[fi[1, 0, 0]], atol=1e-3)
