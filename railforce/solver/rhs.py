"""The compiled right-hand side of a batch: ``M q'' + C q' + K q = F_contact + F_track``.

One function, :func:`case_eval`, evaluates one case at one time: the rail irregularity under
each wheelset (:func:`railforce.track.compiled.sinusoid` and ``add_spline``), the suspension
forces (sparse rows of the assembled matrices), the contact of each wheelset
(:func:`railforce.contact.wheel.wheelset_contact`) and, for the outputs, the frame force
Eq. (3). The integrators of :mod:`railforce.solver.kernel` call it for the accelerations, and
:meth:`railforce.solver.BatchedModel.evaluate_many` for every force of the histories, so what
is integrated and what is reported are one computation.

Layout (:class:`Arrays`, built by :func:`pack` from a :class:`~railforce.solver.BatchedModel`
and passed as the flat buffers of :class:`Packed`, which :func:`arrays` reads back as views):

- the matrices ``[K_ff C_ff K_fp C_fp]`` and ``[K_pf C_pf K_pp C_pp]`` as sparse rows (the
  union of the non-zero patterns of the batch's vehicles), M as its diagonal inverse, the
  frame-force rows of Eq. (3) on ``[q, qp]`` (stiffness) and ``[q', qp']`` (dampers);
- per case and wheelset the contact parameters (``wsp``), per case the speed, creep law,
  friction, clearances and rail (``cp``);
- the track of :func:`railforce.track.compiled.track_arrays`.
"""

from __future__ import annotations

import math
from collections import namedtuple

import numpy as np

from railforce._jit import jit, jit_inline, jit_leaf, view
from railforce.climb.model import MAX_POINTS, N_RAIL_ROWS, N_REC, N_WHEEL_ROWS
from railforce.climb.vehicle import N_META, N_PRM, wheelset_climb
from railforce.contact.tables import TABLE_FIELDS
from railforce.contact.wheel import (
    CP_CRAIL,
    CP_MUF,
    CP_TDW,
    CP_V,
    DAMPING_RAMP,
    N_CP,
    N_WP,
    ROOT_WIDTH,
    W_CONTACT_ANGLE,
    W_DIRECTING,
    W_LATERAL,
    W_LIFT,
    W_RAIL_SHIFT,
    W_WHEEL_LOAD,
    WHEEL_FIELDS,
    WP_CY,
    WP_FR,
    WP_R0,
    WP_TL,
    wheelset_contact,
)
from railforce.track.compiled import (
    SIN_AMPLITUDE,
    SIN_END,
    SIN_FADE,
    SIN_PHASE,
    SIN_START,
    SIN_WAVELENGTH,
    add_spline,
    sinusoid_of,
    track_arrays,
)

__all__ = ["PEAK_FIELDS", "WHEELSET_FIELDS", "Arrays", "Packed", "arrays", "batch_eval",
           "histories", "pack", "scratch", "scratch_parts", "scratch_views",
           "unflatten"]

# per-wheelset parameters (last axis of Packed.wsp)
# (then: each wheel's table of the profile contact, -1 for the conicity model; each wheel's
# flange FASTSIM table, -1 for none)
# (then the climb contact, contact.model: climb: the wheelset's wheel-rail pair, -1 none; its
# static centre height, roll and rolling radius; the indices of its z and phi in the free
# vector; the static contact force and roll moment; the indices of its left and right rail
# heads' lateral coordinates in the free vector and each wheel's static lateral contact force)
# (the contact's own parameters, wsp[..., _R0:_R0 + N_WP], in the order of
# railforce.contact.wheel's WP_R0 ...: wheelset_contact reads that row)
(_LAG, _MW, _JX, _R0, _L0, _NT, _NF, _SING1, _TANG1, _Q0L, _Q0R, _CX, _CY, _TL, _TR, _FL,
 _FR, _CSET, _Z0, _PHI0, _RS, _IZ, _IPH, _FZ0, _MX0, _IRL, _IRR, _FY0L, _FY0R) = range(29)
_NWSP = 29
# per-case parameters (last axis of Packed.cp): first the contact's, cp[:, :N_CP] in the
# order of railforce.contact.wheel's CP_V ... (wheelset_contact reads that row), with the
# flange's friction and the grid of the profile contact's tables; then three for curved track
(_V, _KEXP, _SAT, _MU, _CLRL, _CLRR, _KRAIL, _CRAIL, _MUF, _TW0, _TDW, _CURVED, _LAGREF,
 _DSG0) = range(14)
assert (_R0 + WP_R0, _R0 + WP_CY, _R0 + WP_TL, _R0 + WP_FR, _FR - _R0 + 1) == (
    _R0, _CY, _TL, _FR, N_WP)
assert (CP_V, CP_CRAIL, CP_MUF, CP_TDW, _TDW + 1) == (_V, _CRAIL, _MUF, _TDW, N_CP)
_CLP = 14  # cp[:, _CLP:] the climb contact's parameter row (railforce.climb.model._params)
_NCP = _CLP + N_PRM
# per-body parameters (last axis of Packed.bodies) and index rows (axis 0 of Packed.bidx)
_BLAG, _BH, _BM, _BJX, _BJZ = range(5)
_IY, _IPHI, _IPSI, _PPHI, _IWS = range(5)

#: Per-wheelset outputs of the full evaluation (both wheels share them): the frame force (3)
#: without and with the dampers, sum(Y), the track position, and the design geometry under
#: the wheelset (0 on straight track): curvature [1/m], cant angle [rad] and the unbalanced
#: lateral acceleration in the track plane [m/s^2], + toward the outside of the curve.
WHEELSET_FIELDS = ("frame_force", "frame_force_total", "sum_y", "s", "curvature",
                   "cant_angle", "unbalanced_acceleration")
_FF, _FFT, _SUMY, _S, _KAP, _CANT, _AU = range(7)
GRAVITY = 9.80665  # [m/s^2], railforce.vehicle.assembly.GRAVITY (standard gravity)
#: Output quantities of the running extremes (axis 0 of :class:`~railforce.solver.kernel.
#: PeakSummary`'s arrays), per wheelset and wheel.
PEAK_FIELDS = ("frame_force", "frame_force_total", "directing_force", "lateral_force",
               "wheel_load_max", "wheel_load_min")
