"""railforce performance benchmark: the compiled batched core against the obvious alternatives.

    python benchmarks/run.py [--quick] [--json out.json]

DPKr-2 preset, lateral sinusoid L = 15 m on both rails (start 0 m, raised-cosine run-in 15 m),
amplitudes 2 mm (no flange contact at most speeds) and 6 mm (flange contact, clearance 7 mm),
dopri5 rtol 1e-6, atol 1e-9, max step 1 ms, output every 2 ms, 10 s simulated per case.

(a) one case at 30 m/s, 6 mm: wall time and real-time factor of the compiled core, of the
    compiled right-hand side under the Python integrator, and of the numpy path;
(b) 100 cases (50 speeds 1-50 m/s x 2 amplitudes): the compiled core (each case its own step,
    2 threads; also one common step, and groups by speed), against scipy solve_ivp RK45 and
    railforce's integrator with the numpy right-hand side, and solve_ivp RK45 with the compiled
    right-hand side, each looped over the cases; those are timed on 10 of the 100 cases evenly
    spread in speed and extrapolated (x 10); then the same 100 cases with profile contact
    (Kalker + Polach, the tables of (e)): the compiled core against solve_ivp looped over the
    compiled right-hand side (the numpy path has no profile contact);
(c) peak memory (maxrss of a subprocess) of a 1000-case batch with summary-only output;
(d) accuracy: peak frame and directing forces of the 100-case batch against a run with 100x
    tighter tolerances (rtol 1e-8, atol 1e-11);
(e) the one case of (a) under each creep law (paper, paper + Polach, Kalker, Kalker + Polach),
    and with profile contact (the tables of samples/dpkr2-profiles.yaml as a simulation makes
    them: GOST 10791 on R65 1:20, Kalker + Polach at each contact point, FASTSIM at the flange):
    wall time and its ratio to the paper's law, measured in the same run;
(f) the one case of (a) entering a 600 m curve with 150 mm cant, against straight track in the
    same run, and the evaluation of its stored histories (every force at every output time).

``--quick`` shortens every run (documented in the output); its numbers are not the targets'.
Nothing here asserts: it measures and prints. docs/performance.md records a full run.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import platform
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from railforce.case import load_vehicle  # noqa: E402
from railforce.contact.creep import CreepParameters  # noqa: E402
from railforce.solver import BatchedModel, BatchParameters, integrate  # noqa: E402
from railforce.solver.kernel import (  # noqa: E402
    HAVE_NUMBA,
    FastBatchedModel,
    group_by_speed,
    subset_parameters,
)
from railforce.track import SinusoidSet  # noqa: E402
from railforce.vehicle import assemble  # noqa: E402

SOLVER = dict(rtol=1e-6, atol=1e-9, max_step=1e-3)
OUTPUT_STEP = 2e-3  # [s]
WAVELENGTH, START, FADE_IN = 15.0, 0.0, 15.0  # [m]
AMPLITUDES = (2e-3, 6e-3)  # [m]


def numpy_path(veh, params):
    """The obvious alternative: the same equations vectorised in numpy over the batch
    (tests/reference_model.py, railforce 0.3.0's numpy path, kept as the tests' check)."""
    if str(ROOT / "tests") not in sys.path:
        sys.path.insert(0, str(ROOT / "tests"))
    from reference_model import NumpyReference

    return NumpyReference(BatchedModel(veh, params))


def vehicle():
    return assemble(load_vehicle("dpkr2", None))


def parameters(speed, amplitude) -> BatchParameters:
    """Lateral sinusoid on both rails, one amplitude per case; paper's contact parameters."""
    speed = np.asarray(speed, float)
    n = speed.size
    amp = np.broadcast_to(np.asarray(amplitude, float), (n,))
    ex = SinusoidSet(
        case=np.repeat(np.arange(n), 2), channel=np.tile([0, 1], n), amplitude=np.repeat(amp, 2),
        wavelength=np.full(2 * n, WAVELENGTH), phase=np.zeros(2 * n), start=np.full(2 * n, START),
        fade_in=np.full(2 * n, FADE_IN), end=np.full(2 * n, np.inf), n_cases=n)
    return BatchParameters(speed=speed, creep=CreepParameters.paper(np.full(n, 1000.0)),
                           clearance=np.full((n, 2), 7e-3), rail_stiffness=np.full(n, 30e6),
                           rail_damping=np.full(n, 30e3), excitation=ex)


