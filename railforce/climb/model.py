"""A single wheelset with large lateral, vertical and roll motion on elastic profile contact.

The model of ``railforce climb`` (docs/climb.md). Degrees of freedom: the lateral position
``y`` (left positive), the height ``z`` of the axle's centre above the rails' origin level,
the roll ``phi`` (left side up) and the spin ``Omega`` of the axle; the yaw is a fixed angle
``psi`` and the wheelset moves forward at a fixed speed ``v`` (the longitudinal force and the
yaw moment that hold it are reactions, not computed).

Normal contact: at every evaluation the vertical distance between each wheel's section
(its silhouette in the track's cross-section for the yaw, docs/contact-geometry.md section 3)
and its rail is computed on the rail's lateral grid; every local minimum that penetrates is a
contact point (tread, flange, and more at once), its elastic approach along the normal
``d cos(delta)`` (``d`` the vertical overlap, ``delta`` the contact angle), its normal force
Hertz's for the local curvatures (K. L. Johnson, Contact Mechanics, 1985, section 4.2),
``N = (d_n / (d1(rho) A^(1/3)))^(3/2)`` with ``A = cos(delta_w) / (2 r)`` (the wheel's
curvature in the rolling direction, Meusnier) and ``rho = B / A``, ``B`` half the sum of the
transverse curvatures, times ``1 + chi d_n'`` (Hunt and Crossley's damping; K. H. Hunt,
F. R. E. Crossley, Coefficient of restitution interpreted as damping in vibroimpact, J. Appl.
Mech. 42, 1975). A secondary minimum inside the same penetrated region counts only by its
depth below the pass to the deeper one (its prominence): the force does not jump when a region
splits in two.

Tangential contact: the creepages are the material velocity of the wheel at the contact point
(rolling, spin, roll rate, lateral and vertical velocity, with the point's lead ahead of the
axle) divided by ``v``, in the contact plane (``t_x`` along the rail, ``t_y = n x t_x``), and
the spin creepage ``omega . n / v``; Kalker's linear theory ``F_x = -f11 xi``,
``F_y = -f22 eta - f23 phi`` (J. J. Kalker, Three-dimensional elastic bodies in rolling
contact, 1990) saturated as a vector by Polach's formula (O. Polach, A fast wheel-rail forces
calculation computer code, Vehicle System Dynamics 33 suppl., 1999) through railforce's
:func:`railforce.contact.wheel.saturation`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from railforce._jit import jit
from railforce.contact.creep import SAT_POLACH
from railforce.contact.fastsim import creep_fastsim
from railforce.contact.wheel import saturation

__all__ = ["ClimbSetup", "Prepared", "prepare", "N_REC", "MAX_POINTS", "REC"]

#: Contact points per wheel the model keeps (deepest first).
MAX_POINTS = 4
#: Gravity [m/s^2].
GRAVITY = 9.81

# per-point record fields (MAX_POINTS rows per side): see REC
REC = ("active", "angle", "normal", "fy", "fz", "u", "y_wheel", "depth", "fx", "xi", "eta",
       "spin", "a", "b", "ft", "radius")
N_REC = len(REC)

# wheel arrays (rows of Prepared.wheel); _W_SAG: the wheel's share of the gap search's bound
# (:func:`gap_margins`)
_W_BE, _W_SLOPE, _W_YW, _W_KW, _W_R, _W_SLOPE_P, _W_SAG = range(7)
# rail arrays (rows of Prepared.rail); _R_SAG: at every GAP_STRIDE-th point, the gap's margin
# of the stretch to the next such point (:func:`gap_margins`)
_R_Z, _R_K, _R_YR, _R_SAG = range(4)
#: Rows of the wheel and the rail arrays.
N_WHEEL_ROWS, N_RAIL_ROWS = 7, 4
#: The gap is searched on every GAP_STRIDE-th point of the rail's grid first.
GAP_STRIDE = 8
#: A region's load per unit of penetration is evaluated on every QUAD_STRIDE-th point of the
#: rail's grid (and at the region's ends), linear between them (docs/climb.md section 2:
#: within 0.33 % of every point's own; every 8th point, twice as fast, was 1.4 % off on a
#: flange root).
QUAD_STRIDE = 2


@dataclass(frozen=True)
class ClimbSetup:
    """The wheelset, its load and contact (all SI units).

    mass, roll_inertia, spin_inertia : wheelset [kg], [kg m^2]
    wheel_load : static vertical load per wheel at rest, the wheelset's weight included [N]
        (the dead load on the axle is ``2 wheel_load - mass g``)
    speed : forward speed v [m/s]; aoa : angle of attack [rad], positive = the flanging
        (right) wheel steering toward its rail (the wheelset's yaw is ``-aoa``)
    friction_tread, friction_flange : mu; a contact point counts as flange above
        ``flange_angle`` [rad] (contact angle in the track plane)
    young, poisson : steel; kalker_reduction : factor on Kalker's coefficients
    damping : Hunt and Crossley's chi [s/m] (0: none)
    spin : include the spin creepage
    creep : ``"fastsim"`` (Kalker's FASTSIM on a ``fastsim_grid`` square grid) or
        ``"polach"`` (Polach's method with its spin term)
    kalker_extend : Kalker's coefficients beyond a/b = 10 by a power law (else clamped)
    force_height : height above the rails' origin level at which the lateral force acts [m];
        0, at the rails' top, transfers no load between the wheels (at the axle's height,
        0.46 m, it moves Y h / (2 l0) from the far wheel to the flanging one)
    """

    mass: float = 1500.0
    roll_inertia: float = 800.0
    spin_inertia: float = 100.0
    wheel_load: float = 100e3
    speed: float = 10.0
    aoa: float = 0.0
    friction_tread: float = 0.3
    friction_flange: float = 0.3
    flange_angle: float = math.radians(45.0)
    young: float = 210e9
    poisson: float = 0.28
    kalker_reduction: float = 1.0
    damping: float = 3.0
    spin: bool = True
    force_height: float = 0.0
    creep: str = "fastsim"
    fastsim_grid: int = 16
    kalker_extend: bool = True


@dataclass
class Prepared:
    """Everything the compiled kernel needs, as arrays (built by :func:`prepare`)."""

    wheel: np.ndarray      # (2, 6, nw) per side: be, slope_e, yw, k_wheel, r, slope_profile
    w0: np.ndarray         # (2,) first silhouette lateral ye [m]
    hw: float              # silhouette step [m]
    nw: np.ndarray         # (2,) points per side
    rail: np.ndarray       # (2, 4, nu): z, k_rail, y_rail, gap margin on the side's u grid
    u0: np.ndarray         # (2,) first u [m]
    hu: float              # grid step [m]
    nu: np.ndarray         # (2,)
    datum: np.ndarray      # (2,) u of each tread datum, wheelset centred [m]
    radius: np.ndarray     # (2,) nominal rolling radii [m]
    tip: np.ndarray        # (2, 2) flange tip: silhouette ye and be [m]
    crown: np.ndarray      # (2,) height of each rail's highest point [m]
    hertz: np.ndarray      # (7, nh): log rho, a1, b1, d1, C11, C22, C23
    params: np.ndarray     # float parameters of the kernel (see _params)
    setup: ClimbSetup
    sides: tuple           # the profile_geometry sides (for figures and the rigid start)
    yaw: float


def _hertz_table(young: float, poisson: float, n: int = 241,
                 extend: bool = False) -> np.ndarray:
    """Hertz's semi-axes and approach at N = 1 N, A = 1 1/m over rho = B / A, and Kalker's
    coefficients of that ellipse (its a/b clamped to Kalker's table, 0.1 ... 10; with
    ``extend`` beyond a/b = 10 by :func:`railforce.contact.tables.kalker_extended`'s power
    law instead)."""
    from scipy.special import ellipk

    from railforce.contact.hertz import hertz_ellipse
    from railforce.contact.kalker import kalker_coefficients

    e_star = young / (2.0 * (1.0 - poisson * poisson))
    lr = np.linspace(math.log(1e-3), math.log(1e3), n)
    out = np.empty((7, n))
    for k, x in enumerate(lr):
        rho = math.exp(x)
        e = hertz_ellipse(1.0, 2.0, 2.0 * rho, young, poisson)
        long_axis, short = max(e.a, e.b), min(e.a, e.b)
        m = 1.0 - (short / long_axis) ** 2
        d1 = 3.0 * 1.0 * float(ellipk(m)) / (2.0 * math.pi * long_axis * e_star)
        ratio = min(max(e.a / e.b, 0.1), 10.0)
        if extend and e.a / e.b > 10.0:
            from railforce.contact.tables import kalker_extended

            c11, c22, c23 = kalker_extended(e.a / e.b, poisson)
        else:
            c11, c22, c23 = kalker_coefficients(ratio, poisson)
        out[:, k] = (x, e.a, e.b, d1, c11, c22, c23)
    return out


def prepare(setup: ClimbSetup, contact) -> Prepared:
    """Resample a :class:`~railforce.contact.profile_geometry.ContactSetup`'s two sides for the
    kernel, at the yaw ``-setup.aoa``."""
    from railforce.contact.profile_geometry import FINE_STEP, _sides

    yaw = -float(setup.aoa)
    sides = _sides(contact, yaw)
    hw = FINE_STEP
    hu = float(sides[0].u[1] - sides[0].u[0])
    wheels, rails, w0, nw, u0, nu, tips = [], [], [], [], [], [], []
    for s in sides:
        ye = np.arange(s.ye_fine[0], s.ye_fine[-1], hw)
        yw = np.interp(ye, s.ye_fine, s.yw_fine)
        be = np.interp(ye, s.ye_fine, s.be_fine)
        slope_e = np.interp(ye, s.ye_fine, s.slope_e)
        z1 = s.wheel.slope(yw)
        kw = s.wheel.second(yw) / (1.0 + z1 * z1) ** 1.5
        r = s.radius - s.wheel.z(yw)
        rail_margin, wheel_margin = gap_margins(s.zr, ye, be, s.datum, hu, len(s.u))
        wheels.append(np.vstack([be, slope_e, yw, kw, r, z1, wheel_margin]))
        w0.append(ye[0])
        nw.append(len(ye))
        yr = np.interp(s.u, s.ur_fine, s.yr_fine)
        zr1 = s.rail.slope(yr)
        kr = -s.rail.second(yr) / (1.0 + zr1 * zr1) ** 1.5
        rails.append(np.vstack([s.zr, kr, yr, rail_margin]))
        u0.append(s.u[0])
        nu.append(len(s.u))
        tips.append((ye[0], be[0]))
    nwm, num = max(nw), max(nu)
    wheel = np.full((2, N_WHEEL_ROWS, nwm), np.nan)
    rail = np.full((2, N_RAIL_ROWS, num), np.nan)
    for k in range(2):
        wheel[k, :, :nw[k]] = wheels[k]
        rail[k, :, :nu[k]] = rails[k]
    st = setup
    return Prepared(
        wheel=wheel, w0=np.array(w0), hw=hw, nw=np.array(nw, np.int64), rail=rail,
        u0=np.array(u0), hu=hu, nu=np.array(nu, np.int64),
        datum=np.array([s.datum for s in sides]), radius=np.array([s.radius for s in sides]),
        tip=np.array(tips), crown=np.array([float(np.max(s.zr)) for s in sides]),
        hertz=_hertz_table(st.young, st.poisson, extend=st.kalker_extend),
        params=_params(st, yaw), setup=st,
        sides=sides, yaw=yaw)


def _sag(z: np.ndarray, n: int) -> np.ndarray:
    """For every stretch ``z[a:a+n+1]`` the largest height of ``z`` above the stretch's chord
    (0 where ``z`` is below it)."""
    if len(z) < n + 1:
        n = len(z) - 1
    if n < 2:
        return np.zeros(max(1, len(z) - 1))
    win = np.lib.stride_tricks.sliding_window_view(z, n + 1)
    t = np.linspace(0.0, 1.0, n + 1)
    chord = win[:, :1] + (win[:, -1:] - win[:, :1]) * t
    return np.maximum(0.0, np.max(win - chord, axis=1))


#: The roll up to which :func:`gap_margins`' bound holds [rad]; a wheelset rolled further
#: (it has long left its rails) is searched point by point.
MARGIN_ROLL = 0.1


def gap_margins(zr: np.ndarray, ye: np.ndarray, be: np.ndarray, datum: float, hu: float,
                nu: int) -> tuple[np.ndarray, np.ndarray]:
    """The gap search's bound (:func:`wheel_forces`): the depth by which the gap between two
    points ``GAP_STRIDE`` apart on the rail's grid can lie below the smaller of its two
    values, as the rail's share (row ``_R_SAG`` of the rail's array, at every
    ``GAP_STRIDE``-th point ``a`` for the stretch to the next: the rail's largest height
    above the stretch's chord, exact on its grid, plus 5 um) and the wheel's (row ``_W_SAG``
    of the wheel's, per silhouette point: a function whose slope ranges over ``[s0, s1]`` on
    a stretch of width ``H`` lies at most ``H (s1 - s0) / 4`` below its chord there; the
    slope range of the silhouette's height in the rail's lateral, within ``1.5 H`` of the
    point, for the rolls -MARGIN_ROLL, 0 and MARGIN_ROLL; taken twice). A stretch whose two
    end values are both above the sum of the two has no penetration."""
    n = GAP_STRIDE
    h = n * hu
    starts = np.arange(0, nu - 1, n)
    rail = np.array([float(np.max(_sag(zr[a:min(a + n, nu - 1) + 1], n), initial=0.0))
                     for a in starts])
    rail_row = np.full(nu, np.nan)
    rail_row[starts] = rail + 5e-6
    wheel_row = np.zeros(len(be))
    ok = np.flatnonzero(np.isfinite(be))
    if len(ok) > 2:
        yy, bb = datum + ye[ok], be[ok]
        step = float(ye[1] - ye[0])
        half = max(1, int(math.ceil(1.5 * h / step)))
        for ps in (-MARGIN_ROLL, 0.0, MARGIN_ROLL):
            u = yy * math.cos(ps) - bb * math.sin(ps)
            zw = yy * math.sin(ps) + bb * math.cos(ps)
            du = np.diff(u)
            slope = np.diff(zw) / np.where(du != 0.0, du, np.nan)
            slope = np.concatenate([slope, slope[-1:]])
            slope = np.where(np.isfinite(slope), slope, 0.0)
            pad_hi = np.pad(slope, half, mode="edge")
            win = np.lib.stride_tricks.sliding_window_view(pad_hi, 2 * half + 1)
            rng = win.max(axis=1) - win.min(axis=1)
            wheel_row[ok] = np.maximum(wheel_row[ok], 2.0 * h * rng / 4.0)
    return rail_row, wheel_row


def _params(st: ClimbSetup, yaw: float) -> np.ndarray:
    if st.creep not in ("fastsim", "polach"):
        raise ValueError(f"creep must be 'fastsim' or 'polach', not {st.creep!r}")
    e_star = st.young / (2.0 * (1.0 - st.poisson ** 2))
    g_mod = st.young / (2.0 * (1.0 + st.poisson))
    return np.array([
        st.mass, st.roll_inertia, st.spin_inertia, st.speed, yaw,          # 0-4
        st.friction_tread, st.friction_flange, st.flange_angle,            # 5-7
        e_star, g_mod, st.kalker_reduction, st.damping, 1.0 if st.spin else 0.0,  # 8-12
        2.0 * st.wheel_load - st.mass * GRAVITY, GRAVITY, st.force_height,  # 13-15
        float(st.fastsim_grid) if st.creep == "fastsim" else 0.0,          # 16
    ])


# -- compiled kernel ---------------------------------------------------------------------

@jit
def flange_tip_height(datum, tip_y, tip_b, ps, z):
    """Height of a wheel's flange tip (its silhouette's lowest point at lateral ``tip_y``,
    height ``tip_b`` below the axle) for the wheelset's centre height ``z`` relative to the
    rail and the wheel's roll ``ps`` (the wheelset's roll, signed for its side); above the
    rail's crown the wheel has derailed."""
    return (datum + tip_y) * math.sin(ps) + tip_b * math.cos(ps) + z