_NWF = len(WHEEL_FIELDS)
#: Packed.sin's columns after railforce.track.compiled's: cos and sin of k lag_i for each
#: wheelset i (k = 2 pi / wavelength of the component; lag_i of its case)
_SIN_TURN = SIN_END + 1

#: The arrays and numbers :func:`case_eval` reads, by name: made inside the compiled code by
#: :func:`arrays` as views of a :class:`Packed` (whose fields are what is passed on each call).
Arrays = namedtuple(
    "Arrays",
    "nf nws af_ptr af_col af_val ap_ptr ap_col ap_val minv wsp cp ws_y ws_psi "
    "sin_ptr sin_ch sin smp_s0 smp_ds smp_val smp_curv ffk ffc root_width ramp "
    "load_tol load_passes nb bodies bidx dsg_ds dsg_val dsg_curv tab ftab "
    "clf cli",
)
#: Arrays' arrays, each with its buffer in :class:`Packed` (``f`` float64, ``i`` int64, ``u``
#: uint64) and its number of dimensions, in the order of :func:`arrays` and ``Packed.lay``.
ARRAY_FIELDS = (
    ("af_ptr", "u", 1), ("af_col", "u", 1), ("af_val", "f", 3), ("ap_ptr", "u", 1),
    ("ap_col", "u", 1), ("ap_val", "f", 3), ("minv", "f", 2), ("wsp", "f", 3), ("cp", "f", 2),
    ("ws_y", "i", 1), ("ws_psi", "i", 1), ("sin_ptr", "i", 1), ("sin_ch", "i", 1),
    ("sin", "f", 2), ("smp_s0", "f", 1), ("smp_val", "f", 3), ("smp_curv", "f", 3),
    ("ffk", "f", 3), ("ffc", "f", 3), ("bodies", "f", 3), ("bidx", "i", 2),
    ("dsg_val", "f", 3), ("dsg_curv", "f", 3), ("tab", "f", 3), ("ftab", "f", 4),
    ("clf", "f", 1), ("cli", "i", 1),
)
_CLI = [name for name, _, _ in ARRAY_FIELDS].index("cli")  # (_scratch_offsets reads it)
_LAY = 5  # Packed.lay: per array its offset in its buffer and up to four dimensions
#: What the compiled functions receive: the numbers of :class:`Arrays` and every array of it
#: in three flat buffers (``f``, ``i``, ``u``) with the layout ``lay``. numba passes a
#: namedtuple member by member and an array as its 7-11 words, so that each call of
#: case_eval pushed some 390 words on the stack while Arrays was passed (about 6 % of the
#: profile contact's time, docs/performance.md section 5.6); the views of :func:`arrays` cost
#: a few instructions each.
Packed = namedtuple(
    "Packed",
    "nf nws nb n load_passes root_width ramp load_tol smp_ds dsg_ds f i u lay",
)


def _csr(A, B):
    """Sparse rows of ``A`` and ``B`` (each ``(nveh, r, c)``) on one pattern, the union of
    their non-zeros: ``ptr, cols, values (nveh, 2, nnz)``.

    The row pointers and columns are unsigned (:func:`_rows_times`)."""
    nz = np.any(A != 0.0, axis=0) | np.any(B != 0.0, axis=0)
    ptr = np.zeros(A.shape[1] + 1, np.uint64)
    ptr[1:] = np.cumsum(nz.sum(axis=1))
    rows, cols = np.nonzero(nz)
    vals = np.stack([A[:, rows, cols], B[:, rows, cols]], axis=1)
    return ptr, cols.astype(np.uint64), np.ascontiguousarray(vals)


_ONE = np.uint64(1)


@jit_leaf
def _rows_times(ptr, col, val, iv, k, vec, out, mode, base):
    """``a_r = sum(val[iv, k, m] vec[col[m]])`` over the sparse rows of :func:`_csr`, each
    row summed in its stored order, into ``out``: ``mode`` 0 ``out[r] = -a_r``, 1
    ``out[r] += base[r] - a_r``, 2 ``out[r] -= a_r``.

    The indices are unsigned, so that numba does not test each of them for a negative
    (Python's index from the end): with signed ones the products took 3.2x as long
    (docs/performance.md, section 5.5)."""
    for r in range(ptr.size - 1):
        acc = 0.0
        m = ptr[r]
        end = ptr[r + 1]
        while m < end:
            acc += val[iv, k, m] * vec[col[m]]
            m += _ONE
        if mode == 0:
            out[r] = -acc
        elif mode == 1:
            out[r] += base[r] - acc
        else:
            out[r] -= acc


