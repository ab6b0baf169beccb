"""The wheel-rail contact of one wheel and one wheelset, written once, compiled.

These functions are the only implementation of the contact physics in railforce: the
integrator's right-hand side (:mod:`railforce.solver.rhs`), the output evaluation of every
history, the stability analysis and the numpy-facing functions of
:mod:`railforce.contact.geometry` and :mod:`railforce.contact.creep` call them. They take and
return floats (SI units), so that numba compiles them once and inlines them into the kernel;
:func:`wheelset_contact` takes its parameters as two rows (:data:`WP_R0` ..., :data:`CP_V` ...)
and is inlined into railforce.solver.rhs.case_eval by numba itself.
docs/model.md ("Wheel-rail contact", "Creep laws", "Wheel loads") derives each of them.

Sign conventions (docs/glossary.md): each wheel is described by its *outward* displacement
``w`` relative to its own rail (left wheel ``w = y - eta_left``, right wheel
``w = -(y - eta_right)``, y to the left); contact forces are forces of the rail on the wheel.

References
----------
[1] "Improving a methodology of theoretical determination of the frame and directing forces in
    modern diesel trains", Eastern-European Journal of Enterprise Technologies, 2018,
    doi:10.15587/1729-4061.2018.149838. Equation numbers are its numbers.
[2] Z. Y. Shen, J. K. Hedrick, J. A. Elkins, "A comparison of alternative creep force models
    for rail vehicle dynamic analysis", Proc. 8th IAVSD Symposium, 1983, 591-605.
[3] O. Polach, "A fast wheel-rail forces calculation computer code", Vehicle System Dynamics
    33 (suppl.), 1999, 728-739.
[4] T. J. Dekker, "Finding a zero by means of successive linear interpolation", 1969;
    R. P. Brent, "Algorithms for minimization without derivatives", 1973, ch. 4.
"""

from __future__ import annotations

import math

import numpy as np

from railforce._jit import flat_arrays, jit, jit_inline
from railforce.contact.creep import SAT_NONE, SAT_POLACH, SAT_SHEN_HEDRICK_ELKINS  # codes
from railforce.contact.fastsim import flange_table_forces

#: Width of the rounded corner of the profile at the flange root [m] (rolling_radius below).
ROOT_WIDTH = 2e-3
#: Penetration over which the rail damping comes in fully [m] (flange_force below).
DAMPING_RAMP = 1e-4


#: Share of the wheel loads' tolerance within which the bound of an unevaluated Newton step's
#: residual must lie for :func:`wheelset_contact` to accept it (1/16: an accepted step leaves
#: the loads well inside the tolerance, as an evaluated, quadratically converged one does).
ACCEPT_SHARE = 1.0 / 16.0


#: The parameters of a wheelset's contact, the row ``wp`` of :func:`wheelset_contact`: wheel
#: radius [m], half the distance of the contact points [m], tread and flange conicity, sine
#: and tangent of the flange angle, the static wheel loads [N], the creep coefficients per
#: ``Q^p``, each wheel's table of the profile contact (-1: the conicity model) and its
#: flange's FASTSIM table (-1: none).
(WP_R0, WP_L0, WP_NT, WP_NF, WP_SING1, WP_TANG1, WP_Q0L, WP_Q0R, WP_CX, WP_CY, WP_TL, WP_TR,
 WP_FL, WP_FR) = range(14)
N_WP = 14
#: The parameters of a case's contact, the row ``cp`` of :func:`wheelset_contact`: speed
#: [m/s], the exponent p of the creep coefficients, the saturation's code, friction, the
#: flange clearances [m], the rail's lateral stiffness [N/m] and damping [N s/m], the
#: flange's friction, and the grid of the profile contact's tables (first w, step) [m].
(CP_V, CP_KEXP, CP_SAT, CP_MU, CP_CLRL, CP_CLRR, CP_KRAIL, CP_CRAIL, CP_MUF, CP_TW0,
 CP_TDW) = range(11)
N_CP = 11


#: Per-wheel outputs of :func:`wheelset_contact` (first axis of its ``out``), both wheels
#: (second axis: 0 left, 1 right).
#: The last three, the wheel's lift above its static position [m], its largest loaded
#: contact angle [rad] and its rail head's lateral displacement toward the field side from
#: its static place [m], come from the climb contact (railforce.climb.vehicle); the other
#: models leave them NaN.
(W_CREEP_LATERAL, W_CREEP_LONGITUDINAL, W_CREEP_COEFFICIENT, W_FLANGE_HORIZONTAL,
 W_DIRECTING, W_FLANGE_CONTACT, W_WHEEL_LOAD, W_TREAD_LOAD, W_LATERAL, W_OUTWARD,
 W_RADIUS_INCREMENT, W_LIFT, W_CONTACT_ANGLE, W_RAIL_SHIFT) = range(14)