def sweep(n_speeds):
    """Cases ordered (speed, amplitude): case 2k and 2k+1 share speed k."""
    speeds = np.linspace(1.0, 50.0, n_speeds)
    return np.repeat(speeds, 2), np.tile(AMPLITUDES, n_speeds)


def t_grid(duration):
    n = int(round(duration / OUTPUT_STEP)) + 1
    return np.linspace(0.0, (n - 1) * OUTPUT_STEP, n)


def best_of(fn, repeat):
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), float(np.median(times)), out


def machine():
    cpu = "?"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    import numba
    import scipy

    return dict(nproc=os.cpu_count(), cpu=cpu, python=platform.python_version(),
                numpy=np.__version__, scipy=scipy.__version__, numba=numba.__version__,
                openblas_coretype=os.environ.get("OPENBLAS_CORETYPE"),
                loadavg_start=os.getloadavg())


# ----------------------------------------------------------------------------------------
def bench_single(veh, quick):
    """(a) one case, 30 m/s, 6 mm, 10 s."""
    duration = 10.0
    t_out = t_grid(duration)
    params = parameters([30.0], 6e-3)
    fast = FastBatchedModel(veh, params)
    X0 = np.zeros((1, 2 * fast.nf))
    t0 = time.perf_counter()
    fast.integrate(X0, t_out[:3], **SOLVER)
    fast.rhs(0.0, X0)
    first_call = time.perf_counter() - t0  # compile, or load from numba's cache
    wall, med, res = best_of(lambda: fast.integrate(X0, t_out, **SOLVER), 5)
    wall_sum, _, _ = best_of(lambda: fast.integrate(X0, t_out, store_states=False,
                                                    summary_start=0.0, **SOLVER), 3)
    row = dict(duration_s=duration, first_call_s=first_call, fast_wall_s=wall,
               fast_wall_median_s=med, fast_rtf=duration / wall,
               fast_summary_wall_s=wall_sum, fast_summary_rtf=duration / wall_sum,
               steps=res.steps, rejected=res.rejected, rhs_evaluations=res.rhs_evaluations,
               fast_us_per_rhs=1e6 * wall / res.rhs_evaluations)
    # the compiled right-hand side under railforce's Python integrator
    d_py = 2.0 if quick else duration
    t_py = t_grid(d_py)
    w, _, r = best_of(lambda: integrate(fast.rhs, X0, t_py, **SOLVER), 1)
    row.update(fast_rhs_python_integrator_wall_s=w * duration / d_py,
               fast_rhs_python_integrator_simulated_s=d_py,
               fast_rhs_python_integrator_rtf=d_py / w)
    # the numpy path
    d_np = 1.0 if quick else duration
    ref = numpy_path(veh, params)
    w, _, r = best_of(lambda: integrate(ref.rhs, X0, t_grid(d_np), **SOLVER), 1)
    row.update(numpy_simulated_s=d_np, numpy_wall_s=w, numpy_rtf=d_np / w,
               numpy_us_per_rhs=1e6 * w / r.rhs_evaluations)
    if d_np == duration:
        row["numpy_vs_fast_states_max_abs_dev"] = float(np.abs(r.X - res.X).max())
    return row


