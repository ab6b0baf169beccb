"""``railforce uncertainty``: sample the plausible parameters, run every sample through the
batched core and the batch executors into a resumable folder, and say how sure the verdict is.

The folder (docs/uncertainty.md)::

    DIR/uncertainty.json   the manifest (kind "uncertainty"): the design (method, seed, N),
                           the parameters and their ranges, per criterion the probability of
                           violation, the quantiles, the sensitivity indices and the verdict
    DIR/samples.csv        one row per run: its role in the design, the sampled values, the
                           state of every criterion and its governing value
    DIR/sensitivity.csv    one row per criterion, output, method and parameter
    DIR/cases/<id>/        one folder per run, as in a batch (summary.json, ...)

Runs are found again by their case's hash, as in a batch: a killed run, or the same command
again (or with a larger N: the first points of a seeded Sobol' sequence stay the same),
computes only what is missing.
"""

from __future__ import annotations

import math
import os
import secrets
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from railforce import __version__
from railforce.batch.common import (
    CASES,
    MANIFEST,
    SEARCH_MANIFEST,
    BatchError,
    _json,
    _now,
    _read_json,
)
from railforce.batch.executors import InProcessExecutor
from railforce.batch.planning import DEFAULT_MAX_CHUNK, DEFAULT_MEMORY
from railforce.batch.states import evaluation_state
from railforce.batch.store import _execute, _Progress, _seal, _Store
from railforce.batch.table import _csv_text
from railforce.case.sweep import SweepCase, expand_cases, value_si
from railforce.criteria import registry
from railforce.outputs import write_file_atomic
from railforce.uncertainty import analysis
from railforce.uncertainty.sampling import (
    METHODS,
    Design,
    morris_design,
    morris_steps,
    saltelli_design,
    unit_samples,
)
from railforce.uncertainty.spec import UncertaintySpec, load_uncertainty

__all__ = ["FORMAT_VERSION", "MANIFEST_NAME", "SAMPLES_TABLE", "SENSITIVITY_TABLE",
           "SENSITIVITY_METHODS", "UncertaintyRun", "plan_design", "run_uncertainty"]

MANIFEST_NAME = "uncertainty.json"
SAMPLES_TABLE = "samples.csv"
SENSITIVITY_TABLE = "sensitivity.csv"
FORMAT_VERSION = 1
SENSITIVITY_METHODS = ("sobol", "morris", "both", "none")
DEFAULT_MAX_RUNS = 5000


@dataclass
class UncertaintyRun:
    """What :func:`run_uncertainty` did and found (``manifest`` is ``uncertainty.json``)."""

    out_dir: Path
    manifest: dict
    rows: list[dict]
    computed: int
    reused: int
    failed: int
    wall_time_s: float
    notes: list[str] = field(default_factory=list)

    @property
    def criteria(self) -> dict:
        return self.manifest["criteria"]


def _is_power_of_two(n: int) -> bool:
    return n >= 1 and (n & (n - 1)) == 0


def plan_design(d: int, samples: int, method: str, seed: int, sensitivity: str,
                trajectories: int, levels: int) -> Design:
    """The rows of the design: A (and, for Sobol' indices, B and AB_j), then Morris
    trajectories (``M<t>.<k>``)."""
    if method not in METHODS:
        raise BatchError(f"--method: '{method}' is not one of {', '.join(METHODS)}")
    if sensitivity not in SENSITIVITY_METHODS:
        raise BatchError(f"--sensitivity: '{sensitivity}' is not one of "
                         f"{', '.join(SENSITIVITY_METHODS)}")
    if samples < 2:
        raise BatchError("--samples: at least 2")
    if sensitivity in ("sobol", "both"):
        if not _is_power_of_two(samples):
            lower = 1 << (samples.bit_length() - 1)
            raise BatchError(f"--samples {samples}: Sobol' indices need a power of 2 (the "
                             f"balance of the Sobol' points, scipy.stats.sobol_indices): give "
                             f"{lower} or {lower * 2}")
        design = saltelli_design(method, samples, d, seed)
    else:
        design = Design(unit_samples(method, samples, d, seed), ["A"] * samples, samples, d)
    if sensitivity in ("morris", "both"):
        m = morris_design(trajectories, d, seed + 1, levels)
        design = Design(np.vstack([design.u, m.u]), design.role + m.role, samples, d)
        design.morris_r = trajectories  # type: ignore[attr-defined]
    return design


