"""Running a sweep into a batch folder (:func:`run_batch`): resuming, reusing cases, the
checks of the folder and the sweep, ``batch.json`` and the plots."""

from __future__ import annotations

import contextlib
import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from railforce import __version__
from railforce.batch.common import (
    CASES,
    FORMAT_VERSION,
    MANIFEST,
    PLOTS,
    SEARCH_MANIFEST,
    SEARCH_PARTIAL_TABLE,
    SEARCH_TABLE,
    TABLE,
    BatchError,
    _json,
    _now,
    _read_json,
)
from railforce.batch.executors import InProcessExecutor
from railforce.batch.planning import DEFAULT_MAX_CHUNK, DEFAULT_MEMORY
from railforce.batch.store import _ROLE_WORD, _execute, _inputs_of, _Progress, _seal, _Store
from railforce.batch.table import _csv_text, _table, verdict_row
from railforce.case.sweep import SweepCase, SweepPlan
from railforce.outputs import write_file_atomic

# -- the batch -----------------------------------------------------------------------------

@dataclass
class BatchRun:
    """What :func:`run_batch` did.

    out_dir : the batch folder; manifest : the content of ``batch.json``
    rows : the table, one dict per case; columns : its column order
    computed, reused, failed : sweep indices computed in this run, found done on disk,
        failed (in this run or kept from an earlier one)
    wall_time_s : of this run; chunks : the chunks of this run, as sweep indices
    plots : plot name -> {"png": path, "svg": path} (relative to out_dir)
    notes : what changed since the last run in this folder, in sentences (another sweep, a
        changed measured file and how many cases it made recompute); also in ``runs[-1]``
    """

    out_dir: Path
    manifest: dict
    rows: list[dict]
    columns: list[str]
    computed: list[int]
    reused: list[int]
    failed: list[int]
    wall_time_s: float
    chunks: list[list[int]]
    plots: dict[str, dict[str, str]]
    notes: list[str] = field(default_factory=list)

    @property
    def complete(self) -> bool:
        return self.manifest["counts"]["pending"] == 0


def read_manifest(out_dir: str | os.PathLike[str]) -> dict:
    """The ``batch.json`` of a batch folder.

    Raises BatchError if it is missing or not a batch manifest.
    """
    path = Path(out_dir) / MANIFEST
    data = _read_json(path)
    if not isinstance(data, dict) or data.get("kind") != "batch":
        raise BatchError(f"{out_dir} is not a railforce batch folder (no {MANIFEST} of kind "
                         "'batch')")
    return data


def run_batch(plan: SweepPlan, out_dir: str | os.PathLike[str], *, executor=None,
              histories: bool = False, retry_failed: bool = False,
              memory_limit: int = DEFAULT_MEMORY, max_chunk: int = DEFAULT_MAX_CHUNK,
              plots: bool = True,
              progress: Callable[[float, int, str], None] | None = None,
              new_sweep: bool = False) -> BatchRun:
    """Run (or resume) a sweep into the batch folder ``out_dir``.

    Cases already in the folder with the same hash, the same measured files and railforce
    version are not computed again (with ``histories``, only those that have their
    histories); failed cases are kept as failed unless ``retry_failed``. The manifest and the
    table are rewritten after every chunk. ``progress(done, total, note)``: cases done
    (fractional while chunks run).

    A folder that holds another sweep (another sha256 of the definition) is refused unless
    ``new_sweep``; then its computed cases are reused where the new sweep has them, and
    ``runs[]`` records the sweep of every run. Input files that changed since the last run
    (a measured file) are named in ``BatchRun.notes`` with the number of cases recomputed.

    Raises
    ------
    BatchError
        The folder is used by another batch, holds something else (a critical search, other
        files) or another sweep (without ``new_sweep``).
    """
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise BatchError(f"{out} exists and is not a folder")
    if out.is_dir() and any(not p.name.startswith(".") for p in out.iterdir()):
        if (out / MANIFEST).exists():
            read_manifest(out)
        elif any((out / n).exists() for n in (SEARCH_MANIFEST, SEARCH_TABLE,
                                              SEARCH_PARTIAL_TABLE)):
            raise BatchError(f"{out} is a critical-search folder ({SEARCH_MANIFEST}); a batch "
                             "needs a folder of its own: choose another --out folder")
        elif not (out / CASES).is_dir():
            raise BatchError(f"{out} is not empty and not a batch folder; choose another "
                             "--out folder")
    own = executor is None
    executor = InProcessExecutor() if own else executor
    store = _Store(out)
    store.lock()
    try:
        return _run_locked(plan, out, store, executor, histories=histories,
                           retry_failed=retry_failed, memory_limit=memory_limit,
                           max_chunk=max_chunk, plots=plots, progress=progress,
                           new_sweep=new_sweep)
    finally:
        if own:
            executor.close()
        store.unlock()