def bench_creep_laws(veh, quick):
    """(e) the single case of (a) under each creep law, against the paper's law in the same run."""
    import dataclasses

    duration = 2.0 if quick else 10.0
    t_out = t_grid(duration)
    base = parameters([30.0], 6e-3)
    laws = {"paper (18)": (0, 0), "paper (18) + Polach": (0, 2), "Kalker": (1, 0),
            "Kalker + Polach": (1, 2)}
    rows = {}
    for name, (law, sat) in laws.items():
        creep = dataclasses.replace(base.creep, law=np.array([law]), saturation=np.array([sat]))
        fast = FastBatchedModel(veh, dataclasses.replace(base, creep=creep))
        X0 = np.zeros((1, 2 * fast.nf))
        fast.integrate(X0, t_out[:3], **SOLVER)  # compile or load from the cache
        wall, _, res = best_of(lambda fast=fast, X0=X0: fast.integrate(X0, t_out, **SOLVER), 3)
        rows[name] = dict(wall_s=wall, rtf=duration / wall, steps=res.steps,
                          us_per_rhs=1e6 * wall / res.rhs_evaluations)
    # the same case with profile contact (GOST 10791 new on R65 1:20, 1520 / 1440 mm, the tables
    # of samples/dpkr2-profiles.yaml):
    # Kalker at each contact point, Polach on the tread, FASTSIM (its tables) at the flange
    creep = dataclasses.replace(base.creep, law=np.array([1]), saturation=np.array([2]))
    params = dataclasses.replace(base, creep=creep, contact_tables=profile_tables(veh))
    fast = FastBatchedModel(veh, params)
    X0 = np.zeros((1, 2 * fast.nf))
    fast.integrate(X0, t_out[:3], **SOLVER)
    wall, _, res = best_of(lambda fast=fast, X0=X0: fast.integrate(X0, t_out, **SOLVER), 3)
    rows["Kalker + Polach, profile contact"] = dict(
        wall_s=wall, rtf=duration / wall, steps=res.steps,
        us_per_rhs=1e6 * wall / res.rhs_evaluations)
    ref = rows["paper (18)"]["wall_s"]
    for row in rows.values():
        row["ratio_to_paper_law"] = row["wall_s"] / ref
    return dict(duration_s=duration, laws=rows)


def profile_tables(veh):
    """The contact tables users run, for every wheel of ``veh``: those of
    samples/dpkr2-profiles.yaml (GOST 10791 new on R65 1:20, 1520 / 1440 mm, Kalker's full
    coefficients, the flange's FASTSIM tables at mu 0.3, the friction of
    :meth:`CreepParameters.paper`), made by railforce.contact.tables.tables_for_cases as a
    simulation makes them (with the wheelset's roll in the tables)."""
    from railforce.case import load_case
    from railforce.contact.tables import tables_for_cases

    tables = tables_for_cases([load_case(ROOT / "samples" / "dpkr2-profiles.yaml")])
    if tables.index.shape[1] != veh.n_wheelsets:
        raise ValueError("samples/dpkr2-profiles.yaml is not the benchmark's vehicle")
    return tables


def law_parameters(veh, law):
    """Case (a)'s parameters (30 m/s, 6 mm) under ``law``: ``paper`` (the preset's Eq. (18)),
    ``kalkerpolach`` (Kalker's coefficients saturated by Polach), ``profile`` (the same on the
    tables of :func:`profile_tables`). benchmarks/versions.py keeps its own copy, for trees
    older than this function."""
    params = parameters([30.0], 6e-3)
    if law != "paper":
        creep = dataclasses.replace(params.creep, law=np.array([1]), saturation=np.array([2]))
        params = dataclasses.replace(params, creep=creep)
        if law == "profile":
            params = dataclasses.replace(params, contact_tables=profile_tables(veh))
    return params


