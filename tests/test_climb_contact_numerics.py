"""The climb contact's numerics (railforce.climb.model.wheel_forces, docs/climb.md section 2):
its gap search against a search of every grid point, its quadrature of a region's line load
against a sum over every grid point, both computed here in numpy from the prepared arrays,
and the wheel's edge on the rail's gauge corner (continuous, energy-consistent, pushing the
wheel off the corner)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from railforce.climb.experiment import contact_setup
from railforce.climb.model import (
    MAX_POINTS,
    N_REC,
    ClimbSetup,
    kernel_args,
    prepare,
    wheel_forces,
)
from railforce.contact.profiles import shipped_profile

# rows of the prepared arrays (railforce.climb.model)
W_BE, W_SLOPE, W_YW, W_KW, W_R = range(5)
R_Z, R_K = 0, 1


def _prepared(wheel="S1002", rail="60E1", gauge=1.435, **kw):
    cs = contact_setup(shipped_profile(wheel), shipped_profile(rail), gauge=gauge)
    return prepare(ClimbSetup(speed=8.0, creep="polach", **kw), cs)


def _call(p, side, y, z, phi, gbuf, rec, zd=0.0):
    return wheel_forces(*kernel_args(p), side, p.yaw, p.yaw, y, z, phi, 8.0 / 0.46, 0.0, zd,
                        0.0, 0.0, 0.0, 0.0, gbuf, rec)


def _gap_every_point(p, side, y, z, phi):
    """The vertical gap on every point of the rail's grid, as the kernel defines it (the
    silhouette's point above u by two fixed-point steps, NaN outside it -> inf)."""
    sgn = 1.0 if side == 0 else -1.0
    nw, nu = int(p.nw[side]), int(p.nu[side])
    W = p.wheel[side, :, :nw]
    ye_grid = p.w0[side] + p.hw * np.arange(nw)
    u = p.u0[side] + p.hu * np.arange(nu)
    ps = sgn * phi
    c, s = math.cos(ps), math.sin(ps)
    datum, r0 = p.datum[side], p.radius[side]
    ye = (u - sgn * y - r0 * s) / c - datum
    b = np.interp(ye, ye_grid, W[W_BE])
    ye = (u - sgn * y + b * s) / c - datum
    inside = (ye >= ye_grid[0]) & (ye <= ye_grid[-1])
    b = np.interp(ye, ye_grid, W[W_BE])
    zw = (datum + ye) * s + b * c
    g = np.where(inside, zw + z - p.rail[side, R_Z, :nu], np.inf)
    return g, ye, inside


def _rest_height(p, side, y, phi, load, gbuf, rec):
    """The centre height at which the wheel carries ``load`` [N] at rest (bisection)."""
    lo, hi = 0.3, 0.6
    for _ in range(60):
        z = 0.5 * (lo + hi)
        if _call(p, side, y, z, phi, gbuf, rec)[1] > load:
            lo = z
        else:
            hi = z
    return 0.5 * (lo + hi)


STATES = [(0.0, 0.0), (-0.0075, 0.0), (0.0075, 0.0), (-0.0085, 0.004), (0.003, -0.01),
          (-0.006, 0.02), (0.0, -0.09)]


@pytest.mark.parametrize("wheel,rail", [("S1002", "60E1"), ("GOST-10791-new", "R65")])
def test_gap_search_finds_every_penetrating_point(wheel, rail):
    """The search on every GAP_STRIDE-th point and between them only where a bound allows
    penetration gives, at every point that penetrates, the gap of a search of every point,
    and finds no other: over lateral places from -8.5 to 7.5 mm, rolls up to 0.09 rad and
    loads from 20 to 200 kN, on both wheels."""
    p = _prepared(wheel, rail)
    gbuf = np.empty(int(p.nu.max()))
    rec = np.zeros((MAX_POINTS, N_REC))
    checked = 0
    for side in (0, 1):
        for y, phi in STATES:
            for load in (20e3, 200e3):
                z = _rest_height(p, side, y, phi, load, gbuf, rec)
                _call(p, side, y, z, phi, gbuf, rec)
                nu = int(p.nu[side])
                g, _, _ = _gap_every_point(p, side, y, z, phi)
                pen = g < 0.0
                assert pen.any()
                np.testing.assert_array_equal(gbuf[:nu] < 0.0, pen)
                np.testing.assert_allclose(gbuf[:nu][pen], g[pen], rtol=0, atol=1e-12)
                checked += int(pen.sum())
    assert checked > 1000


