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

    a, b = out["a_compiled_loop"], out["b_solve_ivp"]
    print(f"(a) compiled RK4 loop: {a['wall_s']:.3f} s for {a['simulated_s']:.3f} s simulated "
          f"(RTF {a['rtf']:.2f}), {a['us_per_rhs']:.1f} us per rhs, Y/Q at climb "
          f"{a['yq_climb']:.3f}")
    print(f"(b) solve_ivp RK45 over the compiled rhs: {b['wall_s']:.2f} s for "
          f"{b['simulated_s']:.2f} s ({b['rhs_calls']} calls), extrapolated "
          f"{b['extrapolated_wall_s']:.1f} s: {b['ratio_to_compiled']:.1f} x the compiled loop")
    print(f"(c) one rhs called from Python: {out['c_rhs_from_python_us']:.1f} us")
    if args.json:
        args.json.write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
