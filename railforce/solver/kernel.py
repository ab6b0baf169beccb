"""The compiled integrators of a batch, over the one right-hand side of :mod:`railforce.solver.rhs`.

:class:`FastBatchedModel` is built from the same :class:`~railforce.vehicle.VehicleModel` and
:class:`~railforce.solver.BatchParameters` as :class:`~railforce.solver.BatchedModel` and has
its ``rhs(t, X)`` and ``evaluate(t, X, full=False)``: the physics is written once, in
:func:`railforce.solver.rhs.case_eval` (contact: :mod:`railforce.contact.wheel`, track:
:mod:`railforce.track.compiled`), and called by the integrators here, by the output evaluation
and by the stability analysis alike. An independent vectorised numpy formulation of the same
equations lives in the tests (tests/reference_model.py) and checks this one to round-off.

:meth:`FastBatchedModel.integrate` runs the Dormand-Prince 5(4) loop of
:func:`railforce.solver.integrate` compiled: the same coefficients, error norm (RMS per case,
the worst case of a group governs), step-size rule, landing on output times and divergence
checks, so for one group of all cases the states equal those of ``integrate(model.rhs, ...)``
to round-off. The cases can be split into *groups*, each with its own step control: a group
of one case steps only as finely as that case needs (the default), :func:`group_by_speed`
forms groups of similar speed. Groups run in threads (the compiled code releases the GIL).

With ``store_states=False`` nothing of the histories is kept: only running extremes of the
forces at the output times (:class:`PeakSummary`), so a large batch needs memory for its
states only.

numba is a dependency of railforce; where it cannot be imported, ``FastBatchedModel`` with
``backend="auto"`` runs railforce's Python integrator around the same right-hand side, itself
plain Python then (same results, much slower), and ``backend="numba"`` raises an ImportError
that says how to install it.
"""

from __future__ import annotations

import math
import os
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field

import numpy as np

from railforce._jit import HAVE_NUMBA, jit_leaf
from railforce._jit import jit as _jit
from railforce.errors import SolverError
from railforce.solver.integrators import (
    _A,
    _C,
    _E,
    IntegrationResult,
    _check,
    integrate,
)
from railforce.solver.model import _NO_OUTS, BatchedModel, BatchParameters
from railforce.solver.rhs import (
    _CSET,
    PEAK_FIELDS,
    arrays,
    batch_eval,
    case_eval,
    peak_values,
    scratch,
    scratch_parts,
    scratch_views,
)

njit = _jit  # railforce's compile options (railforce._jit.jit)


__all__ = [
    "HAVE_NUMBA",
    "FastBatchedModel",
    "FastIntegrationResult",
    "PeakSummary",
    "group_by_speed",
    "subset_parameters",
]

# Dormand-Prince tableau as one array (row i: the weights of stages 0..i-1 for stage i)
_A_MAT = np.zeros((7, 7))
for _i, _row in enumerate(_A):
    _A_MAT[_i, : len(_row)] = _row
_C_VEC = np.asarray(_C, float)
_E_VEC = np.asarray(_E, float)


# ----------------------------------------------------------------------------------------
# parameters, groups
# ----------------------------------------------------------------------------------------
def subset_parameters(params: BatchParameters, idx) -> BatchParameters:
    """The parameters of the cases ``idx`` (in that order), excitation included."""
    idx = np.asarray(idx, int)
    sub = params.excitation.subset(idx)  # a SinusoidSet or a CombinedExcitation
    return BatchParameters(
        speed=params.speed[idx], creep=params.creep.subset(idx),
        clearance=params.clearance[idx], rail_stiffness=params.rail_stiffness[idx],
        rail_damping=params.rail_damping[idx], excitation=sub,
        design=None if params.design is None else params.design.subset(idx),
        contact_tables=(None if params.contact_tables is None
                        else params.contact_tables.subset(idx)),
    )


