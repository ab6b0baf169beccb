"""Cost of the flange-climb model (railforce.climb, docs/climb.md), against the obvious
alternative in the same run.

    python benchmarks/climb.py [--json out.json]

(a) one climb run (S1002 on 60E1 1:40, 100 kN per wheel, 10 m/s, 10 mrad, mu 0.3, the force
    rising at 100 kN/s, RK4 at 0.2 ms, FASTSIM 16 x 16 per contact region): wall time of the
    compiled loop (best of 3, compiled beforehand), real-time factor, microseconds per
    right-hand side;
(b) the same right-hand side (compiled) under scipy's solve_ivp (RK45, rtol 1e-6, atol 1e-9,
    max_step 0.2 ms) over the run's first 0.3 s of loading, extrapolated to the run's length:
    the ratio of the two;
(c) the right-hand side alone in a Python loop (one call per evaluation), for the call overhead.

Nothing here asserts: it measures and prints.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from benchmarks.run import best_of, machine  # noqa: E402
from railforce.climb.experiment import (  # noqa: E402
    RunOptions,
    contact_setup,
    run_climb,
    static_state,
)
from railforce.climb.model import MAX_POINTS, REC, ClimbSetup, kernel_args, prepare, rhs  # noqa: E402
from railforce.contact.profiles import shipped_profile  # noqa: E402

AOA, MU = 0.010, 0.3


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", type=Path, help="write the measurements to this JSON file")
    args = ap.parse_args(argv)
    wheel, rail = shipped_profile("S1002"), shipped_profile("60E1")
    opt = RunOptions()
    run_climb(wheel, rail, AOA, MU, options=RunOptions(t_max=0.01))  # compile or load
    wall, _, run = best_of(lambda: run_climb(wheel, rail, AOA, MU, options=opt), 3)
    simulated = float(run.t[-1])
    steps = int(round(simulated / opt.dt))
    evals = 4 * steps + len(run.t)  # RK4's four stages, and one per stored row
    out = {"machine": machine(),
           "a_compiled_loop": {"wall_s": wall, "simulated_s": simulated,
                               "rtf": simulated / wall, "steps": steps,
                               "us_per_rhs": 1e6 * wall / evals,
                               "yq_climb": run.climb.get("yq_climb")}}

    # (b) scipy solve_ivp over the same compiled right-hand side
    from scipy.integrate import solve_ivp

    setup = ClimbSetup(aoa=AOA, friction_tread=MU, friction_flange=MU)
    contact = contact_setup(wheel, rail)
    p = prepare(setup, contact)
    x0 = static_state(p, 0.0, contact)
    k = kernel_args(p)
    gbuf = np.empty(int(max(p.nu)))
    rec = np.zeros((2, MAX_POINTS, len(REC)))
    dx = np.empty(7)
    calls = [0]

    def f(t, x):
        calls[0] += 1
        force = -(opt.rate * (t - opt.hold) if t > opt.hold else 0.0)
        rhs(*k, np.ascontiguousarray(x), force, gbuf, rec, dx)
        return dx.copy()

    span = opt.hold + 0.3
    t0 = time.perf_counter()
    sol = solve_ivp(f, (0.0, span), x0, method="RK45", rtol=1e-6, atol=1e-9,
                    max_step=opt.dt)
    w_ivp = time.perf_counter() - t0
    out["b_solve_ivp"] = {"wall_s": w_ivp, "simulated_s": span, "rhs_calls": calls[0],
                          "success": bool(sol.success),
                          "extrapolated_wall_s": w_ivp * simulated / span,
                          "ratio_to_compiled": w_ivp * simulated / span / wall}

    # (c) the right-hand side alone, called from Python
    n = 20000
    x = np.ascontiguousarray(x0)
    t0 = time.perf_counter()
    for _ in range(n):
        rhs(*k, x, 0.0, gbuf, rec, dx)
    out["c_rhs_from_python_us"] = 1e6 * (time.perf_counter() - t0) / n

    # (d) the vehicle (contact.model: climb, docs/climb.md 7) against the table model, in the
    # same run: one compiled right-hand side of the paper's car (4 wheelsets) at rest, and the
    # paper's case with profiles (sinusoid 6 mm, 30 m/s) over 2 s
    out["d_vehicle"] = vehicle_cost()

    a, b = out["a_compiled_loop"], out["b_solve_ivp"]
    print(f"(a) compiled RK4 loop: {a['wall_s']:.3f} s for {a['simulated_s']:.3f} s simulated "
          f"(RTF {a['rtf']:.2f}), {a['us_per_rhs']:.1f} us per rhs, Y/Q at climb "
          f"{a['yq_climb']:.3f}")
    print(f"(b) solve_ivp RK45 over the compiled rhs: {b['wall_s']:.2f} s for "
          f"{b['simulated_s']:.2f} s ({b['rhs_calls']} calls), extrapolated "
          f"{b['extrapolated_wall_s']:.1f} s: {b['ratio_to_compiled']:.1f} x the compiled loop")
    print(f"(c) one rhs called from Python: {out['c_rhs_from_python_us']:.1f} us")
    d = out["d_vehicle"]
    print(f"(d) the vehicle, one rhs (batch_eval from Python): table model "
          f"{d['profile']['us_per_rhs']:.1f} us, climb {d['climb']['us_per_rhs']:.1f} us "
          f"({d['rhs_ratio']:.0f} x); the paper's case over {d['simulated_s']:.0f} s: "
          f"{d['profile']['run_wall_s']:.2f} s against {d['climb']['run_wall_s']:.1f} s "
          f"({d['run_ratio']:.0f} x; {d['profile']['steps']} against {d['climb']['steps']} "
          f"steps)")
    if args.json:
        args.json.write_text(json.dumps(out, indent=2))


def vehicle_cost(simulated: float = 2.0) -> dict:
    """(d): the paper's car on the table model (contact.model: profile) and on the climb
    contact, samples/dpkr2-profiles.yaml with the paper's 6 mm sinusoid at 30 m/s."""
    import yaml

    from railforce.case import resolve_case
    from railforce.simulation import build_model, simulate
    from railforce.solver.model import _NO_OUTS
    from railforce.solver.rhs import batch_eval

    samples = ROOT / "samples"
    res = {"simulated_s": simulated}
    for model in ("profile", "climb"):
        raw = yaml.safe_load((samples / "dpkr2-profiles.yaml").read_text())
        raw["contact"]["model"] = model
        raw["distance"] = f"{30.0 * simulated} m"
        raw["track"]["irregularities"] = [{
            "type": "sinusoid", "plane": "lateral", "rail": "both", "amplitude": "6 mm",
            "wavelength": "15 m", "phase": "0 deg", "start": "5 m", "fade_in": "10 m"}]
        raw["output"] = {"histories": False}
        case = resolve_case(raw, base_dir=samples)
        m = build_model([case])
        X = np.zeros((1, 2 * m.nf))
        dX = np.empty_like(X)
        P, idx = m.packed, np.arange(1)
        batch_eval(0.0, X, P, 0, dX, _NO_OUTS, idx)
        n = 200 if model == "climb" else 20000
        t0 = time.perf_counter()
        for _ in range(n):
            batch_eval(0.0, X, P, 0, dX, _NO_OUTS, idx)
        us = 1e6 * (time.perf_counter() - t0) / n
        simulate(case)  # compiled or loaded
        wall, _, run = best_of(lambda c=case: simulate(c), 1 if model == "climb" else 3)
        res[model] = {"us_per_rhs": us, "run_wall_s": wall, "steps": run.solver.get("steps")}
    res["rhs_ratio"] = res["climb"]["us_per_rhs"] / res["profile"]["us_per_rhs"]
    res["run_ratio"] = res["climb"]["run_wall_s"] / res["profile"]["run_wall_s"]
    return res


if __name__ == "__main__":
    main()