@jit
def _lin(arr, row, x0, h, n, x):
    """Linear interpolation on a uniform grid (clamped at the ends)."""
    t = (x - x0) / h
    if t <= 0.0:
        return arr[row, 0]
    if t >= n - 1:
        return arr[row, n - 1]
    i = int(t)
    f = t - i
    return arr[row, i] * (1.0 - f) + arr[row, i + 1] * f


@jit
def _hertz_row(hz, log_rho):
    n = hz.shape[1]
    x0 = hz[0, 0]
    h = hz[0, 1] - hz[0, 0]
    t = (log_rho - x0) / h
    if t < 0.0:
        t = 0.0
    if t > n - 1.000001:
        t = n - 1.000001
    i = int(t)
    return i, t - i


@jit
def _hz(hz, row, i, f):
    return hz[row, i] * (1.0 - f) + hz[row, i + 1] * f


@jit
def creep_polach(xi, eta, spin, normal, mu, a, b, f11, f22, f23):
    """Creep forces (F_x, F_y) of one contact by Polach's method (O. Polach, A fast wheel-rail
    forces calculation computer code, Vehicle System Dynamics 33 suppl., 1999, 728-739), in
    Kalker's signs (small creepages: ``F_x = -f11 xi``, ``F_y = -f22 eta - f23 spin``).

    The translational creepage takes the spin's share ``eta + spin a`` where that is larger
    than ``eta``; the resultant is saturated by railforce's Polach saturation
    (:func:`railforce.contact.wheel.saturation`); the spin's own lateral force is Polach's
    ``(9/16) a mu N K_S K_M spin / s_C`` with ``K_S = 1 + 6.3 (1 - exp(-a/b))``, which peaks
    and falls again as the spin grows (a patch in full spinning slip carries little net
    lateral force). ``a``, ``b`` the semi-axes (rolling, lateral) [m], ``normal`` N [N].
    """
    if normal <= 0.0 or mu <= 0.0:
        return 0.0, 0.0
    ab = a * b
    syc = eta
    if abs(eta + spin * a) > abs(eta):
        syc = eta + spin * a
    s_c = math.sqrt(xi * xi + syc * syc)
    if s_c <= 0.0:
        return 0.0, 0.0
    s_t = math.sqrt(xi * xi + eta * eta)
    k = f22    # Kalker's coefficient in the creepage's direction (f22 for pure spin)
    if s_t > 0.0:
        k = math.sqrt((f11 * xi / s_t) ** 2 + (f22 * eta / s_t) ** 2)
    mag = k * s_c
    ftr = saturation(mag, normal, mu, SAT_POLACH) * mag
    ks = 1.0 + 6.3 * (1.0 - math.exp(-a / b))
    # f23 = G (ab)^1.5 C23: Polach's eps_M = 8 b sqrt(ab) G C23 |s_yC| / (3 K_S N mu)
    epm = 8.0 * b * math.sqrt(ab) * (f23 / ab ** 1.5) * abs(syc) / (3.0 * ks * normal * mu)
    de = (epm * epm - 1.0) / (epm * epm + 1.0)
    km = epm * (-de ** 3 / 3.0 + de * de / 2.0 - 1.0 / 6.0) + (1.0 - de * de) ** 1.5 / 3.0
    fx = -ftr * xi / s_c
    fy = -(ftr * eta + 9.0 / 16.0 * a * mu * ks * km * normal * spin) / s_c
    return fx, fy


