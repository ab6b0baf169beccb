"""Per-wheel contact tables from wheel and rail profiles, for the dynamics.

The compiled contact (:func:`railforce.contact.wheel.wheelset_contact`) reads, for each wheel,
one table against the wheel's *outward* displacement ``w`` relative to its rail (the same
``w`` as the conicity model's: left wheel ``y - eta_left``, right wheel ``-(y - eta_right)``),
on a uniform grid, linearly interpolated. The model is the conicity model's with its two
straight lines replaced by the profiles (docs/model.md, "Profile contact"):

- the **tread** carries the wheel load rigidly: the wheel sits on the lowest point of its
  vertical distance to the rail over the wheel's tread region (the profile on the field side
  of :data:`FLANGE_SLOPE`); that point gives the rolling radius, the contact angle (whose
  tangent multiplies the tread load in the lateral force) and the Hertz ellipse, from the
  profiles' transverse curvatures, whence Kalker's coefficients;
- the **flange** is an elastic contact: with the wheel on its tread, the flange region's
  lowest distance to the rail is a gap (or an overlap) ``g_f``, the horizontal penetration
  ``-g_f / tan(delta_f)`` presses the rail aside against its lateral stiffness (the conicity
  model's flange force, ``k_r (w - delta_nom)`` there), the normal force acts at the flange
  point's contact angle ``delta_f``, and its creep forces follow from its own rolling radius and
  Hertz ellipse, saturated at the flange's friction.

The wheelset's **roll** enters each row: the roll of the rigid contact with both wheels on
their treads at the shift that moves this wheel outward by ``w`` (:func:`tread_roll`), held
where the first of the two flanges touches its rail (past it the wheelset stays against the
pressed rail). Its contact angles include the roll, its contact points are where the rolled
wheel touches.

Simplifications (stated in docs/model.md): the contact is in the axle's plane (no yaw, no lead
of the flange contact); the tread's spin creepage is left out (the flange's enters through its
FASTSIM table, :func:`flange_creep_table`, docs/model.md §4.2); a conformal
contact (the sum of the lateral curvatures below :data:`MIN_LATERAL_CURVATURE`) is given that
curvature.

Each column is a function of ``w`` only, so one table serves every case with the same wheels,
rails, gauge, back-to-back distance, inclination and radii; tables are cached in memory by the
profiles' digests, and on disk (railforce's cache folder, ``contact-tables/``) by those and
this file's source.
"""

from __future__ import annotations

import hashlib
import io
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from railforce.contact.hertz import hertz_ellipse
from railforce.contact.kalker import kalker_coefficients

#: Columns of a wheel's table (axis 2 of :attr:`ProfileTables.data`).
(T_DR, T_TAN, T_CX, T_CY, T_PEN, T_TANF, T_SINF, T_DRF, T_CXF, T_CYF, T_AF, T_BF, T_CSF,
 T_SPF) = range(14)
TABLE_FIELDS = ("radius_increment", "tan_contact_angle", "c_x", "c_y", "flange_penetration",
                "tan_flange_angle", "sin_flange_angle", "flange_radius_increment",
                "c_x_flange", "c_y_flange", "a_flange", "b_flange", "c_spin_flange",
                "spin_flange")
#: The columns the flange's FASTSIM table is made of (:func:`flange_creep_tables`), not read
#: by the compiled contact: the flange ellipse's semi-axes at 1 N [m] (``a`` along the rail),
#: Kalker's ``f23 / N`` [m] (``G (a b)^1.5 C23`` at 1 N) and the spin creepage per unit
#: rolling, ``sin(delta_w) / r0`` [1/m] (``delta_w`` the flange point's contact angle from the
#: wheelset's rolled axle).
FLANGE_FASTSIM_COLUMNS = (T_AF, T_BF, T_CSF, T_SPF)
#: The wheel's tread region ends (toward the flange) where its profile first reaches this
#: slope (45 deg): the contact angle of a flange flank is 60-70 deg, of a tread and its flange
#: root below 45 deg.
FLANGE_SLOPE = 1.0
#: Smallest sum of the transverse curvatures of wheel and rail at a contact point [1/m] (a
#: radius of 2 m): a conformal (worn) contact is not Hertzian.
MIN_LATERAL_CURVATURE = 0.5
#: Grid of the tables: outward displacement from -W_RANGE to +W_RANGE in W_STEP [m].
W_RANGE = 0.016
W_STEP = 1e-4