def _check_folder(out: Path) -> dict:
    if out.exists() and not out.is_dir():
        raise BatchError(f"{out} exists and is not a folder")
    if not out.is_dir():
        return {}
    names = {p.name for p in out.iterdir() if not p.name.startswith(".")}
    if MANIFEST in names or SEARCH_MANIFEST in names:
        raise BatchError(f"{out} is a batch or critical-search folder; 'railforce uncertainty' "
                         "writes into a folder of its own: choose another --out folder")
    others = sorted(names - {MANIFEST_NAME, SAMPLES_TABLE, SENSITIVITY_TABLE, CASES,
                             "manifest.json"})
    if others:
        raise BatchError(f"{out} is not empty and not an uncertainty folder (it holds "
                         f"{', '.join(others[:5])}); choose another --out folder")
    previous = _read_json(out / MANIFEST_NAME) if MANIFEST_NAME in names else {}
    if names and MANIFEST_NAME in names and (not isinstance(previous, dict) or
                                             previous.get("kind") != "uncertainty"):
        raise BatchError(f"{out / MANIFEST_NAME} is not an uncertainty manifest")
    return previous or {}


def _design_record(spec: UncertaintySpec, method: str, seed: int, sensitivity: str,
                   trajectories: int, levels: int) -> dict:
    import hashlib
    import json

    rec = {"parameters_sha256": spec.sha256, "method": method, "seed": seed,
           "sensitivity": sensitivity,
           "trajectories": trajectories if sensitivity in ("morris", "both") else None,
           "levels": levels if sensitivity in ("morris", "both") else None}
    rec["sha256"] = hashlib.sha256(json.dumps(rec, sort_keys=True).encode()).hexdigest()
    return rec


