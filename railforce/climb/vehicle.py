"""The vehicle's wheelsets on elastic profile contact: ``contact.model: climb`` (docs/climb.md,
"In the vehicle model").

Each wheelset's lateral position, vertical position, roll and yaw are free coordinates of the
vehicle (:func:`railforce.vehicle.assemble` with ``free_wheelsets=True``: the primary
suspension couples the vertical and roll motion through the assembled matrices). Each wheel's
contact with its rail is :func:`railforce.climb.model.wheel_forces`, the one implementation
of the elastic contact of ``railforce climb``: every penetrated region of the wheel's section
over its rail a contact point with Hertz's line load, Hunt and Crossley's damping and
FASTSIM's (or Polach's) creep forces with spin, found on the profiles at every evaluation.
The rail's lateral and vertical displacement under the wheelset (the track's irregularities)
are taken off the wheelset's position and velocity, so that the contact sees the wheel
relative to its rail.

What this module adds to that function: the arrays of every wheelset's wheel-rail pair for
the compiled right-hand side (:func:`climb_arrays`), the static state about which the vehicle's
coordinates are counted (:func:`static_position`: the centre height and roll at which the
wheels carry the vehicle's static wheel loads), and the per-wheelset call of the right-hand
side (:func:`wheelset_climb`) with the per-wheel outputs and each flange tip's height above
its rail's crown (the derailed test).

Assumptions (docs/climb.md lists them with their sizes):

- the spin is prescribed, ``Omega = v / r_s`` with ``r_s`` the mean rolling radius of the two
  wheels' tread contacts in the static state (no traction or braking torque, and no spin
  degree of freedom: its mode, ``f11 r^2 / (J_y v)``, is far faster than the vehicle's, and
  the table model prescribes it too);
- the wheel's section is the yaw-free one (its silhouette at yaw 0): the yaw enters the
  creepages (the rotation axis), the contact point's lead ``x_c`` at first order and the yaw
  rate; the silhouette's own change with the yaw is of second order (0.1 mm at 10 mrad on a
  70 deg flank) and is left out;
- the rails are rigid in the contact (the table model's lateral rail stiffness and damping
  are not used): the flange's contact stiffness is Hertz's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from railforce._jit import jit
from railforce.climb.model import (
    MAX_POINTS,
    N_RAIL_ROWS,
    N_REC,
    N_WHEEL_ROWS,
    ClimbSetup,
    flange_tip_height,
    prepare,
    wheel_forces,
)
from railforce.contact.tables import contact_model
from railforce.contact.wheel import (
    W_CONTACT_ANGLE,
    W_CREEP_COEFFICIENT,
    W_CREEP_LATERAL,
    W_CREEP_LONGITUDINAL,
    W_DIRECTING,
    W_FLANGE_CONTACT,
    W_FLANGE_HORIZONTAL,
    W_LATERAL,
    W_LIFT,
    W_OUTWARD,
    W_RADIUS_INCREMENT,
    W_RAIL_SHIFT,
    W_TREAD_LOAD,
    W_WHEEL_LOAD,
    WHEEL_FIELDS,
)

__all__ = ["ClimbArrays", "climb_arrays", "climb_summary", "rail_head", "static_position",
           "wheelset_climb",
           "N_META", "N_PRM", "RAIL_HEAD_MASS"]

#: rows of ClimbArrays.meta (each per side): the silhouette's first lateral, the rail grid's
#: first u, the tread datum's u, the nominal radius, the two grid steps, the flange tip's
#: silhouette lateral and height, the rail's crown height; the rail's gauge point (its u
#: where the head's gauge side is GAUGE_DEPTH below the crown), the silhouette's field-side
#: edge (lateral and height)
(_M_W0, _M_U0, _M_DATUM, _M_R, _M_HW, _M_HU, _M_TIPY, _M_TIPB, _M_CROWN, _M_UG, _M_EDGEY,
 _M_EDGEB) = range(12)
N_META = 12
#: the depth below the rail's crown at which the gauge is measured [m] (EN 13848-1: 14 mm)
GAUGE_DEPTH = 0.014
#: the length of a case's parameter row (railforce.climb.model._params)
N_PRM = 17
#: a contact region counts as the flange's above this contact angle [rad] (as railforce climb)
FLANGE_ANGLE = ClimbSetup().flange_angle


@dataclass
class ClimbArrays:
    """The climb contact of a batch: per wheel-rail pair ``k`` (one per distinct wheelset
    setup) ``wheel`` (k, 2, 6, nw), ``rail`` (k, 2, 3, nu), ``meta`` (k, N_META, 2), ``sizes``
    (k, 2, 2) (the silhouette's and the rail grid's point counts, per side), ``hertz`` (k, 7,
    nh); per case ``params`` (n, N_PRM) (railforce.climb.model's parameter row); per case and
    wheelset ``pair`` (n, nws) the pair's index, the static state ``z0``, ``phi0`` [m, rad],
    the static rolling radius ``r_static`` [m] and the static contact forces ``fz0``, ``mx0``
    (the vehicle's static wheel loads: their sum, and their roll moment ``l0 (Q_L - Q_R)``)."""

    wheel: np.ndarray
    rail: np.ndarray
    meta: np.ndarray
    sizes: np.ndarray
    hertz: np.ndarray
    params: np.ndarray
    pair: np.ndarray
    z0: np.ndarray
    phi0: np.ndarray
    r_static: np.ndarray
    fz0: np.ndarray
    mx0: np.ndarray
    #: (n, nws, 2): each wheel's lateral contact force F_y in the static state (the tread's
    #: normal force and spin creep force; its rail head's static place carries it)
    fy0: np.ndarray


@jit
def wheelset_climb(W, R, meta, sizes, hz, prm, y, z, phi, psi, yd, zd, phid, psid, om, eta,
                   vel, rsh, rshd, gbuf, rec, z0, phi0, out, row, full, margin, fy_side):
    """The contact forces of one wheelset on elastic profile contact: ``(F_y, F_z, M_x,
    M_z)`` on it (track axes, about its centre). ``y, z, phi, psi`` and rates: the wheelset's
    absolute position (its centre height ``z`` above the rails' origin level); ``om`` its
    spin; ``eta``, ``vel`` (4,) the rails' lateral (left, right) and vertical (left, right)
    displacements and velocities under it (the irregularities); ``rsh``, ``rshd`` (2,) each
    rail head's lateral displacement toward its field side (left rail +y, right rail -y) from
    its static place, and its rate; ``z0``, ``phi0`` its static state (for the lift).
    ``margin`` (2,) receives each wheel's flange tip height above its rail's crown [m]
    (positive: derailed), ``fy_side`` (2,) each wheel's lateral contact force F_y (on the
    wheel, +y; its rail head carries -F_y). With ``full`` the per-wheel outputs go to
    ``out[row]``.
    The creepages take the wheelset's velocities in space (the irregularity is the rails'
    stationary shape; the rail head's own lateral velocity ``rshd`` is left out of them: it
    would tie the head's small mass to its wheel through the creep damping f22 / v, a mode of
    ~2e4 1/s at 8 m/s that sets the integrator's step, for a creepage ``rshd / v`` that is a
    small share of the wheel's); the rails' apparent velocities ``vel`` and the heads'
    ``rshd`` enter the normal damping's rate of approach, and the irregularity's slope
    ``vel / v`` the contact points' lead (:func:`railforce.climb.model.wheel_forces`)."""
    fy_t = 0.0
    fz_t = 0.0
    mx_t = 0.0
    mz_t = 0.0
    for side in range(2):
        sgn = 1.0 if side == 0 else -1.0
        yr = y - eta[side] - sgn * rsh[side]
        zr = z - eta[2 + side]
        fy, fz, mx, my, mz, en = wheel_forces(
            W, meta[_M_W0], meta[_M_HW, 0], sizes[0], R, meta[_M_U0], meta[_M_HU, 0],
            sizes[1], meta[_M_DATUM], meta[_M_R], hz, prm, side, psi, psi - vel[side] / prm[3],
            yr, zr, phi, om, yd, zd, phid, psid, vel[side] + sgn * rshd[side], vel[2 + side],
            gbuf, rec[side])
        fy_side[side] = fy
        fy_t += fy
        fz_t += fz
        mx_t += mx
        mz_t += mz
        ps = sgn * phi
        datum = meta[_M_DATUM, side]
        # derailed: the flange tip above the rail's crown (flange climb), or the wheel's
        # field-side edge inside its rail's gauge point (wheel drop: no rail under the wheel)
        u_edge = ((meta[_M_EDGEY, side] + datum) * math.cos(ps) + sgn * yr
                  - meta[_M_EDGEB, side] * math.sin(ps))
        margin[side] = max(flange_tip_height(datum, meta[_M_TIPY, side], meta[_M_TIPB, side],
                                             ps, zr) - meta[_M_CROWN, side],
                           meta[_M_UG, side] - u_edge)
        if full:
            r0 = meta[_M_R, side]
            ps0 = sgn * phi0
            lift = ((zr + datum * math.sin(ps) - r0 * math.cos(ps))
                    - (z0 + datum * math.sin(ps0) - r0 * math.cos(ps0)))
            creep_lat = 0.0
            creep_lon = 0.0
            fl_n = 0.0
            fl_h = 0.0
            tread_fz = 0.0
            tread_n = 0.0
            rr_t = r0
            angle = -math.inf
            flag = 0.0
            for k in range(rec.shape[1]):
                r = rec[side, k]
                if r[0] == 0.0:
                    continue
                if r[1] > prm[7]:
                    fl_n += r[2]
                    fl_h += r[2] * math.sin(r[1])
                    flag = 1.0
                else:  # the tread's: its creep forces and its load
                    creep_lat += r[14] * math.cos(r[1])
                    creep_lon += r[8]
                    tread_fz += r[4]
                    if r[2] > tread_n:
                        tread_n = r[2]
                        rr_t = r[15]
                if r[2] > 0.0 and r[1] > angle:
                    angle = r[1]
            o = out[row]
            o[W_CREEP_LATERAL, side] = creep_lat
            o[W_CREEP_LONGITUDINAL, side] = creep_lon
            o[W_CREEP_COEFFICIENT, side] = math.nan
            o[W_FLANGE_HORIZONTAL, side] = fl_h
            o[W_DIRECTING, side] = fl_n
            o[W_FLANGE_CONTACT, side] = flag
            o[W_WHEEL_LOAD, side] = fz
            o[W_TREAD_LOAD, side] = tread_fz
            o[W_LATERAL, side] = fy
            o[W_OUTWARD, side] = sgn * yr
            o[W_RADIUS_INCREMENT, side] = rr_t - r0 if tread_n > 0.0 else 0.0
            o[W_LIFT, side] = lift
            o[W_CONTACT_ANGLE, side] = angle if angle > -math.inf else math.nan
            o[W_RAIL_SHIFT, side] = rsh[side]
    return fy_t, fz_t, mx_t, mz_t


def _buffers(p):
    return (np.empty(int(p.sizes[:, 1].max())), np.zeros((2, MAX_POINTS, N_REC)),
            np.zeros((1, len(WHEEL_FIELDS), 2)), np.zeros(2), np.zeros(2))


def _eval(arr: ClimbArrays, k, prm, z, phi, om, full=False, y=0.0, psi=0.0):
    gbuf, rec, out, margin, fy_side = _buffers(arr)
    f = wheelset_climb(arr.wheel[k], arr.rail[k], arr.meta[k], arr.sizes[k], arr.hertz[k],
                       prm, y, z, phi, psi, 0.0, 0.0, 0.0, 0.0, om, np.zeros(4),
                       np.zeros(4), np.zeros(2), np.zeros(2), gbuf, rec, z, phi, out, 0,
                       full, margin, fy_side)
    return np.array(f), out[0], rec


#: the rail head's lateral mass under one wheel when track.rail_lateral_mass is not given
#: [kg]: a rail on an elastic foundation (Winkler) under a point load deflects as
#: ``exp(-beta |x|) (cos beta x + sin beta |x|)``, ``beta = (k_r / (8 EI))^(1/3)`` for the
#: point stiffness ``k_r``; its kinetic energy is that of a mass ``1.5 m' / beta`` at the load
#: (m' the rail's mass per metre). For UIC 60 (60.2 kg/m, I_z 512 cm^4) at 30 MN/m that is
#: 60 kg, for R65 (64.7 kg/m, I_z ~560 cm^4) 66 kg (M. Hetenyi, Beams on elastic foundation,
#: 1946, for the deflection line; docs/climb.md section 7.2)
RAIL_HEAD_MASS = 60.0


def rail_head(track) -> tuple[float, float, float]:
    """Mass [kg], stiffness [N/m] and damping [N s/m] of each rail head under a wheel on
    ``contact.model: climb`` (the track's rail_lateral_stiffness and rail_lateral_damping,
    its rail_lateral_mass or :data:`RAIL_HEAD_MASS`)."""
    mass = getattr(track, "rail_lateral_mass", None)
    return (RAIL_HEAD_MASS if mass is None else float(mass),
            float(track.rail_lateral_stiffness), float(track.rail_lateral_damping))


def static_position(arr: ClimbArrays, k: int, prm, fz0: float, mx0: float, z_start: float,
                    y: float = 0.0, om: float | None = None):
    """Centre height and roll of pair ``k``'s wheelset, centred and square to the track, at
    which its contact carries the vertical force ``fz0`` and the roll moment ``mx0`` (Newton
    on the two, numerical Jacobian); and the mean rolling radius of its two tread contacts
    there (``y``: shifted laterally by it; ``om``: at that spin, else v / r_s). Raises
    ValueError when it does not converge."""
    z, phi = float(z_start), 0.0
    if om is not None:
        z, phi = _newton(arr, k, prm, fz0, mx0, z, phi, om, y)
        return z, phi, prm[3] / om
    om = prm[3] / float(np.mean(arr.meta[k, _M_R]))
    for _ in range(2):  # the spin v / r_s at the static contact's rolling radius r_s
        z, phi = _newton(arr, k, prm, fz0, mx0, z, phi, om)
        _, out, _ = _eval(arr, k, prm, z, phi, om, full=True)
        r_s = float(np.mean(arr.meta[k, _M_R] + out[W_RADIUS_INCREMENT]))
        om = prm[3] / r_s
    z, phi = _newton(arr, k, prm, fz0, mx0, z, phi, om)
    return z, phi, r_s


def _newton(arr, k, prm, fz0, mx0, z, phi, om, y=0.0):
    """Newton on the vertical force and the roll moment; the contact's forces are summed on
    the rail's grid (50 um), so they carry a noise of ~1e-5 of the load that no step
    removes: the best iterate is kept, and it must be within 1e-4 of the load."""
    best = (math.inf, z, phi)
    for _ in range(40):
        f, _, _ = _eval(arr, k, prm, z, phi, om, y=y)
        res = np.array([f[1] - fz0, f[2] - mx0])
        err = float(np.max(np.abs(res)))
        if err < best[0]:
            best = (err, z, phi)
        if err < 1e-7 * fz0:
            break
        jac = np.empty((2, 2))
        for j, (dz, dp) in enumerate(((1e-8, 0.0), (0.0, 1e-8))):
            g, _, _ = _eval(arr, k, prm, z + dz, phi + dp, om, y=y)
            jac[:, j] = (np.array([g[1] - fz0, g[2] - mx0]) - res) / 1e-8
        step = np.linalg.solve(jac, -res)
        z += float(np.clip(step[0], -5e-5, 5e-5))
        phi += float(np.clip(step[1], -5e-5, 5e-5))
    if not best[0] < 1e-4 * fz0:
        raise ValueError("the static state of the climb contact did not converge")
    return best[1], best[2]


def _pair_arrays(prepared):
    """One wheel-rail pair of a :class:`railforce.climb.model.Prepared` as the rows of
    :class:`ClimbArrays`."""
    meta = np.zeros((N_META, 2))
    meta[_M_W0] = prepared.w0
    meta[_M_U0] = prepared.u0
    meta[_M_DATUM] = prepared.datum
    meta[_M_R] = prepared.radius
    meta[_M_HW] = prepared.hw
    meta[_M_HU] = prepared.hu
    meta[_M_TIPY] = prepared.tip[:, 0]
    meta[_M_TIPB] = prepared.tip[:, 1]
    meta[_M_CROWN] = prepared.crown
    for k in range(2):
        z = prepared.rail[k, 0, :prepared.nu[k]]
        high = np.flatnonzero(z >= prepared.crown[k] - GAUGE_DEPTH)
        meta[_M_UG, k] = prepared.u0[k] + high[0] * prepared.hu
        last = prepared.nw[k] - 1
        meta[_M_EDGEY, k] = prepared.w0[k] + last * prepared.hw
        meta[_M_EDGEB, k] = prepared.wheel[k, 0, last]
    sizes = np.array([prepared.nw, prepared.nu], np.int64)
    return prepared.wheel, prepared.rail, meta, sizes, prepared.hertz


def _setup_of(case) -> ClimbSetup:
    c = case.contact
    return ClimbSetup(
        speed=float(case.speed), aoa=0.0, friction_tread=float(c.friction_tread),
        friction_flange=float(c.friction_flange), young=float(c.hertz.young_modulus),
        poisson=float(c.hertz.poisson_ratio), kalker_reduction=float(c.kalker_reduction),
        creep="fastsim" if getattr(c, "flange_creep", "fastsim") == "fastsim" else "polach")


def climb_arrays(cases, vehicles) -> ClimbArrays | None:
    """The :class:`ClimbArrays` of a batch's cases (their assembled vehicles beside them), or
    None when no case uses ``contact.model: climb``. Every case of a batch must then use it
    (one vehicle topology: the free wheelsets)."""
    from railforce.climb.model import _params
    from railforce.contact.profile_geometry import contact_table
    from railforce.contact.profiles import resolve_profiles

    climb = [contact_model(c) == "climb" for c in cases]
    if not any(climb):
        return None
    if not all(climb):
        raise ValueError("contact.model: climb cannot share a batch with other contact models")
    n = len(cases)
    nws = vehicles[0].n_wheelsets
    pairs: dict[str, int] = {}
    rows = []
    params = np.zeros((n, N_PRM))
    pair = np.zeros((n, nws), np.int64)
    z0, phi0, r_s = (np.zeros((n, nws)) for _ in range(3))
    fz0, mx0 = np.zeros((n, nws)), np.zeros((n, nws))
    fy0 = np.zeros((n, nws, 2))
    for i, (case, veh) in enumerate(zip(cases, vehicles, strict=True)):
        st = _setup_of(case)
        params[i] = _params(st, 0.0)
        ps = resolve_profiles(case)
        extra = np.asarray([st.young, st.poisson], float).tobytes()
        for a, ws in enumerate(veh.wheelsets):
            setup = ps.setup(ws)
            key = setup.key(extra)
            if key not in pairs:
                pairs[key] = len(rows)
                rows.append(_pair_arrays(prepare(st, setup)))
            pair[i, a] = pairs[key]
            q = np.asarray(veh.static_wheel_load[a], float)
            fz0[i, a] = q.sum()
            mx0[i, a] = float(veh.contact_half_distance) * (q[0] - q[1])
    nw = max(r[0].shape[2] for r in rows)
    nu = max(r[1].shape[2] for r in rows)
    nh = max(r[4].shape[1] for r in rows)
    k = len(rows)
    wheel = np.full((k, 2, N_WHEEL_ROWS, nw), np.nan)
    rail = np.full((k, 2, N_RAIL_ROWS, nu), np.nan)
    hertz = np.zeros((k, 7, nh))
    for j, (w, r, _, _, h) in enumerate(rows):
        wheel[j, :, :, :w.shape[2]] = w
        rail[j, :, :, :r.shape[2]] = r
        hertz[j] = h
    arr = ClimbArrays(wheel, rail, np.array([r[2] for r in rows]),
                      np.array([r[3] for r in rows]), hertz, params, pair, z0, phi0, r_s,
                      fz0, mx0, fy0)
    starts = {}
    for i in range(n):
        for a in range(nws):
            kk = int(pair[i, a])
            if kk not in starts:  # first guess: the rigid contact's centre height, less the
                # approach of Hertz on a tread (0.1 mm at 100 kN)
                setup = resolve_profiles(cases[i]).setup(vehicles[i].wheelsets[a])
                table = contact_table(setup, np.array([0.0]), yaw=0.0, cache=False)
                starts[kk] = float(table.centre_height[0])
            start = starts[kk] - 1e-4 * (0.5 * fz0[i, a] / 1e5) ** (2.0 / 3.0)
            z0[i, a], phi0[i, a], r_s[i, a] = static_position(arr, kk, params[i], fz0[i, a],
                                                              mx0[i, a], start)
            _, out, _ = _eval(arr, kk, params[i], z0[i, a], phi0[i, a],
                              params[i][3] / r_s[i, a], full=True)
            fy0[i, a] = out[W_LATERAL]
    return arr


def climb_summary(result) -> dict:
    """summary.json's ``climb`` block of a run on ``contact.model: climb`` (docs/outputs.md):
    per wheelset and wheel the largest lift, contact angle and rail-head deflection, and the
    wheel's flange climb: the last stretch over which its flange carried load at a contact
    angle of at least 45 degrees (the angle ``railforce climb`` takes as a climb's start),
    from where it began to where it ended (the derailment, when this wheel derailed), its
    duration and track distance, the lift at its end and the angle of attack over it (the
    wheelset's yaw relative to the track, positive when the wheel steers toward its rail).
    The whole run counts, the run-in included (a climb is not a statistic)."""
    h = result.histories
    derailed = (getattr(result, "solver", None) or {}).get("derailed") or {}
    limit = FLANGE_ANGLE  # the climb contact's flange regions begin there (45 deg)
    out = {"flange_angle_deg": math.degrees(FLANGE_ANGLE), "wheelsets": []}
    for i, ws in enumerate(result.wheelsets):
        x_ws = result.x - result.wheelset_lag[i]
        wheels = {}
        for j, side in enumerate(("left", "right")):
            lift = h["lift"][:, i, j]
            angle = h["contact_angle"][:, i, j]
            shift = h["rail_shift"][:, i, j]
            sgn = 1.0 if j == 0 else -1.0
            aoa = sgn * h["yaw"][:, i]  # toward this wheel's rail

            def peak(a, scale=1.0):
                return float(np.nanmax(a)) * scale if np.isfinite(a).any() else None

            here = derailed.get("wheelset") == ws and derailed.get("wheel") == side
            on = np.nan_to_num(angle, nan=-1.0) >= limit
            entry = {"lift_max_m": peak(lift), "lift_min_m": (
                         float(np.nanmin(lift)) if np.isfinite(lift).any() else None),
                     "contact_angle_max_deg": peak(angle, 180.0 / math.pi),
                     "rail_shift_max_m": peak(shift), "derailed": bool(here),
                     "derailed_mode": derailed.get("mode") if here else None, "climb": None}
            if on.any():
                b = int(np.flatnonzero(on)[-1]) + 1  # the last stretch: [a, b)
                a = b - 1
                while a > 0 and on[a - 1]:
                    a -= 1
                t_end = float(derailed["t_s"]) if here else float(result.t[b - 1])
                x_end = float(derailed["x_m"]) if here else float(x_ws[b - 1])
                entry["climb"] = {
                    "from_t_s": float(result.t[a]), "from_x_m": float(x_ws[a]),
                    "to_t_s": t_end, "to_x_m": x_end,
                    "duration_s": t_end - float(result.t[a]),
                    "distance_m": x_end - float(x_ws[a]),
                    "to": "derailed" if here else (
                        "run end" if b == result.t.size else "flange unloaded"),
                    "lift_at_end_m": float(lift[b - 1]),
                    "aoa_at_start_mrad": float(aoa[a]) * 1e3,
                    "aoa_mean_mrad": float(np.mean(aoa[a:b])) * 1e3,
                    "aoa_max_mrad": float(np.max(aoa[a:b])) * 1e3}
            wheels[side] = entry
        out["wheelsets"].append({"wheelset": ws, "wheels": wheels})
    return out