@dataclass(frozen=True)
class ProfileTables:
    """The contact tables of a batch: ``data`` (ntables, nrows, len(TABLE_FIELDS)) on the
    grid ``w0 + k dw``; ``index`` (ncases, nws, 2) the table of each wheel (left, right);
    ``half_distance`` (ncases, nws) half the distance of the two wheels' tread contact points
    with the wheelset centred (the lever arm of the contact forces, ``l0``; NaN: the vehicle's
    own for a case on the conicity model); ``touch`` (ntables, 3) per table where its flange
    touches the rail ``w_fc`` [m], the flange's contact angle there [rad] and the wheel
    profile's flange height [m]; ``flange`` (nflange, nodes, nodes, 2) the flange contacts'
    FASTSIM tables (:func:`flange_creep_table`), ``flange_index`` (ncases, nws, 2) the one of
    each wheel (-1: the flange's creep by Kalker's linear theory and Polach's saturation, no
    spin: ``contact.flange_creep: polach``), ``flange_friction`` (nflange,) the flange friction
    each was made for."""

    data: np.ndarray
    w0: float
    dw: float
    index: np.ndarray
    half_distance: np.ndarray | None = None
    touch: np.ndarray | None = None
    notes: tuple[str, ...] = ()
    flange: np.ndarray | None = None
    flange_index: np.ndarray | None = None
    flange_friction: np.ndarray | None = None

    def subset(self, idx) -> ProfileTables:
        idx = np.asarray(idx, int)
        return ProfileTables(self.data, self.w0, self.dw, self.index[idx],
                             None if self.half_distance is None else self.half_distance[idx],
                             self.touch, self.notes, self.flange,
                             None if self.flange_index is None else self.flange_index[idx],
                             self.flange_friction)

    def row(self, table: int, w: float) -> np.ndarray:
        """The interpolated columns of one table at ``w`` (numpy, for checks)."""
        t = self.data[table]
        x = self.w0 + self.dw * np.arange(t.shape[0])
        return np.array([np.interp(w, x, t[:, k]) for k in range(t.shape[1])])


#: The contact models that read the wheel and rail profiles: ``profile`` (these tables in the
#: dynamics) and ``climb`` (elastic contact on the profiles at every step, docs/climb.md; its
#: criteria and events read these tables' flange angle and reach as profile contact does).
PROFILE_MODELS = ("profile", "climb")


def contact_model(obj) -> str:
    """The contact model of a case (or of its ``contact``): ``conicity``, ``profile`` or
    ``climb``; an object without one (a case of an old format) is on ``conicity``."""
    return getattr(getattr(obj, "contact", obj), "model", "conicity")


def reads_profiles(obj) -> bool:
    """Whether a case (or its ``contact``) reads the wheel and rail profiles
    (:data:`PROFILE_MODELS`)."""
    return contact_model(obj) in PROFILE_MODELS

#: Kalker's table ends at a/b = 10; beyond it (slender flange ellipses) C11 and C22 are
#: extended by the power law of the table's last interval, a/b 8 to 10 (an extrapolation,
#: not Kalker's values; docs/model.md §4.2).
KALKER_TABLE_END = 10.0