def pack(model, load_tolerance: float, load_passes: int) -> Packed:
    """A :class:`~railforce.solver.BatchedModel`'s arrays laid out for :func:`case_eval`."""
    n, nws = model.n, model.nws

    def per_vehicle(a, ndim):
        a = np.asarray(a, float)
        return np.ascontiguousarray(a[None] if a.ndim == ndim else a)

    af_ptr, af_col, af_val = _csr(per_vehicle(model.A_free, 2),
                                  per_vehicle(model.A_free_el, 2))
    ap_ptr, ap_col, ap_val = _csr(per_vehicle(model.A_pres, 2),
                                  per_vehicle(model.A_pres_el, 2))
    wsp = np.empty((n, nws, _NWSP))
    for k, a in ((_LAG, model.lag), (_MW, model.m_w), (_JX, model.jx_w), (_R0, model.r0),
                 (_L0, model.l0), (_NT, model.n_t), (_NF, model.n_f), (_SING1, model.sin_g1),
                 (_TANG1, model.tan_g1), (_Q0L, model.q0[..., 0]), (_Q0R, model.q0[..., 1]),
                 (_CX, model.c_x), (_CY, model.c_y)):
        wsp[..., k] = np.broadcast_to(a, (n, nws))
    p = model.params
    tables = p.contact_tables
    wsp[..., _FL] = wsp[..., _FR] = -1.0
    ftab = np.zeros((1, 2, 2, 2))
    if tables is None:
        wsp[..., _TL] = wsp[..., _TR] = -1.0
        tab = np.zeros((1, 2, len(TABLE_FIELDS)))
    else:
        wsp[..., _TL] = tables.index[..., 0]
        wsp[..., _TR] = tables.index[..., 1]
        tab = np.ascontiguousarray(tables.data, float)
        if tables.flange is not None:  # the flange's creep by FASTSIM, with its spin
            wsp[..., _FL] = tables.flange_index[..., 0]
            wsp[..., _FR] = tables.flange_index[..., 1]
            ftab = np.ascontiguousarray(tables.flange, float)
            used = tables.flange_index >= 0
            case_mu = np.broadcast_to(np.asarray(p.creep.friction_flange, float)[:, None, None],
                                      used.shape)
            if not np.array_equal(tables.flange_friction[tables.flange_index[used]],
                                  case_mu[used]):
                raise ValueError("a flange FASTSIM table was made for another flange friction "
                                 "than its case's")
        if tables.half_distance is not None:  # the profiles' lever arm of the contact
            wsp[..., _L0] = np.where(np.isfinite(tables.half_distance),
                                     tables.half_distance, wsp[..., _L0])
    cp = np.zeros((n, _NCP))
    climb = getattr(p, "climb", None)
    if (climb is None) == (len(getattr(model.vehicle, "ws_z", ())) > 0):
        raise ValueError("free wheelsets (assemble(free_wheelsets=True)) need the climb "
                         "contact (BatchParameters.climb), and the climb contact needs them")
    wsp[..., _CSET] = -1.0
    if climb is None:
        clw = np.zeros((1, 2, 6, 1))
        clr = np.zeros((1, 2, 3, 1))
        clm = np.zeros((1, N_META, 2))
        cln = np.ones((1, 2, 2), np.int64)
        clh = np.zeros((1, 7, 2))
    else:  # contact.model: climb (railforce.climb.vehicle)
        veh0 = model.vehicle
        clw, clr, clm = climb.wheel, climb.rail, climb.meta
        cln, clh = climb.sizes, climb.hertz
        cp[:, _CLP:] = climb.params
        for k, a in ((_CSET, climb.pair), (_Z0, climb.z0), (_PHI0, climb.phi0),
                     (_RS, climb.r_static), (_FZ0, climb.fz0), (_MX0, climb.mx0)):
            wsp[..., k] = a
        wsp[..., _IZ] = np.broadcast_to(np.asarray(veh0.ws_z, float), (n, nws))
        wsp[..., _IPH] = np.broadcast_to(np.asarray(veh0.ws_phi, float), (n, nws))
        if len(veh0.ws_rail) != nws:
            raise ValueError("the climb contact needs the rail heads "
                             "(railforce.vehicle.with_rail_heads)")
        wsp[..., _IRL] = np.broadcast_to(np.asarray(veh0.ws_rail[:, 0], float), (n, nws))
        wsp[..., _IRR] = np.broadcast_to(np.asarray(veh0.ws_rail[:, 1], float), (n, nws))
        wsp[..., _FY0L] = climb.fy0[..., 0]
        wsp[..., _FY0R] = climb.fy0[..., 1]
    cp[:, _MUF] = p.creep.friction_flange
    if tables is not None:
        cp[:, _TW0] = tables.w0
        cp[:, _TDW] = tables.dw
    cp[:, _V] = p.speed
    cp[:, _KEXP] = model.k_exp[:, 0]
    cp[:, _SAT] = p.creep.saturation
    cp[:, _MU] = p.creep.friction
    cp[:, _CLRL] = p.clearance[:, 0]
    cp[:, _CLRR] = p.clearance[:, 1]
    cp[:, _KRAIL] = p.rail_stiffness
    cp[:, _CRAIL] = p.rail_damping
    veh = model.vehicle
    nb = len(veh.body_names)
    free = {lab: k for k, lab in enumerate(veh.free_labels)}
    pres = {lab: k for k, lab in enumerate(veh.prescribed_labels)}
    idx = np.full((5, nb), -1, np.int64)  # y, phi, psi (free), phi (prescribed), wheelset
    for b, name in enumerate(veh.body_names):
        idx[0, b] = free.get(f"{name}.y", -1)
        idx[1, b] = free.get(f"{name}.phi", -1)
        idx[2, b] = free.get(f"{name}.psi", -1)
        idx[3, b] = pres.get(f"{name}.phi", -1)
        idx[4, b] = veh.wheelsets.index(name) if name in veh.wheelsets else -1
    minv_all = per_vehicle(model.minv, 1)
    body_m = np.zeros((n, nb))
    body_jx = np.zeros((n, nb))
    body_jz = np.zeros((n, nb))
    mass = 1.0 / minv_all[np.minimum(np.arange(n), minv_all.shape[0] - 1)]  # (n, nf)
    for b in range(nb):
        if idx[0, b] >= 0:
            body_m[:, b] = mass[:, idx[0, b]]
        if idx[1, b] >= 0:
            body_jx[:, b] = mass[:, idx[1, b]]
        elif idx[4, b] >= 0:
            body_jx[:, b] = np.broadcast_to(model.jx_w, (n, nws))[:, idx[4, b]]
        if idx[2, b] >= 0:
            body_jz[:, b] = mass[:, idx[2, b]]
    design = p.design
    if design is None:
        dsg_s0, dsg_ds = np.zeros(n), 1.0
        dsg_val = dsg_curv = np.zeros((n, 0, 5))
    else:
        dsg_s0, dsg_ds = np.ascontiguousarray(design.s0, float), float(design.ds)
        dsg_val = np.ascontiguousarray(design.values, float)
        dsg_curv = np.ascontiguousarray(design.curvature, float)
    sin_ptr, sin_ch, sin, *smp = track_arrays(p.excitation)
    case_of = np.repeat(np.arange(n), np.diff(sin_ptr))  # each component's case
    turn = (2.0 * np.pi / sin[:, SIN_WAVELENGTH])[:, None] * wsp[case_of, :, _LAG]
    sin = np.ascontiguousarray(np.concatenate(
        [sin, np.stack([np.cos(turn), np.sin(turn)], axis=-1).reshape(len(sin), 2 * nws)],
        axis=1))
    lag = np.asarray(model.body_lag, float)
    bodies = np.ascontiguousarray(np.stack([lag, np.asarray(model.body_h, float), body_m,
                                            body_jx, body_jz], axis=-1))
    cp[:, _CURVED] = np.asarray(model.curved, float)
    cp[:, _LAGREF] = lag.mean(axis=1)
    cp[:, _DSG0] = dsg_s0
    return _flatten(Arrays(
        model.nf, nws, af_ptr, af_col, af_val, ap_ptr, ap_col, ap_val,
        per_vehicle(model.minv, 1), wsp, cp,
        np.asarray(model.ws_y, np.int64), np.asarray(model.ws_psi, np.int64),
        sin_ptr, sin_ch, sin, *smp,
        per_vehicle(model.ff_k, 2), per_vehicle(model.ff_c, 2), ROOT_WIDTH, DAMPING_RAMP,
        float(load_tolerance), int(load_passes), nb, bodies, np.ascontiguousarray(idx),
        dsg_ds, dsg_val, dsg_curv, tab, ftab,
        # the climb contact's arrays in two fields (railforce.climb.vehicle.ClimbArrays, each
        # pair's rows read back by climb_pair): every field of Packed costs on every call
        np.concatenate([np.ravel(a).astype(float) for a in (clw, clr, clm, clh)]),
        np.concatenate([[clw.shape[0], clw.shape[3], clr.shape[3], clh.shape[2]],
                        np.ravel(cln)]).astype(np.int64),
    ))


