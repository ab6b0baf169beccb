"""The benchmark's case (a) timed in several source trees, in alternating processes.

    python benchmarks/versions.py ROOT [ROOT ...] [--rounds 5] [--repeat 9] [--law paper]

Each ROOT is a checkout of railforce (a ``git worktree add --detach /tmp/v030 a35f301`` of
0.3.0, say, beside the current tree). For each round, every tree runs in a fresh process of
this interpreter: it imports railforce from ROOT (asserted), builds case (a) of
benchmarks/run.py from ROOT's own benchmark functions and preset (DPKr-2, 30 m/s, 6 mm lateral
sinusoid, 10 s, dopri5 rtol 1e-6, atol 1e-9, max step 1 ms), integrates it once to load the
compiled code, then ``--repeat`` times, and prints the least thread CPU time
(``time.thread_time``) of ``FastBatchedModel.integrate``. ``--law``: ``paper`` (the preset's
Eq. (18)), ``kalkerpolach``, or ``profile`` (Kalker + Polach on the tables of
samples/dpkr2-profiles.yaml; trees from 0.6.0 on). The processes alternate so that the
trees share the machine's load alike; the summary gives each tree's best and median of the
rounds' bests, and their ratio to the first ROOT's. Nothing here asserts; docs/performance.md
records runs (section 5.4).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys

# run in the child process: time case (a) in the tree argv[1]
_CHILD = r"""
import dataclasses, importlib.util, json, os, sys, time
from pathlib import Path
root, reps, law = sys.argv[1], int(sys.argv[2]), sys.argv[3]
sys.path.insert(0, root)
import railforce.resources as res
res.configs_dir = lambda: Path(root) / "configs"
import railforce.case.loader as ld
if hasattr(ld, "configs_dir"):
    ld.configs_dir = res.configs_dir
spec = importlib.util.spec_from_file_location("brun", f"{root}/benchmarks/run.py")
b = importlib.util.module_from_spec(spec)
spec.loader.exec_module(b)
import numpy as np
import railforce
assert railforce.__file__.startswith(root), railforce.__file__
veh = b.vehicle()
params = b.parameters([30.0], 6e-3)
if law != "paper":
    creep = dataclasses.replace(params.creep, law=np.array([1]), saturation=np.array([2]))
    params = dataclasses.replace(params, creep=creep)
    if law == "profile":
        params = dataclasses.replace(params, contact_tables=b.profile_tables(veh))
fast = b.FastBatchedModel(veh, params)
X0 = np.zeros((1, 2 * fast.nf))
t_out = b.t_grid(10.0)
fast.integrate(X0, t_out[:3], **b.SOLVER)
ts = []
for _ in range(reps):
    t0 = time.thread_time()
    r = fast.integrate(X0, t_out, **b.SOLVER)
    ts.append(time.thread_time() - t0)
print(json.dumps(dict(best=min(ts), nfev=int(r.rhs_evaluations), steps=int(r.steps),
                      load=os.getloadavg()[0])))
"""


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("roots", nargs="+")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--repeat", type=int, default=9)
    ap.add_argument("--law", choices=("paper", "kalkerpolach", "profile"), default="paper")
    ap.add_argument("--json")
    a = ap.parse_args(argv)
    roots = [os.path.abspath(r) for r in a.roots]
    best = {r: [] for r in roots}
    info = {}
    for k in range(a.rounds):
        for r in roots:
            out = subprocess.run([sys.executable, "-c", _CHILD, r, str(a.repeat), a.law],
                                 capture_output=True, text=True, check=True)
            d = json.loads(out.stdout.strip().splitlines()[-1])
            best[r].append(d["best"])
            info[r] = d
            print(f"round {k + 1} {r}: {d['best']:.4f} s ({d['nfev']} rhs, {d['steps']} steps,"
                  f" load {d['load']:.2f})", flush=True)
    ref = min(best[roots[0]])
    for r in roots:
        b = sorted(best[r])
        med = b[len(b) // 2]
        print(f"{r}: best {b[0]:.4f} s, median of the bests {med:.4f} s, range "
              f"{b[0]:.4f}-{b[-1]:.4f}; best / first tree's best {b[0] / ref:.3f}")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(dict(law=a.law, bests=best, last=info), f, indent=1)


if __name__ == "__main__":
    main()