def kalker_extended(ratio: float, poisson: float) -> tuple[float, float, float]:
    """``(C11, C22, C23)`` of Kalker's table, extended beyond a/b = 10 by the power law of
    its last interval (a/b 8 to 10: C11, C22 grow about as (a/b)^0.64 and ^0.71 at nu 0.28,
    C23 as ^1.20); an extrapolation, not Kalker's values."""
    ratio = max(ratio, 0.1)
    if ratio <= KALKER_TABLE_END:
        return kalker_coefficients(ratio, poisson)
    end = kalker_coefficients(KALKER_TABLE_END, poisson)
    before = kalker_coefficients(0.8 * KALKER_TABLE_END, poisson)
    scale = math.log(ratio / KALKER_TABLE_END) / math.log(1.0 / 0.8)
    return tuple(e * (e / b) ** scale for e, b in zip(end, before, strict=True))


def _creep_coefficients(radius, angle, curvature_wheel, curvature_rail, young, poisson):
    """``(c_x, c_y, a, b, c_s)`` at a normal force of 1 N: ``K = c N^(2/3)`` with Kalker's
    ``G a b C11``, ``G a b C22`` of the Hertz ellipse, whose area ``a b`` grows as
    ``N^(2/3)``; its semi-axes ``a`` (rolling direction), ``b``, which grow as ``N^(1/3)``;
    and ``c_s = G (a b)^1.5 C23``, ``f23 = c_s N``. The wheel's curvature in the
    rolling direction at a point of contact angle ``angle`` (the wheel's own, from its axle)
    is ``cos(angle) / radius`` (Meusnier's theorem: the rolling circle's curvature 1/r seen
    along the surface's normal), which on a flange flank (60-70 deg) is a third to a half of
    1/r."""
    lateral = max(curvature_wheel + curvature_rail, MIN_LATERAL_CURVATURE)
    e = hertz_ellipse(1.0, math.cos(angle) / radius, lateral, young, poisson)  # at N = 1 N
    c11, c22, c23 = kalker_extended(e.a_over_b, poisson)
    g = e.shear_modulus
    ab = e.a * e.b
    return g * ab * c11, g * ab * c22, e.a, e.b, g * ab**1.5 * c23


def contact_position(side) -> float:
    """Distance of the wheel's tread contact from the track's centre line with the wheelset
    centred [m]."""
    from railforce.contact.profile_geometry import _point

    g = side.gap(np.zeros(1), np.zeros(1))[0]
    _, yw = side.wheel_height(0.0, 0.0, side.u)
    i = int(np.argmin(np.where(yw >= _flange_split(side), g, np.inf)))
    return float(_point(side, 0.0, 0.0, g, i)["u"])


def table_grid() -> np.ndarray:
    """The outward displacements ``w`` of a table's rows [m]."""
    return np.arange(-W_RANGE, W_RANGE + 0.5 * W_STEP, W_STEP)