def bench_curve(veh, quick):
    """(f) the case of (a) on a curve: the DPKr-2 at 30 m/s through a 60 m clothoid into a
    600 m curve with 150 mm cant (a_u = 0.58 m/s^2), with the same lateral sinusoid, against
    the same case on straight track, measured in the same run; and the output evaluation of
    the stored 10 s histories (every force at every output time, what a result reports)."""
    import dataclasses

    from railforce.track.design import DesignGeometry, DesignTrack, Section

    duration = 2.0 if quick else 10.0
    t_out = t_grid(duration)
    base = parameters([30.0], 6e-3)
    curve = DesignGeometry((Section("tangent", 30.0), Section("transition", 60.0),
                            Section("curve", 1000.0, 1 / 600.0, -0.15 / 1.6)))
    design = DesignTrack.of_cases([curve], [-100.0], [30.0 * duration + 10.0], 0.25)
    rows = {}
    for name, params in (("straight", base), ("600 m curve", dataclasses.replace(
            base, design=design))):
        fast = FastBatchedModel(veh, params)
        X0 = np.zeros((1, 2 * fast.nf))
        fast.integrate(X0, t_out[:3], **SOLVER)
        wall, _, res = best_of(lambda fast=fast, X0=X0: fast.integrate(X0, t_out, **SOLVER), 3)
        ev, _, _ = best_of(lambda fast=fast, res=res: fast.reference.evaluate_many(
            t_out, res.X), 3)
        rows[name] = dict(wall_s=wall, rtf=duration / wall, steps=res.steps,
                          us_per_rhs=1e6 * wall / res.rhs_evaluations, evaluate_many_s=ev)
    ref = rows["straight"]["wall_s"]
    for row in rows.values():
        row["ratio_to_straight"] = row["wall_s"] / ref
    return dict(duration_s=duration, cases=rows)