_DTYPES = {"f": np.float64, "i": np.int64, "u": np.uint64}


def _flatten(a: Arrays) -> Packed:
    """:class:`Packed` of ``a``: its arrays one after the other in the buffer of their type,
    with their offsets and shapes in ``lay`` (:func:`arrays` reads them back)."""
    parts = {k: [] for k in _DTYPES}
    size = dict.fromkeys(_DTYPES, 0)
    lay = np.zeros((len(ARRAY_FIELDS), _LAY), np.int64)
    for k, (name, kind, ndim) in enumerate(ARRAY_FIELDS):
        v = np.asarray(getattr(a, name))
        if v.ndim != ndim or v.dtype != _DTYPES[kind]:
            raise TypeError(f"Packed: {name} is {v.dtype} {v.shape}, not {kind} of {ndim} axes")
        lay[k, 0] = size[kind]
        lay[k, 1:1 + ndim] = v.shape
        parts[kind].append(v.ravel())
        size[kind] += v.size
    buf = {k: np.ascontiguousarray(np.concatenate(parts[k]) if parts[k] else np.zeros(0),
                                   _DTYPES[k]) for k in _DTYPES}
    return Packed(int(a.nf), int(a.nws), int(a.nb), int(a.cp.shape[0]), int(a.load_passes),
                  float(a.root_width), float(a.ramp), float(a.load_tol), float(a.smp_ds),
                  float(a.dsg_ds), buf["f"], buf["i"], buf["u"], lay.ravel())


def unflatten(P: Packed) -> Arrays:
    """The :class:`Arrays` of a :class:`Packed` in Python (numpy views of its buffers), for
    inspection and tests; the compiled functions use :func:`arrays`."""
    buf = {"f": P.f, "i": P.i, "u": P.u}
    lay = P.lay.reshape(len(ARRAY_FIELDS), _LAY)
    views = {}
    for k, (name, kind, ndim) in enumerate(ARRAY_FIELDS):
        shape = tuple(int(d) for d in lay[k, 1:1 + ndim])
        o = int(lay[k, 0])
        views[name] = buf[kind][o:o + int(np.prod(shape))].reshape(shape)
    return Arrays(nf=P.nf, nws=P.nws, root_width=P.root_width, ramp=P.ramp,
                  load_tol=P.load_tol, load_passes=P.load_passes, nb=P.nb, smp_ds=P.smp_ds,
                  dsg_ds=P.dsg_ds, **views)


@jit_inline
def _v1(buf, lay, k):
    """Array ``k`` of ARRAY_FIELDS with 1 axis, a view of its buffer (``_v2`` etc.: 2-4)."""
    return view(buf, lay[_LAY * k], (lay[_LAY * k + 1],))


@jit_inline
def _v2(buf, lay, k):
    return view(buf, lay[_LAY * k], (lay[_LAY * k + 1], lay[_LAY * k + 2]))


@jit_inline
def _v3(buf, lay, k):
    return view(buf, lay[_LAY * k], (lay[_LAY * k + 1], lay[_LAY * k + 2], lay[_LAY * k + 3]))


@jit_inline
def _v4(buf, lay, k):
    return view(buf, lay[_LAY * k], (lay[_LAY * k + 1], lay[_LAY * k + 2], lay[_LAY * k + 3],
                                     lay[_LAY * k + 4]))


@jit_inline
def arrays(P):
    """The :class:`Arrays` of a :class:`Packed`: views of its buffers (no array is created;
    the caller keeps ``P`` alive), in the order of :data:`ARRAY_FIELDS`."""
    f, i, u, y = P.f, P.i, P.u, P.lay
    return Arrays(
        P.nf, P.nws, _v1(u, y, 0), _v1(u, y, 1), _v3(f, y, 2), _v1(u, y, 3), _v1(u, y, 4),
        _v3(f, y, 5), _v2(f, y, 6), _v3(f, y, 7), _v2(f, y, 8), _v1(i, y, 9), _v1(i, y, 10),
        _v1(i, y, 11), _v1(i, y, 12), _v2(f, y, 13), _v1(f, y, 14), P.smp_ds, _v3(f, y, 15),
        _v3(f, y, 16), _v3(f, y, 17), _v3(f, y, 18), P.root_width, P.ramp, P.load_tol,
        P.load_passes, P.nb, _v3(f, y, 19), _v2(i, y, 20), P.dsg_ds, _v3(f, y, 21),
        _v3(f, y, 22), _v3(f, y, 23), _v4(f, y, 24), _v1(f, y, 25), _v1(i, y, 26))


@jit_inline
def _scratch_offsets(P):
    """Where each part of the scratch starts in its buffer, and its end (:func:`scratch_views`
    gives the parts their shapes; a size that did not match a shape would fail there)."""
    nf, nws, nb, n = P.nf, P.nws, P.nb, P.n
    nu = P.i[P.lay[_LAY * _CLI] + 2]  # Arrays.cli[2]: the climb contact's rail grid
    o1 = 4 * nws
    o2 = o1 + 4 * nws
    o3 = o2 + 4 * nws
    o4 = o3 + 2 * nf + 4 * nws
    o5 = o4 + 2 * nws
    o6 = o5 + nf
    o7 = o6 + nws * _NWF * 2
    o8 = o7 + nws * len(WHEELSET_FIELDS)
    o9 = o8 + 2 * nf + 4 * nws
    o10 = o9 + nf
    o11 = o10 + 3 * (nb + 1) * 5
    o12 = o11 + 5 * nws
    o13 = o12 + max(nws, nb + 1)
    o14 = o13 + n * nws * 4
    o15 = o14 + nu + 2 * MAX_POINTS * N_REC + 6
    o16 = o15 + n * nws * 2
    return (0, o1, o2, o3, o4, o5, o6, o7, o8, o9, o10, o11, o12, o13, o14, o15, o16)