def wheel_table(side, r0: float, young: float, poisson: float,
                w: np.ndarray | None = None, roll=None) -> np.ndarray:
    """The table of one wheel over its rail (``side``: a prepared wheel over its rail from
    :func:`railforce.contact.profile_geometry.wheel_on_rail`) against the outward
    displacement ``w`` [m]; ``r0`` the wheelset's nominal rolling radius (the increments are
    against it); ``roll`` the wheelset's roll angle at each row [rad] (left side up; None:
    upright), as :func:`tread_roll` finds it."""
    from railforce.contact.profile_geometry import _point

    w = table_grid() if w is None else np.asarray(w)
    y = side.sign * w  # the wheelset's shift that moves this wheel outward by w
    phi = np.zeros_like(w) if roll is None else np.asarray(roll, float)
    g = side.gap(y, phi)
    _, yw = side.wheel_height(y[:, None], phi[:, None], side.u[None, :])
    split = _flange_split(side)
    tread = np.where(yw >= split, g, np.inf)
    flange = np.where(yw < split, g, np.inf)
    out = np.empty((w.size, len(TABLE_FIELDS)))
    last = g.shape[1] - 1
    for k in range(w.size):
        gk = g[k]
        it, jf = int(np.argmin(tread[k])), int(np.argmin(flange[k]))
        # a contact point is a true local minimum of the whole distance function; the lowest
        # point of a region at its border is not one (the wheel touches beyond the border)
        tread_ok = bool(np.isfinite(gk[it]) and 0 < it < last and gk[it - 1] >= gk[it]
                        and gk[it + 1] >= gk[it] and yw[k, it - 1] >= split)
        flange_ok = bool(np.isfinite(gk[jf]) and 0 < jf < last and gk[jf - 1] >= gk[jf]
                         and gk[jf + 1] >= gk[jf] and yw[k, jf + 1] < split)
        if not tread_ok and k > 0 and out[k - 1, T_PEN] >= 0.0:
            out[k] = out[k - 1]  # past the flange's touch: frozen below
            continue
        if not tread_ok:
            if not np.isfinite(gk[it]):
                raise ValueError(f"no tread contact at w = {w[k] * 1e3:.2f} mm")
            # the rigid contact has left the tread region (it jumped to the flange, or a
            # conformal flange root carried it over the border): the flange touches here, the
            # tread keeps its last contact
            out[k] = out[k - 1] if k > 0 else np.nan
            t = None
        else:
            t = _point(side, float(y[k]), float(phi[k]), gk, it)
            out[k, T_DR] = t["rolling_radius"] - r0
            out[k, T_TAN] = math.tan(t["contact_angle"])
            out[k, T_CX], out[k, T_CY] = _creep_coefficients(
                t["rolling_radius"], t["contact_angle"] - side.sign * phi[k],
                t["curvature_wheel"], t["curvature_rail"], young, poisson)[:2]
        if flange_ok:
            f = _point(side, float(y[k]), float(phi[k]), gk, jf)
            tan_f = math.tan(f["contact_angle"])
            out[k, T_PEN] = 0.0 if t is None else -(f["gap"] - t["gap"]) / tan_f
            out[k, T_TANF] = tan_f
            out[k, T_SINF] = math.sin(f["contact_angle"])
            out[k, T_DRF] = f["rolling_radius"] - r0
            angle_w = f["contact_angle"] - side.sign * phi[k]  # from the rolled axle
            (out[k, T_CXF], out[k, T_CYF], out[k, T_AF], out[k, T_BF],
             out[k, T_CSF]) = _creep_coefficients(f["rolling_radius"], angle_w,
                                                  f["curvature_wheel"], f["curvature_rail"],
                                                  young, poisson)
            out[k, T_SPF] = math.sin(angle_w) / r0
        elif t is None:
            raise ValueError(f"no contact on tread or flange at w = {w[k] * 1e3:.2f} mm")
        else:  # no flange point facing the rail yet: far away
            out[k, T_PEN], out[k, T_TANF], out[k, T_SINF] = -1.0, 1.0, 1.0 / math.sqrt(2.0)
            out[k, T_DRF] = out[k, T_CXF] = out[k, T_CYF] = 0.0
            out[k, [T_AF, T_BF, T_CSF, T_SPF]] = 0.0
    return _beyond_flange_contact(w, out)


def _beyond_flange_contact(w: np.ndarray, out: np.ndarray) -> np.ndarray:
    """Past the flange's first touch ``w_fc`` the rail head is pressed aside by the
    penetration, so the wheel stays against the displaced rail where it touched: every column
    keeps its value at ``w_fc`` but the penetration, ``w - w_fc`` (the conicity model's
    ``w - delta_nom``)."""
    pen = out[:, T_PEN]
    touch = np.flatnonzero((pen >= 0.0) & (out[:, T_CXF] > 0.0))
    if touch.size == 0:
        raise ValueError("the flange does not reach its rail within the table's range")
    k = int(touch[0])
    if k == 0:
        raise ValueError("the flange touches its rail at the table's first row")
    if out[k - 1, T_CXF] > 0.0 and out[k, T_CXF] > 0.0 and pen[k] > pen[k - 1]:
        frac = -pen[k - 1] / (pen[k] - pen[k - 1])
        w_fc = w[k - 1] + frac * (w[k] - w[k - 1])
        at_touch = out[k - 1] + frac * (out[k] - out[k - 1])
    else:  # the flange point appears (or the tread contact passes its border) in this row
        w_fc, at_touch = w[k], out[k].copy()
    if not np.isfinite(at_touch).all():
        raise ValueError(f"the flange's contact at w = {w_fc * 1e3:.2f} mm is not defined")
    beyond = w >= w_fc
    out[beyond] = at_touch
    out[beyond, T_PEN] = w[beyond] - w_fc
    return out