def run_uncertainty(case: str | os.PathLike[str], out_dir: str | os.PathLike[str], *,
                    samples: int, method: str = "sobol", seed: int | None = None,
                    sensitivity: str = "sobol", trajectories: int = 10, levels: int = 4,
                    executor=None, memory_limit: int = DEFAULT_MEMORY,
                    max_chunk: int = DEFAULT_MAX_CHUNK, max_runs: int = DEFAULT_MAX_RUNS,
                    new_design: bool = False, retry_failed: bool = False,
                    n_resamples: int = 999,
                    progress: Callable[[float, int, str], None] | None = None
                    ) -> UncertaintyRun:
    """Sample the case's uncertain parameters (:func:`~railforce.uncertainty.spec.
    load_uncertainty`), run every sample into ``out_dir`` and analyse them.

    ``samples`` is the base sample size N: N runs for the probabilities (the rows of A; with
    Sobol' indices also the N rows of B, so 2N), N (d + 1) more for Sobol' indices (B and
    AB_j, d parameters), ``trajectories`` x (d + 1) for Morris screening. ``seed`` None: a
    new one, or the folder's when it holds this design (a resumed run).

    Raises
    ------
    CaseError
        The case or a range is invalid (file, line, field).
    BatchError
        The folder holds something else or another design (without ``new_design``), the
        design is too large (``max_runs``), an option is invalid.
    """
    t0 = time.perf_counter()
    out = Path(out_dir)
    previous = _check_folder(out)
    spec = load_uncertainty(case)
    d = len(spec.parameters)
    old_design = previous.get("design") or {}
    if seed is None:
        seed = old_design.get("seed") if old_design.get("parameters_sha256") == spec.sha256 \
            and isinstance(old_design.get("seed"), int) else secrets.randbelow(2 ** 31)
    record = _design_record(spec, method, seed, sensitivity, trajectories, levels)
    notes = list(spec.notes)
    if old_design and old_design.get("sha256") != record["sha256"]:
        if not new_design:
            raise BatchError(
                f"{out} holds another uncertainty design (sha256 "
                f"{str(old_design.get('sha256'))[:16]}: method {old_design.get('method')}, "
                f"seed {old_design.get('seed')}, sensitivity {old_design.get('sensitivity')}; "
                f"this one {record['sha256'][:16]}: method {method}, seed {seed}, "
                f"sensitivity {sensitivity}, or other ranges). Give --new-design to run it "
                "into this folder (runs it shares are reused), or choose another --out folder")
        notes.append(f"another design than the last run's ({str(old_design.get('sha256'))[:16]})")
    elif old_design and old_design.get("samples") not in (None, samples):
        notes.append(f"N changed from {old_design.get('samples')} to {samples}: the runs the "
                     "two share are reused")
    design = plan_design(d, samples, method, seed, sensitivity, trajectories, levels)
    runs = len(design.role)
    if runs > max_runs:
        raise BatchError(
            f"the design has {runs} runs ({_runs_text(samples, d, sensitivity, trajectories)}), "
            f"more than the limit of {max_runs}: every run is resolved and held in memory "
            f"before the first one starts; give --max-runs {runs}, a smaller N, or "
            "--sensitivity morris (cheaper for many parameters)")
    values = np.column_stack([p.distribution.ppf(design.u[:, j])
                              for j, p in enumerate(spec.parameters)]) if d else design.u
    points = [{p.key: p.distribution.written(values[i, j])
               for j, p in enumerate(spec.parameters)} for i in range(runs)]
    where = [{p.key: (p.field, p.line) for p in spec.parameters}] * runs
    cases = expand_cases([(spec.base, None)], points, [(None, {})],
                         sweep_source=spec.base.source, point_lines=where, scenario_lines={})
    for i, sc in enumerate(cases):
        sc.label = f"{design.role[i]}: " + sc.label
    own = executor is None
    executor = InProcessExecutor() if own else executor
    store = _Store(out)
    store.lock()
    try:
        store.cleanup()
        statuses: dict[str, tuple[str, dict | None]] = {}
        todo: list[SweepCase] = []
        reused = 0
        for sc in cases:
            if sc.case_id in statuses:
                continue
            status, payload, _ = store.status(sc, False)
            if status == "failed" and retry_failed:
                status, payload = "pending", None
            statuses[sc.case_id] = (status, payload)
            if status == "pending":
                todo.append(sc)
            else:
                reused += 1
        runs_list = list(previous.get("runs") or [])
        this_run = {"run": (runs_list[-1].get("run", 0) + 1) if runs_list else 1,
                    "started": _now(), "finished": None, "railforce_version": __version__,
                    "design_sha256": record["sha256"], "samples": samples,
                    "executor": executor.describe(), "to_compute": len(todo),
                    "reused": reused, "computed": 0, "failed": 0, "wall_time_s": None,
                    "notes": notes}
        runs_list.append(this_run)
        failed_now = [0]

        def on_case(sc: SweepCase, status: str, info: dict) -> None:
            statuses[sc.case_id] = (status, info["payload"])
            this_run["computed"] += status == "done"
            failed_now[0] += status == "failed"
            this_run["failed"] = failed_now[0]

        def save(final: bool = False) -> tuple[dict, list[dict]]:
            manifest, rows, sens = _results(spec, design, cases, statuses, record, samples,
                                            runs_list, notes, n_resamples=n_resamples,
                                            analyse=final)
            write_file_atomic(out / SAMPLES_TABLE, _csv_text(_columns(spec, rows), rows))
            if final:
                write_file_atomic(out / SENSITIVITY_TABLE,
                                  _csv_text(list(SENSITIVITY_COLUMNS), sens))
            write_file_atomic(out / MANIFEST_NAME, _json(manifest))
            _seal(out, [MANIFEST_NAME, SAMPLES_TABLE, SENSITIVITY_TABLE], "uncertainty")
            return manifest, rows

        save()
        bar = _Progress(total=len(todo), callback=progress)
        bar.report("starting")
        _execute(todo, store, executor, histories=False, run_number=this_run["run"],
                 memory_limit=memory_limit, max_chunk=max_chunk, progress=bar,
                 on_case=on_case, on_chunk=save, sweep_sha256=record["sha256"])
        this_run["finished"] = _now()
        this_run["wall_time_s"] = round(time.perf_counter() - t0, 3)
        manifest, rows = save(final=True)
    finally:
        if own:
            executor.close()
        store.unlock()
    return UncertaintyRun(out, manifest, rows, this_run["computed"], reused,
                          sum(s == "failed" for s, _ in statuses.values()),
                          this_run["wall_time_s"], notes)


