"""The flange contact's creep forces: railforce's compiled ``flange_creep`` against FASTSIM
(tests/fastsim_reference.py) without and with the flange's spin creepage, at the flange
contact points of the shipped profile pairs (docs/validation.md §1h, "The flange contact's
creep forces against FASTSIM"). ``flange_creep`` has two models: ``contact.flange_creep:
polach`` (Kalker's linear coefficients of the flange's own Hertz ellipse, Polach's saturation,
no spin; railforce 0.5.0-0.6.0), which the tables below compare, and ``fastsim`` (the default
since 0.7.0: a FASTSIM table per wheel with the spin), which ``--table`` checks.
FASTSIM runs on the tables' own ellipse: the rolling-direction curvature ``cos(delta_w) /
r_f`` (Meusnier; ``delta_w`` the wheel's own contact angle) and C11, C22, C23 of
``railforce.contact.tables.kalker_extended`` (Kalker's table, extended beyond a/b = 10), so
its linear limit is the tables' ``c_x_flange``, ``c_y_flange`` (checked and printed).

    python docs/scripts/flange_fastsim.py            # the tables of validation.md
    python docs/scripts/flange_fastsim.py --grid     # FASTSIM's grid convergence there
    python docs/scripts/flange_fastsim.py --table    # the dynamics' FASTSIM table, and
                                                     # Polach's spin extension, against FASTSIM

Frame of the left wheel's flange contact (the right one is its mirror image): ``x`` forward,
``t = (0, cos d, sin d)`` the contact plane's lateral tangent (toward +y, i.e. toward the
left rail, and up the flange: the direction of ``F_t`` in railforce.contact.wheel), the normal
``n = x × t = (0, -sin d, cos d)`` into the wheel. Kalker's creepages in this frame: ``xi =
-xi_railforce`` (railforce's longitudinal creepage is the rail's slip on the wheel),
``eta = s cos d`` with ``s = (y' - v psi) / v`` railforce's lateral creepage, and the spin
``phi = omega . n / v = -sin d_w / r0`` (the wheelset's angular velocity ``v / r0`` about its
axle, ``d_w`` the wheel's own contact angle from that axle: ``d`` less the wheelset's roll, 0.5
to 0.9 mrad here; the yaw rate's share ``psi' cos d / v`` is left out). A force along ``+t``
lifts the wheel up its flange: it is the friction Nadal's limit assumes, and it lowers the
contact's own ``Y/Q = (N sin d - F_t cos d) / (N cos d + F_t sin d)`` (Y, Q: the wheel's
forces on the rail).
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np
from scipy.optimize import brentq

# the numpy FASTSIM is the tests' reference implementation (railforce's own is compiled in
# railforce.climb.model): read from the tests folder, as benchmarks/run.py reads its reference
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tests"))
from fastsim_reference import fastsim  # noqa: E402

from railforce.contact.hertz import hertz_ellipse
from railforce.contact.kalker import kalker_coefficients
from railforce.contact.profile_geometry import ContactSetup, _point, wheel_on_rail
from railforce.contact.profiles import shipped_profile
from railforce.contact.tables import (
    MIN_LATERAL_CURVATURE,
    ROLL_STEP,
    T_CXF,
    T_CYF,
    W_RANGE,
    _flange_split,
    _touch,
    kalker_extended,
    table_grid,
    tread_roll,
    wheelset_tables,
)
from railforce.contact.wheel import flange_creep

YOUNG, POISSON = 210e9, 0.28
SHEAR = YOUNG / (2.0 * (1.0 + POISSON))
MU = 0.30
NO_TABLE = np.zeros((1, 2, 2, 2))  # no FASTSIM table: contact.flange_creep: polach
PAIRS = {
    "GOST-10791-new on R65 1:20": dict(wheel="GOST-10791-new", rail="R65", gauge=1.520,
                                       b2b=1.440, inclination=1 / 20, r0=0.475),
    "S1002 on 60E1 1:40": dict(wheel="S1002", rail="60E1", gauge=1.435, b2b=1.360,
                               inclination=1 / 40, r0=0.46),
}


def left_table(pair):
    """The pair's two wheels over their rails and the left wheel's table (with the roll)."""
    w_p, r_p = shipped_profile(pair["wheel"]), shipped_profile(pair["rail"])
    setup = ContactSetup(wheel_left=w_p, wheel_right=w_p, rail_left=r_p, rail_right=r_p,
                         gauge=pair["gauge"], back_to_back=pair["b2b"],
                         inclination=pair["inclination"], radius_left=pair["r0"],
                         radius_right=pair["r0"])
    left, right = (wheel_on_rail(setup, s) for s in ("left", "right"))
    t_l, _ = wheelset_tables(left, right, pair["r0"], YOUNG, POISSON)
    return left, right, t_l


def flange_point(pair):
    """The left flange's contact where it touches its rail (the tables' ``w_fc``, the rolled
    wheelset): angle (against the track; ``delta_wheel`` the wheel's own, from its rolled
    axle), rolling radius, lateral curvature sum, and the tables' ``c_x, c_y``."""
    left, right, t_l = left_table(pair)
    w_fc, _ = _touch(t_l)
    ys = np.arange(-W_RANGE, W_RANGE + 0.5 * ROLL_STEP, ROLL_STEP)
    phi = float(np.interp(w_fc, ys, tread_roll(left, right, ys)))
    y = left.sign * w_fc
    g = left.gap(np.array([y]), np.array([phi]))
    _, yw = left.wheel_height(np.array([[y]]), np.array([[phi]]), left.u[None, :])
    flange = np.where(yw[0] < _flange_split(left), g[0], np.inf)
    f = _point(left, y, phi, g[0], int(np.argmin(flange)))
    row = np.array([np.interp(w_fc, table_grid(), t_l[:, k]) for k in (T_CXF, T_CYF)])
    return {"w_fc": w_fc, "delta": f["contact_angle"], "roll": left.sign * phi,
            "delta_wheel": f["contact_angle"] - left.sign * phi, "r_f": f["rolling_radius"],
            "lateral": max(f["curvature_wheel"] + f["curvature_rail"], MIN_LATERAL_CURVATURE),
            "c_x": float(row[0]), "c_y": float(row[1]), "r0": pair["r0"]}