def group_by_speed(speed, ratio=1.5, max_size=None) -> list[np.ndarray]:
    """Split cases into groups of similar speed, for integrators with one step per group.

    The creep damping ``K / v`` makes slow cases stiff: in a group with a common step the
    slowest case sets the step of all. Cases are sorted by speed and a new group starts when
    the speed exceeds ``ratio`` times the slowest speed of the current group (or the group has
    ``max_size`` cases). Returns the case indices of each group, slowest group first.

    For the compiled core a group per case (``groups=None`` in
    :meth:`FastBatchedModel.integrate`) is fastest: batching there buys nothing, while a common
    step pays for the hardest moment of every case. Grouping pays for the numpy path, whose
    cost per step is mostly Python overhead shared by the group.
    """
    speed = np.asarray(speed, float)
    if ratio <= 1.0:
        raise ValueError("ratio must be > 1")
    order = np.argsort(speed, kind="stable")
    groups, current, v_low = [], [], None
    for i in order:
        if current and (speed[i] > ratio * v_low or (max_size and len(current) >= max_size)):
            groups.append(np.array(current))
            current = []
        if not current:
            v_low = speed[i]
        current.append(int(i))
    if current:
        groups.append(np.array(current))
    return groups


# ----------------------------------------------------------------------------------------
# compiled integrators over one group of cases (the step is common to the group).
# Each calls the kernel from one place only (stages in a loop): every call site would be
# another inlined copy of the kernel for LLVM to optimise, and compile time grows with them.
# The functions called per evaluation that take arrays and make none are compiled without
# reference counting (railforce._jit.jit_leaf). The dopri5 loop calls case_eval itself, not
# through _group_rhs: each level of calls passes the model and the scratch again (some 400
# words on the stack per call while they were 40-odd arrays; three buffers and one since
# rhs.Packed became flat, docs/performance.md section 5.6).
# ----------------------------------------------------------------------------------------
@jit_leaf
def _group_rhs(cases, t, Xg, P, out, sb):
    nf = P.nf
    qdd = scratch_views(P, sb)[5]
    for g in range(cases.size):
        case_eval(cases[g], t, Xg[g], P, sb, False)
        for j in range(nf):
            out[g, j] = Xg[g, nf + j]
            out[g, nf + j] = qdd[j]


@njit
def _bad_case(X, limit):
    """Index of the first case with a non-finite or exploding state, -1 if none (_check)."""
    for g in range(X.shape[0]):
        for j in range(X.shape[1]):
            a = X[g, j]
            if not np.isfinite(a) or abs(a) > limit:
                return g
    return -1


@njit
def _record(t, cases, X, P, peaks, t_start, sb):
    """At an output time: update the running extremes. The integrators call it only when
    there are extremes to keep: a call of this njit function reference-counts ``P`` and the
    scratch (about 50 arrays until they became four buffers, docs/performance.md sections 5
    and 5.6): about 3 % of the benchmark's case when it was called at every output time to
    store the states."""
    outs = np.empty((len(PEAK_FIELDS), P.nws, 2))
    sc = scratch_parts(P, sb)
    for g in range(cases.size):
        if t < t_start[g]:
            continue
        case_eval(cases[g], t, X[g], P, sb, True)
        peak_values(sc.wheel, sc.wheelset, outs)
        pk = peaks[g]
        for i in range(P.nws):
            for j in range(2):
                for q in range(4):
                    a = abs(outs[q, i, j])
                    if a > pk[q, i, j]:
                        pk[q, i, j] = a
                if outs[4, i, j] > pk[4, i, j]:
                    pk[4, i, j] = outs[4, i, j]
                if -outs[5, i, j] > pk[5, i, j]:  # the minimum is kept negated
                    pk[5, i, j] = -outs[5, i, j]


#: status of a group whose case derailed (contact.model: climb): not an error, the run ends
DERAILED = 3