def test_region_force_is_the_sum_over_every_point():
    """Without friction and damping the vertical force of a region is the line load summed
    over every grid point, each with its own Hertz stiffness (c = (3/8) cos(delta) sqrt(rho)
    d1^-1.5 per unit of vertical penetration, docs/climb.md section 2; the trapezoid to the
    gap's zeros beyond the end points): the kernel's quadrature (every 2nd point, linear
    between) within 0.5 % of the load, vertically and laterally, on tread and flange
    (measured: 0.00-0.12 % vertically, up to 0.33 % laterally on a flange root; every 8th
    point gave 1.4 %)."""
    p = _prepared(friction_tread=0.0, friction_flange=0.0, damping=0.0)
    hz = p.hertz
    gbuf = np.empty(int(p.nu.max()))
    rec = np.zeros((MAX_POINTS, N_REC))
    for side, y, phi in [(0, 0.0, 0.0), (1, 0.0, 0.0), (1, -0.0075, 0.0), (0, -0.0075, 0.0),
                         (1, -0.0085, 0.004)]:
        z = _rest_height(p, side, y, phi, 80e3, gbuf, rec)
        fy, fz = _call(p, side, y, z, phi, gbuf, rec)[:2]
        sgn = 1.0 if side == 0 else -1.0
        g, ye, _ = _gap_every_point(p, side, y, z, phi)
        nw = int(p.nw[side])
        ye_grid = p.w0[side] + p.hw * np.arange(nw)
        W = p.wheel[side, :, :nw]
        slope = np.interp(ye, ye_grid, W[W_SLOPE])
        kw = np.interp(ye, ye_grid, W[W_KW])
        rr = np.interp(ye, ye_grid, W[W_R])
        delta = np.arctan(slope) + sgn * phi
        A = np.cos(np.arctan(slope)) / (2.0 * rr)
        B = np.maximum(0.5 * (kw + p.rail[side, R_K, :len(g)]), 1e-3 * A)
        d1 = np.interp(np.log(B / A), hz[0], hz[3])
        c = 0.375 * np.cos(delta) * np.sqrt(B / A) / d1 ** 1.5
        pen = -g
        total_z, total_y = 0.0, 0.0
        m = 0
        while m < len(g):
            if not pen[m] > 0:
                m += 1
                continue
            i = m
            while m + 1 < len(g) and pen[m + 1] > 0:
                m += 1
            j = m
            w = np.ones(j - i + 1)
            lo = pen[i] / (pen[i] + g[i - 1]) if i > 0 and np.isfinite(g[i - 1]) else 0.0
            hi = pen[j] / (pen[j] + g[j + 1]) if j + 1 < len(g) and np.isfinite(g[j + 1]) else 0.0
            if i == j:
                w[0] = 0.5 * (lo + hi)
            else:
                w[0], w[-1] = 0.5 * (1 + lo), 0.5 * (1 + hi)
            q = 2.0 * c[i:j + 1] * pen[i:j + 1] * p.hu * w   # vertical, per strip
            total_z += q.sum()
            total_y += (-sgn * np.tan(delta[i:j + 1]) * q).sum()
            m += 1
        assert fz == pytest.approx(total_z, rel=5e-3)
        assert abs(fy - total_y) < 5e-3 * total_z


def test_wheel_edge_on_the_gauge_corner_is_pushed_off_it():
    """A wheel whose field-side edge bears on its rail's rounded gauge corner (the rails
    spread by 175 mm, the wheel carrying about 60 kN there): the edge is a corner of the
    wheel, so the rail's surface gives the normal, which pushes the wheel inward off the
    corner. The force is the elastic energy's gradient (-dE/dy within 3 %), continuous as the
    edge crosses the rail's grid (its second difference over 5 um steps below 20 N, where a
    grid point entering at its whole penetration jumped by hundreds), and more than 0.4 of the
    vertical load inward (the wheel's chamfer alone, 7 deg, gave 0.05)."""
    p = _prepared(gauge=1.435 + 0.175, friction_tread=0.0, friction_flange=0.0, damping=0.0)
    gbuf = np.empty(int(p.nu.max()))
    rec = np.zeros((MAX_POINTS, N_REC))
    z = _rest_height(p, 0, 0.0, 0.0, 60e3, gbuf, rec)
    ys = np.linspace(0.0, 1.5e-4, 31)
    out = np.array([_call(p, 0, y, z, 0.0, gbuf, rec) for y in ys])
    fy, fz, energy = out[:, 0], out[:, 1], out[:, 5]
    assert np.all(-fy > 0.4 * fz)     # left wheel: inward is -y
    assert np.max(np.abs(np.diff(fy, 2))) < 20.0
    assert np.max(np.abs(np.diff(fz, 2))) < 20.0
    de = -np.gradient(energy, ys)
    np.testing.assert_allclose(fy[2:-2], de[2:-2], rtol=0.03)


def test_edge_on_the_gauge_corner_is_the_same_on_either_side():
    """The same wheel on the same rail, mirrored (the right wheel, with friction): the edge's
    force and the region's load centre (where its creep is taken) are the left wheel's
    mirrored. The edge's lateral on the rail's grid once took the left side's sign on the
    right wheel, which put the right wheel's load centre 0.7 m off and its creep forces there."""
    p = _prepared(gauge=1.435 + 0.175)
    gbuf = np.empty(int(p.nu.max()))
    left, right = np.zeros((MAX_POINTS, N_REC)), np.zeros((MAX_POINTS, N_REC))
    z = _rest_height(p, 0, 0.0, 0.0, 60e3, gbuf, left)
    a = _call(p, 0, 0.0, z, 0.0, gbuf, left)
    b = _call(p, 1, 0.0, z, 0.0, gbuf, right)
    assert a[1] == pytest.approx(b[1], rel=1e-9)
    assert a[0] == pytest.approx(-b[0], rel=1e-9)
    assert a[2] == pytest.approx(-b[2], rel=1e-9)
    np.testing.assert_allclose(right[:, :6], left[:, :6] * [1, 1, 1, -1, 1, 1], rtol=1e-9,
                               atol=1e-9)