def bench_batch(veh, quick):
    """(b) 100 cases with the compiled core against looped solve_ivp and railforce integrate."""
    from scipy.integrate import solve_ivp

    n_speeds = 10 if quick else 50
    duration = 2.0 if quick else 10.0
    speed, amp = sweep(n_speeds)
    n = speed.size
    params = parameters(speed, amp)
    t_out = t_grid(duration)
    fast = FastBatchedModel(veh, params)
    X0 = np.zeros((n, 2 * fast.nf))
    run = dict(store_states=False, summary_start=0.0, **SOLVER)
    fast.integrate(X0, t_out[:3], **SOLVER)  # load the compiled code (numba's cache)
    w_ind, _, r_ind = best_of(lambda: fast.integrate(X0, t_out, workers=2, **run), 3)
    w_ind1, _, _ = best_of(lambda: fast.integrate(X0, t_out, workers=1, **run), 1)
    w_com, _, r_com = best_of(lambda: fast.integrate(X0, t_out, groups=[np.arange(n)], **run), 1)
    groups = group_by_speed(speed, ratio=1.5)
    w_grp, _, r_grp = best_of(lambda: fast.integrate(X0, t_out, groups=groups, workers=2,
                                                     **run), 1)
    row = dict(n_cases=n, duration_s=duration,
               fast_independent_2threads_wall_s=w_ind, fast_independent_1thread_wall_s=w_ind1,
               fast_common_step_wall_s=w_com, fast_speed_groups_wall_s=w_grp,
               n_speed_groups=len(groups), steps_independent_total=r_ind.steps,
               steps_independent_per_case=r_ind.group_stats[:, 0].tolist(),
               min_step_per_case=r_ind.group_stats[:, 3].tolist(),
               speed=speed.tolist(), amplitude=amp.tolist(),
               steps_common=r_com.steps, rejected_common=r_com.rejected,
               min_step_common=r_com.min_step, steps_speed_groups=r_grp.steps)

    # the looped alternatives, on a subset evenly spread in speed
    n_sub = 2 if quick else 10
    sub = np.unique(np.round(np.linspace(0, n - 1, n_sub)).astype(int))
    w_ivp, w_rf, ivp_fail = 0.0, 0.0, []
    for i in sub:
        ref1 = numpy_path(veh, subset_parameters(params, [i]))

        def fun(t, y, ref1=ref1):
            return ref1.rhs(t, y[None])[0]

        t0 = time.perf_counter()
        sol = solve_ivp(fun, (t_out[0], t_out[-1]), np.zeros(2 * fast.nf), method="RK45",
                        t_eval=t_out, **SOLVER)
        w_ivp += time.perf_counter() - t0
        if not sol.success:
            ivp_fail.append(int(i))
        t0 = time.perf_counter()
        integrate(ref1.rhs, np.zeros((1, 2 * fast.nf)), t_out, **SOLVER)
        w_rf += time.perf_counter() - t0
    w_ivpc, _ = solve_ivp_compiled_loop(veh, params, sub, t_out)
    scale = n / sub.size
    row.update(subset=sub.tolist(), subset_speeds=speed[sub].tolist(),
               solve_ivp_subset_wall_s=w_ivp, solve_ivp_extrapolated_wall_s=w_ivp * scale,
               solve_ivp_failed_cases=ivp_fail,
               railforce_loop_subset_wall_s=w_rf, railforce_loop_extrapolated_wall_s=w_rf * scale)
    row["ratio_solve_ivp_over_fast"] = row["solve_ivp_extrapolated_wall_s"] / w_ind
    row["ratio_railforce_loop_over_fast"] = row["railforce_loop_extrapolated_wall_s"] / w_ind
    row.update(solve_ivp_compiled_rhs_subset_wall_s=w_ivpc,
               solve_ivp_compiled_rhs_extrapolated_wall_s=w_ivpc * scale,
               ratio_solve_ivp_compiled_rhs_over_fast=w_ivpc * scale / w_ind)
    row["profile"] = bench_batch_profile(veh, speed, amp, sub, t_out, row)
    # the numpy batch with one common step (integrate(model.rhs) on all cases): timed on the
    # first 0.3 s, then extrapolated per right-hand-side evaluation to the common-step count
    # of the compiled run (the same algorithm takes the same steps)
    d_nb = 0.3
    t0 = time.perf_counter()
    rn = integrate(numpy_path(veh, params).rhs, X0, t_grid(d_nb), **SOLVER)
    w_nb = time.perf_counter() - t0
    row.update(numpy_batch_probe_s=d_nb, numpy_batch_probe_wall_s=w_nb,
               numpy_batch_probe_rhs_evaluations=rn.rhs_evaluations,
               numpy_batch_estimated_wall_s=w_nb / rn.rhs_evaluations * r_com.rhs_evaluations)
    return row, r_ind, params, t_out


def solve_ivp_compiled_loop(veh, params, sub, t_out):
    """scipy solve_ivp RK45 over the compiled right-hand side (FastBatchedModel.rhs), looped
    over the cases ``sub``: (wall [s], failed cases)."""
    from scipy.integrate import solve_ivp

    wall, failed = 0.0, []
    for i in sub:
        one = FastBatchedModel(veh, subset_parameters(params, [i]))
        y0 = np.zeros(2 * one.nf)
        one.rhs(0.0, y0[None])  # compiled code loaded

        def fun(t, y, one=one):
            return one.rhs(t, y[None])[0]

        t0 = time.perf_counter()
        sol = solve_ivp(fun, (t_out[0], t_out[-1]), y0, method="RK45", t_eval=t_out, **SOLVER)
        wall += time.perf_counter() - t0
        if not sol.success:
            failed.append(int(i))
    return wall, failed