@jit_leaf
def _on_climb(cases, P):
    """Whether a case of the group is on the climb contact (contact.model: climb), whose
    derailed test runs after each accepted step. The other models skip the test's call: as
    an njit function (it took ``P`` and the scratch, then about 50 arrays, each
    reference-counted on entry and exit: docs/performance.md, section 5) it cost 4-5 % of the
    benchmark's case on the conicity model, where the test has nothing to do."""
    wsp = arrays(P).wsp
    for g in range(cases.size):
        if wsp[cases[g], 0, _CSET] >= 0.0:
            return True
    return False


@jit_leaf
def _derailed(cases, t, X, P, sb, stats, k, tmp, evaluate):
    """Index (in the group) of the first case on the climb contact in which a wheel has
    derailed at ``t`` (a positive margin, railforce.climb.vehicle.wheelset_climb), -1 if none;
    the wheelset, the side and the output index ``k`` being integrated toward go to
    ``stats[8:11]``. The margins are each case's from its last evaluation (part 15 of the
    scratch, per case): dopri5's last stage is evaluated at the accepted state (FSAL), so it passes
    ``evaluate=False``; RK4 (``evaluate=True``) evaluates the state ``X`` first, through
    _group_rhs (one case at a time: no other inlined copy of the kernel)."""
    margin = scratch_views(P, sb)[15]
    wsp = arrays(P).wsp
    for g in range(cases.size):
        c = cases[g]
        if wsp[c, 0, _CSET] < 0.0:
            continue
        if evaluate:
            _group_rhs(cases[g:g + 1], t, X[g:g + 1], P, tmp, sb)
        for i in range(P.nws):
            for j in range(2):
                if margin[c, i, j] > 0.0:
                    stats[8] = i
                    stats[9] = j
                    stats[10] = k
                    return g
    return -1


@njit
def _fail(stats, state, code, case, t, h):
    stats[5] = code
    stats[6] = case
    stats[7] = t
    state[0] = t
    state[1] = h
    return code