def _sweep_record(plan: SweepPlan) -> dict:
    return {"sha256": plan.sha256, "source": plan.source, "title": plan.title}


def _previous_sweep(previous: dict) -> dict:
    """The sweep of the last run of a manifest: ``runs[-1].sweep``, else its ``sweep``."""
    runs = previous.get("runs") or []
    last = runs[-1].get("sweep") if runs and isinstance(runs[-1], dict) else None
    if isinstance(last, dict) and last.get("sha256"):
        return last
    sweep = previous.get("sweep") or {}
    return {"sha256": sweep.get("sha256"), "source": sweep.get("source"),
            "title": previous.get("title")}


def _check_same_sweep(plan: SweepPlan, out: Path, previous: dict, new_sweep: bool) -> bool:
    """Whether the folder's last sweep differs; refuse that unless ``new_sweep``."""
    last = _previous_sweep(previous)
    if not previous or not last.get("sha256") or last["sha256"] == plan.sha256:
        return False
    if not new_sweep:
        runs = previous.get("runs") or []
        raise BatchError(
            f"{out} holds the results of another sweep: sha256 {last['sha256'][:16]} "
            f"({last.get('source')}, {len(runs)} run(s)); this sweep ({plan.source}) is "
            f"sha256 {plan.sha256[:16]}. Give --new-sweep to run it into this folder (the "
            "cases it shares with the old sweep are reused; batch.json records the sweep of "
            "every run), or choose another --out folder")
    return True


def _input_changes(plan: SweepPlan, previous: dict, todo: list[SweepCase],
                   current: dict[str, dict]) -> tuple[list[dict], list[str]]:
    """The input files (measured files, case and vehicle files) whose sha256 changed since
    the last run, each with the number of cases recomputed that read it; and the sentences."""
    before = {i.get("file"): i for i in previous.get("inputs") or [] if isinstance(i, dict)}
    changes, notes = [], []
    explained: set[str] = set()
    for f, item in current.items():
        old = before.get(f)
        if old is None or old.get("sha256") == item["sha256"]:
            continue
        readers = [sc for sc in todo if any(i["file"] == f for i in sc.inputs)]
        explained.update(sc.case_id for sc in readers)
        changes.append({"role": item["role"], "file": f, "sha256_before": old.get("sha256"),
                        "sha256_now": item["sha256"], "cases_recomputed": len(readers)})
        word = _ROLE_WORD.get(item["role"], "input file")
        if readers:
            notes.append(f"the {word} {f} changed since the last run (sha256 "
                         f"{str(old.get('sha256'))[:12]} -> {item['sha256'][:12]}): "
                         f"{len(readers)} case(s) recomputed")
        else:
            notes.append(f"the {word} {f} changed since the last run (sha256 "
                         f"{str(old.get('sha256'))[:12]} -> {item['sha256'][:12]}), but "
                         "not the cases made from it: none recomputed")
    old_cases = {(c.get("label"), c.get("scenario"), c.get("case_file")): c.get("sha256")
                 for c in previous.get("cases") or [] if isinstance(c, dict)}
    other = [sc for sc in todo if sc.case_id not in explained
             and old_cases.get((sc.label, sc.scenario, sc.case_file)) not in (None, sc.sha256)]
    if other:
        notes.append(f"{len(other)} case(s) differ from the same point of the last run (their "
                     "resolved case changed, e.g. a vehicle preset was edited): recomputed")
    return changes, notes


def _remove_stale_plots(out: Path, keep: dict) -> None:
    """Delete every plot file in DIR/plots that ``keep`` (the manifest's plots) does not
    list, so that no figure of an earlier run stays beside the new results."""
    folder = out / PLOTS
    if not folder.is_dir():
        return
    listed = {str(Path(path)) for paths in keep.values() for path in paths.values()}
    for f in folder.iterdir():
        if f.is_file() and str(f.relative_to(out)) not in listed:
            f.unlink(missing_ok=True)
    with contextlib.suppress(OSError):
        folder.rmdir()  # only if empty