def bench_batch_profile(veh, speed, amp, sub, t_out, conicity):
    """(b) with profile contact: the 100 cases of (b) on the tables of (e) under Kalker +
    Polach, the compiled core (own step, 2 threads) against solve_ivp over the compiled
    right-hand side on the same subset; and against the numpy solve_ivp loop of (b) (the
    conicity model and the paper's law: the numpy path has no profile contact)."""
    import dataclasses

    n = speed.size
    tables = profile_tables(veh).subset(np.zeros(n, int))  # every case on the same tables
    base = parameters(speed, amp)
    creep = dataclasses.replace(base.creep, law=np.ones(n, np.int64),
                                saturation=np.full(n, 2, np.int64))
    params = dataclasses.replace(base, creep=creep, contact_tables=tables)
    fast = FastBatchedModel(veh, params)
    X0 = np.zeros((n, 2 * fast.nf))
    fast.integrate(X0, t_out[:3], **SOLVER)
    w, _, r = best_of(lambda: fast.integrate(X0, t_out, workers=2, store_states=False,
                                             summary_start=0.0, **SOLVER), 3)
    w_ivpc, failed = solve_ivp_compiled_loop(veh, params, sub, t_out)
    scale = n / sub.size
    return dict(fast_independent_2threads_wall_s=w, steps_independent_total=r.steps,
                solve_ivp_compiled_rhs_subset_wall_s=w_ivpc,
                solve_ivp_compiled_rhs_extrapolated_wall_s=w_ivpc * scale,
                solve_ivp_compiled_rhs_failed_cases=failed,
                ratio_solve_ivp_compiled_rhs_over_fast=w_ivpc * scale / w,
                ratio_numpy_solve_ivp_conicity_over_fast=(
                    conicity["solve_ivp_extrapolated_wall_s"] / w))


def bench_accuracy(veh, r_ind, params, t_out):
    """(d) peaks of the batch against 100x tighter tolerances."""
    fast = FastBatchedModel(veh, params)
    X0 = np.zeros((params.n_cases, 2 * fast.nf))
    t0 = time.perf_counter()
    tight = fast.integrate(X0, t_out, store_states=False, summary_start=0.0, rtol=1e-8,
                           atol=1e-11, max_step=SOLVER["max_step"], workers=2)
    wall = time.perf_counter() - t0
    out = dict(reference_rtol=1e-8, reference_atol=1e-11, reference_wall_s=wall)
    for name, floor in (("frame_force_max", 1e3), ("directing_force_max", 1e3)):
        a = getattr(r_ind.summary, name)
        b = getattr(tight.summary, name)
        sel = b > floor
        rel = np.abs(a - b)[sel] / b[sel]
        out[name] = dict(max_rel_dev=float(rel.max()) if rel.size else None,
                         max_abs_dev_kN=float(np.abs(a - b).max() / 1e3),
                         peaks_compared=int(sel.sum()), floor_kN=floor / 1e3,
                         largest_peak_kN=float(b.max() / 1e3))
    return out


_MEMORY_CHILD = r"""
import json, resource, sys, time, tracemalloc
sys.path.insert(0, sys.argv[1])
import numpy as np
from benchmarks.run import SOLVER, parameters, sweep, t_grid, vehicle
from railforce.solver.kernel import FastBatchedModel
n_speeds, duration = int(sys.argv[2]), float(sys.argv[3])
veh = vehicle()
speed, amp = sweep(n_speeds)
fast = FastBatchedModel(veh, parameters(speed, amp))
X0 = np.zeros((speed.size, 2 * fast.nf))
rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
tracemalloc.start()
t0 = time.perf_counter()
r = fast.integrate(X0, t_grid(duration), store_states=False, summary_start=0.0, workers=2,
                   **SOLVER)
wall = time.perf_counter() - t0
_, peak_py = tracemalloc.get_traced_memory()
print(json.dumps(dict(n_cases=int(speed.size), duration_s=duration, wall_s=wall,
                      steps=r.steps, maxrss_before_MiB=rss0 / 1024,
                      maxrss_MiB=resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
                      tracemalloc_peak_MiB=peak_py / 2**20,
                      directing_force_max_kN=float(r.summary.directing_force_max.max() / 1e3))))
"""


def bench_memory(quick):
    """(c) 1000 cases, summary only, in a fresh process."""
    n_speeds, duration = 500, (1.0 if quick else 10.0)
    p = subprocess.run([sys.executable, "-c", _MEMORY_CHILD, str(ROOT), str(n_speeds),
                        str(duration)], capture_output=True, text=True, check=True)
    return json.loads(p.stdout.strip().splitlines()[-1])