@njit
def _dopri5_chunk(cases, t_out, k0, k1, X, K, state, rtol, atol, max_step, limit, P,
                  store, peaks, t_start, stats, sb):
    """Outputs ``k0 .. k1-1`` of the Dormand-Prince loop of integrators._dopri5, compiled.

    ``X`` (ng, ns) and ``K`` (7, ng, ns) carry the state and the stages between chunks
    (before output 0 the caller puts f(t0, X0) into ``K[0]``); ``state`` = [t, h].
    ``stats`` = [steps, rejected, rhs evaluations, min step, max step, status (0 ok,
    1 diverged, 2 step underflow), failing case (in the group), time]. Returns the status.
    """
    ng, ns = X.shape
    nf = P.nf
    qdd = scratch_parts(P, sb).qdd
    Xi = np.empty((ng, ns))
    acc = np.empty(ns)
    t = state[0]
    h = state[1]
    climb = _on_climb(cases, P)
    for k in range(k0, k1):
        if k == 0:
            t = t_out[0]
            h = min(max_step, 1e-4)
        t_end = t_out[k]
        while k > 0 and t < t_end - 1e-12 * max(1.0, abs(t_end)):
            h_try = min(h, max_step)
            last = t + h_try >= t_end - 1e-12
            if last:
                h_try = t_end - t
            for i in range(1, 7):
                for g in range(ng):
                    # sum_m A[i, m] K[m] in the order of m for each j, the loop over j
                    # innermost so that it runs on vectors (section 5.6)
                    for j in range(ns):
                        acc[j] = 0.0
                    for m in range(i):
                        a = _A_MAT[i, m]
                        for j in range(ns):
                            acc[j] += a * K[m, g, j]
                    for j in range(ns):
                        Xi[g, j] = X[g, j] + h_try * acc[j]
                # (_group_rhs written out: each call passes P and the scratch, and one level
                # of it was 5 % of the time while they were 40-odd arrays)
                ti = t + _C_VEC[i] * h_try
                for g in range(ng):
                    case_eval(cases[g], ti, Xi[g], P, sb, False)
                    for j in range(nf):
                        K[i, g, j] = Xi[g, nf + j]
                        K[i, g, nf + j] = qdd[j]
            stats[2] += 6
            # X_new = Xi (FSAL); error norm: RMS per case, the worst case governs
            err = 0.0
            for g in range(ng):
                for j in range(ns):
                    acc[j] = 0.0
                for m in range(7):
                    a = _E_VEC[m]
                    for j in range(ns):
                        acc[j] += a * K[m, g, j]
                for j in range(ns):
                    e = h_try * acc[j]
                    scale = atol + rtol * max(abs(X[g, j]), abs(Xi[g, j]))
                    acc[j] = (e / scale) ** 2
                acc_e = 0.0
                for j in range(ns):  # the sum in the order of j
                    acc_e += acc[j]
                eg = math.sqrt(acc_e / ns)
                if eg > err or math.isnan(eg):  # max; a NaN stays (as np.max)
                    err = eg
            if not np.isfinite(err):
                bad = _bad_case(Xi, limit)
                if bad >= 0:
                    return _fail(stats, state, 1, bad, t + h_try, h)
                err = 1e10
            if err <= 1.0:
                t = t_end if last else t + h_try
                X[:, :] = Xi
                K[0] = K[6]
                stats[0] += 1
                stats[3] = min(stats[3], h_try)
                stats[4] = max(stats[4], h_try)
                bad = _bad_case(X, limit)
                if bad >= 0:
                    return _fail(stats, state, 1, bad, t, h)
                if climb:  # the margins of stage 6, evaluated at the accepted X (FSAL)
                    bad = _derailed(cases, t, X, P, sb, stats, k, Xi[:1], False)
                    if bad >= 0:
                        return _fail(stats, state, DERAILED, bad, t, h)
                factor = min(5.0, 0.9 * err**-0.2) if err > 0 else 5.0
                if not last:
                    h = h_try * factor
                else:
                    h = max(h, h_try * factor)
            else:
                stats[1] += 1
                h = h_try * max(0.2, 0.9 * err**-0.2)
                if h < 1e-12:
                    return _fail(stats, state, 2, -1, t, h)
        if store.shape[0] > 0:
            store[k - k0] = X
        if peaks.shape[0] > 0:
            _record(t, cases, X, P, peaks, t_start, sb)
    state[0] = t
    state[1] = h
    return 0


@njit
def _rk4_chunk(cases, t_out, k0, k1, X, K, state, h0, limit, P, store, peaks, t_start, stats,
               sb):
    """Outputs ``k0 .. k1-1`` of integrators._rk4, compiled (``K`` is (4, ng, ns) scratch)."""
    ng, ns = X.shape
    Xs = np.empty((ng, ns))
    t = state[0]
    climb = _on_climb(cases, P)
    for k in range(k0, k1):
        if k == 0:
            t = t_out[0]
        else:
            span = t_out[k] - t
            m = max(1, int(math.ceil(span / h0 - 1e-9)))
            h = span / m
            for _ in range(m):
                for i in range(4):  # k1 = f(t, X), k2 = f(t + h/2, X + h/2 k1), ...
                    if i == 0:
                        Xs[:, :] = X
                        ti = t
                    elif i < 3:
                        for g in range(ng):
                            for j in range(ns):
                                Xs[g, j] = X[g, j] + h / 2 * K[i - 1, g, j]
                        ti = t + h / 2
                    else:
                        for g in range(ng):
                            for j in range(ns):
                                Xs[g, j] = X[g, j] + h * K[2, g, j]
                        ti = t + h
                    _group_rhs(cases, ti, Xs, P, K[i], sb)
                for g in range(ng):
                    for j in range(ns):
                        X[g, j] = X[g, j] + h / 6 * (K[0, g, j] + 2 * K[1, g, j]
                                                     + 2 * K[2, g, j] + K[3, g, j])
                t += h
                stats[0] += 1
                stats[2] += 4
                bad = _bad_case(X, limit)
                if bad >= 0:
                    return _fail(stats, state, 1, bad, t, 0.0)
                if climb:
                    bad = _derailed(cases, t, X, P, sb, stats, k, Xs[:1], True)
                    if bad >= 0:
                        return _fail(stats, state, DERAILED, bad, t, 0.0)
            t = t_out[k]
        if store.shape[0] > 0:
            store[k - k0] = X
        if peaks.shape[0] > 0:
            _record(t, cases, X, P, peaks, t_start, sb)
    state[0] = t
    return 0