def _runs_text(n: int, d: int, sensitivity: str, r: int) -> str:
    parts = []
    if sensitivity in ("sobol", "both"):
        parts.append(f"N (d + 2) = {n} x {d + 2} for Sobol' indices")
    else:
        parts.append(f"N = {n} samples")
    if sensitivity in ("morris", "both"):
        parts.append(f"{r} Morris trajectories x (d + 1) = {r * (d + 1)}")
    return ", ".join(parts)


# -- the tables and the analysis -----------------------------------------------------------

#: the columns of sensitivity.csv (docs/uncertainty.md)
SENSITIVITY_COLUMNS = ("criterion", "output", "method", "parameter", "first", "first_low",
                       "first_high", "total", "total_low", "total_high", "mu_star",
                       "mu_star_low", "mu_star_high", "mu", "sigma", "n", "note")

_KIND_FIELDS = ("state", "value", "limit", "margin", "governing")


def _kinds(statuses: dict) -> list[str]:
    found: set[str] = set()
    for status, payload in statuses.values():
        if status == "done" and payload:
            for c in payload.get("criteria") or []:
                found.add(str(c.get("name", "")).split(".")[0])
    known = registry.names()
    return [k for k in known if k in found] + sorted(found - set(known) - {""})


def _rows(spec: UncertaintySpec, design: Design, cases: list[SweepCase], statuses: dict,
          kinds: list[str]) -> list[dict]:
    rows = []
    for i, sc in enumerate(cases):
        status, payload = statuses.get(sc.case_id, ("pending", None))
        row: dict[str, Any] = {"index": i, "role": design.role[i], "case_id": sc.case_id,
                               "status": status}
        for p in spec.parameters:
            v = sc.values.get(p.key)
            row[p.key] = v
            row[f"{p.key} [SI]"] = value_si(v)[0]
        if status == "pending":
            rows.append(row)
            continue
        summary = payload if status == "done" else None
        error = None if status == "done" else (payload or {})
        for kind in ("any", *kinds):
            ev = evaluation_state(summary, kind, error)
            prefix = "verdict" if kind == "any" else kind
            if kind == "any":
                row["verdict"] = ev["state"]
                row["verdict_reasons"] = ev["reason"]
                row["creep_above_friction"] = ev["creep_above_friction"]
                row["first_event.kind"] = (ev["first_event"] or {}).get("kind")
                row["error"] = ev["error"]
                continue
            for f in _KIND_FIELDS:
                row[f"{prefix}.{f}"] = ev[f]
        row["folder"] = f"{CASES}/{sc.case_id}"
        rows.append(row)
    return rows


def _columns(spec: UncertaintySpec, rows: list[dict]) -> list[str]:
    head = ["index", "role", "case_id", "status"]
    params = [c for p in spec.parameters for c in (p.key, f"{p.key} [SI]")]
    run = ["verdict", "verdict_reasons", "creep_above_friction", "first_event.kind"]
    seen: dict[str, None] = {}
    for r in rows:
        for k in r:
            seen.setdefault(k, None)
    kinds = [k for k in seen if k not in head + params + run + ["error", "folder"]]
    return head + params + run + kinds + ["error", "folder"]


def _number(v: Any) -> float:
    if v is None:
        return math.nan
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.nan


def _margin(row: dict, kind: str) -> float | None:
    """The margin of ``kind`` in one row for its quantiles: an infinite value (the Y/Q of a
    lifted wheel, written null in summary.json) has an infinite margin, on the violated side
    of an upper limit, not a missing one (which would leave the quantiles to the runs that
    kept their wheels on the rails)."""
    margin = row.get(f"{kind}.margin")
    value = row.get(f"{kind}.value")
    if margin is None and isinstance(value, float) and math.isinf(value):
        crit = registry.by_name(kind)
        upper = crit is None or crit.comparison == "<="
        return -math.inf if (value > 0) == upper else math.inf
    return margin


