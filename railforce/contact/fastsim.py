"""Kalker's FASTSIM, compiled: the creep forces of one contact with spin, and the flange
contact's table of them.

:func:`creep_fastsim` is railforce's one FASTSIM (J. J. Kalker, "A fast algorithm for the
simplified theory of rolling contact", Vehicle System Dynamics 11, 1982, 1-13): the single
wheelset of ``railforce climb`` (:mod:`railforce.climb.model`) calls it at every contact point
and step, and :func:`flange_table` tabulates it for the flange contact of the vehicle's
profile contact (:func:`railforce.contact.wheel.flange_creep`; docs/model.md §4.2). The
tests' numpy FASTSIM (tests/fastsim_reference.py) is the independent check of both.

**The flange's table.** The flange contact of a wheel's profile table acts at one point (the
table freezes the geometry where the flange touches its rail, docs/model.md §4.2): one
contact angle, one ellipse shape a/b, Kalker's C11, C22, C23 and one spin creepage
``phi = -sin(delta_w) / r0`` (the wheelset's rotation ``v / r0`` about its axle seen along
the contact normal; ``delta_w`` the wheel's own contact angle, from its rolled axle). The
ellipse's semi-axes grow as ``N^(1/3)``, ``f11, f22`` as ``N^(2/3)`` and ``f23`` as ``N``, so
in FASTSIM the force over ``mu N`` depends on the normal force only through the normalised
creepages ``X = f11 xi / (mu N)``, ``E = f22 eta / (mu N)`` (the spin's ``f23 phi / (mu N)``
is the same at every N): one table ``F / (mu N)`` over ``(X, E)`` per wheel and flange
friction serves every normal force exactly. The table is polar: the size ``r = |(X, E)|``
mapped to ``rho = r / (2 + r)`` (``rho = 1`` full sliding) and the direction, both uniform
(:data:`FLANGE_RADIAL` x :data:`FLANGE_ANGULAR` nodes), each node computed by FASTSIM on a
:data:`FLANGE_GRID` x :data:`FLANGE_GRID` grid; the dynamics interpolate it bilinearly
(:func:`flange_table_forces`). A Cartesian table in ``X / (1 + |X|)``, ``E / (1 + |E|)``
misses the force's direction near the corners by up to 0.2 mu N; the polar one stays within
0.017 mu N of FASTSIM on its own grid over ``|X|`` to 500 and ``|E|`` to 50 on the shipped
flanges (docs/validation.md §1h). Kalker's signs: ``x`` the rolling direction, ``F = -f11 xi``,
``F_y = -f22 eta - f23 phi`` at small creepages, ``xi, eta`` the wheel's slip on the rail.
"""

from __future__ import annotations

import math

import numpy as np

from railforce._jit import jit

__all__ = ["FLANGE_ANGULAR", "FLANGE_GRID", "FLANGE_RADIAL", "FLANGE_SCALE", "creep_fastsim",
           "flange_table", "flange_table_forces"]

#: Nodes of a flange table: radial (uniform in r / (FLANGE_SCALE + r), both ends included) and
#: angular (uniform from -pi to pi, both ends included: 5 degrees apart).
FLANGE_RADIAL = 61
FLANGE_ANGULAR = 73
#: The normalised creepage at the middle of the radial axis.
FLANGE_SCALE = 2.0
#: FASTSIM's grid (strips x elements) for each node of a flange table.
FLANGE_GRID = 80
#: Normalised creepage of a table's outer nodes (rho = 1): full sliding.
_SLIDING = 1e9


@jit
def creep_fastsim(xi, eta, spin, normal, mu, a, b, f11, f22, f23, n):
    """Creep forces (F_x, F_y) of one contact by Kalker's FASTSIM (J. J. Kalker, A fast
    algorithm for the simplified theory of rolling contact, Vehicle System Dynamics 11, 1982)
    on an ``n`` x ``n`` grid, with one flexibility per creepage from Kalker's coefficients
    (``L1 = 8 a^2 b / (3 f11)``, ``L2 = 8 a^2 b / (3 f22)``, ``L3 = pi a^3 b / (4 f23)``) and
    the traction marched from the leading edge by the midpoint rule, as ``fastsim`` of the
    tests' numpy reference (tests/fastsim_reference.py) with ``flexibility="three"``
    (railforce's one FASTSIM, compiled for the time loop; the test compares the two)."""
    if normal <= 0.0 or mu <= 0.0:
        return 0.0, 0.0
    kx = xi * 3.0 * f11 / (8.0 * a * a * b)
    ky = eta * 3.0 * f22 / (8.0 * a * a * b)
    ks = spin * 4.0 * f23 / (math.pi * a * a * a * b)
    dy = 2.0 * b / n
    p0 = 2.0 * normal / (math.pi * a * b)
    fx = 0.0
    fy = 0.0
    for j in range(n):
        yj = -b + dy * (j + 0.5)
        half = a * math.sqrt(1.0 - (yj / b) ** 2)
        dx = 2.0 * half / n
        px = 0.0
        py = 0.0
        x_prev = half
        slope_x = kx - ks * yj
        for k in range(n):
            x = half - dx * (k + 0.5)
            step = x_prev - x
            mid = 0.5 * (x_prev + x)
            px -= slope_x * step
            py -= (ky + ks * mid) * step
            bound = mu * p0 * (1.0 - (x / a) ** 2 - (yj / b) ** 2)
            size = math.sqrt(px * px + py * py)
            if size > bound:
                px *= bound / size
                py *= bound / size
            fx += px * dx * dy
            fy += py * dx * dy
            x_prev = x
    return fx, fy