WHEEL_FIELDS = ("creep_lateral", "creep_longitudinal", "creep_coefficient",
                "flange_horizontal", "directing_force", "flange_contact", "wheel_load",
                "tread_load", "lateral_force", "outward", "radius_increment", "lift",
                "contact_angle", "rail_shift")


@jit
def rolling_radius(w, clearance, tread_conicity, flange_conicity, root_width):
    """Rolling-radius increment of a wheel and its slope, Eq. (14)-(17) in [1].

    Piecewise-linear profile: conicity ``n_t`` (tread) while the wheel is inside the clearance,
    ``n_f`` beyond it, continuous at ``w = delta_nom``; the corner is rounded by a parabola over
    ``root_width`` (a flange-root fillet), so the contact angle changes continuously.

    Returns ``(dr [m], d(dr)/dw [-])``; the slope is the tangent of the contact angle.
    """
    half = 0.5 * root_width
    x = w - clearance
    # g(x): 0 below the fillet, x above it, a parabola in between (C1 continuous)
    inside = min(max(x + half, 0.0), root_width)
    g = x if x > half else inside * inside / (2.0 * root_width)
    dg = inside / root_width
    dn = flange_conicity - tread_conicity
    return tread_conicity * w + dn * g, tread_conicity + dn * dg


@jit
def flange_force(w, w_dot, clearance, rail_stiffness, rail_damping, ramp_length):
    """Horizontal flange force H of an elastic rail [N] and whether the gap is closed.

    ``H = k_r (w - delta_nom) + c_r ramp w'`` once the gap is closed, never negative (the rail
    cannot pull); the damping part grows over the first ``ramp_length`` of penetration, so the
    force starts from zero at first touch. The normal force is ``H / sin(gamma_1)``, its
    vertical part ``H / tan(gamma_1)``.
    """
    pen = w - clearance
    if not pen > 0.0:  # open: the ramp's division is not made
        return 0.0, False
    ramp = min(pen / ramp_length, 1.0)
    return max(rail_stiffness * pen + rail_damping * ramp * w_dot, 0.0), True


@jit
def load_power(tread_load, exponent):
    """``max(Q, 0)^p``: the load dependence of the linear creep coefficients."""
    q = max(tread_load, 0.0)
    if exponent == 0.5:
        return math.sqrt(q)  # Eq. (18) of [1]
    return q**exponent  # Hertz: a b ~ Q^(2/3)


@jit
def saturation(force, normal, friction, mode):
    """Factor on the linear creep force vector that limits it by friction.

    With ``u = |F_lin| / (mu N)``: none 1; Shen-Hedrick-Elkins [2]
    ``F = mu N (u - u^2/3 + u^3/27)`` for ``u < 3``, else ``mu N``; Polach [3]
    ``F = (2 mu N / pi) (eps / (1 + eps^2) + arctan eps)``, ``eps = pi u / 4``. Both keep the
    slope at zero creep (factor -> 1) and never exceed ``mu N``; a wheel without load has none.
    """
    return saturation_slope(force, normal, friction, mode)[0]


@jit
def creep_forces(tread_load, lateral_creepage, longitudinal_creepage, c_x, c_y, exponent,
                 sat_mode, friction):
    """Lateral and longitudinal creep force of one wheel [N] and its lateral coefficient.

    ``K_x = c_x Q^p``, ``K_y = c_y Q^p`` (Eq. (18) of [1] or Kalker's f11, f22); Eq. (6) with
    (8)/(9) ``F_x = K_x xi_x``, Eq. (7) ``F_y = -K_y xi_y`` (the force opposes the slip); the
    resultant saturated at ``mu Q``. Returns ``(F_y, F_x, K_y)`` (``K_y`` unsaturated).
    """
    fy, fx, k_y, _, _ = creep_forces_slope(tread_load, lateral_creepage, longitudinal_creepage,
                                           c_x, c_y, exponent, sat_mode, friction)
    return fy, fx, k_y


