"""Where the compiled right-hand side spends its time, down to the instruction: perf + numba.

    python benchmarks/profile_compiled.py [--law profile|kalkerpolach|paper] [--seconds 20]
                                          [--annotate case_eval] [--top 12]

Needs Linux ``perf`` and ``objdump`` (binutils) on the PATH; nothing here is a dependency of
railforce. The script re-runs itself under ``perf record -e cpu-clock`` (no hardware counters
are needed, so it works on virtual machines). The child builds case (a) of benchmarks/run.py
(DPKr-2, 30 m/s, 6 mm lateral sinusoid, 10 s, dopri5 rtol 1e-6, max step 1 ms) under the chosen
law (``profile``: Kalker + Polach on the tables of samples/dpkr2-profiles.yaml). It compiles
it afresh in a temporary numba cache, because code loaded from the cache has no assembly to
name its functions. It then writes ``/tmp/perf-PID.map`` (each compiled function's address
and size, which perf reads to name the samples) and dumps the machine code of the hot
functions. Then it integrates the case repeatedly for ``--seconds``.

The parent prints:
- each compiled function's and libm's share of the samples;
- for ``--annotate`` (a part of a function's name), that function's hottest windows of
  instructions, and its disassembly with the samples per instruction (the sample lands on the
  instruction after a slow one: a division, a load that missed).

Nothing here asserts. docs/performance.md, section 5.5, records what it found.
"""

from __future__ import annotations

import argparse
import collections
import ctypes
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HOT = ("case_eval", "wheelset_contact", "dopri5_chunk", "group_rhs", "flange_creep",
       "wheelset_climb")


def _child(law: str, seconds: float, out: Path) -> None:
    """Build, compile, map, dump, then integrate the case for ``seconds``."""
    for p in (ROOT, ROOT / "benchmarks"):
        sys.path.insert(0, str(p))
    import numpy as np
    import run as b
    from numba.core.registry import CPUDispatcher

    veh = b.vehicle()
    fast = b.FastBatchedModel(veh, b.law_parameters(veh, law))
    x0 = np.zeros((1, 2 * fast.nf))
    t_out = b.t_grid(10.0)
    fast.integrate(x0, t_out[:3], **b.SOLVER)
    seen = {}
    for name, mod in list(sys.modules.items()):
        if not name.startswith("railforce"):
            continue
        for obj in list(vars(mod).values()):
            if not isinstance(obj, CPUDispatcher):
                continue
            for cres in obj.overloads.values():
                lib = cres.library
                engine = lib._codegen._engine
                for fn in set(re.findall(r"^([A-Za-z_][\w.$]*):\s*$", lib.get_asm_str(), re.M)):
                    try:
                        addr = engine.get_function_address(fn)
                    except Exception:  # noqa: BLE001 - a name that is not a function
                        continue
                    if addr:
                        seen[addr] = re.sub(r"B\d+v\d+B.*", "", fn)
    rows = sorted(seen.items())
    with open(f"/tmp/perf-{os.getpid()}.map", "w") as fh:
        for k, (addr, fn) in enumerate(rows):
            size = min(rows[k + 1][0] - addr, 0x40000) if k + 1 < len(rows) else 0x10000
            fh.write(f"{addr:x} {size:x} {fn}\n")
            if any(h in fn for h in HOT) and not fn.startswith(("cfunc", "_ZN7cpython")):
                (out / f"code_{fn}_{addr:x}.bin").write_bytes(ctypes.string_at(addr, size))
    t0, n, best = time.time(), 0, float("inf")
    while time.time() - t0 < seconds:
        t1 = time.thread_time()
        fast.integrate(x0, t_out, **b.SOLVER)
        best = min(best, time.thread_time() - t1)
        n += 1
    print(f"{n} runs of the case under perf, best {best:.4f} s thread time", file=sys.stderr)