@jit
def scratch(P):
    """The work array of :func:`case_eval` (one per thread): one buffer, whose parts
    :func:`scratch_views` names (one array is passed on each call, not sixteen)."""
    o = _scratch_offsets(P)
    sb = np.zeros(o[16])
    # each case's and wheelset's sum(Y) of its last two evaluations: none yet
    sb[o[13]:o[14]] = np.nan
    return sb


@jit_inline
def scratch_views(P, sb):
    """The parts of the scratch ``sb`` of :func:`scratch`, as views:

    0-2 the rail positions, velocities and accelerations under each wheelset (nws, 4);
    3 ``big = [q, q', qp, qp']``; 4 the prescribed coordinates' suspension forces; 5 the
    accelerations (nf,); 6 the per-wheel outputs (nws, len(WHEEL_FIELDS), 2); 7 the
    per-wheelset outputs (nws, len(WHEELSET_FIELDS)); curved track: 8 the frame offsets
    ``[T, T']`` in the layout of big, 9 the inertial and gravity forces of the curve, 10 the
    design geometry at each body and at the reference point (value, d/ds, d2/ds2 of each
    channel), 11 per wheelset curvature, d2(cant angle)/ds2, widening, d(widening)/ds, cant
    angle; 12 track positions; 13 each case's and wheelset's sum(Y) of its last two
    evaluations at distinct times ``[t0, S0, t1, S1]``, the first guess of the next one's
    wheel loads (wheel.wheelset_contact; nan: none yet); 14 the climb contact's gap on a
    rail's grid, each wheel's contact regions, and the rail heads' displacements, rates and
    the wheels' lateral contact forces (read back by climb_buffers); 15 per case each wheel's
    derailed margin (the flange tip's height above its rail's crown, or the wheel's edge
    inside its gauge point) at the case's last evaluation: the integrator's derailed test
    reads dopri5's last stage's (kernel._derailed)."""
    nws, nb, n = P.nws, P.nb, P.n
    o = _scratch_offsets(P)
    return (view(sb, o[0], (nws, 4)), view(sb, o[1], (nws, 4)), view(sb, o[2], (nws, 4)),
            view(sb, o[3], (o[4] - o[3],)), view(sb, o[4], (o[5] - o[4],)),
            view(sb, o[5], (o[6] - o[5],)), view(sb, o[6], (nws, _NWF, 2)),
            view(sb, o[7], (nws, len(WHEELSET_FIELDS))), view(sb, o[8], (o[9] - o[8],)),
            view(sb, o[9], (o[10] - o[9],)), view(sb, o[10], (3, nb + 1, 5)),
            view(sb, o[11], (5, nws)), view(sb, o[12], (o[13] - o[12],)),
            view(sb, o[13], (n, nws, 4)), view(sb, o[14], (o[15] - o[14],)),
            view(sb, o[15], (n, nws, 2)))


#: Parts of the scratch by name (:func:`scratch_parts`).
ScratchParts = namedtuple("ScratchParts", "eta big qdd wheel wheelset warm margin")


@jit
def scratch_parts(P, sb):
    """Parts 0, 3, 5, 6, 7, 13 and 15 of the scratch ``sb``, those of :func:`scratch_views`,
    for the functions with numba's reference counts and for Python: the rail positions,
    ``big``, the accelerations, the per-wheel and per-wheelset outputs, the first guesses of
    the wheel loads and the derailed margins (:class:`ScratchParts`). scratch_views is
    inlined here, so its views are made with the reference counts of this function (a view
    *returned* by a function without them must not reach one that has them: it would release
    a reference it was never given)."""
    v = scratch_views(P, sb)
    return ScratchParts(v[0], v[3], v[5], v[6], v[7], v[13], v[15])