@jit
def saturation_slope(force, normal, friction, mode):
    """:func:`saturation` ``s(u)``, ``u ds/du`` and ``u^2 d2s/du2``, ``u = |F_lin| / (mu N)``:
    the factor and its logarithmic slopes, for the derivatives of the creep forces with
    respect to the load.

    Shen-Hedrick-Elkins: ``u s' = -u/3 + 2 u^2/27``, ``u^2 s'' = 2 u^2/27`` (``u < 3``),
    ``-1/u`` and ``2/u`` beyond; Polach, ``eps = pi u / 4``:
    ``d/d eps (eps / (1 + eps^2) + arctan eps) = 2 / (1 + eps^2)^2``, so
    ``u s' = 1 / (1 + eps^2)^2 - s`` and ``u^2 s'' = -4 eps^2 / (1 + eps^2)^3 - 2 u s'``. The
    factor is computed as in :func:`saturation`."""
    if mode == SAT_NONE:
        return 1.0, 0.0, 0.0
    limit = friction * normal
    if limit <= 0.0:
        return 0.0, 0.0, 0.0
    u = force / limit
    if mode == SAT_SHEN_HEDRICK_ELKINS:
        if u < 3.0:
            return (1.0 - u / 3.0 + u * u / 27.0, -u / 3.0 + 2.0 * u * u / 27.0,
                    2.0 * u * u / 27.0)
        return 1.0 / u, -1.0 / u, 2.0 / u
    eps = 0.25 * math.pi * u  # Polach
    if eps < 1e-4:
        e2 = eps * eps
        return 1.0 - (2.0 / 3.0) * e2, -(4.0 / 3.0) * e2, -(4.0 / 3.0) * e2
    inv_d = 1.0 / (1.0 + eps * eps)  # one division for both terms
    s = (eps * inv_d + math.atan(eps)) / (2.0 * eps)
    us1 = inv_d * inv_d - s
    return s, us1, -4.0 * eps * eps * inv_d * inv_d * inv_d - 2.0 * us1


#: ``sup |u s'(u)|`` and ``sup |u^2 s''(u)|`` of each saturation ``s`` over ``u >= 0``,
#: rounded up (:func:`third_derivative_bound`). Shen-Hedrick-Elkins: ``u s' = -u/3 + 2 u^2/27``
#: is largest in size at ``u = 9/4`` (3/8) and ``-1/u`` beyond 3, ``u^2 s'' = 2 u^2 / 27`` and
#: ``2 / u`` beyond 3 (2/3 at u = 3). Polach: 0.40200 at u = 1.514 and 0.54717 at u = 2.415,
#: from a grid of 2.2 million points over 0.01-1e7 (both vanish at either end;
#: tests/test_load_newton.py checks the bound against finite differences of the forces).
SAT_SLOPE_SUP = ((0.0, 0.0), (0.375, 2.0 / 3.0), (0.403, 0.548))


#: ``sup |u^3 s'''(u)|`` of each saturation (:func:`third_derivative_bound`), rounded up:
#: Shen-Hedrick-Elkins 0 below u = 3 and ``-6/u`` beyond (2 at u = 3); Polach 1.25811 at
#: u = 3.249 on the grid above, with
#: ``u^3 s''' = -8 eps^2 / (1 + eps^2)^3 + 24 eps^4 / (1 + eps^2)^4 - 2 u s' - 4 u^2 s''``.
SAT_THIRD_SUP = (0.0, 2.0, 1.259)


@jit
def third_derivative_bound(exponent, mode):
    """``K3`` with ``|d^3 F / dQ^3| <= K3 |F_lin(Q)| / Q^3`` for the creep forces of
    :func:`creep_forces` at every load ``Q > 0`` and every creepage (``F_lin = c xi Q^p``).

    With ``f(Q) = Q^p s(u)``, ``u = k Q^q``, ``q = p - 1``, ``sigma_k = u^k s^(k)(u)`` and
    ``D = Q d/dQ`` (``D s = q sigma_1``, ``D sigma_1 = q (sigma_1 + sigma_2)``,
    ``D sigma_2 = q (2 sigma_2 + sigma_3)``): ``Q^3 f''' = (D^3 - 3 D^2 + 2 D) f``, which is
    ``Q^p (p q (p - 2) s + c1 sigma_1 + c2 sigma_2 + q^3 sigma_3)`` with
    ``c1 = 3 p^2 q + 3 p q^2 + q^3 - 6 p q - 3 q^2 + 2 q`` and
    ``c2 = 3 p q^2 + 3 q^3 - 3 q^2``. K3 is the sum of the coefficients' sizes times the sups
    of :data:`SAT_SLOPE_SUP` and :data:`SAT_THIRD_SUP` (``0 < s <= 1``; 8/27 for Kalker's
    p = 2/3 unsaturated, 0.495 under Polach). It bounds the remainder of the forces'
    second-order extrapolation in the load, by which :func:`wheelset_contact` accepts its
    second-order step without evaluating the forces again."""
    p = exponent
    q = p - 1.0
    # (the modes as saturation_slope reads them: any other than none and SHE is Polach)
    m = mode if mode == SAT_NONE or mode == SAT_SHEN_HEDRICK_ELKINS else SAT_POLACH
    a1, a2 = SAT_SLOPE_SUP[m]
    c1 = 3.0 * p * p * q + 3.0 * p * q * q + q * q * q - 6.0 * p * q - 3.0 * q * q + 2.0 * q
    c2 = 3.0 * p * q * q + 3.0 * q * q * q - 3.0 * q * q
    return (abs(p * q * (p - 2.0)) + abs(c1) * a1 + abs(c2) * a2
            + abs(q * q * q) * SAT_THIRD_SUP[m])