def _samples(data: Path):
    """(instruction pointer, symbol) of every sample."""
    text = subprocess.run(["perf", "script", "-i", str(data), "-F", "ip,sym"],
                          capture_output=True, text=True, check=True).stdout
    for line in text.splitlines():
        parts = line.split(None, 1)
        if len(parts) == 2:
            yield int(parts[0], 16), parts[1].strip()


def _report(out: Path, annotate: str | None, top: int) -> None:
    samples = list(_samples(out / "perf.data"))
    libm = ("__ieee754_", "__atan", "__sin", "__cos", "__exp", "__log", "pow@", "atan@",
            "sin@", "cos@", "exp@", "log@", "sincos@")
    by_sym = collections.Counter(sym for _, sym in samples
                                 if sym.startswith(("_ZN9railforce", *libm)))
    total = sum(by_sym.values())
    print(f"{total} samples in railforce's compiled code and libm")
    for sym, n in by_sym.most_common(top):
        print(f"{100 * n / total:6.1f} %  {sym}")
    if not annotate:
        return
    dumps = []
    for f in out.glob("code_*.bin"):
        m = re.search(r"code_(.*)_([0-9a-f]+)\.bin$", f.name)
        if m and annotate in m.group(1):
            start = int(m.group(2), 16)
            dumps.append((start, start + f.stat().st_size, f))
    counts = collections.Counter()
    for ip, _ in samples:
        for start, end, f in dumps:
            if start <= ip < end:
                counts[(f, ip - start)] += 1
    if not counts:
        print(f"no samples in a function named like {annotate!r}")
        return
    per_file = collections.Counter()
    for (f, _), n in counts.items():
        per_file[f] += n
    f = per_file.most_common(1)[0][0]
    asm = subprocess.run(["objdump", "-D", "-b", "binary", "-mi386:x86-64",
                          "--no-show-raw-insn", str(f)],
                         capture_output=True, text=True, check=True).stdout
    lines = []
    for line in asm.splitlines():
        m = re.match(r"\s*([0-9a-f]+):\s*(.*)", line)
        if m:
            off = int(m.group(1), 16)
            lines.append((counts.get((f, off), 0), off, m.group(2)))
    n_all = sum(n for n, _, _ in lines)
    print(f"\n{f.name}: {n_all} samples; hottest windows of 40 instructions")
    windows = [(sum(n for n, _, _ in lines[i:i + 40]), lines[i][1], lines[min(i + 40,
                                                                          len(lines)) - 1][1])
               for i in range(0, len(lines), 40)]
    for n, a, b in sorted(windows, reverse=True)[:top]:
        print(f"{100 * n / n_all:6.1f} %  {a:x}-{b:x}")
    listing = out / "annotated.txt"
    with listing.open("w") as fh:
        for n, off, ins in lines:
            mark = f"{n:6d} {100 * n / n_all:5.1f}%" if n else " " * 13
            fh.write(f"{mark} {off:6x} {ins}\n")
    print(f"annotated disassembly: {listing}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--law", choices=("profile", "kalkerpolach", "paper"), default="profile")
    ap.add_argument("--seconds", type=float, default=20.0)
    ap.add_argument("--annotate", help="a part of a compiled function's name, e.g. case_eval")
    ap.add_argument("--top", type=int, default=12)
    ap.add_argument("--out", type=Path, help="folder for perf.data and the dumps (default: a "
                    "new temporary folder)")
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        return _child(args.law, args.seconds, args.out)
    out = args.out or Path(tempfile.mkdtemp(prefix="railforce-perf-"))
    out.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, NUMBA_CACHE_DIR=str(out / "numba-cache"))
    subprocess.run(["perf", "record", "-e", "cpu-clock", "-F", "4000", "-o",
                    str(out / "perf.data"), sys.executable, __file__, "--child", "--law",
                    args.law, "--seconds", str(args.seconds), "--out", str(out)],
                   env=env, check=True)
    _report(out, args.annotate, args.top)


if __name__ == "__main__":
    main()