@jit_leaf
def curve_frames(c, t, packed, tbig, fcurve, dsg, wsd, pos):
    """The frames of a curved track (railforce.track.design) at time ``t`` for case ``c`` of
    the model ``packed`` (:class:`Packed`).

    Every body's coordinates are relative to the track frame at its own position
    ``s_b = v t - lag_b`` (the track's centre line at rail level, rolled by the cant). The
    suspension sees their differences: each frame's rigid offset relative to the frame at the
    car's reference point ``s_r`` (the mean of the bodies' positions), lateral
    ``Y(s_b) - Y(s_r) - H(s_r)(s_b - s_r) - h_b phi_t(s_b)`` (the chord of the curve and the roll
    of the body's centre of gravity at height h_b), roll ``phi_t(s_b)`` and yaw
    ``H(s_b) - H(s_r)``, with their rates, into ``tbig`` (the layout of ``big``). The curve's
    inertial and gravity forces on each free coordinate go to ``fcurve``: lateral
    ``-m (v^2 kappa + g phi_t) + m h v^2 phi_t''``, roll ``-J_x v^2 phi_t''``, yaw
    ``-J_z v^2 kappa'`` (the frame's centripetal acceleration, the component of gravity in the
    canted track plane, and the frame's angular accelerations). Left out: Coriolis terms
    (a frame rate times a small relative velocity), the second-order change of the vertical
    loads with the cant (cos phi_t, and the vertical part of the centripetal force), the
    gyroscopic moments of the wheelsets, and the gravitational stiffness of the static
    preloads under the frames' relative rotations (the offsets act through the elastic
    stiffness only).
    """
    P = arrays(packed)
    nf, nws = P.nf, P.nws
    v = P.cp[c, _V]
    for j in range(tbig.size):
        tbig[j] = 0.0
    for j in range(nf):
        fcurve[j] = 0.0
    nb = P.nb
    cp = P.cp[c]
    # the design geometry at every body and (row nb) at the reference point, in one call
    for b in range(nb):
        pos[b] = v * t - P.bodies[c, b, _BLAG]
    s_ref = v * t - cp[_LAGREF]
    pos[nb] = s_ref
    rows = pos[:nb + 1]
    dv, dd1, dd2 = dsg[0], dsg[1], dsg[2]
    for k in range(3):
        for b in range(nb + 1):
            for ch in range(5):
                dsg[k, b, ch] = 0.0
    add_spline(c, rows, cp[_DSG0], P.dsg_ds, P.dsg_val, P.dsg_curv, dv, dd1, dd2)
    kap_r, h_r, y_r = dv[nb, 0], dv[nb, 2], dv[nb, 3]
    npres = 2 * nws
    for b in range(nb):
        s_b = pos[b]
        kap, kap1 = dv[b, 0], dd1[b, 0]
        phi, phi1, phi2 = dv[b, 1], dd1[b, 1], dd2[b, 1]
        heading, lateral = dv[b, 2], dv[b, 3]
        h = P.bodies[c, b, _BH]
        d = s_b - s_ref
        ty = lateral - y_r - h_r * d - h * phi
        tyd = v * (heading - h_r - kap_r * d) - h * v * phi1
        iy, iphi = P.bidx[_IY, b], P.bidx[_IPHI, b]
        ipsi, pphi, iw = P.bidx[_IPSI, b], P.bidx[_PPHI, b], P.bidx[_IWS, b]
        if iy >= 0:
            tbig[iy] = ty
            tbig[nf + iy] = tyd
            m = P.bodies[c, b, _BM]
            fcurve[iy] = -m * (v * v * kap + GRAVITY * phi) + m * h * v * v * phi2
        if iphi >= 0:
            tbig[iphi] = phi
            tbig[nf + iphi] = v * phi1
            fcurve[iphi] = -P.bodies[c, b, _BJX] * v * v * phi2
        if pphi >= 0:
            tbig[2 * nf + pphi] = phi
            tbig[2 * nf + npres + pphi] = v * phi1
        if ipsi >= 0:
            tbig[ipsi] = heading - h_r
            tbig[nf + ipsi] = v * (kap - kap_r)
            fcurve[ipsi] = -P.bodies[c, b, _BJZ] * v * v * kap1
        if iw >= 0:
            wsd[0, iw] = kap
            wsd[1, iw] = phi2
            wsd[2, iw] = dv[b, 4]
            wsd[3, iw] = dd1[b, 4]
            wsd[4, iw] = phi


@jit_leaf
def _first_guess(wm, t):
    """The first guess of a wheelset's sum(Y) at time ``t`` from its last two evaluations
    ``wm = [t0, S0, t1, S1]`` (:func:`scratch`): the line through them, not further out than
    ten times their distance in time, else ``S1`` (nan before the first evaluation)."""
    t0, s0, t1, s1 = wm[0], wm[1], wm[2], wm[3]
    if abs(t - t1) <= 10.0 * abs(t1 - t0):
        return s1 + (s1 - s0) * ((t - t1) / (t1 - t0))
    return s1


@jit_leaf
def _remember(wm, t, s):
    """Keep a wheelset's converged sum(Y) ``s`` at time ``t`` for :func:`_first_guess` (a
    second evaluation at the same time replaces the first)."""
    if t != wm[2]:
        wm[0] = wm[2]
        wm[1] = wm[3]
        wm[2] = t
    wm[3] = s


@jit_leaf
def climb_pair(clf, cli, cs):
    """The climb contact's arrays of wheel-rail pair ``cs`` from Packed's ``clf``/``cli``:
    wheel (2, N_WHEEL_ROWS, nw), rail (2, N_RAIL_ROWS, nu), meta (N_META, 2), sizes (2, 2),
    hertz (7, nh), as in :class:`railforce.climb.vehicle.ClimbArrays` (views of Packed's
    arrays, which its caller keeps alive: no array is created)."""
    k, nw, nu, nh = cli[0], cli[1], cli[2], cli[3]
    sw, sr = 2 * N_WHEEL_ROWS * nw, 2 * N_RAIL_ROWS * nu
    o_r = k * sw
    o_m = o_r + k * sr
    o_h = o_m + k * 2 * N_META
    return (view(clf, cs * sw, (2, N_WHEEL_ROWS, nw)),
            view(clf, o_r + cs * sr, (2, N_RAIL_ROWS, nu)),
            view(clf, o_m + cs * 2 * N_META, (N_META, 2)),
            view(cli, 4 + cs * 4, (2, 2)),
            view(clf, o_h + cs * 7 * nh, (7, nh)))


@jit_leaf
def climb_buffers(cbuf, nu):
    """The climb contact's scratch in ``cbuf``: the gap on a rail's grid (nu), each wheel's
    contact regions (2, MAX_POINTS, N_REC), and the rail heads' displacements, rates and the
    wheels' lateral contact forces (3, 2)."""
    n_rec = 2 * MAX_POINTS * N_REC
    return (cbuf[:nu], cbuf[nu:nu + n_rec].reshape((2, MAX_POINTS, N_REC)),
            cbuf[nu + n_rec:nu + n_rec + 6].reshape((3, 2)))