@jit
def creep_forces_slope(tread_load, lateral_creepage, longitudinal_creepage, c_x, c_y,
                       exponent, sat_mode, friction):
    """:func:`creep_forces` (the same values) and the derivatives of ``F_y`` and ``F_x`` with
    respect to the tread load: ``(F_y, F_x, K_y, dF_y/dQ, dF_x/dQ)``.

    ``F = F_lin s(u)`` with ``F_lin ~ Q^p`` and ``u = |F_lin| / (mu Q) ~ Q^(p-1)``, so
    ``dF/dQ = (F_lin / Q) (p s + (p - 1) u s'(u))``; 0 for a wheel without load."""
    fy, fx, k_y, dfy, dfx, _, _, _ = creep_forces_unit(
        tread_load, lateral_creepage, longitudinal_creepage, c_x, c_y,
        creep_unit(lateral_creepage, longitudinal_creepage, c_x, c_y), exponent, sat_mode,
        friction)
    return fy, fx, k_y, dfy, dfx


@jit
def creep_unit(lateral_creepage, longitudinal_creepage, c_x, c_y):
    """``|(c_x xi_x, c_y xi_y)|``: the linear creep force's magnitude per ``Q^p``, which
    does not depend on the load (computed once per wheel in the load loop of
    :func:`wheelset_contact`)."""
    a = c_x * longitudinal_creepage
    b = c_y * lateral_creepage
    return math.sqrt(a * a + b * b)


@jit_inline
def creep_forces_unit(tread_load, lateral_creepage, longitudinal_creepage, c_x, c_y, unit,
                      exponent, sat_mode, friction):
    """:func:`creep_forces_slope` with the load-independent ``unit`` of :func:`creep_unit`
    given: ``|F_lin| = Q^p unit``, which is returned too, for :func:`third_derivative_bound`,
    and the second derivatives with respect to the load,
    ``d2F/dQ2 = (F_lin / Q^2) (p q s + q (3 p - 2) u s' + q^2 u^2 s'')``, ``q = p - 1``:
    ``(F_y, F_x, K_y, dF_y/dQ, dF_x/dQ, |F_lin|, d2F_y/dQ2, d2F_x/dQ2)``."""
    load = load_power(tread_load, exponent)
    k_y = c_y * load
    fy = -k_y * lateral_creepage
    fx = c_x * load * longitudinal_creepage
    sat, usat, u2sat = saturation_slope(load * unit, tread_load, friction, sat_mode)
    if tread_load > 0.0:
        q = exponent - 1.0
        gain = (exponent * sat + q * usat) / tread_load
        gain2 = ((exponent * q * sat + q * (3.0 * exponent - 2.0) * usat + q * q * u2sat)
                 / (tread_load * tread_load))
    else:
        gain = gain2 = 0.0
    return fy * sat, fx * sat, k_y, fy * gain, fx * gain, load * unit, fy * gain2, fx * gain2


@jit
def _lerp(tab, k, i, col, f):
    """Column ``col`` of table ``k`` between rows ``i`` and ``i + 1`` at fraction ``f``."""
    a = tab[k, i, col]
    return a + f * (tab[k, i + 1, col] - a)


@jit
def table_row(tab, k, w, w0, dw):
    """Row of table ``k`` (railforce.contact.tables) at outward displacement ``w``, linear
    between the grid's rows and continued linearly past its ends: ``(dr, tan delta, c_x, c_y,
    flange penetration, tan delta_f, sin delta_f, flange dr, c_x flange, c_y flange)``."""
    n = tab.shape[1]
    x = (w - w0) / dw
    i = min(max(int(math.floor(x)), 0), n - 2)
    f = x - i
    # scalars, not row views: a view costs a reference count (an atomic operation) per call
    return (_lerp(tab, k, i, 0, f), _lerp(tab, k, i, 1, f), _lerp(tab, k, i, 2, f),
            _lerp(tab, k, i, 3, f), _lerp(tab, k, i, 4, f), _lerp(tab, k, i, 5, f),
            _lerp(tab, k, i, 6, f), _lerp(tab, k, i, 7, f), _lerp(tab, k, i, 8, f),
            _lerp(tab, k, i, 9, f))