def _tread_gap(side, split, y, phi):
    """Lowest vertical distance of a wheel's tread region (the profile from ``split``, its
    :func:`_flange_split`, toward the field side) to its rail, per row (refined by a parabola
    through the grid's neighbours), for wheelset shifts ``y`` and rolls ``phi``."""
    z, yw = side.wheel_height(y[:, None], phi[:, None], side.u[None, :])
    g = np.where(yw >= split, z - side.zr[None, :], np.nan)
    g = np.where(np.isnan(g), np.inf, g)
    i = np.clip(np.argmin(g, axis=1), 1, g.shape[1] - 2)
    rows = np.arange(len(y))
    gm, g0, gp = g[rows, i - 1], g[rows, i], g[rows, i + 1]
    with np.errstate(invalid="ignore"):
        den = gm - 2.0 * g0 + gp
        ok = np.isfinite(den) & (den > 0)
        t = np.clip(np.where(ok, 0.5 * (gm - gp) / np.where(ok, den, 1.0), 0.0), -0.5, 0.5)
        return np.where(ok, g0 - 0.25 * (gm - gp) * t, g0)


#: Brackets of the wheelset's roll searched by :func:`tread_roll`, the narrow one first [rad].
ROLL_BRACKETS = (0.01, 0.05)
#: Spacing of the shifts at which :func:`wheelset_tables` solves the roll [m]; the roll is
#: interpolated linearly between them (it is continuous in the shift, and nearly linear on a
#: tread: the interpolation moves it by less than 1e-3 of its value on the shipped profiles).
ROLL_STEP = 2.5e-4


def tread_roll(left, right, y: np.ndarray) -> np.ndarray:
    """The wheelset's roll angle [rad] (left side up) at each lateral shift ``y`` [m] (left
    positive) with both wheels resting on their treads: the rigid contact's roll, with the
    flanges left out (in the dynamics a flange is an elastic contact that presses its rail
    aside while its wheel stays on the tread). ``left``, ``right``: the wheelset's two wheels
    over their rails (:func:`railforce.contact.profile_geometry.wheel_on_rail`). The roll is
    the root of (lowest tread distance left) - (right), which rises with the roll: regula
    falsi (Illinois) in the brackets :data:`ROLL_BRACKETS`, to 1e-12 m."""
    y = np.asarray(y, float)
    split_l, split_r = _flange_split(left), _flange_split(right)

    def f(y, phi):  # the two wheels' lowest tread distances, left minus right
        return _tread_gap(left, split_l, y, phi) - _tread_gap(right, split_r, y, phi)

    for bracket in ROLL_BRACKETS:
        lo, hi = np.full(y.shape, -bracket), np.full(y.shape, bracket)
        f_lo, f_hi = f(y, lo), f(y, hi)
        if np.all(f_lo < 0.0) and np.all(f_hi > 0.0):
            break
    else:
        raise ValueError(f"the wheelset's roll on its treads lies outside "
                         f"+-{ROLL_BRACKETS[-1] * 1e3:g} mrad")
    phi = np.zeros_like(y)
    side = np.zeros(y.shape, int)
    todo = np.arange(y.size)
    for _ in range(200):
        a, b, fa, fb = lo[todo], hi[todo], f_lo[todo], f_hi[todo]
        x = (a * fb - b * fa) / (fb - fa)
        fx = f(y[todo], x)
        phi[todo] = x
        up = fx > 0.0
        hi[todo] = np.where(up, x, b)
        f_hi[todo] = np.where(up, fx, np.where(side[todo] == -1, 0.5 * fb, fb))
        lo[todo] = np.where(up, a, x)
        f_lo[todo] = np.where(up, np.where(side[todo] == 1, 0.5 * fa, fa), fx)
        side[todo] = np.where(up, 1, -1)
        keep = (np.abs(fx) > 1e-12) & (hi[todo] - lo[todo] > 1e-13)
        todo = todo[keep]
        if todo.size == 0:
            return phi
    raise ValueError("the wheelset's roll on its treads did not converge")