@njit
def _integrate_chunk(rk4, cases, t_out, k0, k1, X, K, state, rtol, atol, max_step, h0, limit,
                     P, store, peaks, t_start, stats):
    """The one compiled entry point of both integrators."""
    sb = scratch(P)
    if rk4:
        return _rk4_chunk(cases, t_out, k0, k1, X, K, state, h0, limit, P, store, peaks,
                          t_start, stats, sb)
    return _dopri5_chunk(cases, t_out, k0, k1, X, K, state, rtol, atol, max_step, limit, P,
                         store, peaks, t_start, stats, sb)


# ----------------------------------------------------------------------------------------
# results
# ----------------------------------------------------------------------------------------
def _new_peaks(n, nws):
    """Running extremes before the first sample: 0 for magnitudes, -inf for the wheel loads
    (kept as max Q and max -Q)."""
    peaks = np.zeros((n, len(PEAK_FIELDS), nws, 2))
    peaks[:, 4:] = -np.inf
    return peaks


@dataclass
class PeakSummary:
    """Running extremes over the output times inside each case's window.

    All arrays have the case on axis 0 [N]:

    frame_force_max : (n, nws) max |frame force (3)| (primary lateral springs)
    frame_force_total_max : (n, nws) max |frame force with the primary lateral dampers|
    directing_force_max : (n, nws, 2) max flange normal force N = H / sin(gamma_1), left, right
    lateral_force_max : (n, nws, 2) max |Y| of each wheel
    wheel_load_max, wheel_load_min : (n, nws, 2) (-inf / inf when no sample counted)
    t_start : (n,) [s] first time that counts in each case
    """

    frame_force_max: np.ndarray
    frame_force_total_max: np.ndarray
    directing_force_max: np.ndarray
    lateral_force_max: np.ndarray
    wheel_load_max: np.ndarray
    wheel_load_min: np.ndarray
    t_start: np.ndarray

    @classmethod
    def from_running(cls, peaks, t_start):
        return cls(
            frame_force_max=peaks[:, 0, :, 0].copy(),
            frame_force_total_max=peaks[:, 1, :, 0].copy(),
            directing_force_max=peaks[:, 2].copy(),
            lateral_force_max=peaks[:, 3].copy(),
            wheel_load_max=peaks[:, 4].copy(),
            wheel_load_min=-peaks[:, 5],
            t_start=np.asarray(t_start, float).copy(),
        )


@dataclass
class FastIntegrationResult(IntegrationResult):
    """:class:`IntegrationResult` of the compiled integrator, with per-group counts.

    ``X`` is ``None`` when the states were not stored (``store_states=False``); ``X_final``
    holds the states at the last output time. ``summary`` holds the running extremes when they
    were asked for. ``group_stats`` has one row per group: steps, rejected steps, right-hand
    side evaluations, smallest and largest step [s], number of cases.
    """

    X_final: np.ndarray | None = None
    summary: PeakSummary | None = None
    #: case index -> where a flange tip passed its rail's crown (contact.model: climb): time
    #: ``t_s``, ``wheelset`` (running order) and ``side`` (0 left, 1 right), and ``outputs``
    #: the number of output times reached before (the states after are NaN)
    derailed: dict = field(default_factory=dict)
    groups: list = field(default_factory=list)
    group_stats: np.ndarray | None = None