@jit_leaf
def case_eval(c, t, x, packed, sb, full):
    """Accelerations of case ``c`` at time ``t`` [s] for its state ``x`` (2 nf,), with the
    model ``packed`` (:class:`Packed`).

    ``sb`` is the scratch of :func:`scratch`, whose parts :func:`scratch_views` names: the rail
    positions, velocities and accelerations under each wheelset go to parts 0-2 (nws, 4),
    ``[q, q', qp, qp']`` to part 3, the accelerations to part 5 (nf,). With ``full``, part 6
    (nws, len(WHEEL_FIELDS), 2) receives every per-wheel quantity and part 7
    (nws, len(WHEELSET_FIELDS)) the frame force (stiffness part, total), sum(Y) and the track
    position of each wheelset.
    """
    P = arrays(packed)
    nf, nws = P.nf, P.nws
    eta, vel, acc, big, fpres, qdd, wout, wsout, tbig, fcurve, dsg, wsd, pos, warm, cbuf, \
        margin = scratch_views(packed, sb)
    npres = P.ap_ptr.size - 1  # 2 nws, or 0 with free wheelsets (contact.model: climb)
    iv = c if P.af_val.shape[0] > 1 else 0
    v = P.cp[c, _V]
    curved = P.cp[c, _CURVED] != 0.0
    if curved:
        curve_frames(c, t, packed, tbig, fcurve, dsg, wsd, pos)
    # rail irregularity at each wheelset, Eq. (4), (5) and the sampled track; d/dt = v d/ds
    for i in range(nws):
        pos[i] = v * t - P.wsp[c, i, _LAG]
    # (the loop of railforce.track.compiled.rail_geometry, written here with scalar calls only:
    # a call with a dozen arrays per evaluation measured 0.4 us of a 2.5 us right-hand side)
    for i in range(nws):
        for ch in range(4):
            eta[i, ch] = 0.0
            vel[i, ch] = 0.0
            acc[i, ch] = 0.0
    for m in range(P.sin_ptr[c], P.sin_ptr[c + 1]):
        ch = P.sin_ch[m]
        k = 2.0 * math.pi / P.sin[m, SIN_WAVELENGTH]
        # the argument at wheelset i, k (v t - lag_i - start) + phase, is theta - k lag_i: one
        # sine and cosine for all wheelsets, turned by cos and sin of k lag_i (pack's columns)
        theta = k * (v * t - P.sin[m, SIN_START]) + P.sin[m, SIN_PHASE]
        st = math.sin(theta)
        ct = math.cos(theta)
        for i in range(nws):
            ca = P.sin[m, _SIN_TURN + 2 * i]
            sa = P.sin[m, _SIN_TURN + 2 * i + 1]
            e, g1, g2 = sinusoid_of(st * ca - ct * sa, ct * ca + st * sa, pos[i],
                                    P.sin[m, SIN_AMPLITUDE], k, P.sin[m, SIN_START],
                                    P.sin[m, SIN_FADE], P.sin[m, SIN_END])
            eta[i, ch] += e
            vel[i, ch] += g1
            acc[i, ch] += g2
    if P.smp_val.shape[1] > 0:
        add_spline(c, pos[:nws], P.smp_s0[c], P.smp_ds, P.smp_val, P.smp_curv, eta, vel, acc)
    for i in range(nws):
        if full:
            wsout[i, _S] = pos[i]
        if curved:  # gauge widening: each rail outward by half of it
            eta[i, 0] += 0.5 * wsd[2, i]
            eta[i, 1] -= 0.5 * wsd[2, i]
            vel[i, 0] += 0.5 * wsd[3, i]
            vel[i, 1] -= 0.5 * wsd[3, i]
        for ch in range(4):
            vel[i, ch] = vel[i, ch] * v
            acc[i, ch] = acc[i, ch] * (v * v)
    # big = [q, q', qp, qp']: each wheelset's prescribed vertical position (z_L + z_R) / 2 and
    # roll (z_L - z_R) / (2 S), and their rates
    for j in range(2 * nf):
        big[j] = x[j]
    # (with free wheelsets nothing is prescribed: the slots hold the wheelset's own z and phi,
    # for the outputs only)
    for i in range(nws):
        l0 = P.wsp[c, i, _L0]
        if npres == 0:
            iz, iph = int(P.wsp[c, i, _IZ]), int(P.wsp[c, i, _IPH])
            big[2 * nf + 2 * i] = x[iz]
            big[2 * nf + 2 * i + 1] = x[iph]
            big[2 * nf + 2 * nws + 2 * i] = x[nf + iz]
            big[2 * nf + 2 * nws + 2 * i + 1] = x[nf + iph]
            continue
        big[2 * nf + 2 * i] = 0.5 * (eta[i, 2] + eta[i, 3])
        big[2 * nf + 2 * i + 1] = (eta[i, 2] - eta[i, 3]) / (2.0 * l0)
        big[2 * nf + 2 * nws + 2 * i] = 0.5 * (vel[i, 2] + vel[i, 3])
        big[2 * nf + 2 * nws + 2 * i + 1] = (vel[i, 2] - vel[i, 3]) / (2.0 * l0)
    # suspension forces: f = -[K_ff C_ff K_fp C_fp] big, f_pres = -[K_pf C_pf K_pp C_pp] big
    _rows_times(P.af_ptr, P.af_col, P.af_val, iv, 0, big, qdd, 0, qdd)
    _rows_times(P.ap_ptr, P.ap_col, P.ap_val, iv, 0, big, fpres, 0, fpres)
    if curved:  # the frames' offsets through the elastic suspension, the curve's forces
        _rows_times(P.af_ptr, P.af_col, P.af_val, iv, 1, tbig, qdd, 1, fcurve)
        _rows_times(P.ap_ptr, P.ap_col, P.ap_val, iv, 1, tbig, fpres, 2, fpres)
    cp = P.cp[c]
    for i in range(nws):
        wp = P.wsp[c, i]
        l0 = wp[_L0]
        zdd = 0.5 * (acc[i, 2] + acc[i, 3])
        phidd = (acc[i, 2] - acc[i, 3]) / (2.0 * l0)
        iy, ipsi = P.ws_y[i], P.ws_psi[i]
        cs = int(wp[_CSET])
        if cs >= 0:  # contact.model: climb: the wheelset free on elastic profile contact
            iz, iph = int(wp[_IZ]), int(wp[_IPH])
            irl, irr = int(wp[_IRL]), int(wp[_IRR])
            # the wheelset's yaw rate in space: its own, and the curve's frame (v kappa)
            psid = x[nf + ipsi] + (v * wsd[0, i] if curved else 0.0)
            c_w, c_r, c_m, c_n, c_h = climb_pair(P.clf, P.cli, cs)
            cgap, crec, crail = climb_buffers(cbuf, P.cli[2])
            crail[0, 0] = x[irl]
            crail[0, 1] = x[irr]
            crail[1, 0] = x[nf + irl]
            crail[1, 1] = x[nf + irr]
            f_y, f_z, m_x, m_z = wheelset_climb(
                c_w, c_r, c_m, c_n, c_h, cp[_CLP:], x[iy],
                wp[_Z0] + x[iz], wp[_PHI0] + x[iph], x[ipsi], x[nf + iy], x[nf + iz],
                x[nf + iph], psid, v / wp[_RS], eta[i], vel[i], crail[0], crail[1], cgap,
                crec, wp[_Z0], wp[_PHI0], wout, i, full, margin[c, i], crail[2])
            qdd[iy] += f_y
            qdd[iz] += f_z - wp[_FZ0]  # the static loads balance gravity and the preloads
            qdd[iph] += m_x - wp[_MX0]
            qdd[ipsi] += m_z
            # each rail head carries its wheel's lateral force, -F_y, toward its field side
            # (+y on the left rail, -y on the right), less the static force its static place
            # carries
            qdd[irl] += -(crail[2, 0] - wp[_FY0L])
            qdd[irr] += crail[2, 1] - wp[_FY0R]
            if full:
                wsout[i, _SUMY] = f_y
            continue
        q_sum = wp[_MW] * zdd - fpres[2 * i]  # vertical equilibrium: dynamic Q_L + Q_R
        roll_load = wp[_JX] * phidd - fpres[2 * i + 1]  # roll equilibrium without contact
        kappa = 0.0
        if curved:  # the roll acceleration of the canted frame; the curvature's creepage
            roll_load += wp[_JX] * v * v * wsd[1, i]
            kappa = wsd[0, i]
        sum_y, m_z = wheelset_contact(
            x[iy], x[nf + iy], x[ipsi], x[nf + ipsi], eta[i, 0], eta[i, 1], vel[i, 0],
            vel[i, 1], q_sum, roll_load, kappa, wp[_R0:_R0 + N_WP], cp[:N_CP], P.root_width,
            P.ramp, P.load_tol, P.load_passes, P.tab, P.ftab, wout, i, full,
            _first_guess(warm[c, i], t))
        _remember(warm[c, i], t, sum_y)
        qdd[iy] += sum_y
        qdd[ipsi] += m_z
        if full:
            wsout[i, _SUMY] = sum_y
            for j in range(2):  # the climb contact's outputs only
                wout[i, W_LIFT, j] = math.nan
                wout[i, W_CONTACT_ANGLE, j] = math.nan
                wout[i, W_RAIL_SHIFT, j] = math.nan
    for r in range(nf):
        qdd[r] = qdd[r] * P.minv[iv, r]
    if full:
        # frame force, Eq. (3): rows on [q, qp] (stiffness) and [q', qp'] (dampers)
        for i in range(nws):
            a = 0.0
            b = 0.0
            for j in range(nf):
                a += P.ffk[iv, i, j] * x[j]
                b += P.ffc[iv, i, j] * x[nf + j]
            for j in range(npres):
                a += P.ffk[iv, i, nf + j] * big[2 * nf + j]
                b += P.ffc[iv, i, nf + j] * big[2 * nf + npres + j]
            if curved:  # the frames' offsets (the rows are elastic: no preload term)
                for j in range(nf):
                    a += P.ffk[iv, i, j] * tbig[j]
                    b += P.ffc[iv, i, j] * tbig[nf + j]
                for j in range(npres):
                    a += P.ffk[iv, i, nf + j] * tbig[2 * nf + j]
                    b += P.ffc[iv, i, nf + j] * tbig[2 * nf + npres + j]
            wsout[i, _FF] = a
            wsout[i, _FFT] = a + b
            kap = wsd[0, i] if curved else 0.0
            cant = wsd[4, i] if curved else 0.0
            wsout[i, _KAP] = kap
            wsout[i, _CANT] = cant
            sgn = 1.0 if kap > 0.0 else (-1.0 if kap < 0.0 else 0.0)
            wsout[i, _AU] = sgn * (v * v * kap + GRAVITY * cant)