def wheelset_tables(left, right, r0: float, young: float, poisson: float):
    """The tables of a wheelset's two wheels with its roll: ``(left table, right table)``.

    The roll at each row is the rigid tread contact's (:func:`tread_roll`) at the shift that
    moves that wheel outward by ``w``; once a flange touches its rail, the wheelset stays
    against that rail (the tables are frozen past the touch), so the roll is held at its value
    where the first of the two flanges touches (each wheel's own touch found on a first,
    rolled pass)."""
    w = table_grid()
    y = np.arange(-W_RANGE, W_RANGE + 0.5 * ROLL_STEP, ROLL_STEP)
    roll = tread_roll(left, right, y)

    def tables(y_min, y_max):  # left wheel outward by w: y = +w; right wheel: y = -w
        return (wheel_table(left, r0, young, poisson, w, np.interp(np.clip(w, y_min, y_max),
                                                                   y, roll)),
                wheel_table(right, r0, young, poisson, w, np.interp(np.clip(-w, y_min, y_max),
                                                                    y, roll)))

    t_l, t_r = tables(-W_RANGE, W_RANGE)
    # the shifts with both wheels on their treads: -w_fc(right) < y < w_fc(left)
    return tables(-_touch(t_r)[0], _touch(t_l)[0])


def _flange_split(side) -> float:
    """Wheel coordinate where the tread region ends: the first point from the tread datum
    toward the flange where the profile's slope reaches :data:`FLANGE_SLOPE`."""
    yw = side.yw_fine
    slope = side.wheel.slope(yw)
    steep = np.flatnonzero((slope >= FLANGE_SLOPE) & (yw < 0.0))
    if steep.size == 0:
        raise ValueError("the wheel profile has no flange flank (no slope of 45 deg)")
    return float(yw[steep.max()])


_CACHE: dict[str, list] = {}
#: Digest of this file's source: part of the disk cache's key, so that a change of how the
#: tables are computed never reads an old table.
_SOURCE_DIGEST = hashlib.sha256(Path(__file__).read_bytes()).hexdigest()
#: ... and, for the flange's FASTSIM tables, of railforce/contact/fastsim.py's source too (read
#: as a file, once: importing the module would import numba)
_FLANGE_DIGEST = hashlib.sha256(Path(__file__).with_name("fastsim.py").read_bytes()
                                + _SOURCE_DIGEST.encode()).hexdigest()[:16]


def _entry_path(key: str) -> Path:
    from railforce.contact.profile_geometry import cache_root

    return cache_root() / "contact-tables" / f"{key}.npz"


def _load_entry(key: str):
    """A wheelset's two tables from the disk cache (None if absent or damaged)."""
    try:
        with np.load(_entry_path(key), allow_pickle=False) as data:
            return [(np.array(data[f"table{j}"]), float(data["position"][j]),
                     tuple(float(v) for v in data["touch"][j])) for j in range(2)]
    except Exception:  # noqa: BLE001 - a missing or damaged cache file: compute again
        return None


def _store_entry(key: str, entry) -> None:
    _store_arrays(_entry_path(key), table0=entry[0][0], table1=entry[1][0],
                  position=np.array([e[1] for e in entry]),
                  touch=np.array([e[2] for e in entry]))