ELLIPSES = {
    "tables": "the tables' ellipse: cos(d)/r_f, Kalker's C extended beyond a/b 10",
    "clamped": "cos(d)/r_f, C of Kalker's a/b = 10 row beyond it",
    "old": "1/r_f, C clamped at a/b 10 (the tables before the Meusnier fix)",
}


def ellipse(point, normal, variant="tables"):
    """The flange's Hertz ellipse at ``normal`` [N] and Kalker's ``(C11, C22, C23)``:
    ``"tables"`` as ``tables._creep_coefficients`` takes it (the rolling-direction curvature
    ``cos(delta_w) / r_f``, ``delta_w`` the wheel's own contact angle, measured from its rolled
    axle as Meusnier's theorem on the wheel's surface of revolution needs; the coefficients of
    :func:`kalker_extended`); for the sensitivities ``"clamped"`` (the
    same ellipse, the coefficients of Kalker's a/b = 10 row beyond it) and ``"old"`` (the
    curvature ``1 / r_f`` and the clamp: the tables before the Meusnier fix)."""
    kx = point["r_f"] if variant == "old" else point["r_f"] / math.cos(point["delta_wheel"])
    e = hertz_ellipse(normal, 1.0 / kx, point["lateral"], YOUNG, POISSON)
    if variant == "tables":
        c = kalker_extended(e.a / e.b, POISSON)
    elif variant in ("clamped", "old"):
        c = kalker_coefficients(min(max(e.a / e.b, 0.1), 10.0), POISSON)
    else:
        raise ValueError(variant)
    return e.a, e.b, tuple(float(v) for v in c)