def _run_locked(plan, out, store, executor, *, histories, retry_failed, memory_limit,
                max_chunk, plots, progress, new_sweep=False) -> BatchRun:
    t0 = time.perf_counter()
    previous = _read_json(out / MANIFEST) or {}
    sweep_changed = _check_same_sweep(plan, out, previous, new_sweep)
    store.cleanup()
    runs = list(previous.get("runs", []))
    run_number = (runs[-1]["run"] + 1) if runs else 1
    entries: list[dict] = []
    by_id: dict[str, dict] = {}
    for sc in plan.cases:
        status, payload, record = store.status(sc, histories)
        if status == "failed" and retry_failed:
            status, payload, record = "pending", None, {}
        e = {"status": status, "summary": payload if status == "done" else None,
             "error": payload if status == "failed" else None,
             "computed_in_run": record.get("computed_in_run"), "chunk": record.get("chunk")}
        entries.append(by_id.setdefault(sc.case_id, e))
    reused = [sc.index for sc, e in zip(plan.cases, entries, strict=True)
              if e["status"] == "done"]
    kept_failed = [sc.index for sc, e in zip(plan.cases, entries, strict=True)
                   if e["status"] == "failed"]
    todo: list[SweepCase] = []
    seen: set[str] = set()
    for sc, e in zip(plan.cases, entries, strict=True):
        if e["status"] == "pending" and sc.case_id not in seen:
            seen.add(sc.case_id)
            todo.append(sc)
    inputs = _inputs_of(plan.cases)
    changes, notes = _input_changes(plan, previous, todo, inputs)
    if sweep_changed:
        last = _previous_sweep(previous)
        notes.insert(0, f"another sweep than the last run's (sha256 {last['sha256'][:16]}, "
                        f"{last.get('source')}): {len(reused)} case(s) reused, {len(todo)} to "
                        "compute")
    this_run = {"run": run_number, "started": _now(), "finished": None,
                "railforce_version": __version__, "sweep": _sweep_record(plan),
                "sweep_changed": sweep_changed, "input_changes": changes, "notes": notes,
                "executor": executor.describe(),
                "histories": histories, "memory_limit_bytes": memory_limit,
                "max_chunk": max_chunk, "to_compute": len(todo), "reused": len(reused),
                "computed": 0, "failed": 0, "chunks": None, "wall_time_s": None}
    runs.append(this_run)
    plot_paths: dict[str, dict[str, str]] = previous.get("plots", {}) or {}
    if todo or sweep_changed:
        plot_paths = {}  # the earlier plots do not show what this run's table will
    _remove_stale_plots(out, plot_paths)

    def manifest() -> dict:
        return _manifest(plan, entries, runs, plot_paths, histories, inputs)

    def save() -> tuple[list[str], list[dict]]:
        columns, rows = _table(plan, entries)
        write_file_atomic(out / TABLE, _csv_text(columns, rows))
        write_file_atomic(out / MANIFEST, _json(manifest()))
        _seal(out, [TABLE, MANIFEST], "batch")
        return columns, rows

    save()
    computed: list[int] = []
    failed_now: list[int] = []
    indices: dict[str, list[int]] = {}
    for sc in plan.cases:
        indices.setdefault(sc.case_id, []).append(sc.index)

    def on_case(sc: SweepCase, status: str, info: dict) -> None:
        e = by_id[sc.case_id]
        e["status"] = status
        e["summary"] = info["payload"] if status == "done" else None
        e["error"] = info["payload"] if status == "failed" else None
        e["computed_in_run"] = run_number
        e["chunk"] = info["record"]["chunk"]
        (computed if status == "done" else failed_now).extend(indices[sc.case_id])
        this_run["computed"] = len(computed)
        this_run["failed"] = len(failed_now)

    bar = _Progress(total=len(todo), callback=progress)
    bar.report("starting")

    chunks, _ = _execute(todo, store, executor, histories=histories, run_number=run_number,
                         memory_limit=memory_limit, max_chunk=max_chunk, progress=bar,
                         on_case=on_case, on_chunk=save, sweep_sha256=plan.sha256)
    this_run["chunks"] = chunks
    if plots:
        try:
            plot_paths = _make_plots(plan, entries, out) or {}
        except Exception as exc:  # noqa: BLE001 - the results stand without their plots
            plot_paths = {}
            this_run["plot_error"] = f"{type(exc).__name__}: {exc}"
        _remove_stale_plots(out, plot_paths)
    this_run["finished"] = _now()
    this_run["wall_time_s"] = round(time.perf_counter() - t0, 3)
    columns, rows = save()
    return BatchRun(out, manifest(), rows, columns, sorted(computed), sorted(reused),
                    sorted(failed_now + kept_failed), this_run["wall_time_s"], chunks,
                    plot_paths, notes)