@jit
def flange_creep(h, sin_f, slip_lateral, xi_long, c_x, c_y, friction, ftab, k, side):
    """Creep forces at a flange contact of horizontal force ``h`` (profile contact): the
    normal force ``N = h / sin(delta_f)``, Kalker's coefficients of its own ellipse
    (``f = c N^(2/3)``), the lateral creepage in the contact plane ``slip cos(delta_f)``, the
    longitudinal one ``xi_long`` from the flange's larger rolling radius and the yaw rate.
    With a FASTSIM table (``k >= 0``: table ``k`` of ``ftab``,
    :func:`railforce.contact.fastsim.flange_table`) the forces are FASTSIM's with the flange's
    spin at the normalised creepages ``X = f11 xi / (mu N)``, ``E = f22 eta / (mu N)`` in
    Kalker's signs (``xi = -xi_long``; ``eta = side slip cos(delta_f)``: the right wheel's
    contact is the mirror image of a left one, ``side`` +1 left, -1 right); with ``k < 0``
    Kalker's linear theory saturated by Polach at ``mu_flange N``, without spin
    (``contact.flange_creep: polach``). Returns ``(F_t, F_x)``: along the contact plane's
    lateral tangent (the one pointing to +y) and longitudinal."""
    if h <= 0.0:
        return 0.0, 0.0
    normal = h / sin_f
    cos_f = math.sqrt(max(1.0 - sin_f * sin_f, 0.0))
    if k < 0:
        ft, fx, _ = creep_forces(normal, slip_lateral * cos_f, xi_long, c_x, c_y, 2.0 / 3.0,
                                 SAT_POLACH, friction)
        return ft, fx
    if not friction > 0.0:
        return 0.0, 0.0
    scale = 1.0 / (friction * normal ** (1.0 / 3.0))  # f / (mu N) = c / (mu N^(1/3))
    tx, ty = flange_table_forces(ftab, k, -c_x * xi_long * scale,
                                 side * c_y * slip_lateral * cos_f * scale)
    mun = friction * normal
    return side * ty * mun, tx * mun