def forces(point, normal, s, xi_rf, spin=True, strips=120, points=120, variant="tables",
           flexibility="three"):
    """``(F_t, F_x)`` [N] by railforce and by FASTSIM (spin included or not)."""
    d = point["delta"]
    ft_rf, fx_rf = flange_creep(normal * math.sin(d), math.sin(d), s, xi_rf, point["c_x"],
                                point["c_y"], MU, NO_TABLE, -1, 1.0)  # polach: no spin
    a, b, c = ellipse(point, normal, variant)
    phi = -math.sin(point["delta_wheel"]) / point["r0"] if spin else 0.0
    r = fastsim(a, b, normal, MU, SHEAR, *c, xi=-xi_rf, eta=s * math.cos(d), phi=phi,
                strips=strips, points=points, flexibility=flexibility)
    return (ft_rf, fx_rf), (float(r.fy), float(r.fx))


def yq(d, normal, ft):
    """The flange contact's own Y/Q (the wheel's forces on the rail)."""
    return ((normal * math.sin(d) - ft * math.cos(d))
            / (normal * math.cos(d) + ft * math.sin(d)))


def polach_spin(a, b, normal, friction, c11, c22, c23, xi, eta, phi):
    """Polach's method with his spin extension (O. Polach, "A fast wheel-rail forces
    calculation computer code", Vehicle System Dynamics 33 suppl., 1999, 728-739), as its
    formulas are commonly quoted (not checked against the paper), in Kalker's signs:
    ``s_yC = eta + phi a`` where that exceeds ``|eta|``, else ``eta``; ``s_C = |(xi, s_yC)|``;
    the translational force ``F = 2 mu N / pi (e / (1 + e^2) + atan e)`` with ``e = pi G a b
    C s_C / (4 mu N)``, ``C = |(C11 xi, C22 eta)| / |(xi, eta)|``, directed along
    ``-(xi, eta) / s_C``; the spin's ``F_yS = 9/16 a mu N K_S K_M phi / s_C`` with
    ``K_S = 1 + 6.3 (1 - exp(-a / b))``, ``e_M = 8 b sqrt(a b) G C23 |s_yC| / (3 K_S mu N)``,
    ``d = (e_M^2 - 1) / (e_M^2 + 1)``, ``K_M = |e_M| (d^3/3 - d^2/2 + 1/6) - sqrt((1 -
    d^2)^3) / 3`` (small spin: ``F_yS -> -G (a b)^1.5 C23 phi``, Kalker's). ``(F_y, F_x)``."""
    syc = eta + phi * a
    if not abs(syc) > abs(eta):
        syc = eta
    sc = math.hypot(xi, syc)
    if sc == 0.0:
        return 0.0, 0.0
    s = math.hypot(xi, eta)
    cj = math.hypot(c11 * xi / s, c22 * eta / s) if s > 0.0 else 0.0
    e = math.pi * SHEAR * a * b * cj * sc / (4.0 * normal * friction)
    f = 2.0 * normal * friction / math.pi * (e / (1.0 + e * e) + math.atan(e))
    ks = 1.0 + 6.3 * (1.0 - math.exp(-a / b))
    em = 8.0 * b * math.sqrt(a * b) * SHEAR * c23 * abs(syc) / (3.0 * ks * normal * friction)
    dm = (em * em - 1.0) / (em * em + 1.0)
    km = em * (dm**3 / 3.0 - dm * dm / 2.0 + 1.0 / 6.0) - math.sqrt((1.0 - dm * dm) ** 3) / 3.0
    return -f * eta / sc + 9.0 / 16.0 * a * friction * normal * ks * km * phi / sc, -f * xi / sc