def _results(spec: UncertaintySpec, design: Design, cases: list[SweepCase], statuses: dict,
             record: dict, samples: int, runs_list: list[dict], notes: list[str], *,
             n_resamples: int, analyse: bool) -> tuple[dict, list[dict], list[dict]]:
    kinds = _kinds(statuses)
    rows = _rows(spec, design, cases, statuses, kinds)
    counts = {s: sum(r["status"] == s for r in rows) for s in ("done", "failed", "pending")}
    manifest: dict[str, Any] = {
        "kind": "uncertainty", "format_version": FORMAT_VERSION,
        "railforce_version": __version__,
        "case": {"source": spec.base.source, "sha256_file": spec.base.file_sha256},
        "description": spec.description,
        "complete": counts["pending"] == 0,
        "design": {**record, "samples": samples, "runs": len(rows),
                   "probability_runs": sum(r in ("A", "B") for r in design.role),
                   "roles": {"A": "probability (and Sobol')", "B": "probability and Sobol'",
                             "AB<j>": "Sobol': A with parameter j from B",
                             "M<t>.<k>": "Morris trajectory t, step k"}},
        "parameters": [p.to_dict() for p in spec.parameters],
        "counts": counts, "table": SAMPLES_TABLE, "sensitivity_table": SENSITIVITY_TABLE,
        "cases_folder": CASES, "notes": notes, "runs": runs_list,
        "criteria": {}, "verdict": None,
    }
    if not analyse or counts["pending"]:
        return manifest, rows, []
    sens_rows: list[dict] = []
    prob_idx = [i for i, r in enumerate(design.role) if r in ("A", "B")]
    has_sobol = any(r.startswith("AB") for r in design.role)
    has_morris = any(r.startswith("M") for r in design.role)
    steps = morris_steps(_morris_part(design)) if has_morris else []
    m_offset = next((i for i, r in enumerate(design.role) if r.startswith("M")), 0)
    keys = [p.key for p in spec.parameters]
    for kind in ("any", *kinds):
        prefix = "verdict" if kind == "any" else kind
        state_col = "verdict" if kind == "any" else f"{kind}.state"
        states = [rows[i][state_col] for i in prob_idx]
        bad = np.array([s != "satisfied" for s in (r[state_col] for r in rows)], dtype=float)
        margin = np.array([_number(r.get(f"{prefix}.margin")) for r in rows]) \
            if kind != "any" else None
        entry: dict[str, Any] = {"probability": analysis.probability(states)}
        if kind != "any":
            entry["value"] = analysis.quantiles([rows[i].get(f"{kind}.value")
                                                 for i in prob_idx])
            entry["margin"] = analysis.quantiles([_margin(rows[i], kind) for i in prob_idx])
            limits = [float(x) for x in (rows[i].get(f"{kind}.limit") for i in prob_idx)
                      if x is not None]
            same = bool(limits) and max(limits) - min(limits) <= 1e-6 * max(
                abs(max(limits)), 1e-300)
            # one number when the sampled parameters do not move the limit (to round-off),
            # else its quantiles (Nadal's limit moves with the flange angle and friction)
            entry["limit"] = (limits[0] if same else analysis.quantiles(limits)
                              if limits else None)
            gov = [rows[i].get(f"{kind}.governing") for i in prob_idx]
            entry["governing"] = {g: gov.count(g) for g in dict.fromkeys(gov) if g}
        outputs = [("not_satisfied", bad)] + ([("margin", margin)] if margin is not None else [])
        entry["sobol"], entry["morris"] = {}, {}
        for name, y in outputs:
            if has_sobol:
                ia, ib = design.rows("A"), design.rows("B")
                iab = np.array([design.rows(f"AB{j}") for j in range(design.d)])
                res = analysis.sobol(y[ia], y[ib], y[iab], n_resamples=n_resamples,
                                     seed=record["seed"] % (2 ** 31))
                entry["sobol"][name] = {**res, "parameters": keys}
                for j, k in enumerate(keys):
                    sens_rows.append({"criterion": kind, "output": name, "method": "sobol",
                                      "parameter": k, "n": design.n, "note": res["reason"],
                                      **({f: res[f][j] for f in (
                                          "first", "first_low", "first_high", "total",
                                          "total_low", "total_high")}
                                         if res.get("first") is not None else {})})
            if has_morris:
                ym = y[m_offset:]
                res = analysis.morris_indices(ym, steps, design.d, n_resamples=n_resamples,
                                              seed=record["seed"] % (2 ** 31))
                entry["morris"][name] = {**res, "parameters": keys}
                for j, k in enumerate(keys):
                    sens_rows.append({"criterion": kind, "output": name, "method": "morris",
                                      "parameter": k, "n": res["effects"][j],
                                      "note": (f"{res['skipped']} step(s) without a finite "
                                               "value left out") if res["skipped"] else None,
                                      **{f: res[f][j] for f in ("mu_star", "mu_star_low",
                                                                "mu_star_high", "mu",
                                                                "sigma")}})
        xs = {p.key: np.array([_number(v) for v in design_values(spec, cases, prob_idx, p)])
              for p in spec.parameters}
        entry["verdict"] = _verdict(kind, entry, spec, xs, np.array(
            [s != "satisfied" for s in states], dtype=float))
        if kind == "any":
            manifest["verdict"] = entry["verdict"]
        manifest["criteria"][kind] = entry
    return manifest, rows, sens_rows