@jit
def side_contact(P_wheel, P_w0, hw, P_nw, P_rail, P_u0, hu, P_nu, P_datum, P_radius, hz,
                 prm, side, q, qd, gbuf, rec):
    """Contact forces of one wheel: returns (F_y, F_z, M_x, M_spin, elastic energy) on the
    wheelset (track frame, about its centre; M_spin about the axle) and fills ``rec``
    (MAX_POINTS x N_REC) with its contact regions (the deepest MAX_POINTS).
    The wheelset of ``railforce climb``: fixed yaw ``prm[4]``, no yaw rate, rails at rest
    (:func:`wheel_forces` is the physics)."""
    fy, fz, mx, my, mz, en = wheel_forces(P_wheel, P_w0, hw, P_nw, P_rail, P_u0, hu, P_nu,
                                          P_datum, P_radius, hz, prm, side, prm[4], prm[4],
                                          q[0], q[1], q[2], q[3], qd[0], qd[1], qd[2], 0.0,
                                          0.0, 0.0, gbuf, rec)
    cy, sy_ = math.cos(prm[4]), math.sin(prm[4])
    cph, sph = math.cos(q[2]), math.sin(q[2])
    return fy, fz, mx, -sy_ * mx + cy * cph * my + cy * sph * mz, en


@jit
def _silhouette(Wk, w0, hw, nw, datum, r0, sy, c, s, u):
    """The wheel's silhouette point above the rail's lateral ``u`` for the wheel's lateral
    place ``sy`` (signed for its side) and roll ``cos, sin = c, s``: its silhouette lateral
    ``ye``, the grid cell ``(k, f)`` of ``ye`` (index and fraction, for every row of
    ``Wk``) and its height relative to the axle's centre (NaN outside the silhouette; as
    profile_geometry's wheel_height)."""
    ye = (u - sy - r0 * s) / c - datum
    b = _lin(Wk, _W_BE, w0, hw, nw, ye)
    ye = (u - sy + b * s) / c - datum
    t = (ye - w0) / hw
    if not (t >= 0.0 and t <= nw - 1):
        return ye, 0, 0.0, math.nan
    k = int(t)
    if k > nw - 2:
        k = nw - 2
    f = t - k
    b = Wk[_W_BE, k] * (1.0 - f) + Wk[_W_BE, k + 1] * f
    return ye, k, f, (datum + ye) * s + b * c