# ----------------------------------------------------------------------------------------
# the model
# ----------------------------------------------------------------------------------------
class FastBatchedModel:
    """:class:`BatchedModel` with the compiled integrator.

    Same constructor and the same ``rhs(t, X)`` / ``evaluate(t, X, full=False)`` (those of
    :attr:`reference`, the :class:`BatchedModel` itself: one right-hand side). ``backend``:
    ``"auto"`` (the compiled integrator if numba can be imported), ``"numba"`` (error without
    it) or ``"numpy"`` (railforce's Python integrator, :func:`railforce.solver.integrate`,
    around the same right-hand side: the same states to round-off, slower).
    """

    def __init__(self, vehicles, params: BatchParameters, *, backend: str = "auto"):
        if backend not in ("auto", "numba", "numpy"):
            raise ValueError(f"unknown backend {backend!r}")
        if backend == "numba" and not HAVE_NUMBA:
            raise ImportError(
                "the fast core needs numba (a railforce dependency): pip install numba, "
                "or use backend='auto' / the numpy BatchedModel"
            )
        self.reference = BatchedModel(vehicles, params)
        self._vehicles = list(vehicles) if isinstance(vehicles, list | tuple) else [vehicles]
        self.params = params
        self.vehicle = self.reference.vehicle
        self.n, self.nf, self.nws = self.reference.n, self.reference.nf, self.reference.nws
        self.compiled = HAVE_NUMBA and backend != "numpy"
        self.backend = "numba" if self.compiled else "numpy"

    @property
    def _packed(self):
        return self.reference.packed

    # -- the same interface as BatchedModel ------------------------------------------------
    def rhs(self, t, X):
        """dX/dt of shape ``(n, 2 nf)``."""
        return self.reference.rhs(t, X)

    def evaluate(self, t, X, full=False):
        """Accelerations; with ``full``, the dict of every force (:meth:`BatchedModel.evaluate`)."""
        return self.reference.evaluate(t, X, full=full)

    def outputs(self, t, X):
        """The summary quantities of every case, ``(n, len(PEAK_FIELDS), nws, 2)`` [N]."""
        X = np.ascontiguousarray(X, float)
        out = np.zeros((X.shape[0], len(PEAK_FIELDS), self.nws, 2))
        batch_eval(float(t), X, self._packed, 2, np.empty((0, 0)), out, np.arange(X.shape[0]))
        return out

    # -- the compiled integrator ---------------------------------------------------------
    def integrate(self, X0, t_out, *, method="dopri5", rtol=1e-6, atol=1e-9, max_step=1e-3,
                  fixed_step=2e-4, divergence_limit=1e3, position=None, on_output=None,
                  groups=None, store_states=True, summary_start=None, workers=None,
                  chunk=256) -> FastIntegrationResult:
        """Integrate all cases; arguments as :func:`railforce.solver.integrate`, plus:

        groups : list of index arrays, each integrated with one common step (as
            ``integrate`` does for a whole batch); ``None``: every case its own step.
            ``[np.arange(n)]`` reproduces ``integrate(model.rhs, ...)`` to round-off.
        store_states : keep ``X`` at every output time (``(n_out, n, 2 nf)``); ``False``
            keeps only the final states and the summary (memory independent of duration).
        summary_start : ``None`` for no summary, else per-case (or scalar) time [s] from which
            output samples count in :class:`PeakSummary`.
        workers : threads over groups (default: the number of CPUs).
        on_output : ``on_output(k, t, X)`` as in ``integrate`` (needs ``store_states`` and a
            single group); it is called in order, after each chunk of ``chunk`` outputs.
        """
        t_out = np.ascontiguousarray(t_out, float)
        X0 = np.array(X0, float)
        n, ns = X0.shape
        if n != self.n or ns != 2 * self.nf:
            raise ValueError(f"X0 must have shape ({self.n}, {2 * self.nf})")
        if method not in ("dopri5", "rk4"):
            raise ValueError(f"unknown method {method!r}")
        groups = ([np.array([i]) for i in range(n)] if groups is None
                  else [np.asarray(g, np.int64) for g in groups])
        flat = np.sort(np.concatenate(groups)) if groups else np.zeros(0, int)
        if flat.size != n or np.any(flat != np.arange(n)):
            raise ValueError("groups must partition the cases 0..n-1")
        if on_output is not None and (len(groups) != 1 or not store_states):
            raise ValueError("on_output needs store_states=True and a single group")
        if not self.compiled:
            return self._integrate_numpy(X0, t_out, groups, method, rtol, atol, max_step,
                                         fixed_step, divergence_limit, position, on_output,
                                         store_states, summary_start)
        n_out = t_out.size
        want_summary = summary_start is not None
        t_start = (np.broadcast_to(np.asarray(summary_start, float), (n,)).copy()
                   if want_summary else np.zeros(n))
        out = np.empty((n_out, n, ns)) if store_states else None
        peaks = _new_peaks(n if want_summary else 0, self.nws)
        X_final = np.empty((n, ns))
        stats = np.zeros((len(groups), 11))
        stats[:, 3] = np.inf
        P = self._packed
        wall = time.perf_counter()

        def run(gi):
            idx = groups[gi]
            Xg = np.ascontiguousarray(X0[idx])
            K = np.zeros((7 if method == "dopri5" else 4, idx.size, ns))
            state = np.array([t_out[0], 0.0])
            st = stats[gi]
            if method == "dopri5":  # K[0] = f(t0, X0), as integrators._dopri5 starts
                batch_eval(t_out[0], Xg, P, 0, K[0], _NO_OUTS, idx)
                st[2] += 1
            pk = np.ascontiguousarray(peaks[idx]) if want_summary else peaks
            ts = np.ascontiguousarray(t_start[idx])
            step = chunk if on_output is not None else n_out
            for k0 in range(0, n_out, step):
                k1 = min(n_out, k0 + step)
                store = (np.empty((k1 - k0, idx.size, ns)) if store_states
                         else np.empty((0, idx.size, ns)))
                status = _integrate_chunk(method == "rk4", idx, t_out, k0, k1, Xg, K, state,
                                          rtol, atol, max_step, fixed_step, divergence_limit,
                                          P, store, pk, ts, st)
                if store_states:
                    out[k0:k1, idx] = store
                if status == DERAILED and store_states:  # the outputs not reached
                    out[int(st[10]):, idx] = np.nan
                if status:
                    return status
                if on_output is not None:
                    for k in range(k0, k1):
                        on_output(k, t_out[k], out[k])
            X_final[idx] = Xg
            if want_summary:
                peaks[idx] = pk
            return 0

        workers = workers or os.cpu_count() or 1
        if workers > 1 and len(groups) > 1:
            # biggest groups first, handed out dynamically to the threads
            order = sorted(range(len(groups)), key=lambda g: -groups[g].size)
            with ThreadPoolExecutor(max_workers=workers) as pool:
                status = list(pool.map(run, order))
            status = dict(zip(order, status, strict=True))
        else:
            status = {g: run(g) for g in range(len(groups))}
        wall = time.perf_counter() - wall
        derailed = {}
        for gi in range(len(groups)):
            if status[gi] == DERAILED:  # a result, not an error: the run ends there
                st = stats[gi]
                derailed[int(groups[gi][int(st[6])])] = dict(
                    t_s=float(st[7]), wheelset=int(st[8]), side=int(st[9]),
                    outputs=int(st[10]))
            elif status[gi]:
                self._raise(status[gi], groups[gi], stats[gi], divergence_limit, position)
        res = FastIntegrationResult(t_out, out, {}, X_final=X_final, groups=groups)
        res.derailed = derailed
        res.group_stats = np.column_stack([stats[:, :5], [g.size for g in groups]])
        res.steps = int(stats[:, 0].sum())
        res.rejected = int(stats[:, 1].sum())
        res.rhs_evaluations = int(stats[:, 2].sum())
        res.wall_time = wall
        if method == "dopri5":
            res.min_step = float(stats[:, 3].min())
            res.max_step_taken = float(stats[:, 4].max())
            res.settings = {"method": "dopri5", "rtol": float(rtol), "atol": float(atol),
                            "max_step_s": float(max_step)}
        else:
            res.settings = {"method": "rk4", "step_s": float(fixed_step)}
        res.settings.update(steps=res.steps, rejected_steps=res.rejected,
                            rhs_evaluations=res.rhs_evaluations, backend="numba",
                            step_groups=len(groups))
        if method == "dopri5":
            res.settings.update(min_step_s=res.min_step, max_step_taken_s=res.max_step_taken)
        if want_summary:
            res.summary = PeakSummary.from_running(peaks, t_start)
        return res

    @staticmethod
    def _raise(status, idx, st, limit, position):
        t = float(st[7])
        if status == 2:
            raise SolverError("step size underflow: the solution changes faster than the "
                              "integrator can follow", time=t)
        case = int(idx[int(st[6])])
        Xbad = np.full((case + 1, 1), np.nan)  # reuse _check's message for the failing case
        Xbad[:case] = 0.0
        _check(Xbad, t, limit, position)

    def _integrate_numpy(self, X0, t_out, groups, method, rtol, atol, max_step, fixed_step,
                         limit, position, on_output, store_states, summary_start):
        """The same service on the numpy reference path (numba absent or backend='numpy')."""
        n, ns = X0.shape
        want_summary = summary_start is not None
        t_start = np.broadcast_to(np.asarray(summary_start if want_summary else 0.0, float),
                                  (n,)).copy()
        peaks = _new_peaks(n, self.nws)
        out = np.empty((t_out.size, n, ns)) if store_states else None
        X_final = np.empty((n, ns))
        res_all = FastIntegrationResult(t_out, out, {}, X_final=X_final, groups=groups)
        rows = []
        wall = time.perf_counter()
        for idx in groups:
            vehicles = (self._vehicles[0] if len(self._vehicles) == 1
                        else [self._vehicles[i] for i in idx])
            sub = FastBatchedModel(vehicles, subset_parameters(self.params, idx),
                                   backend="numpy")

            def on_out(k, t, X, idx=idx, sub=sub):
                if want_summary:
                    o = sub.outputs(t, X)
                    win = t >= t_start[idx]
                    pk = peaks[idx]
                    a = np.abs(o[:, :4])
                    pk[win, :4] = np.maximum(pk[win, :4], a[win])
                    pk[win, 4] = np.maximum(pk[win, 4], o[win, 4])
                    pk[win, 5] = np.maximum(pk[win, 5], -o[win, 5])
                    peaks[idx] = pk
                if on_output is not None:
                    on_output(k, t, X)

            on_out(0, t_out[0], X0[idx])
            r = integrate(sub.reference.rhs, X0[idx], t_out, method=method, rtol=rtol,
                          atol=atol, max_step=max_step, fixed_step=fixed_step,
                          divergence_limit=limit, position=position, on_output=on_out)
            if store_states:
                out[:, idx] = r.X
            X_final[idx] = r.X[-1]
            rows.append([r.steps, r.rejected, r.rhs_evaluations, r.min_step,
                         r.max_step_taken, idx.size])
        res_all.wall_time = time.perf_counter() - wall
        res_all.group_stats = np.array(rows, float)
        res_all.steps = int(res_all.group_stats[:, 0].sum())
        res_all.rejected = int(res_all.group_stats[:, 1].sum())
        res_all.rhs_evaluations = int(res_all.group_stats[:, 2].sum())
        res_all.settings = {"method": method, "backend": "numpy", "step_groups": len(groups),
                            "steps": res_all.steps, "rejected_steps": res_all.rejected,
                            "rhs_evaluations": res_all.rhs_evaluations}
        # the tolerances or the step, as the compiled path reports them
        res_all.settings.update({"rtol": float(rtol), "atol": float(atol),
                                 "max_step_s": float(max_step)} if method == "dopri5"
                                else {"step_s": float(fixed_step)})
        if want_summary:
            res_all.summary = PeakSummary.from_running(peaks, t_start)
        return res_all