def _morris_part(design: Design) -> Design:
    idx = [i for i, r in enumerate(design.role) if r.startswith("M")]
    return Design(design.u[idx], [design.role[i] for i in idx],
                  getattr(design, "morris_r", 0), design.d)


def design_values(spec: UncertaintySpec, cases: list[SweepCase], idx: list[int], p) -> list:
    """The sampled values of parameter ``p`` in the runs ``idx``, as numbers in the unit
    they were written in (a discrete range: the value's position in its list)."""
    out = []
    dist = p.distribution
    for i in idx:
        v = cases[i].values.get(p.key)
        if dist.kind == "discrete":
            out.append(float(dist.values.index(v)) if v in dist.values else math.nan)
        elif isinstance(v, int | float):
            out.append(float(v))
        else:
            try:
                out.append(float(str(v).split()[0]))
            except ValueError:
                out.append(math.nan)
    return out


def _fmt_x(p, x: float) -> str:
    d = p.distribution
    if d.kind == "discrete":
        return str(d.values[int(round(x))])
    return f"{x:.4g}{(' ' + d.unit) if d.unit else ''}"


def _verdict(kind: str, entry: dict, spec: UncertaintySpec, xs: dict, bad: np.ndarray
             ) -> dict[str, Any]:
    """The robust verdict of one criterion in plain words, with the parameters it depends on
    and where it flips."""
    pr = entry["probability"]
    n, v, u, s = pr["n"], pr["violated"], pr["undetermined"], pr["satisfied"]
    name = "the verdict (every criterion)" if kind == "any" else kind
    pct = f"{pr['confidence'] * 100:.0f} %"
    drivers = _drivers(entry, spec)
    if not drivers and 0 < bad.sum() < bad.size:
        # no indices (--sensitivity none): rank by how much the share of runs not satisfied
        # changes across the parameter's quartiles (a marginal view, as the flips)
        spreads = []
        for p in spec.parameters:
            x = xs[p.key]
            ok = np.isfinite(x)
            if ok.sum() >= 4:
                cf = analysis.conditional_flip(x[ok], bad[ok], bins=4 if ok.sum() >= 16 else 2)
                spreads.append({"parameter": p.key, "measure": "spread of the share not "
                                "satisfied over its quartiles", "index": cf["spread"],
                                "low": None, "high": None})
        drivers = sorted(spreads, key=lambda dr: -dr["index"])
    out: dict[str, Any] = {"status": None, "text": "", "drivers": drivers, "flips": []}
    if n == 0:
        out.update(status="undetermined", text=f"{name}: no sample was evaluated")
        return out
    if s == n:
        out.update(status="satisfied_for_all", text=(
            f"{name} is satisfied for every plausible combination sampled ({n} of {n}); the "
            f"probability of violation is below {pr['ci_high']:.2%} ({pct}, Clopper-Pearson)"))
    elif v == n:
        out.update(status="violated_for_all", text=(
            f"{name} is violated for every plausible combination sampled ({n} of {n}); the "
            f"probability of violation is above {pr['ci_low']:.2%} ({pct}, Clopper-Pearson)"))
    elif s == 0:
        out.update(status="not_satisfied_for_all", text=(
            f"{name} is satisfied in none of the {n} plausible combinations sampled: {v} "
            f"violated, {u} undetermined (a failed run or one that left the model's range, "
            "never taken as safe)"))
    else:
        out.update(status="dependent", text=(
            f"{name} depends on the parameters: violated in {v} of {n} plausible "
            f"combinations ({v / n:.1%}), satisfied in {s}" +
            (f", undetermined in {u}" if u else "") +
            f"; the probability of violation lies in {pr['ci_low']:.1%}-{pr['ci_high']:.1%} "
            f"({pct}, Clopper-Pearson" + (", the undetermined counted either way)" if u
                                          else ")")))
        by_key = {p.key: p for p in spec.parameters}
        flips = []
        for dname in [dr["parameter"] for dr in drivers[:3]]:
            p = by_key[dname]
            x = xs[dname]
            ok = np.isfinite(x)
            if ok.sum() < 4:
                continue
            cf = analysis.conditional_flip(x[ok], bad[ok], bins=4 if ok.sum() >= 16 else 2)
            g = cf["groups"]
            lo, hi = g[0], g[-1]
            flips.append({"parameter": dname, **cf})
            shown_name = dname.removeprefix("vehicle.overrides.")
            def span(g: dict, p=p) -> str:
                if g["from"] == g["to"]:
                    return f"at {_fmt_x(p, g['from'])}"
                return f"from {_fmt_x(p, g['from'])} to {_fmt_x(p, g['to'])}"
            if cf["spread"] > 0:
                out["text"] += (f". With {shown_name} {span(lo)} it is not satisfied in "
                                f"{lo['share_not_satisfied']:.0%} of the samples, "
                                f"{span(hi)} in {hi['share_not_satisfied']:.0%}")
                # a flip of the verdict, not noise: the share changes by half or more and
                # does not go back and forth across the groups
                if cf["flips"] and cf["spread"] >= 0.5 and cf["monotonic"]:
                    a, b = cf["flips"][0]["between"]
                    out["text"] += (f" (it flips between {_fmt_x(p, a)} and "
                                    f"{_fmt_x(p, b)})")
                elif not cf["monotonic"]:
                    out["text"] += (" (the share does not change monotonically along it: "
                                    "the noise of few samples or an interaction with other "
                                    "parameters; see samples.csv)")
        out["flips"] = flips
    if drivers:
        def ci(dr: dict) -> str:
            if dr.get("low") is None or dr.get("high") is None:
                return ""
            return f", {pct} CI {dr['low']:.2f}-{dr['high']:.2f}"
        shown = ", ".join(f"{dr['parameter'].removeprefix('vehicle.overrides.')} "
                          f"({dr['measure']} {dr['index']:.2f}{ci(dr)})"
                          for dr in drivers[:3] if dr["index"] is not None)
        if shown:
            out["text"] += f". Most influential: {shown}"
    return out


def _drivers(entry: dict, spec: UncertaintySpec) -> list[dict]:
    """The parameters ranked by their influence on the criterion: the total Sobol' index of
    "not satisfied" (when the state varies), else of the margin, else Morris mu*."""
    keys = [p.key for p in spec.parameters]
    for out_name in ("not_satisfied", "margin"):
        res = (entry.get("sobol") or {}).get(out_name)
        if res and res.get("total") is not None:
            order = np.argsort([-t for t in res["total"]])
            return [{"parameter": keys[j], "measure": f"S_T of {out_name}",
                     "index": res["total"][j], "low": res["total_low"][j],
                     "high": res["total_high"][j], "first": res["first"][j]}
                    for j in order]
    for out_name in ("not_satisfied", "margin"):
        res = (entry.get("morris") or {}).get(out_name)
        if res and any(m is not None for m in res["mu_star"]) and any(
                (m or 0) > 0 for m in res["mu_star"]):
            order = np.argsort([-(m if m is not None else -1) for m in res["mu_star"]])
            return [{"parameter": keys[j], "measure": f"Morris mu* of {out_name}",
                     "index": res["mu_star"][j], "low": res["mu_star_low"][j],
                     "high": res["mu_star_high"][j]} for j in order]
    return []