@jit
def _row(Wk, row, k, f):
    return Wk[row, k] * (1.0 - f) + Wk[row, k + 1] * f


@jit
def _edge_share(p_end, g_out):
    """The share of a grid step beyond a region's end point (penetration ``p_end`` > 0) up to
    where the linear gap reaches zero, its next point's gap being ``g_out`` (>= 0; inf: the
    silhouette ends there, no share)."""
    if not g_out < math.inf:
        return 0.0
    return p_end / (p_end + g_out)


@jit
def _silhouette_edge(Wk, Rk, w0, hw, nw, datum, sy, cph, sps, z, u0, hu, nu, ke, m, p_m):
    """A region's end at the silhouette's end ``ke`` (0: the flange tip, ``nw - 1``: the
    field-side edge), its last grid point ``m`` inside it penetrating by ``p_m``: the share
    of a grid step (as :func:`_edge_share`'s) of the penetration's linear interpolant from
    ``m`` to the edge, the edge's own penetration (0 if it does not penetrate; then the
    share ends where the interpolant reaches zero), its distance from ``m`` [m] and its
    lateral ``u`` on the rail's grid."""
    ye = w0 + ke * hw
    b = Wk[_W_BE, ke]
    u_e = (datum + ye) * cph - b * sps + sy
    d = abs(u_e - (u0 + m * hu))
    if d > hu:
        d = hu
    zr = _lin(Rk, _R_Z, u0, hu, nu, u_e)
    p_e = zr - ((datum + ye) * sps + b * cph + z)
    if p_e <= 0.0:
        return d / hu * _edge_share(p_m, -p_e), 0.0, d, u_e
    return d / hu * (1.0 + p_e / p_m), p_e, d, u_e