@jit
def peak_values(wout, wsout, pk_out):
    """The PEAK_FIELDS of one case (``pk_out`` (len(PEAK_FIELDS), nws, 2)) from the full
    outputs of :func:`case_eval`."""
    for i in range(wout.shape[0]):
        for j in range(2):
            pk_out[0, i, j] = wsout[i, _FF]
            pk_out[1, i, j] = wsout[i, _FFT]
            pk_out[2, i, j] = wout[i, W_DIRECTING, j]
            pk_out[3, i, j] = wout[i, W_LATERAL, j]
            pk_out[4, i, j] = wout[i, W_WHEEL_LOAD, j]
            pk_out[5, i, j] = wout[i, W_WHEEL_LOAD, j]


@jit
def batch_eval(t, X, P, mode, out, outs, cases):
    """Cases ``cases`` (rows of ``X``) at time ``t``: ``mode`` 0 dX/dt into ``out``
    (n, 2 nf), 1 the accelerations into ``out`` (n, nf), 2 the PEAK_FIELDS into ``outs``
    (n, len(PEAK_FIELDS), nws, 2).

    One entry point for the three, so that numba compiles the kernel once, not three times.
    """
    sb = scratch(P)
    sc = scratch_parts(P, sb)
    nf = P.nf
    for g in range(X.shape[0]):
        case_eval(cases[g], t, X[g], P, sb, mode == 2)
        if mode == 0:
            for j in range(nf):
                out[g, j] = X[g, nf + j]
                out[g, nf + j] = sc.qdd[j]
        elif mode == 1:
            out[g] = sc.qdd
        else:
            peak_values(sc.wheel, sc.wheelset, outs[g])


@jit
def histories(t_out, X_out, P, qdd, eta, qp, wheel, wheelset):
    """Every output at the times ``t_out`` (T,) for the states ``X_out`` (T, n, 2 nf): the
    accelerations ``qdd`` (T, n, nf), the rail positions ``eta`` (T, n, nws, 4), the prescribed
    coordinates ``qp`` (T, n, 2 nws), ``wheel`` (T, n, len(WHEEL_FIELDS), nws, 2) and
    ``wheelset`` (T, n, len(WHEELSET_FIELDS), nws)."""
    sb = scratch(P)
    sc = scratch_parts(P, sb)
    nf, nws = P.nf, P.nws
    for k in range(t_out.size):
        for c in range(X_out.shape[1]):
            case_eval(c, t_out[k], X_out[k, c], P, sb, True)
            qdd[k, c] = sc.qdd
            eta[k, c] = sc.eta
            for j in range(2 * nws):
                qp[k, c, j] = sc.big[2 * nf + j]
            for i in range(nws):
                for f in range(_NWF):
                    wheel[k, c, f, i, 0] = sc.wheel[i, f, 0]
                    wheel[k, c, f, i, 1] = sc.wheel[i, f, 1]
                for f in range(len(WHEELSET_FIELDS)):
                    wheelset[k, c, f, i] = sc.wheelset[i, f]