@jit_inline
def wheelset_contact(y, y_dot, psi, psi_dot, eta_l, eta_r, eta_dot_l, eta_dot_r, q_sum,
                     roll_load, curvature, wp, cp, root_width, ramp_length, load_tol,
                     load_passes, tab, ftab, out, row, full, s_start):
    """The contact forces of one wheelset: ``(sum Y, M_z)`` on the wheelset.

    ``y, psi`` and rates: wheelset lateral displacement and yaw; ``eta_*``: lateral rail
    positions and rates; ``q_sum``: dynamic part of ``Q_L + Q_R`` from the vertical equilibrium;
    ``roll_load``: ``J_x phi'' - f_phi``, the roll equilibrium without the contact moment;
    ``curvature``: the track's at the wheelset (its frame turns at ``v kappa``); ``wp`` and
    ``cp``: the wheelset's and the case's parameters (rows laid out as :data:`WP_R0` ... and
    :data:`CP_V` ...: a few arrays, not some fifty numbers, are passed on each call), ``tab``
    and ``ftab`` the tables of the profile contact and of the flange's FASTSIM. The
    wheel loads carry the roll moment ``r0 sum(Y)``, and ``sum(Y) = G(sum(Y))`` depends on them
    (normal components ``-Q tan(delta)``, ``K ~ Q^p``, saturation at ``mu Q``): the fixed point
    is solved per wheelset by Newton's method from ``S = s_start`` (the caller's first guess:
    :func:`railforce.solver.rhs.case_eval` extrapolates the wheelset's last two converged
    values; 0 where it is not finite), with the exact slope
    ``G' = r0 / (2 l0) (tan d_L + tan d_R + dF_y,R/dQ_R - dF_y,L/dQ_L)`` over the loaded
    wheels (the creep forces' own load dependence from :func:`creep_forces_slope`); once the
    residual has changed sign, a step that leaves the bracket or does not halve it is
    replaced by bisection [4]. It stops when the residual is at most ``load_tol`` times the
    static axle load, after at most ``load_passes`` evaluations: 3.16 on the benchmark's case
    on average from 0, where the secant method took four, 2.12 from the extrapolated guess
    (docs/performance.md, sections 5.2, 5.3). Without ``full`` it also stops at a Newton step
    corrected to second order whose residual it can bound within :data:`ACCEPT_SHARE` of that
    tolerance without evaluating the forces there (by the forces' exact second derivatives
    and :func:`third_derivative_bound`): sum(Y) is then the step, and the longitudinal forces
    their second-order extrapolation to its loads; 1.35 evaluations on average with a
    first-order step and a bound of the second derivatives (section 5.5), XXX with this one
    (section 5.6). The answer depends on the guess by at most the tolerance.

    With ``full`` the per-wheel quantities are written into ``out[row]`` (``out`` of shape
    ``(rows, len(WHEEL_FIELDS), 2)``): the wheel loads are those in equilibrium with the
    returned forces.
    """
    r0, l0, n_t, n_f = wp[WP_R0], wp[WP_L0], wp[WP_NT], wp[WP_NF]
    sin_g1, tan_g1, q0_l, q0_r = wp[WP_SING1], wp[WP_TANG1], wp[WP_Q0L], wp[WP_Q0R]
    c_x, c_y = wp[WP_CX], wp[WP_CY]
    t_l, t_r, f_l, f_r = int(wp[WP_TL]), int(wp[WP_TR]), int(wp[WP_FL]), int(wp[WP_FR])
    speed, exponent, sat_mode, friction = cp[CP_V], cp[CP_KEXP], int(cp[CP_SAT]), cp[CP_MU]
    clr_l, clr_r, k_rail, c_rail = cp[CP_CLRL], cp[CP_CLRR], cp[CP_KRAIL], cp[CP_CRAIL]
    friction_flange, t_w0, t_dw = cp[CP_MUF], cp[CP_TW0], cp[CP_TDW]
    w_l = y - eta_l
    w_r = -(y - eta_r)
    wd_l = y_dot - eta_dot_l
    wd_r = -(y_dot - eta_dot_r)
    slip_y = y_dot - speed * psi  # Eq. (12), (13): lateral slip speed, both wheels
    # the longitudinal creepage's yaw part, Eq. (8), (9), with the yaw rate of the track frame
    # in a curve, v kappa: the outer wheel has the longer way (0 on straight track)
    yaw_l = psi_dot * l0 / speed + l0 * curvature
    if t_l < 0:  # conicity model
        dr_l, sl_l = rolling_radius(w_l, clr_l, n_t, n_f, root_width)  # Eq. (14)
        dr_r, sl_r = rolling_radius(w_r, clr_r, n_t, n_f, root_width)  # Eq. (15)
        h_l, closed_l = flange_force(w_l, wd_l, clr_l, k_rail, c_rail, ramp_length)
        h_r, closed_r = flange_force(w_r, wd_r, clr_r, k_rail, c_rail, ramp_length)
        cx_l = cx_r = c_x
        cy_l = cy_r = c_y
        sinf_l = sinf_r = sin_g1
        vfl_l, vfl_r = h_l / tan_g1, h_r / tan_g1  # vertical parts of the flange forces
        ft_l = ft_r = fxf_l = fxf_r = 0.0
        cosf_l = cosf_r = 0.0
        dr_spin = 0.0  # the article's Eq. (8), (9): each wheel's radius against r0
    else:  # profile contact: the wheels' tables (railforce.contact.tables)
        (dr_l, sl_l, cx_l, cy_l, pen_l, tanf_l, sinf_l, drf_l, cxf_l,
         cyf_l) = table_row(tab, t_l, w_l, t_w0, t_dw)
        (dr_r, sl_r, cx_r, cy_r, pen_r, tanf_r, sinf_r, drf_r, cxf_r,
         cyf_r) = table_row(tab, t_r, w_r, t_w0, t_dw)
        # the wheelset turns freely about its axle (neither braked nor driven): quasi-
        # statically at v over its mean rolling radius, where the two treads' longitudinal
        # creep forces balance; each wheel's creepage is its radius against that mean (the
        # profiles' rolling radius at the centred position is not the nominal r0: 0.26 mm
        # off on GOST 10791 / R65 1:20, which against r0 braked every wheel by ~6 kN)
        dr_spin = 0.5 * (dr_l + dr_r)
        h_l, closed_l = flange_force(pen_l, wd_l, 0.0, k_rail, c_rail, ramp_length)
        h_r, closed_r = flange_force(pen_r, wd_r, 0.0, k_rail, c_rail, ramp_length)
        # the flange's creep forces: F_t along the contact plane's tangent (+y and up on the
        # left flange, +y and down on the right one), F_x longitudinal; the vertical parts of
        # the flange's normal and tangential forces (nothing of it, and none of its divisions,
        # where the flange is not in contact)
        ft_l = fxf_l = ft_r = fxf_r = cosf_l = cosf_r = vfl_l = vfl_r = 0.0
        if h_l > 0.0:
            ft_l, fxf_l = flange_creep(h_l, sinf_l, slip_y / speed,
                                       (drf_l - dr_spin) / r0 + yaw_l, cxf_l, cyf_l,
                                       friction_flange, ftab, f_l, 1.0)
            cosf_l = math.sqrt(max(1.0 - sinf_l * sinf_l, 0.0))
            vfl_l = h_l / tanf_l + ft_l * sinf_l
        if h_r > 0.0:
            ft_r, fxf_r = flange_creep(h_r, sinf_r, slip_y / speed,
                                       (drf_r - dr_spin) / r0 - yaw_l, cxf_r, cyf_r,
                                       friction_flange, ftab, f_r, -1.0)
            cosf_r = math.sqrt(max(1.0 - sinf_r * sinf_r, 0.0))
            vfl_r = h_r / tanf_r - ft_r * sinf_r
    xi_l = (dr_l - dr_spin) / r0 + yaw_l
    xi_r = (dr_r - dr_spin) / r0 - yaw_l
    tol = load_tol * (q0_l + q0_r)
    # the loads act on the rails, at l0 - w from the wheelset's centre: a wheelset shifted by
    # y against the rails puts the moment y sum(Q) of its axle load on the wheels, and a widened
    # gauge shortens the arms of the static loads (0 at y = eta = 0)
    arm = l0 - 0.5 * (w_l + w_r)
    shift = ((q0_l + q0_r + q_sum) * (y - 0.5 * (eta_l + eta_r))
             + 0.5 * (w_l + w_r) * (q0_l - q0_r))
    # the first guess: the caller's (rhs.case_eval: extrapolated from the same wheelset's
    # converged sum(Y) of its last two evaluations), 0 without one
    s_y = s_start if abs(s_start) < math.inf else 0.0
    r_old = pos = neg = math.nan
    y_l = y_r = fy_l = fy_r = fx_l = fx_r = k_l = k_r = qt_l = qt_r = 0.0
    inv_arm = 1.0 / arm
    lever = r0 * inv_arm  # d(Q_R - Q_L) / d sum(Y)
    creepage = slip_y / speed
    unit_l = creep_unit(creepage, xi_l, cx_l, cy_l)  # |F_lin| / Q^p, fixed in the loop
    unit_r = creep_unit(creepage, xi_r, cx_r, cy_r)
    # a step is accepted unevaluated when its residual is bounded within the tolerance (not
    # for the outputs, ``full``, whose loads are evaluated at the answer): the second-order
    # step d = d0 + G'' d0^2 / (2 (1 - G')) from the Newton step d0, with G's exact curvature
    # G'' = b^2 (F_y,L'' + F_y,R''), b = r0 / (2 arm) the loads' change per unit of sum(Y)
    # (the treads' normal components are linear in the loads while these stay positive),
    # leaves a residual of at most |G''| (|d0 delta| + delta^2 / 2), delta = d - d0, and the
    # third-order remainder K3 b^3 / 6 |d|^3 sum(|F_lin| / Q_min^3), K3 of
    # third_derivative_bound
    b = 0.5 * lever
    k3 = 0.0 if full else third_derivative_bound(exponent, sat_mode) * b * b * b / 6.0
    sum_y = math.nan
    for _ in range(load_passes):
        q_diff = (roll_load - r0 * s_y + shift) * inv_arm
        qt_l = q0_l + 0.5 * (q_sum + q_diff) - vfl_l  # tread loads (the flange carries its
        qt_r = q0_r + 0.5 * (q_sum - q_diff) - vfl_r  # share)
        fy_l, fx_l, k_l, dfy_l, dfx_l, lin_l, d2fy_l, d2fx_l = creep_forces_unit(
            qt_l, creepage, xi_l, cx_l, cy_l, unit_l, exponent, sat_mode, friction)  # (6), (7)
        fy_r, fx_r, k_r, dfy_r, dfx_r, lin_r, d2fy_r, d2fx_r = creep_forces_unit(
            qt_r, creepage, xi_r, cx_r, cy_r, unit_r, exponent, sat_mode, friction)
        # lateral force of the rail on the wheel (the flange's friction: 0 in the conicity
        # model)
        y_l = fy_l - max(qt_l, 0.0) * sl_l - h_l + ft_l * cosf_l
        y_r = fy_r + max(qt_r, 0.0) * sl_r + h_r + ft_r * cosf_r
        res = y_l + y_r - s_y
        if not abs(res) > tol:
            break
        if res > 0.0:
            pos = s_y
        if res < 0.0:
            neg = s_y
        # Newton: G' = r0 / (2 arm) (d y_R / d Q_R - d y_L / d Q_L)
        slope = b * ((sl_l if qt_l > 0.0 else 0.0) + (sl_r if qt_r > 0.0 else 0.0)
                     + dfy_r - dfy_l)
        step = s_y + res / (1.0 - slope)
        if pos == pos and neg == neg and (not (step - pos) * (step - neg) < 0.0
                                          or abs(res) > 0.5 * abs(r_old)):
            step = 0.5 * (pos + neg)  # bisection of the bracket
        elif not full:
            d0 = step - s_y
            g2 = b * b * (d2fy_l + d2fy_r)
            delta = 0.5 * g2 * d0 * d0 / (1.0 - slope)
            d = d0 + delta
            dq = b * d  # the loads' change: Q_L - dq, Q_R + dq
            ql = qt_l - abs(dq)  # the least loads on the way
            qr = qt_r - abs(dq)
            if ql > 0.0 and qr > 0.0:
                l3 = ql * ql * ql
                r3 = qr * qr * qr
                ad = abs(d)
                if ((abs(g2) * (abs(d0 * delta) + 0.5 * delta * delta) * l3 * r3
                     + k3 * ad * ad * ad * (lin_l * r3 + lin_r * l3))
                        <= ACCEPT_SHARE * tol * l3 * r3):
                    # G's second-order extrapolation to the step is the step itself, the
                    # longitudinal forces their second-order extrapolation
                    sum_y = s_y + d
                    fx_l += (0.5 * d2fx_l * dq - dfx_l) * dq
                    fx_r += (0.5 * d2fx_r * dq + dfx_r) * dq
                    break
        r_old = res
        s_y = step
    if sum_y != sum_y:
        sum_y = y_l + y_r
    m_z = -l0 * (fx_l + fxf_l) + l0 * (fx_r + fxf_r)  # yaw moment of the longitudinal creep
    if full:
        q_diff = (roll_load - r0 * sum_y + shift) / arm  # the loads in equilibrium
        out[row, W_CREEP_LATERAL, 0], out[row, W_CREEP_LATERAL, 1] = fy_l, fy_r
        out[row, W_CREEP_LONGITUDINAL, 0], out[row, W_CREEP_LONGITUDINAL, 1] = fx_l, fx_r
        out[row, W_CREEP_COEFFICIENT, 0], out[row, W_CREEP_COEFFICIENT, 1] = k_l, k_r
        out[row, W_FLANGE_HORIZONTAL, 0], out[row, W_FLANGE_HORIZONTAL, 1] = h_l, h_r
        out[row, W_DIRECTING, 0], out[row, W_DIRECTING, 1] = h_l / sinf_l, h_r / sinf_r
        out[row, W_FLANGE_CONTACT, 0] = 1.0 if closed_l else 0.0
        out[row, W_FLANGE_CONTACT, 1] = 1.0 if closed_r else 0.0
        out[row, W_WHEEL_LOAD, 0] = q0_l + 0.5 * (q_sum + q_diff)
        out[row, W_WHEEL_LOAD, 1] = q0_r + 0.5 * (q_sum - q_diff)
        out[row, W_TREAD_LOAD, 0], out[row, W_TREAD_LOAD, 1] = qt_l, qt_r
        out[row, W_LATERAL, 0], out[row, W_LATERAL, 1] = y_l, y_r
        out[row, W_OUTWARD, 0], out[row, W_OUTWARD, 1] = w_l, w_r
        out[row, W_RADIUS_INCREMENT, 0], out[row, W_RADIUS_INCREMENT, 1] = dr_l, dr_r
    return sum_y, m_z