def table_check(name, pair, p):
    """The dynamics' flange creep (``contact.flange_creep: fastsim``: the FASTSIM table that
    ``railforce.contact.tables`` makes for the wheel's flange, read by ``flange_creep``), and
    Polach's spin extension, against FASTSIM with spin (120 x 120) over N 10-100 kN,
    s -0.02..0.02, xi 0 .. the flange's geometric one."""
    from railforce.contact.tables import flange_creep_table

    left, right, t_l = left_table(pair)
    tab = flange_creep_table(t_l, MU)[None]
    d = p["delta"]
    phi = -math.sin(p["delta_wheel"]) / p["r0"]
    xg = (p["r_f"] - p["r0"]) / p["r0"]
    worst_pol = worst_tab = 0.0
    for n in (10e3, 25e3, 50e3, 100e3):
        a, b, c = ellipse(p, n)
        mun = MU * n
        for xi in (0.0, 0.003, 0.01, xg):
            for s in np.linspace(-0.02, 0.02, 21):
                eta = s * math.cos(d)
                r = fastsim(a, b, n, MU, SHEAR, *c, xi=-xi, eta=eta, phi=phi, strips=120,
                            points=120)
                pol = polach_spin(a, b, n, MU, *c, -xi, eta, phi)
                worst_pol = max(worst_pol, abs(pol[0] - float(r.fy)) / mun)
                ft, fx = flange_creep(n * math.sin(d), math.sin(d), s, xi, p["c_x"], p["c_y"],
                                      MU, tab, 0, 1.0)
                worst_tab = max(worst_tab, abs(ft - float(r.fy)) / mun,
                                abs(fx - float(r.fx)) / mun)
    print(f"{name}: against FASTSIM with spin (120 x 120), the largest error: Polach's spin "
          f"extension (F_t) {worst_pol:.3f} mu N; railforce's FASTSIM table (F_t, F_x) "
          f"{worst_tab:.4f} mu N")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--grid", action="store_true", help="FASTSIM's grid convergence")
    parser.add_argument("--table", action="store_true",
                        help="the dynamics' FASTSIM table (and Polach's spin extension) "
                             "against FASTSIM")
    args = parser.parse_args(argv)
    for name, pair in PAIRS.items():
        p = flange_point(pair)
        if args.table:
            table_check(name, pair, p)
            continue
        d = p["delta"]
        a1, b1, c1 = ellipse(p, 1.0)
        print(f"\n## {name}: flange touches at w_fc {p['w_fc'] * 1e3:.2f} mm, delta_f "
              f"{math.degrees(d):.2f} deg (the wheel's own "
              f"{math.degrees(p['delta_wheel']):.2f}, roll {p['roll'] * 1e3:.2f} mrad), r_f "
              f"{p['r_f'] * 1e3:.1f} mm (r0 {p['r0'] * 1e3:.0f}),"
              f" lateral curvature {p['lateral']:.2f} 1/m, spin sin(d_w)/r0 "
              f"{math.sin(p['delta_wheel']) / p['r0']:.3f} 1/m, geometric xi (r_f - r0)/r0 "
              f"{(p['r_f'] - p['r0']) / p['r0']:.4f}")
        for n in (10e3, 50e3, 100e3):
            a, b, c = ellipse(p, n)
            ao, bo, co = ellipse(p, n, "old")
            print(f"N {n / 1e3:.0f} kN: a {a * 1e3:.2f} b {b * 1e3:.2f} mm a/b {a / b:.3f} "
                  f"C11 {c[0]:.3f} C22 {c[1]:.3f} C23 {c[2]:.3f}; before the fix (1/r_f): a "
                  f"{ao * 1e3:.2f} b {bo * 1e3:.2f} a/b {ao / bo:.3f} C11 {co[0]:.3f} "
                  f"C22 {co[1]:.3f} C23 {co[2]:.3f}")
        fx1, fy1 = SHEAR * a1 * b1 * c1[0], SHEAR * a1 * b1 * c1[1]
        print(f"tables' c_x, c_y {p['c_x']:.6g}, {p['c_y']:.6g}; FASTSIM's ellipse G a b C11, "
              f"G a b C22 at 1 N {fx1:.6g}, {fy1:.6g} (relative {fx1 / p['c_x'] - 1:+.1e}, "
              f"{fy1 / p['c_y'] - 1:+.1e})")
        if not (abs(fx1 / p["c_x"] - 1) < 1e-4 and abs(fy1 / p["c_y"] - 1) < 1e-4):
            raise SystemExit("FASTSIM's ellipse is not the tables' (c_x, c_y differ)")
        if args.grid:
            print("grid | F_t, F_x (N 50 kN, s -0.005, xi 0.005, spin) | (N 10 kN, s 0, xi 0)")
            for m in (15, 30, 60, 120, 240):
                _, f1 = forces(p, 50e3, -0.005, 0.005, strips=m, points=m)
                _, f2 = forces(p, 10e3, 0.0, 0.0, strips=m, points=m)
                print(f"{m} x {m} | {f1[0]:.1f}, {f1[1]:.1f} | {f2[0]:.1f}, {f2[1]:.1f}")
            continue
        print("| N kN | s | xi | railforce F_t, F_x | FASTSIM no spin F_t, F_x | ratio F_t "
              "| FASTSIM spin F_t, F_x | spin - no spin, dF_t / mu N | Y/Q rf / no spin / "
              "spin |")
        worst = {"nospin": 0.0, "nospin_x": 0.0, "spin": 0.0, "spin_down": 0.0}
        for n in (10e3, 25e3, 50e3, 100e3):
            for xi in (0.0, 0.005, 0.01):
                for s in (-0.02, -0.01, -0.005, -0.002, 0.0, 0.002, 0.005, 0.01, 0.02):
                    rf, ns = forces(p, n, s, xi, spin=False)
                    _, sp = forces(p, n, s, xi, spin=True)
                    mun = MU * n
                    worst["nospin"] = max(worst["nospin"], abs(rf[0] - ns[0]) / mun)
                    worst["nospin_x"] = max(worst["nospin_x"], abs(rf[1] - ns[1]) / mun)
                    worst["spin"] = max(worst["spin"], abs(sp[0] - ns[0]) / mun)
                    worst["spin_down"] = min(worst["spin_down"], (sp[0] - ns[0]) / mun)
                    if n in (10e3, 50e3, 100e3) and s in (-0.01, -0.002, 0.0, 0.002, 0.01) \
                            and xi in (0.0, 0.01):
                        ratio = f"{rf[0] / ns[0]:.3f}" if abs(ns[0]) > 1.0 else "-"
                        print(f"| {n / 1e3:.0f} | {s:+.3f} | {xi:.3f} | {rf[0] / 1e3:+.2f}, "
                              f"{rf[1] / 1e3:+.2f} | {ns[0] / 1e3:+.2f}, {ns[1] / 1e3:+.2f} | "
                              f"{ratio} | {sp[0] / 1e3:+.2f}, {sp[1] / 1e3:+.2f} | "
                              f"{(sp[0] - ns[0]) / mun:+.3f} | {yq(d, n, rf[0]):.3f} / "
                              f"{yq(d, n, ns[0]):.3f} / {yq(d, n, sp[0]):.3f} |")
        print(f"largest |F_t railforce - FASTSIM no spin| {worst['nospin']:.3f} mu N, F_x "
              f"{worst['nospin_x']:.3f} mu N; largest |F_t spin - no spin| {worst['spin']:.3f}"
              f" mu N, most negative F_t spin - no spin {worst['spin_down']:+.3f} mu N (N 10-100 "
              f"kN, s -0.02..0.02, xi 0-0.01)")
        xg = (p["r_f"] - p["r0"]) / p["r0"]
        w_rf = w_sp = 0.0
        for n in (10e3, 25e3, 50e3, 100e3):
            for s in np.linspace(-0.02, 0.02, 21):
                rf, ns = forces(p, n, s, xg, spin=False)
                _, sp = forces(p, n, s, xg, spin=True)
                w_rf = max(w_rf, abs(rf[0] - ns[0]) / (MU * n))
                w_sp = max(w_sp, abs(sp[0] - ns[0]) / (MU * n))
        print(f"with the flange's geometric xi {xg:.4f} over N 10-100 kN, s -0.02..0.02: largest"
              f" |F_t railforce - no spin| {w_rf:.3f} mu N, |F_t spin - no spin| {w_sp:.3f} mu N;"
              f" at N 50 kN:")
        for s in (-0.01, 0.0, 0.01):
            rf, ns = forces(p, 50e3, s, xg, spin=False)
            _, sp = forces(p, 50e3, s, xg, spin=True)
            print(f"  s {s:+.3f}: railforce {rf[0] / 1e3:+.2f}, {rf[1] / 1e3:+.2f}; no spin "
                  f"{ns[0] / 1e3:+.2f}, {ns[1] / 1e3:+.2f}; spin {sp[0] / 1e3:+.2f}, "
                  f"{sp[1] / 1e3:+.2f} kN")
        print("the same lateral force Y = N sin d - F_t cos d as without spin at N0 50 kN: the "
              "normal force with spin, and Q_f = N cos d + F_t sin d")
        for xi in (0.0, 0.01):
            for s in (-0.01, -0.002, 0.0, 0.002, 0.01):
                _, ns = forces(p, 50e3, s, xi, spin=False)
                target = 50e3 * math.sin(d) - ns[0] * math.cos(d)

                def gap(n, s=s, xi=xi, target=target, p=p, d=d):
                    return n * math.sin(d) - forces(p, n, s, xi)[1][0] * math.cos(d) - target

                n_sp = brentq(gap, 20e3, 200e3, xtol=1.0)
                ft_sp = forces(p, n_sp, s, xi)[1][0]
                q_ns = 50e3 * math.cos(d) + ns[0] * math.sin(d)
                q_sp = n_sp * math.cos(d) + ft_sp * math.sin(d)
                print(f"  xi {xi:.3f} s {s:+.3f}: Y {target / 1e3:.2f} kN; N {n_sp / 1e3:.2f} kN "
                      f"({n_sp / 50e3 - 1:+.1%}); Q_f {q_ns / 1e3:.2f} -> {q_sp / 1e3:.2f} kN; "
                      f"F_t/mu N "
                      f"{ns[0] / (MU * 50e3):+.3f} -> {ft_sp / (MU * n_sp):+.3f}")
        print("the same normal force N 50 kN: the lateral force Y = N sin d - F_t cos d of "
              "railforce / FASTSIM no spin / with spin")
        for xi in (0.0, 0.01):
            for s in (-0.01, -0.002, 0.0, 0.002, 0.01):
                rf, ns = forces(p, 50e3, s, xi, spin=False)
                _, sp = forces(p, 50e3, s, xi, spin=True)
                y_rf, y_ns, y_sp = (50e3 * math.sin(d) - f[0] * math.cos(d) for f in (rf, ns, sp))
                print(f"  xi {xi:.3f} s {s:+.3f}: Y {y_rf / 1e3:.2f} / {y_ns / 1e3:.2f} / "
                      f"{y_sp / 1e3:.2f} kN (railforce {y_rf / y_sp - 1:+.1%} of with spin)")
        print("sensitivity (N 50 kN, xi 0): F_t by FASTSIM with spin | C of Kalker's a/b = 10 "
              "row beyond it | the ellipse before the fix (1/r_f, clamped) | Kalker's single "
              "weighted flexibility")
        for s in (-0.01, 0.0, 0.01):
            _, sp = forces(p, 50e3, s, 0.0)
            _, sk = forces(p, 50e3, s, 0.0, variant="clamped")
            _, so = forces(p, 50e3, s, 0.0, variant="old")
            _, sw = forces(p, 50e3, s, 0.0, flexibility="weighted")
            print(f"  s {s:+.3f}: {sp[0] / 1e3:+.2f} | clamped: {sk[0] / 1e3:+.2f} | 1/r_f: "
                  f"{so[0] / 1e3:+.2f} | weighted: {sw[0] / 1e3:+.2f} kN")

if __name__ == "__main__":
    main()