# ----------------------------------------------------------------------------------------
def table(res):
    a, b, c, d = res["single"], res["batch"], res["memory"], res["accuracy"]
    q = " (--quick)" if res["quick"] else ""
    scale = b["n_cases"] / len(b["subset"])
    rows = [
        ("(a) one case 30 m/s, 10 s: compiled core", f"{a['fast_wall_s']:.3f} s",
         f"RTF {a['fast_rtf']:.0f} (target >= 100)"),
        ("    same, summary only (running maxima)", f"{a['fast_summary_wall_s']:.3f} s",
         f"RTF {a['fast_summary_rtf']:.0f}"),
        ("    compiled rhs + Python dopri5", f"{a['fast_rhs_python_integrator_wall_s']:.2f} s",
         f"RTF {a['fast_rhs_python_integrator_rtf']:.1f}"
         + (" (timed on 2 s, x5)" if res["quick"] else "")),
        ("    numpy path (BatchedModel + integrate)",
         f"{a['numpy_wall_s'] * a['duration_s'] / a['numpy_simulated_s']:.1f} s",
         f"RTF {a['numpy_rtf']:.2f}" + (f" (timed on {a['numpy_simulated_s']:g} s, scaled)"
                                        if a["numpy_simulated_s"] != a["duration_s"] else "")),
        (f"(b) {b['n_cases']} cases x {b['duration_s']:g} s: compiled, own step, 2 threads",
         f"{b['fast_independent_2threads_wall_s']:.2f} s", "the batch figure"),
        ("    compiled, own step, 1 thread", f"{b['fast_independent_1thread_wall_s']:.2f} s", ""),
        ("    compiled, one common step (= integrate)", f"{b['fast_common_step_wall_s']:.2f} s",
         f"{b['steps_common']} steps vs max "
         f"{int(max(b['steps_independent_per_case']))} of one case"),
        (f"    compiled, {b['n_speed_groups']} speed groups (ratio 1.5)",
         f"{b['fast_speed_groups_wall_s']:.2f} s", f"{b['steps_speed_groups']} steps in all"),
        (f"    solve_ivp RK45 loop (numpy rhs), {len(b['subset'])} cases x{scale:g}",
         f"{b['solve_ivp_extrapolated_wall_s']:.0f} s",
         f"ratio {b['ratio_solve_ivp_over_fast']:.0f}x (target >= 20x)"),
        (f"    railforce integrate loop (numpy rhs), same {len(b['subset'])} x{scale:g}",
         f"{b['railforce_loop_extrapolated_wall_s']:.0f} s",
         f"ratio {b['ratio_railforce_loop_over_fast']:.0f}x"),
        (f"    solve_ivp RK45 loop (compiled rhs), same {len(b['subset'])} x{scale:g}",
         f"{b['solve_ivp_compiled_rhs_extrapolated_wall_s']:.0f} s",
         f"ratio {b['ratio_solve_ivp_compiled_rhs_over_fast']:.0f}x (target >= 20x)"),
        ("    profile contact, Kalker + Polach: compiled, own step, 2 threads",
         f"{b['profile']['fast_independent_2threads_wall_s']:.2f} s",
         f"{b['profile']['ratio_numpy_solve_ivp_conicity_over_fast']:.0f}x the numpy "
         "solve_ivp loop above (target >= 100x)"),
        (f"    profile contact: solve_ivp RK45 loop (compiled rhs), {len(b['subset'])} "
         f"x{scale:g}", f"{b['profile']['solve_ivp_compiled_rhs_extrapolated_wall_s']:.0f} s",
         f"ratio {b['profile']['ratio_solve_ivp_compiled_rhs_over_fast']:.0f}x "
         "(target >= 20x)"),
        ("    numpy batch, one common step (estimated)",
         f"{b['numpy_batch_estimated_wall_s']:.0f} s",
         f"from {b['numpy_batch_probe_s']:g} s probe"),
        (f"(c) {c['n_cases']} cases x {c['duration_s']:g} s, summary only: peak RSS",
         f"{c['maxrss_MiB']:.0f} MiB", f"wall {c['wall_s']:.1f} s (target < 2048 MiB)"),
        ("(d) peak frame force vs rtol 1e-8: max rel. dev.",
         f"{100 * d['frame_force_max']['max_rel_dev']:.3f} %", "target <= 0.5 %"),
        ("    peak directing force (> 1 kN): max rel. dev.",
         f"{100 * d['directing_force_max']['max_rel_dev']:.3f} %"
         if d["directing_force_max"]["max_rel_dev"] is not None else "-",
         f"{d['directing_force_max']['peaks_compared']} peaks"),
    ]
    e = res.get("creep_laws")
    if e:
        for k, (name, row) in enumerate(e["laws"].items()):
            rows.append((("(e) " if k == 0 else "    ") + f"one case, {e['duration_s']:g} s, "
                         f"{name}", f"{row['wall_s']:.3f} s",
                         f"RTF {row['rtf']:.0f}, {row['ratio_to_paper_law']:.2f}x the paper's "
                         f"law, {row['steps']} steps"))
    f = res.get("curve")
    if f:
        for k, (name, row) in enumerate(f["cases"].items()):
            rows.append((("(f) " if k == 0 else "    ") + f"one case, {f['duration_s']:g} s, "
                         f"{name}", f"{row['wall_s']:.3f} s",
                         f"RTF {row['rtf']:.0f}, {row['ratio_to_straight']:.2f}x straight, "
                         f"{row['steps']} steps; histories evaluated in "
                         f"{row['evaluate_many_s']:.3f} s"))
    w0 = max(len(r[0]) for r in rows)
    w1 = max(len(r[1]) for r in rows)
    lines = [f"railforce benchmark{q}: {res['machine']['cpu']}, {res['machine']['nproc']} CPUs"]
    lines += [f"{r[0]:<{w0}}  {r[1]:>{w1}}  {r[2]}" for r in rows]
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="short runs (smoke test, not targets)")
    ap.add_argument("--json", type=Path, help="write all measurements to this JSON file")
    args = ap.parse_args(argv)
    if not HAVE_NUMBA:
        sys.exit("benchmarks/run.py measures the compiled core: pip install 'railforce[fast]'")
    res = dict(quick=args.quick, machine=machine(), solver=dict(SOLVER, output_step=OUTPUT_STEP))
    veh = vehicle()
    t0 = time.perf_counter()
    res["single"] = bench_single(veh, args.quick)
    print(f"(a) done {time.perf_counter() - t0:.0f} s", file=sys.stderr)
    res["batch"], r_ind, params, t_out = bench_batch(veh, args.quick)
    print(f"(b) done {time.perf_counter() - t0:.0f} s", file=sys.stderr)
    res["accuracy"] = bench_accuracy(veh, r_ind, params, t_out)
    print(f"(d) done {time.perf_counter() - t0:.0f} s", file=sys.stderr)
    res["creep_laws"] = bench_creep_laws(veh, args.quick)
    print(f"(e) done {time.perf_counter() - t0:.0f} s", file=sys.stderr)
    res["curve"] = bench_curve(veh, args.quick)
    print(f"(f) done {time.perf_counter() - t0:.0f} s", file=sys.stderr)
    res["memory"] = bench_memory(args.quick)
    res["machine"]["loadavg_end"] = os.getloadavg()
    res["total_wall_s"] = time.perf_counter() - t0
    res["self_maxrss_MiB"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(table(res))
    if args.json:
        args.json.write_text(json.dumps(res, indent=1))
    return res


if __name__ == "__main__":
    main()