# ------------------------------------------------------------------------------------------
# the same functions over arrays (numpy in, numpy out), for the numpy-facing functions of
# railforce.contact.geometry and railforce.contact.creep
# ------------------------------------------------------------------------------------------
@jit
def _rolling_radius_many(w, clearance, n_t, n_f, root_width, out):
    for k in range(w.size):
        out[0, k], out[1, k] = rolling_radius(w[k], clearance[k], n_t[k], n_f[k],
                                              root_width[k])


@jit
def _flange_force_many(w, w_dot, clearance, k_rail, c_rail, ramp, out):
    for k in range(w.size):
        h, closed = flange_force(w[k], w_dot[k], clearance[k], k_rail[k], c_rail[k], ramp[k])
        out[0, k] = h
        out[1, k] = 1.0 if closed else 0.0


@jit
def _saturation_many(force, normal, friction, mode, out):
    for k in range(force.size):
        out[k] = saturation(force[k], normal[k], friction[k], int(mode[k]))


def rolling_radius_array(w, clearance, tread_conicity, flange_conicity, root_width=ROOT_WIDTH):
    """:func:`rolling_radius` over arrays (broadcast together): ``(dr, slope)``."""
    shape, flat = flat_arrays(w, clearance, tread_conicity, flange_conicity, root_width)
    out = np.empty((2, flat[0].size))
    _rolling_radius_many(*flat, out)
    return out[0].reshape(shape), out[1].reshape(shape)


def flange_force_array(w, w_dot, clearance, rail_stiffness, rail_damping,
                       ramp_length=DAMPING_RAMP):
    """:func:`flange_force` over arrays (broadcast together): ``(H, closed)``."""
    shape, flat = flat_arrays(w, w_dot, clearance, rail_stiffness, rail_damping, ramp_length)
    out = np.empty((2, flat[0].size))
    _flange_force_many(*flat, out)
    return out[0].reshape(shape), out[1].reshape(shape) > 0.5


def saturation_array(force, normal, friction, mode):
    """:func:`saturation` over arrays (broadcast together)."""
    shape, flat = flat_arrays(force, normal, friction, mode)
    out = np.empty(flat[0].size)
    _saturation_many(*flat, out)
    return out.reshape(shape)
