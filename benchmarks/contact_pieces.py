"""Where the profile contact's right-hand side spends its time: a compiled micro-benchmark.

    python benchmarks/contact_pieces.py [--repeat 7]

The benchmark's case (a) of benchmarks/run.py (DPKr-2, 30 m/s, 6 mm lateral sinusoid, 10 s,
dopri5 rtol 1e-6, max step 1 ms) under Kalker + Polach with the production contact tables of
samples/dpkr2-profiles.yaml (GOST 10791 on R65 1:20, FASTSIM at the flange), integrated once;
then, in compiled loops, the thread CPU time (least of ``--repeat``) per call of:

- ``case_eval`` over the 5001 stored states (one right-hand side each, in time order: the
  wheel loads' first guess from the states 2 ms before, coarser than the integrator's stages);
  the same with the first guess dropped (Newton from 0), and with the load loop capped at one
  evaluation of the creep forces (wrong results: what the converged loads cost);
- the pieces, each over 4096 inputs of the ranges of that case: ``creep_forces_slope``
  (Kalker's ``Q^(2/3)`` and Polach's ``atan``, two per wheelset and evaluation of the loads),
  ``load_power`` (the ``pow`` alone), ``atan``, ``table_row`` (one profile table row, two per
  wheelset), ``flange_creep`` with its FASTSIM table (a wheel in flange contact).

Nothing here asserts. docs/performance.md, section 5.3, records a run.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
for p in (ROOT, ROOT / "benchmarks"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from numba import njit  # noqa: E402
from run import SOLVER, machine, parameters, profile_tables, t_grid, vehicle  # noqa: E402

from railforce.contact.creep import SAT_POLACH  # noqa: E402
from railforce.contact.wheel import (  # noqa: E402
    creep_forces_slope,
    flange_creep,
    load_power,
    table_row,
)
from railforce.solver.kernel import FastBatchedModel  # noqa: E402
from railforce.solver.model import LOAD_PASSES, LOAD_TOLERANCE  # noqa: E402
from railforce.solver.rhs import (  # noqa: E402
    _TDW,
    _TW0,
    case_eval,
    pack,
    scratch,
    scratch_parts,
    unflatten,
)


@njit
def _rhs_loop(P, X, t, cold, reps):
    sc = scratch(P)
    parts = scratch_parts(P, sc)
    acc = 0.0
    for _ in range(reps):
        for k in range(X.shape[0]):
            if cold:  # drop the first guess: Newton from 0
                for i in range(parts.warm.shape[1]):
                    parts.warm[0, i, 3] = np.nan
            case_eval(0, t[k], X[k], P, sc, False)
            acc += parts.qdd[0]
    return acc


@njit
def _creep_loop(q, cr, xi, reps):
    acc = 0.0
    for _ in range(reps):
        for k in range(q.size):  # Kalker's coefficients of about 60 kN, mu 0.25
            fy, fx, _, dfy, _ = creep_forces_slope(q[k], cr[k], xi[k], 3.6e6, 3.2e6,
                                                   2.0 / 3.0, SAT_POLACH, 0.25)
            acc += fy + fx + dfy
    return acc


@njit
def _pow_loop(q, reps):
    acc = 0.0
    for _ in range(reps):
        for k in range(q.size):
            acc += load_power(q[k], 2.0 / 3.0)
    return acc


@njit
def _atan_loop(q, reps):
    acc = 0.0
    for _ in range(reps):
        for k in range(q.size):
            acc += math.atan(q[k] * 1e-5)
    return acc


@njit
def _table_loop(tab, w, w0, dw, reps):
    acc = 0.0
    for _ in range(reps):
        for k in range(w.size):
            a = table_row(tab, 0, w[k], w0, dw)
            acc += a[0] + a[1] + a[2] + a[3] + a[4] + a[5] + a[6] + a[7] + a[8] + a[9]
    return acc


@njit
def _flange_loop(h, slip, xi, ftab, reps):
    acc = 0.0
    for _ in range(reps):
        for k in range(h.size):
            ft, fx = flange_creep(h[k], 0.85, slip[k], xi[k], 5e5, 4e5, 0.3, ftab, 0, 1.0)
            acc += ft + fx
    return acc


def _per_call(fn, args, calls, repeat):
    """Least thread CPU time per call [ns] of ``fn(*args, reps)`` (about 2e5 calls a run)."""
    fn(*args, 1)  # compile
    reps = max(1, int(2e5 // calls))
    best = math.inf
    for _ in range(repeat):
        t0 = time.thread_time()
        fn(*args, reps)
        best = min(best, time.thread_time() - t0)
    return 1e9 * best / (reps * calls)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--json", type=Path)
    a = ap.parse_args(argv)
    m = machine()
    veh = vehicle()
    base = parameters([30.0], 6e-3)
    creep = dataclasses.replace(base.creep, law=np.array([1]), saturation=np.array([2]))
    params = dataclasses.replace(base, creep=creep, contact_tables=profile_tables(veh))
    fast = FastBatchedModel(veh, params)
    t = t_grid(10.0)
    res = fast.integrate(np.zeros((1, 2 * fast.nf)), t, **SOLVER)
    X = np.ascontiguousarray(res.X[:, 0])
    model = fast.reference
    P = pack(model, LOAD_TOLERANCE, LOAD_PASSES)
    P1 = pack(model, LOAD_TOLERANCE, 1)
    rng = np.random.default_rng(1)
    n = 4096
    q = rng.uniform(4e4, 1.2e5, n)  # tread loads [N]
    cr = rng.uniform(-3e-3, 3e-3, n)  # creepages
    xi = rng.uniform(-2e-3, 2e-3, n)
    w = rng.uniform(-5e-3, 9e-3, n)  # outward displacement [m]
    h = rng.uniform(1e3, 6e4, n)  # flange force [N]
    A = unflatten(P)
    ftab = A.ftab
    rows = {
        "case_eval, first guess from the history": (_rhs_loop, (P, X, t, False), X.shape[0]),
        "case_eval, Newton from 0": (_rhs_loop, (P, X, t, True), X.shape[0]),
        "case_eval, one evaluation of the creep forces (wrong)": (_rhs_loop, (P1, X, t, True),
                                                                  X.shape[0]),
        "creep_forces_slope, Kalker + Polach": (_creep_loop, (q, cr, xi), n),
        "load_power Q^(2/3) (pow)": (_pow_loop, (q,), n),
        "atan": (_atan_loop, (q,), n),
        "table_row": (_table_loop, (A.tab, w, A.cp[0, _TW0], A.cp[0, _TDW]), n),
        "flange_creep, FASTSIM table": (_flange_loop, (h, cr, xi, ftab), n),
    }
    out = {}
    for name, (fn, args, calls) in rows.items():
        out[name] = _per_call(fn, args, calls, a.repeat)
        print(f"{name:55s} {out[name]:8.1f} ns per call")
    m["loadavg_end"] = os.getloadavg()
    print(f"integrate: {res.rhs_evaluations} rhs, {res.steps} steps; load {m['loadavg_start']}"
          f" -> {m['loadavg_end']}")
    if a.json:
        a.json.write_text(json.dumps(dict(machine=m, ns_per_call=out,
                                          rhs_evaluations=int(res.rhs_evaluations)), indent=1))


if __name__ == "__main__":
    main()