def _store_arrays(path: Path, **arrays) -> None:
    """Arrays into the disk cache (an ``.npz`` written atomically)."""
    from railforce.outputs import write_file_atomic

    buf = io.BytesIO()
    np.savez(buf, **arrays)
    try:
        write_file_atomic(path, buf.getvalue(), fsync=False)
    except OSError:  # a read-only home: no cache, same result
        pass


def tables_for_cases(cases, flange: bool = True) -> ProfileTables | None:
    """The tables of a batch's cases, or None when no case uses profile contact; with
    ``flange`` also the flange contacts' FASTSIM tables (what the dynamics need; the geometry's
    readers, :func:`flange_angle` and :func:`flange_reach`, do not)."""
    from railforce.contact.profile_geometry import wheel_on_rail
    from railforce.contact.profiles import resolve_profiles, wheel_dimensions

    if not any(reads_profiles(c) for c in cases):
        return None
    wheelsets = None
    tables: list[np.ndarray] = []
    touch: list[tuple[float, float, float]] = []
    keys: dict[tuple, int] = {}
    keys_of: list[str] = []  # the key of each table, for its flange's FASTSIM tables
    index = None
    for n, case in enumerate(cases):
        if index is None:
            wheelsets = case.vehicle.wheelsets
            index = np.full((len(cases), len(wheelsets), 2), -1, np.int64)
            half = np.zeros((len(cases), len(wheelsets)))
        if not reads_profiles(case):
            continue
        ps = resolve_profiles(case)
        r0 = float(case.vehicle.wheel.radius.value)
        young = float(case.contact.hertz.young_modulus)
        poisson = float(case.contact.hertz.poisson_ratio)
        reduction = float(case.contact.kalker_reduction)
        extra = _SOURCE_DIGEST.encode() + np.asarray([r0, young, poisson, reduction],
                                                     np.float64).tobytes()
        for i, ws in enumerate(wheelsets):
            setup = ps.setup(ws)
            # one key for memory and disk: everything that decides the pair's tables (a
            # wheel's table depends on the other wheel too, through the wheelset's roll)
            key = setup.key(extra)
            if key not in _CACHE:
                entry = _load_entry(key)
                if entry is None:
                    sides = [wheel_on_rail(setup, side) for side in ("left", "right")]
                    entry = []
                    pair = wheelset_tables(*sides, r0, young, poisson)
                    for table, prepared, side in zip(pair, sides, ("left", "right"),
                                                     strict=True):
                        table[:, [T_CX, T_CY, T_CXF, T_CYF, T_CSF]] *= reduction  # Kalker's reduced
                        w_fc, angle = _touch(table)
                        height = wheel_dimensions(ps.wheels[(ws, side)])["flange_height"] / 1e3
                        entry.append((table, contact_position(prepared), (w_fc, angle, height)))
                    _store_entry(key, entry)
                _CACHE[key] = entry
            for j in range(2):
                if (key, j) not in keys:
                    keys[(key, j)] = len(tables)
                    keys_of.append(f"{key}-{j}")
                    tables.append(_CACHE[key][j][0])
                    touch.append(_CACHE[key][j][2])
                index[n, i, j] = keys[(key, j)]
                half[n, i] += 0.5 * _CACHE[key][j][1]
    flange, flange_index, flange_friction = (_flange_tables(cases, index, tables, keys_of)
                                             if flange else (None, None, None))
    return ProfileTables(np.ascontiguousarray(np.stack(tables)), -W_RANGE, W_STEP, index,
                         np.where(index[..., 0] >= 0, half, np.nan), np.array(touch),
                         flange=flange, flange_index=flange_index,
                         flange_friction=flange_friction)


_FLANGE_CACHE: dict[str, np.ndarray] = {}