@jit
def _fill_flange_table(radii, angles, a, b, f11, f22, f23, spin, friction, grid, out):
    for i in range(radii.size):
        for j in range(angles.size):
            x = radii[i] * math.cos(angles[j])
            e = radii[i] * math.sin(angles[j])
            fx, fy = creep_fastsim(x * friction / f11, e * friction / f22, spin, 1.0, friction,
                                   a, b, f11, f22, f23, grid)
            out[i, j, 0] = fx / friction
            out[i, j, 1] = fy / friction


def flange_table(a: float, b: float, f11: float, f22: float, f23: float, spin: float,
                 friction: float, radial: int = FLANGE_RADIAL, angular: int = FLANGE_ANGULAR,
                 grid: int = FLANGE_GRID) -> np.ndarray:
    """The table ``F / (mu N)`` (``radial, angular, 2``: Kalker's ``F_x``, ``F_y``) of a
    contact over the normalised creepages ``X = f11 xi / (mu N)``, ``E = f22 eta / (mu N)``
    in polar form: axis 0 ``rho = r / (FLANGE_SCALE + r)``, ``r = |(X, E)|``, uniform from 0
    to 1 (full sliding); axis 1 the direction ``atan2(E, X)``, uniform from -pi to pi.

    ``a, b`` [m] the ellipse's semi-axes (``a`` along the rolling direction), ``f11, f22``
    [N], ``f23`` [N m] Kalker's coefficients, all at a normal force of 1 N; ``spin`` the spin
    creepage [1/m]; ``friction`` mu. Computed at ``N = 1 N``: with ``mu N = mu``, the
    creepages of node ``(X, E)`` are ``X mu / f11`` and ``E mu / f22``, the spin's normalised
    size ``f23 spin / mu`` (valid at every N, see the module's docstring)."""
    rho = np.linspace(0.0, 1.0, radial)
    radii = np.where(rho < 1.0, FLANGE_SCALE * rho / np.maximum(1.0 - rho, 1e-300), _SLIDING)
    angles = np.linspace(-math.pi, math.pi, angular)
    out = np.empty((radial, angular, 2))
    _fill_flange_table(radii, angles, a, b, f11, f22, f23, spin, friction, grid, out)
    return out


@jit
def flange_table_forces(tab, k, x, e):
    """Bilinear value of flange table ``k`` of ``tab`` (``ntables, radial, angular, 2``,
    :func:`flange_table`) at the normalised creepages ``(X, E)``: Kalker's
    ``(F_x, F_y) / (mu N)``."""
    nr = tab.shape[1]
    nt = tab.shape[2]
    r = math.sqrt(x * x + e * e)
    sr = r / (FLANGE_SCALE + r) * (nr - 1)
    st = (math.atan2(e, x) + math.pi) * ((nt - 1) / (2.0 * math.pi))
    i = min(max(int(sr), 0), nr - 2)
    j = min(max(int(st), 0), nt - 2)
    fr = sr - i
    ft = st - j
    w00 = (1.0 - fr) * (1.0 - ft)
    w10 = fr * (1.0 - ft)
    w01 = (1.0 - fr) * ft
    w11 = fr * ft
    return (w00 * tab[k, i, j, 0] + w10 * tab[k, i + 1, j, 0] + w01 * tab[k, i, j + 1, 0]
            + w11 * tab[k, i + 1, j + 1, 0],
            w00 * tab[k, i, j, 1] + w10 * tab[k, i + 1, j, 1] + w01 * tab[k, i, j + 1, 1]
            + w11 * tab[k, i + 1, j + 1, 1])