def _manifest(plan: SweepPlan, entries: list[dict], runs: list[dict],
              plot_paths: dict, histories: bool, inputs: dict[str, dict] | None = None
              ) -> dict:
    counts = {"total": len(plan.cases),
              "done": sum(e["status"] == "done" for e in entries),
              "failed": sum(e["status"] == "failed" for e in entries),
              "pending": sum(e["status"] == "pending" for e in entries)}
    verdicts = [verdict_row(e["summary"], None)["verdict"] if e["status"] == "done" else
                "undetermined" if e["status"] == "failed" else "pending" for e in entries]
    x = plan.x_parameter()
    users: dict[str, int] = {}
    for sc in plan.cases:
        for item in sc.inputs:
            users[item["file"]] = users.get(item["file"], 0) + 1
    return {
        "kind": "batch",
        "format_version": FORMAT_VERSION,
        "railforce_version": __version__,
        "title": plan.title,
        "description": plan.description,
        "complete": counts["pending"] == 0,
        "counts": counts,
        "verdicts": {k: verdicts.count(k) for k in
                     ("satisfied", "violated", "undetermined", "not_evaluated", "pending")},
        "sweep": {"source": plan.source, "sha256": plan.sha256, "definition": plan.definition,
                  "parameters": [{"key": p.key, "path": list(p.path), "kind": p.kind,
                                  "si_unit": p.si_unit} for p in plan.parameters],
                  "x_parameter": x.key if x else None,
                  "reference": [r.model_dump(by_alias=True) for r in plan.plots.reference]},
        "inputs": [{**item, "cases": users.get(f, 0)} for f, item in (inputs or {}).items()],
        "table": TABLE,
        "cases_folder": CASES,
        "plots": plot_paths,
        "histories": histories,
        "cases": [{"index": sc.index, "id": sc.case_id, "sha256": sc.sha256, "label": sc.label,
                   "values": sc.values, "scenario": sc.scenario, "case_file": sc.case_file,
                   "title": sc.case.title, "folder": f"{CASES}/{sc.case_id}",
                   "status": e["status"], "computed_in_run": e["computed_in_run"],
                   "chunk": e["chunk"],
                   "verdict": v,
                   "verdict_reasons": (verdict_row(e["summary"], None)["verdict_reasons"]
                                       if e["status"] == "done" else
                                       verdict_row(None, e["error"])["verdict_reasons"]
                                       if e["status"] == "failed" else None),
                   "inputs": [dict(i) for i in sc.inputs],
                   "error": (e["error"] or {}).get("message") if e["error"] else None}
                  for sc, e, v in zip(plan.cases, entries, verdicts, strict=True)],
        "runs": runs,
        "notes": [
            "every case is integrated with its own step control: its numbers do not depend "
            "on the cases that shared its chunk beyond round-off (cases/<id>/batch-case.json "
            "records the chunk)",
            "maxima are of absolute values after the run-in (summary.json 'evaluation')",
            "verdict: satisfied, violated or undetermined (a failed run, or a run whose "
            "verdict cannot be given: the model left its range); only satisfied is safe",
        ],
    }


def _make_plots(plan: SweepPlan, entries: list[dict], out: Path) -> dict | None:
    x = plan.x_parameter()
    if x is None or not any(e["status"] == "done" for e in entries):
        return None
    from railforce.plots import sweep_plots

    points = [(sc, e["summary"]) for sc, e in zip(plan.cases, entries, strict=True)
              if e["status"] == "done"]
    files = sweep_plots(points, x, plan.parameters, out / PLOTS, title=plan.title,
                        reference=plan.plots.reference)
    return {name: {fmt: str(Path(p).relative_to(out)) for fmt, p in paths.items()}
            for name, paths in files.items()}