@jit
def _weight(m, i, j, e_lo, e_hi):
    """The trapezoid's weight of grid point ``m`` in region ``i..j`` with the shares
    ``e_lo``, ``e_hi`` of a step beyond its ends."""
    if i == j:
        return 0.5 * (e_lo + e_hi)
    if m == i:
        return 0.5 * (1.0 + e_lo)
    if m == j:
        return 0.5 * (1.0 + e_hi)
    return 1.0


@jit
def _next_node(m, j):
    """The node of a region's quadrature after grid point ``m`` (the next multiple of
    QUAD_STRIDE, or the region's end ``j``)."""
    n = (m // QUAD_STRIDE + 1) * QUAD_STRIDE
    return j if n > j else n


@jit
def _strip(Wk, Rk, w0, hw, nw, datum, r0, sy, cph, sph, sps, sgn, hz, u0, hu, m, sl, yd, zd,
           wx, wy, wz, ryd, rzd, chi):
    """The line load of :func:`wheel_forces` at the rail's grid point ``m`` per unit of
    vertical penetration and grid step weight: ``(f_y, f_z, m_x, m_y, m_z, |f|, |f| u,
    |f| A, |f| B, e)``, the normal force's components (track axes) and moments about the
    wheelset's centre, its magnitude and its products with the lateral ``u`` and Hertz's
    curvatures ``A, B`` (for the region's load centre and ellipse), ``e`` the elastic energy
    per p^2.

    The strip's stiffness: Hertz's N = K d_n^1.5 along the normal d_n = d cos(delta),
    K = (d1 A^(1/3))^-1.5 (``d1`` from the Hertz table at rho = B / A), is what a line load
    q = 2 c p over the gap's curvature 2 B / cos^3(delta) gives, c = (3/8) cos(delta) K
    sqrt(2 B / A) / sqrt(2) in the vertical; times ``1 + chi`` (rate of approach), Hunt and
    Crossley's damping, and not below zero."""
    u = u0 + m * hu
    ye, kk, ff, zw = _silhouette(Wk, w0, hw, nw, datum, r0, sy, cph, sps, u)
    slope_e = _row(Wk, _W_SLOPE, kk, ff)
    kw = _row(Wk, _W_KW, kk, ff)
    rr = _row(Wk, _W_R, kk, ff)
    kr = Rk[_R_K, m]
    # the contact angle delta = delta_w + sgn phi, delta_w = atan(slope_e)
    cdw = 1.0 / math.sqrt(1.0 + slope_e * slope_e)
    sdw = slope_e * cdw
    cd = cdw * cph - sdw * sps
    sd = sdw * cph + cdw * sps
    A = cdw / (2.0 * rr)
    B = 0.5 * (kw + kr)
    if B < 1e-3 * A:
        B = 1e-3 * A
    rho = B / A
    hi, hf = _hertz_row(hz, math.log(rho))
    d1 = _hz(hz, 3, hi, hf)
    c = 0.375 * cd * math.sqrt(rho) / (d1 * math.sqrt(d1))
    # the wheel's point above u, relative to the centre, and its velocity
    be = _row(Wk, _W_BE, kk, ff)
    yw = _row(Wk, _W_YW, kk, ff)
    slope_p = _row(Wk, _W_SLOPE_P, kk, ff)
    xc = sgn * sl * (rr * slope_p - (datum + yw))
    py0 = sgn * (datum + ye)
    py = py0 * cph - be * sph
    pz = py0 * sph + be * cph
    vy = yd + (wz * xc - wx * pz)
    vz = zd + (wx * py - wy * xc)
    ny, nz = -sgn * sd, cd
    rate = -((vy - ryd) * ny + (vz - rzd) * nz)
    f = 2.0 * c * hu / cd * (1.0 + chi * rate)
    if f < 0.0:
        f = 0.0
    fy = f * ny
    fz = f * nz
    return (fy, fz, py * fz - pz * fy, -xc * fz, xc * fy, f, f * u, f * A, f * B, c * hu)


@jit
def wheel_forces(P_wheel, P_w0, hw, P_nw, P_rail, P_u0, hu, P_nu, P_datum, P_radius, hz,
                 prm, side, yaw, lead_yaw, y, z, phi, om, yd, zd, phid, psid, ryd, rzd, gbuf,
                 rec):
    """Contact forces of one wheel on its rail, the one implementation of the elastic profile
    contact (``railforce climb`` and the vehicle's ``contact.model: climb``).

    ``y, z, phi``: the wheelset's lateral position, centre height and roll relative to this
    wheel's rail (the rail's own lateral and vertical displacement taken off), ``yd, zd,
    phid`` their rates in space; ``om`` the spin, ``yaw`` the wheelset's yaw in space [rad]
    and ``psid`` its yaw rate [rad/s]: the creepages are the wheel's material velocity at the
    contact (the rail is at rest: an irregularity is a stationary shape of the rail, its
    material does not move with ``v eta'``). ``lead_yaw``: the wheelset's yaw relative to
    the rail's direction under it (``yaw - eta'``), which places the contact points ahead of
    or behind the axle; ``ryd, rzd``: the rail's apparent lateral and vertical velocity under
    the moving wheelset (``v eta'``), which the normal damping's rate of approach takes off.
    Returns ``(F_y, F_z, M_x, M_y, M_z, elastic energy)``
    on the wheelset: forces in track axes, moments about its centre; fills ``rec``
    (MAX_POINTS x N_REC) with its contact regions (the deepest MAX_POINTS).

    A region is a run of penetrating grid points; its line load is integrated over the linear
    interpolant of the penetration between the grid points, to where it reaches zero beyond
    the end points (:func:`_edge_share`), so that a grid point entering or leaving the region
    changes the force continuously (docs/climb.md section 2). The gap is searched on every
    ``GAP_STRIDE``-th grid point first; a stretch between two of them is searched point by
    point only where the gap could be below zero there (:func:`gap_margins`)."""
    sgn = 1.0 if side == 0 else -1.0
    w0 = P_w0[side]
    nw = P_nw[side]
    u0 = P_u0[side]
    nu = P_nu[side]
    datum = P_datum[side]
    r0 = P_radius[side]
    Wk = P_wheel[side]
    Rk = P_rail[side]
    for k in range(rec.shape[0]):
        for j in range(rec.shape[1]):
            rec[k, j] = 0.0
    cph, sph = math.cos(phi), math.sin(phi)
    sps = sgn * sph        # sin of the wheel's roll, signed for its side (cos: cph)
    sy = sgn * y
    # the gap on the rail's grid: every GAP_STRIDE-th point, then point by point between two
    # of them where it may be below zero (the bound: gap_margins' rows _R_SAG and _W_SAG)
    exact = abs(phi) > MARGIN_ROLL
    last = -1
    w_last = 0.0
    i = 0
    while True:
        u = u0 + i * hu
        ye, kk, ff, zw = _silhouette(Wk, w0, hw, nw, datum, r0, sy, cph, sps, u)
        g = math.inf if math.isnan(zw) else zw + z - Rk[_R_Z, i]
        w_i = 0.0 if math.isnan(zw) else Wk[_W_SAG, kk]
        gbuf[i] = g
        if last >= 0:
            ga = gbuf[last]
            a_in = ga < math.inf
            b_in = g < math.inf
            low = ga if ga < g else g
            bound = Rk[_R_SAG, last] + (w_last if w_last > w_i else w_i)
            if a_in and b_in and low >= bound and not exact:
                for m in range(last + 1, i):   # no penetration between them
                    gbuf[m] = low
            elif not (a_in or b_in):           # both outside the silhouette: all between
                for m in range(last + 1, i):
                    gbuf[m] = math.inf
            else:
                for m in range(last + 1, i):
                    um = u0 + m * hu
                    ye, kk, ff, zw = _silhouette(Wk, w0, hw, nw, datum, r0, sy, cph, sps, um)
                    gbuf[m] = math.inf if math.isnan(zw) else zw + z - Rk[_R_Z, m]
        if i == nu - 1:
            break
        last = i
        w_last = w_i
        i += GAP_STRIDE
        if i > nu - 1:
            i = nu - 1
    v = prm[3]
    cy, sy_ = math.cos(yaw), math.sin(yaw)
    sl = math.sin(lead_yaw)
    # angular velocity: roll rate about x, spin about the axle e_a = Rx(phi) Rz(yaw) e_y
    eax, eay, eaz = -sy_, cy * cph, cy * sph
    wx = phid + om * eax
    wy = om * eay
    wz = om * eaz + psid
    fy_t = 0.0
    fz_t = 0.0
    mx_t = 0.0
    my_t = 0.0
    mz_t = 0.0
    energy = 0.0
    # regions: runs of grid points where the wheel penetrates the rail
    nreg = 0
    i = 0
    while i < nu:
        if not gbuf[i] < 0.0:
            i += 1
            continue
        j = i
        while j + 1 < nu and gbuf[j + 1] < 0.0:
            j += 1
        # the region i..j: a line load on the rail's grid, q = 2 c p (vertical), with c from
        # Hertz's stiffness of the local curvatures (a parabolic gap gives Hertz's N(d)),
        # integrated over the linear interpolant of p to its zeros beyond i and j; the load
        # per unit of p (the strip's stiffness, direction, lever arms, damping) at every
        # QUAD_STRIDE-th grid point and at i and j (:func:`_strip`), linear between them
        e_lo = _edge_share(-gbuf[i], gbuf[i - 1]) if i > 0 else 0.0
        e_hi = _edge_share(-gbuf[j], gbuf[j + 1]) if j + 1 < nu else 0.0
        # a region ending where the wheel's silhouette ends (its field-side edge, or its
        # flange tip) inside the rail: integrated to the edge, which is a corner of the wheel
        # (:func:`_silhouette_edge`)
        pe_lo = 0.0
        pe_hi = 0.0
        d_lo = d_hi = u_lo = u_hi = 0.0
        if i > 0 and not gbuf[i - 1] < math.inf:
            e_lo, pe_lo, d_lo, u_lo = _silhouette_edge(Wk, Rk, w0, hw, nw, datum, sy, cph, sps,
                                                       z, u0, hu, nu, 0, i, -gbuf[i])
        if j + 1 < nu and not gbuf[j + 1] < math.inf:
            e_hi, pe_hi, d_hi, u_hi = _silhouette_edge(Wk, Rk, w0, hw, nw, datum, sy, cph, sps,
                                                       z, u0, hu, nu, nw - 1, j, -gbuf[j])
        sw = 0.0
        s_fy = 0.0
        s_fz = 0.0
        s_mx = 0.0
        s_my = 0.0
        s_mz = 0.0
        s_u = 0.0
        s_a = 0.0
        s_b = 0.0
        pmax = 0.0
        # nodes: i, the multiples of QUAD_STRIDE inside, j; on each piece between two nodes
        # the load per unit of p is linear between its two ends, one fixed rule (a quadratic
        # overshot across a flange root; switching to every point's strip where two nodes
        # differ, or blending it in, made the error control reject 3-4 steps in 5 on a worn
        # tread, against 1 in 3 so)
        sa = i
        qa = _strip(Wk, Rk, w0, hw, nw, datum, r0, sy, cph, sph, sps, sgn, hz, u0, hu, sa,
                    sl, yd, zd, wx, wy, wz, ryd, rzd, prm[11])
        q_i = qa
        while True:
            sb = _next_node(sa, j)
            qb = qa
            if sb > sa:
                qb = _strip(Wk, Rk, w0, hw, nw, datum, r0, sy, cph, sph, sps, sgn, hz, u0, hu,
                            sb, sl, yd, zd, wx, wy, wz, ryd, rzd, prm[11])
            end = sb + 1 if sb == j else sb
            pa = pb = 0.0
            ea = eb = 0.0
            for m in range(sa, end):
                p = -gbuf[m]
                w = _weight(m, i, j, e_lo, e_hi)
                lb = (m - sa) / (sb - sa) if sb > sa else 0.0
                wp = w * p
                pa += wp * (1.0 - lb)
                pb += wp * lb
                ea += wp * p * (1.0 - lb)
                eb += wp * p * lb
                if p > pmax:
                    pmax = p
            s_fy += qa[0] * pa + qb[0] * pb
            s_fz += qa[1] * pa + qb[1] * pb
            s_mx += qa[2] * pa + qb[2] * pb
            s_my += qa[3] * pa + qb[3] * pb
            s_mz += qa[4] * pa + qb[4] * pb
            sw += qa[5] * pa + qb[5] * pb
            s_u += qa[6] * pa + qb[6] * pb
            s_a += qa[7] * pa + qb[7] * pb
            s_b += qa[8] * pa + qb[8] * pb
            energy += qa[9] * ea + qb[9] * eb
            if sb >= j:
                break
            sa = sb
            qa = qb
        # the edge's force: the elastic energy sum c p^2 du ends at the edge, which moves with
        # the wheel along u: -d/du_edge of it, c p_edge^2, along u (away from the rail's
        # material), at the edge's point
        for end in range(2):
            pe = pe_lo if end == 0 else pe_hi
            if pe > 0.0:
                ke = 0 if end == 0 else nw - 1
                ce = (q_i[9] if end == 0 else qb[9]) / hu
                fe = (ce * pe * pe) * (1.0 if end == 0 else -1.0) * sgn
                # the energy of the step to the edge as the trapezoid of p^2 (the weights
                # took p_m's times the trapezoid of p): continuous as the edge crosses a
                # grid point
                pm = -gbuf[i] if end == 0 else -gbuf[j]
                energy += ce * (d_lo if end == 0 else d_hi) * pe * (pe - pm) * 0.5
                py0 = sgn * (datum + w0 + ke * hw)
                pz = py0 * sph + Wk[_W_BE, ke] * cph
                xc = sgn * sl * (Wk[_W_R, ke] * Wk[_W_SLOPE_P, ke] - (datum + Wk[_W_YW, ke]))
                s_fy += fe
                s_mx += -pz * fe
                s_mz += xc * fe
                sw += abs(fe)
                s_u += abs(fe) * (u_lo if end == 0 else u_hi)
        n_tot = sw
        Fy = s_fy
        Fz = s_fz
        Mx = s_mx
        My = s_my
        Mz = s_mz
        fx = 0.0
        fyc = 0.0
        xi = 0.0
        eta = 0.0
        spin = 0.0
        aa = 0.0
        bb = 0.0
        uc = u0 + i * hu
        rrc = r0
        delta = 0.0
        yw = 0.0
        if n_tot > 0.0:
            # creep at the region's load centre, Kalker + Polach on its Hertz ellipse; the
            # region's contact angle: its resultant normal force's
            uc = s_u / n_tot
            delta = math.atan2(-sgn * s_fy, s_fz)
            A = s_a / n_tot
            B = s_b / n_tot
            ye, kk, ff, zw = _silhouette(Wk, w0, hw, nw, datum, r0, sy, cph, sps, uc)
            be = _row(Wk, _W_BE, kk, ff)
            yw = _row(Wk, _W_YW, kk, ff)
            rr = _row(Wk, _W_R, kk, ff)
            rrc = rr
            slope_p = _row(Wk, _W_SLOPE_P, kk, ff)
            xc = sgn * sl * (rr * slope_p - (datum + yw))
            py0 = sgn * (datum + ye)
            px = xc
            py = py0 * cph - be * sph
            pz = py0 * sph + be * cph
            vx = v + (wy * pz - wz * py)
            vy = yd + (wz * px - wx * pz)
            vz = zd + (wx * py - wy * px)
            cd, sd = math.cos(delta), math.sin(delta)
            ny, nz = -sgn * sd, cd
            tyy, tyz = cd, sgn * sd
            mu = prm[6] if delta > prm[7] else prm[5]
            if mu > 0.0 and v > 0.0:
                xi = vx / v
                eta = (vy * tyy + vz * tyz) / v
                spin = (wy * ny + wz * nz) / v * prm[12]
                hi, hf = _hertz_row(hz, math.log(B / A))
                sc = (n_tot / A) ** (1.0 / 3.0)
                aa = _hz(hz, 1, hi, hf) * sc
                bb = _hz(hz, 2, hi, hf) * sc
                ab = aa * bb
                gmod = prm[9] * prm[10]
                f11 = gmod * ab * _hz(hz, 4, hi, hf)
                f22 = gmod * ab * _hz(hz, 5, hi, hf)
                f23 = gmod * ab ** 1.5 * _hz(hz, 6, hi, hf)
                if prm[16] > 0.0:
                    fx, fyc = creep_fastsim(xi, eta, spin, n_tot, mu, aa, bb, f11, f22, f23,
                                            int(prm[16]))
                else:
                    fx, fyc = creep_polach(xi, eta, spin, n_tot, mu, aa, bb, f11, f22, f23)
                cfy = fyc * tyy
                cfz = fyc * tyz
                Fy += cfy
                Fz += cfz
                Mx += py * cfz - pz * cfy
                My += pz * fx - px * cfz
                Mz += px * cfy - py * fx
        fy_t += Fy
        fz_t += Fz
        mx_t += Mx
        my_t += My
        mz_t += Mz
        # record the region (the deepest MAX_POINTS are kept)
        slot = -1
        if nreg < MAX_POINTS:
            slot = nreg
            nreg += 1
        else:
            kmin = 0
            for k in range(1, MAX_POINTS):
                if rec[k, 7] < rec[kmin, 7]:
                    kmin = k
            if pmax > rec[kmin, 7]:
                slot = kmin
        if slot >= 0:
            r = rec[slot]
            r[0] = 1.0
            r[1] = delta
            r[2] = n_tot
            r[3] = Fy
            r[4] = Fz
            r[5] = uc
            r[6] = yw
            r[7] = pmax
            r[8] = fx
            r[9] = xi
            r[10] = eta
            r[11] = spin
            r[12] = aa
            r[13] = bb
            r[14] = fyc
            r[15] = rrc
        i = j + 1
    return fy_t, fz_t, mx_t, my_t, mz_t, energy


@jit
def rhs(P_wheel, P_w0, hw, P_nw, P_rail, P_u0, hu, P_nu, P_datum, P_radius, hz, prm,
        x, y_ext, gbuf, rec, out):
    """d/dt of the state ``x = (y, z, phi, Omega, y', z', phi')`` under the lateral force
    ``y_ext`` on the axle's centre [N, left positive]; returns the elastic energy."""
    q = x[0:4]
    qd = x[4:7]
    fy = y_ext
    fz = -prm[13] - prm[0] * prm[14]
    mx = -(prm[15] - x[1]) * y_ext      # the force acts at height prm[15]
    ms = 0.0
    en = 0.0
    for side in range(2):
        a, b, c, d, e = side_contact(P_wheel, P_w0, hw, P_nw, P_rail, P_u0, hu, P_nu,
                                     P_datum, P_radius, hz, prm, side, q, qd, gbuf, rec[side])
        fy += a
        fz += b
        mx += c
        ms += d
        en += e
    out[0] = x[4]
    out[1] = x[5]
    out[2] = x[6]
    out[3] = ms / prm[2]
    out[4] = fy / prm[0]
    out[5] = fz / prm[0]
    out[6] = mx / prm[1]
    return en


@jit
def integrate(P_wheel, P_w0, hw, P_nw, P_rail, P_u0, hu, P_nu, P_datum, P_radius, hz, prm,
              x0, dt, n_steps, every, t_hold, rate, force0, y_max, tip, crown, out_x, out_f,
              out_rec, out_e, status):
    """RK4 with a fixed step from ``x0``; the lateral force on the wheelset is ``-force0``,
    and ``-force0 - rate (t - t_hold)`` after ``t_hold`` (toward the right rail). Every
    ``every`` steps the
    state, the force, the points and the energy are stored; returns the number of rows.
    Stops when the right wheel's flange tip rises above its rail's crown (``status[0]`` 1,
    ``status[1]`` the time), when the state is lost (not finite, or the wheelset 50 mm off
    the centre: 2), or when the force reaches ``y_max`` or the time ends (0)."""
    nx = 7
    gbuf = np.empty(max(P_nu[0], P_nu[1]))
    rec = np.zeros((2, MAX_POINTS, N_REC))
    k1 = np.empty(nx)
    k2 = np.empty(nx)
    k3 = np.empty(nx)
    k4 = np.empty(nx)
    xt = np.empty(nx)
    x = x0.copy()
    row = 0
    t = 0.0
    for step in range(n_steps + 1):
        f = -force0 - (rate * (t - t_hold) if t > t_hold else 0.0)
        if step % every == 0 or step == n_steps:
            if row >= out_x.shape[0]:
                return row
            en = rhs(P_wheel, P_w0, hw, P_nw, P_rail, P_u0, hu, P_nu, P_datum, P_radius, hz,
                     prm, x, f, gbuf, rec, k1)
            out_x[row, 0] = t
            out_x[row, 1:] = x
            out_f[row] = f
            out_rec[row] = rec
            out_e[row] = en
            row += 1
            if -f > y_max:
                status[0] = 0
                return row
        # the right wheel's flange tip above its rail's crown: derailed
        tipz = flange_tip_height(P_datum[1], tip[0], tip[1], -x[2], x[1])
        if tipz > crown:
            status[0] = 1
            status[1] = t
            if step % every != 0 and row < out_x.shape[0]:   # store the instant
                en = rhs(P_wheel, P_w0, hw, P_nw, P_rail, P_u0, hu, P_nu, P_datum, P_radius,
                         hz, prm, x, f, gbuf, rec, k1)
                out_x[row, 0] = t
                out_x[row, 1:] = x
                out_f[row] = f
                out_rec[row] = rec
                out_e[row] = en
                row += 1
            return row
        ok = True
        for j in range(nx):
            if not math.isfinite(x[j]):
                ok = False
        if not ok or abs(x[0]) > 0.05:
            status[0] = 2
            status[1] = t
            return row
        if step == n_steps:
            break
        f1 = f
        t2 = t + 0.5 * dt
        f2 = -force0 - (rate * (t2 - t_hold) if t2 > t_hold else 0.0)
        t4 = t + dt
        f4 = -force0 - (rate * (t4 - t_hold) if t4 > t_hold else 0.0)
        rhs(P_wheel, P_w0, hw, P_nw, P_rail, P_u0, hu, P_nu, P_datum, P_radius, hz, prm, x, f1,
            gbuf, rec, k1)
        for j in range(nx):
            xt[j] = x[j] + 0.5 * dt * k1[j]
        rhs(P_wheel, P_w0, hw, P_nw, P_rail, P_u0, hu, P_nu, P_datum, P_radius, hz, prm, xt,
            f2, gbuf, rec, k2)
        for j in range(nx):
            xt[j] = x[j] + 0.5 * dt * k2[j]
        rhs(P_wheel, P_w0, hw, P_nw, P_rail, P_u0, hu, P_nu, P_datum, P_radius, hz, prm, xt,
            f2, gbuf, rec, k3)
        for j in range(nx):
            xt[j] = x[j] + dt * k3[j]
        rhs(P_wheel, P_w0, hw, P_nw, P_rail, P_u0, hu, P_nu, P_datum, P_radius, hz, prm, xt,
            f4, gbuf, rec, k4)
        for j in range(nx):
            x[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
        t += dt
    return row


def kernel_args(p: Prepared):
    """The arrays of a :class:`Prepared` in the kernel's argument order."""
    return (p.wheel, p.w0, p.hw, p.nw, p.rail, p.u0, p.hu, p.nu, p.datum, p.radius, p.hertz,
            p.params)