def flange_creep_table(table: np.ndarray, friction: float) -> np.ndarray:
    """The FASTSIM table of a wheel's flange contact (:func:`railforce.contact.fastsim.
    flange_table`) for flange friction ``friction``: the flange point's ellipse, Kalker's
    coefficients (with the case's reduction) and spin, where the flange touches its rail (the
    table's last row: past the touch every column but the penetration is that point's)."""
    from railforce.contact.fastsim import flange_table

    at = table[-1]
    if not at[T_CXF] > 0.0:
        raise ValueError("the table's flange does not touch its rail within its range")
    return flange_table(float(at[T_AF]), float(at[T_BF]), float(at[T_CXF]),
                        float(at[T_CYF]), float(at[T_CSF]), -float(at[T_SPF]), friction)


def _flange_tables(cases, index, tables, keys_of):
    """Per wheel of each case on profile contact whose ``contact.flange_creep`` is
    ``fastsim``, its flange's FASTSIM table for the case's flange friction (memory and disk
    cache by the wheel table's key, the friction and the FASTSIM module's source)."""
    findex = np.full(index.shape, -1, np.int64)
    made: dict[tuple[int, float], int] = {}
    out: list[np.ndarray] = []
    frictions: list[float] = []
    for n, case in enumerate(cases):
        if (not reads_profiles(case)
                or getattr(case.contact, "flange_creep", "fastsim") != "fastsim"):
            continue
        mu = float(case.contact.friction_flange)
        for i in range(index.shape[1]):
            for j in range(2):
                t = int(index[n, i, j])
                if (t, mu) not in made:
                    key = hashlib.sha256(
                        f"{keys_of[t]}|{mu!r}|{_FLANGE_DIGEST}".encode()).hexdigest()
                    if key not in _FLANGE_CACHE:
                        path = _entry_path(f"flange-{key}")
                        try:
                            with np.load(path, allow_pickle=False) as data:
                                _FLANGE_CACHE[key] = np.array(data["table"])
                        except Exception:  # noqa: BLE001 - absent or damaged: compute again
                            _FLANGE_CACHE[key] = flange_creep_table(tables[t], mu)
                            _store_arrays(path, table=_FLANGE_CACHE[key])
                    made[(t, mu)] = len(out)
                    out.append(_FLANGE_CACHE[key])
                    frictions.append(mu)
                findex[n, i, j] = made[(t, mu)]
    if not out:
        return None, findex, None
    return np.ascontiguousarray(np.stack(out)), findex, np.array(frictions)



def _touch(table: np.ndarray) -> tuple[float, float]:
    """Where a table's flange touches its rail, ``w_fc`` [m] (past it the penetration is
    ``w - w_fc``), and the flange's contact angle there [rad]."""
    k = int(np.flatnonzero(table[:, T_PEN] >= 0.0)[0])
    w = -W_RANGE + W_STEP * k
    return w - float(table[k, T_PEN]), math.atan(float(table[k, T_TANF]))


def flange_angle(case) -> float:
    """The flange angle of a case's criteria (Nadal's limit) [rad]: the vehicle file's on the
    conicity model; with profile contact the smallest over its wheels of the flange's contact
    angle where it touches the rail (a flatter flange climbs at a lower Y/Q, so the
    smallest is the cautious one)."""
    if not reads_profiles(case):
        return float(case.vehicle.wheel.flange_angle.value)
    tables = tables_for_cases([case], flange=False)
    return float(tables.touch[tables.index[0], 1].min())


def flange_reach(case):
    """Per wheel ``(clearance, flange height)`` [m], each (nws, 2), of a case on profile
    contact: where its table's flange first touches the rail (the outward displacement
    ``w_fc``) and the depth of its profile's flange tip below the tread datum; None on the
    conicity model (the case's ``track.flange_clearance`` and ``wheel.flange_height``)."""
    if not reads_profiles(case):
        return None
    tables = tables_for_cases([case], flange=False)
    facts = tables.touch[tables.index[0]]  # (nws, 2, 3)
    return facts[..., 0], facts[..., 2]
