"""Critical values (:func:`find_critical`): the lowest value of a parameter at which a
criterion is violated, by a scan and k-section of the first crossing
(:func:`bracket_first_crossing`), with ``search.json`` and ``evaluations.csv``."""

from __future__ import annotations

import contextlib
import dataclasses
import json
import os
import shutil
import tempfile
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from railforce import __version__
from railforce.batch.common import (
    CASES,
    MANIFEST,
    SEARCH_MANIFEST,
    SEARCH_PARTIAL_TABLE,
    SEARCH_TABLE,
    BatchError,
    _json,
    _now,
    _read_json,
)
from railforce.batch.executors import InProcessExecutor
from railforce.batch.planning import DEFAULT_MAX_CHUNK, DEFAULT_MEMORY
from railforce.batch.states import _RANK, DERAILED, STATES, _event_text, evaluation_state
from railforce.batch.store import _ROLE_WORD, _execute, _inputs_of, _Progress, _seal, _Store
from railforce.batch.table import _csv_text
from railforce.case.sweep import BaseCase, SweepCase, expand_cases, parse_parameter
from railforce.case.units import QuantityError, split_quantity
from railforce.criteria import registry
from railforce.outputs import write_file_atomic

# -- critical values -----------------------------------------------------------------------

@dataclass
class SearchResult:
    """The answer to "the lowest value of a parameter at which a criterion is violated".

    Every evaluation is "satisfied", "violated" or "undetermined" (a failed run, or a run
    whose verdict cannot be given: the model left its range, the stretch evaluated was too
    short; :func:`evaluation_state`). Only "satisfied" counts as safe: the search brackets the
    first change from satisfied to not satisfied.

    status : "bracketed" (the first crossing lies in (passing, violating], the upper end a
        real violation), "not_violated" (every evaluation is satisfied), "violated_at_low"
        (the lowest value already violates) or "undetermined" (``reason`` says why: the
        bracket's upper end is an undetermined run, the lowest value is, or the bracket did
        not reach the tolerance)
    passing : the highest value of the bracket that is satisfied, in ``unit``, or None
    violating : the bracket's upper end when it is a real violation, else None
    upper, upper_state : the bracket's upper end (the first value found not satisfied) and
        its state ("violated" or "undetermined"), whatever the status
    reason : why the answer is undetermined (None otherwise)
    first_violated : the lowest evaluated value that is violated, or None
    tolerance : the requested bracket width [unit]
    evaluations : every point evaluated (state, reason, margin, governing, the validity
        flags, iteration; see docs/batch.md)
    crossings : state changes between neighbouring scan points ("pass->violated",
        "pass->undetermined", ...; more than one: the response is not monotonic)
    validity : what the answer rests on: ``creep_above_friction`` and
        ``outside_model_range`` of the evaluations that decide it (``governing``: the passing
        value and the upper end; for "not_violated" every evaluation)
    counts : evaluations per state
    notes : what the answer rests on, in sentences, for the report
    """

    parameter: str
    unit: str
    criterion: str
    low: float
    high: float
    tolerance: float
    status: str
    passing: float | None
    violating: float | None
    iterations: int
    evaluations: list[dict]
    crossings: list[dict]
    notes: list[str]
    out_dir: Path | None = None
    wall_time_s: float = 0.0
    upper: float | None = None
    upper_state: str | None = None
    reason: str | None = None
    first_violated: float | None = None
    validity: dict = field(default_factory=dict)
    counts: dict = field(default_factory=dict)

    @property
    def width(self) -> float | None:
        if self.passing is None or self.upper is None:
            return None
        return abs(self.upper - self.passing)

    def to_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["out_dir"] = str(self.out_dir) if self.out_dir else None
        d["width"] = self.width
        return {"kind": "search", "railforce_version": __version__, **d}


def _split_unit(text: str | float) -> tuple[float, str]:
    if isinstance(text, int | float):
        return float(text), ""
    try:
        number, unit = split_quantity(text)
    except QuantityError as exc:
        raise BatchError(str(exc)) from None
    return number, unit


@dataclass
class Bracket:
    """What :func:`bracket_first_crossing` found (see :class:`SearchResult` for the fields)."""

    status: str
    passing: float | None
    violating: float | None
    iterations: int
    crossings: list[dict]
    upper: float | None = None
    upper_state: str | None = None
    converged: bool = False


_WORD = {"satisfied": "pass", "violated": "violated", "undetermined": "undetermined"}


def _as_state(value: Any) -> str:
    """An evaluation's state: a state name, or True (violated), False (satisfied), None (a
    failed evaluation: undetermined)."""
    if value is True:
        return "violated"
    if value is False:
        return "satisfied"
    if value is None:
        return "undetermined"
    if value in _RANK:
        return value
    raise ValueError(f"not an evaluation state: {value!r}")


def bracket_first_crossing(evaluate: Callable[[list[float], int], dict[float, Any]],
                           low: float, high: float, *, tolerance: float, scan: int = 7,
                           per_iteration: int = 3, max_iterations: int = 30) -> Bracket:
    """Bracket the first change from "satisfied" to "not satisfied" of a response in
    [low, high].

    ``evaluate(values, iteration)`` returns value -> state ("satisfied", "violated",
    "undetermined"; or True = violated, False = satisfied, None = failed = undetermined); the
    values of one call are evaluated together (one batch). An undetermined evaluation is
    never taken as safe: it ends the satisfied stretch like a violation. First ``scan``
    evenly spaced values (iteration 0); the first value that is not satisfied and the
    satisfied value before it bracket the first crossing; then ``per_iteration`` evenly
    spaced values inside the bracket per iteration, keeping the first change each time, until
    the bracket is at most ``tolerance`` wide. Status "bracketed" only when the upper end is a
    real violation and the bracket reached the tolerance; "undetermined" when the upper end
    is an undetermined evaluation (at the lowest value too) or the tolerance was not reached.
    """
    seen: dict[float, str] = {}

    def run(values: list[float], it: int) -> None:
        seen.update({v: _as_state(st) for v, st in evaluate(values, it).items()})

    def first_change(points: list[float]) -> tuple[float, float] | str | None:
        for i, p in enumerate(points):
            if seen[p] != "satisfied":
                return "low" if i == 0 else (points[i - 1], p)
        return None

    scan_points = [low + (high - low) * i / (scan - 1) for i in range(scan)]
    run(scan_points, 0)
    crossings = [{"from": p, "to": q, "change": f"{_WORD[seen[p]]}->{_WORD[seen[q]]}"}
                 for p, q in zip(scan_points, scan_points[1:], strict=False)
                 if seen[p] != seen[q]]
    change = first_change(scan_points)
    if change is None:
        return Bracket("not_violated", None, None, 0, crossings, converged=True)
    if change == "low":
        state = seen[scan_points[0]]
        return Bracket("violated_at_low" if state == "violated" else "undetermined", None,
                       scan_points[0] if state == "violated" else None, 0, crossings,
                       upper=scan_points[0], upper_state=state, converged=True)
    passing, upper = change
    iterations = 0
    while upper - passing > tolerance * (1 + 1e-9) and iterations < max_iterations:
        iterations += 1
        inner = [passing + (upper - passing) * (i + 1) / (per_iteration + 1)
                 for i in range(per_iteration)]
        run(inner, iterations)
        nxt = first_change([passing, *inner, upper])
        if not isinstance(nxt, tuple):  # pragma: no cover - passing is satisfied, upper not
            break
        passing, upper = nxt
    done = upper - passing <= tolerance * (1 + 1e-9)
    state = seen[upper]
    status = "bracketed" if done and state == "violated" else "undetermined"
    return Bracket(status, passing, upper if state == "violated" else None, iterations,
                   crossings, upper=upper, upper_state=state, converged=done)


def _check_search_folder(out: Path) -> None:
    """A critical search writes into an empty folder or its own (search.json, evaluations.csv,
    cases/): never into a batch folder or a folder of other files."""
    if out.exists() and not out.is_dir():
        raise BatchError(f"{out} exists and is not a folder")
    if not out.is_dir():
        return
    names = {p.name for p in out.iterdir() if not p.name.startswith(".")}
    if MANIFEST in names:
        raise BatchError(
            f"{out} is a batch folder ({out / MANIFEST}); 'railforce critical' writes its "
            f"{SEARCH_MANIFEST}, {SEARCH_TABLE} and {CASES}/ into a folder of its own: choose "
            "another --out folder")
    others = sorted(names - {SEARCH_MANIFEST, SEARCH_TABLE, SEARCH_PARTIAL_TABLE, CASES,
                             "manifest.json"})
    if others:
        raise BatchError(f"{out} is not empty and not a critical-search folder (it holds "
                         f"{', '.join(others[:5])}); choose another --out folder")


def _fmt_value(v: float | None, unit: str) -> str:
    if v is None:
        return "-"
    return f"{v:.6g} {unit}" if unit and unit != "-" else f"{v:.6g}"


def _flags_text(ev: dict) -> list[str]:
    """Sentences for the validity flags of one evaluation."""
    out = []
    if ev.get("creep_above_friction"):
        ratio = ev.get("creep_to_friction_max")
        out.append("its verdict rests on creep forces above mu Q" +
                   (f" (up to {ratio:.3g} x mu Q)" if ratio else "") +
                   " under a linear creep law without saturation")
    if ev.get("first_event"):
        out.append(f"the model left its range ({_event_text(ev['first_event'])})")
    elif ev.get("status") == "failed":
        out.append("the run failed")
    return out


def _search_validity(status: str, passing_ev: dict | None, upper_ev: dict | None,
                     evaluations: list[dict], unit: str) -> tuple[dict, list[str]]:
    """What the answer rests on (A3 of issue 11): the governing evaluations' flags."""
    if status == "not_violated":
        governing = [(e, "evaluated") for e in evaluations]
    else:
        governing = [(e, role) for e, role in ((passing_ev, "passing"), (upper_ev, "upper"))
                     if e is not None]
    creep = any(bool(e.get("creep_above_friction")) for e, _ in governing)
    outside = any(e.get("first_event") is not None or e.get("status") == "failed"
                  for e, _ in governing)
    notes = []
    if status == "not_violated":
        n_creep = sum(bool(e.get("creep_above_friction")) for e in evaluations)
        if n_creep:
            ratios = [e["creep_to_friction_max"] for e in evaluations
                      if e.get("creep_to_friction_max")]
            notes.append(
                f"{n_creep} of {len(evaluations)} evaluations rest on creep forces above mu Q"
                + (f" (up to {max(ratios):.3g} x mu Q)" if ratios else "") +
                " under a linear creep law without saturation: 'not violated' rests on forces "
                "friction cannot transmit; check with contact.saturation: polach")
    else:
        for e, role in governing:
            flags = _flags_text(e)
            if flags:
                what = {"passing": "the passing evaluation", "upper": "the upper end"}[role]
                notes.append(f"{what} of the bracket, {_fmt_value(e['value'], unit)} "
                             f"({e['state']}): " + "; ".join(flags) +
                             ("; check with contact.saturation: polach"
                              if e.get("creep_above_friction") else ""))
    return ({"creep_above_friction": creep, "outside_model_range": outside,
             "governing": [{"role": role, "value": e["value"], "state": e["state"],
                            "creep_above_friction": e.get("creep_above_friction"),
                            "creep_to_friction_max": e.get("creep_to_friction_max"),
                            "model_valid": e.get("model_valid"),
                            "first_event": e.get("first_event"),
                            "evaluated_from_x_m": e.get("evaluated_from_x_m"),
                            "evaluated_to_x_m": e.get("evaluated_to_x_m")}
                           for e, role in governing]}, notes)


def _request_text(request: dict) -> str:
    """A search's options in words, for messages."""
    unit = request.get("unit") or ""
    u = f" {unit}" if unit and unit != "-" else ""
    fixed = request.get("fixed") or {}
    return (f"--vary {request.get('parameter')} --criterion {request.get('criterion')} "
            f"--from {request.get('low'):.6g}{u} --to {request.get('high'):.6g}{u} --tol "
            f"{request.get('tolerance'):.6g}{u} --scan {request.get('scan')} --per-iteration "
            f"{request.get('per_iteration')}"
            + "".join(f" --set {k}={v}" for k, v in fixed.items())
            + f" on {request.get('base')}")


def _same_request(a: Any, b: dict) -> bool:
    """Whether the request recorded in a folder (``a``, read from JSON) is ``b``."""
    return isinstance(a, dict) and json.loads(_json(a)) == json.loads(_json(b))


#: the columns of evaluations.csv (docs/batch.md)
EVALUATION_COLUMNS = (
    "value", "value_as_written", "state", "reason", "violated", "margin", "governing",
    "verdict_status", "creep_above_friction", "creep_to_friction_max", "model_valid",
    "first_event_kind", "first_event_x_m", "evaluated_from_x_m", "evaluated_to_x_m",
    "status", "iteration", "case_id", "error")


def find_critical(base: BaseCase | str | os.PathLike[str], parameter: str, low: str | float,
                  high: str | float, *, criterion: str, tolerance: str | float | None = None,
                  scan: int = 7, per_iteration: int = 3, fixed: dict[str, Any] | None = None,
                  out_dir: str | os.PathLike[str] | None = None, executor=None,
                  memory_limit: int = DEFAULT_MEMORY, max_iterations: int = 30,
                  progress: Callable[[float, int, str], None] | None = None,
                  force: bool = False) -> SearchResult:
    """The lowest value of ``parameter`` in [low, high] at which ``criterion`` is violated.

    The response of a vehicle is not monotonic in general (resonances, flange contact that
    sets in and stops), so this does not bisect blindly: it first evaluates ``scan`` evenly
    spaced values (one batch), takes the **first** change from satisfied to not satisfied,
    and narrows that bracket by evaluating ``per_iteration`` evenly spaced values inside it
    per iteration (one batch each), keeping the first change each time, until the bracket is
    at most ``tolerance`` wide (default: 1/100 of the range). A violation narrower than the
    scan step can be missed; the result lists every change seen in the scan.

    An evaluation that failed or whose verdict is undetermined (the model left its range,
    see :func:`evaluation_state`) is never taken as safe: it ends the satisfied stretch, and
    the answer says whether the bracket's upper end is a violation or an undetermined run.

    ``parameter`` is a sweep parameter (``speed``, ``amplitude``, a dotted path); ``low``,
    ``high`` and ``tolerance`` are written in one unit (``"20 m/s"``) or are plain numbers for
    a dimensionless parameter. ``fixed``: further changes (parameter -> value) applied to every
    point. Evaluations are cached in ``out_dir/cases`` like a batch (a search that was killed
    resumes), with ``search.json`` and ``evaluations.csv`` beside them; ``out_dir`` must be
    empty, new or a search folder (a batch folder is refused).

    While the search runs, ``search.json`` says ``"complete": false, "status": "incomplete"``
    (with the options, and the error if it failed) and the evaluations so far are in
    ``evaluations.partial.csv``; ``evaluations.csv`` and the answer in ``search.json`` are
    written only when the search ends. A folder whose incomplete search had other options is
    refused (:class:`BatchError`) unless ``force``; with the same options it is resumed.
    """
    known = registry.names()
    if criterion not in ("any", DERAILED) and criterion not in known:
        raise BatchError(f"unknown criterion '{criterion}'; one of: any, {DERAILED} (contact."
                         f"model: climb), {', '.join(known)}")
    if scan < 2 or per_iteration < 1:
        raise BatchError("scan needs at least 2 points and per_iteration at least 1")
    a, unit = _split_unit(low)
    b, unit_b = _split_unit(high)
    if unit_b != unit:
        raise BatchError(f"low ('{low}') and high ('{high}') must be written in the same unit")
    if not b > a:
        raise BatchError(f"high ('{high}') must be above low ('{low}')")
    if tolerance is None:
        tol = (b - a) / 100
    else:
        tol, unit_t = _split_unit(tolerance)
        if unit_t != unit:
            raise BatchError(f"the tolerance ('{tolerance}') must be written in the unit of "
                             f"low ('{low}')")
        if tol <= 0:
            raise BatchError("the tolerance must be positive")
    try:
        parse_parameter(parameter)
    except ValueError as exc:
        raise BatchError(f"--vary: {exc}") from None
    own_dir = out_dir is None
    if not own_dir:
        _check_search_folder(Path(out_dir))
    if not isinstance(base, BaseCase):
        base = BaseCase.from_file(base)
    out = Path(tempfile.mkdtemp(prefix="railforce-search-")) if own_dir else Path(out_dir)
    previous = {} if own_dir else (_read_json(out / SEARCH_MANIFEST) or {})
    request = {"parameter": parameter, "criterion": criterion, "low": a, "high": b,
               "tolerance": tol, "unit": unit or "-", "scan": scan,
               "per_iteration": per_iteration, "max_iterations": max_iterations,
               "fixed": dict(fixed or {}), "base": base.source}
    own_exec = executor is None
    executor = InProcessExecutor() if own_exec else executor
    store = _Store(out)
    try:
        store.lock()
    except BaseException:
        if own_exec:
            executor.close()
        raise
    t0 = time.perf_counter()
    started = _now()
    marked = [False]
    evaluations: list[dict] = []
    cache: dict[float, dict] = {}
    fixed = dict(fixed or {})
    finished = [0]
    inputs: dict[str, dict] = {}
    recomputed: list[SweepCase] = []

    def fmt(v: float) -> Any:
        text = f"{v:.12g}"
        return f"{text} {unit}" if unit else float(text)

    def _evaluated(values: list[float], iteration: int) -> list[float]:
        evaluate(values, iteration)
        return values

    def evaluate(values: Iterable[float], iteration: int) -> None:
        values = [v for v in values if v not in cache]
        if not values:
            return
        cases = expand_cases(
            [(base, None)], [{parameter: fmt(v)} for v in values],
            [("fixed", fixed)] if fixed else [(None, {})], sweep_source=base.source,
            point_lines=[{parameter: ("--vary", None)}] * len(values),
            scenario_lines={"fixed": {k: ("--set", None) for k in fixed}})
        inputs.update(_inputs_of(cases))
        todo, statuses = [], {}
        for sc in cases:
            status, payload, _ = store.status(sc, False)
            statuses[sc.case_id] = (status, payload)
            if status == "pending":
                todo.append(sc)
        recomputed.extend(todo)

        def on_case(sc, status, info):
            statuses[sc.case_id] = (status, info["payload"])

        before = finished[0]

        def report(done: float, total: int, note: str) -> None:
            if progress is not None:  # cumulative over the iterations
                progress(before + done, before + total, f"iteration {iteration}: {note}")

        bar = _Progress(total=len(todo), callback=report)
        _execute(todo, store, executor, histories=False, run_number=iteration,
                 memory_limit=memory_limit, max_chunk=DEFAULT_MAX_CHUNK, progress=bar,
                 on_case=on_case)
        for v, sc in zip(values, cases, strict=True):
            status, payload = statuses[sc.case_id]
            state = evaluation_state(payload if status == "done" else None, criterion,
                                     None if status == "done" else (payload or {}))
            event = state["first_event"] or {}
            ev = {"value": v, "value_as_written": fmt(v),
                  "status": "done" if status == "done" else "failed",
                  "state": state["state"], "reason": state["reason"],
                  "violated": {"violated": True, "satisfied": False}.get(state["state"]),
                  "margin": state["margin"], "governing": state["governing"],
                  "verdict_status": state["verdict_status"],
                  "creep_above_friction": state["creep_above_friction"],
                  "creep_to_friction_max": state["creep_to_friction_max"],
                  "model_valid": state["model_valid"], "first_event": state["first_event"],
                  "first_event_kind": event.get("kind"), "first_event_x_m": event.get("x_m"),
                  "evaluated_from_x_m": state["evaluated_from_x_m"],
                  "evaluated_to_x_m": state["evaluated_to_x_m"],
                  "iteration": iteration, "case_id": sc.case_id, "error": state["error"]}
            cache[v] = ev
            evaluations.append(ev)
        finished[0] += len(todo)
        _save()

    def _mark(error: str | None = None) -> None:
        """search.json while the search runs: incomplete, with what it was asked (a killed or
        failed search leaves this, never an answer; docs/batch.md)."""
        reason = ("the search did not finish: it failed (" + error + ")" if error else
                  "the search is running, or was killed before it finished")
        write_file_atomic(out / SEARCH_MANIFEST, _json({
            "kind": "search", "railforce_version": __version__, "complete": False,
            "status": "incomplete", "reason": reason + "; not an answer. Run the same "
            "'railforce critical' again with this --out to resume it",
            "error": error, "request": request, "parameter": parameter,
            "unit": unit or "-", "criterion": criterion, "low": a, "high": b,
            "tolerance": tol, "scan": scan, "per_iteration": per_iteration, "fixed": fixed,
            "base": base.source, "started_utc": started, "updated_utc": _now(),
            "evaluated": len(evaluations), "table": SEARCH_PARTIAL_TABLE,
            "cases_folder": CASES,
            "inputs": list(inputs.values()) or previous.get("inputs") or []}))
        marked[0] = True

    def _save() -> None:
        if own_dir:
            return
        ordered = sorted(evaluations, key=lambda e: e["value"])
        write_file_atomic(out / SEARCH_PARTIAL_TABLE,
                          _csv_text(list(EVALUATION_COLUMNS), ordered))
        _mark()
        _seal(out, [SEARCH_PARTIAL_TABLE, SEARCH_MANIFEST], "search")

    try:
        resumed = None
        if not own_dir and previous.get("complete") is False:
            if not force and not _same_request(previous.get("request"), request):
                old = previous.get("request")
                raise BatchError(
                    f"{out} holds an incomplete search"
                    + (f" ({_request_text(old)})" if isinstance(old, dict) else "")
                    + f", started {previous.get('started_utc', '?')}, that was killed or "
                    "failed" + (f" ({previous['error']})" if previous.get("error") else "")
                    + ": its search.json is not an answer. Run it again with its own options "
                    "to resume it, choose another --out folder, or add --force to discard it "
                    "and run this search there (the evaluated cases under cases/ are kept and "
                    "reused where they match)")
            resumed = previous
        if not own_dir:  # from here on the folder says that it holds no answer yet
            _mark()
            (out / SEARCH_TABLE).unlink(missing_ok=True)  # a previous search's, or stale
            _seal(out, [SEARCH_PARTIAL_TABLE, SEARCH_MANIFEST], "search")
        found = bracket_first_crossing(
            lambda values, it: {v: cache[v]["state"] for v in _evaluated(values, it)},
            a, b, tolerance=tol, scan=scan, per_iteration=per_iteration,
            max_iterations=max_iterations)
        status, passing, violating = found.status, found.passing, found.violating
        iterations, crossings = found.iterations, found.crossings
        ordered = sorted(evaluations, key=lambda e: e["value"])
        counts = {st: sum(e["state"] == st for e in ordered) for st in STATES}
        u = unit or "-"
        upper_ev = cache.get(found.upper) if found.upper is not None else None
        passing_ev = cache.get(passing) if passing is not None else None
        violated_values = [e["value"] for e in ordered if e["state"] == "violated"
                           and (passing is None or e["value"] > passing)]
        first_violated = violated_values[0] if violated_values else None
        reason = None
        if status == "undetermined":
            if found.upper_state == "undetermined":
                where = ("at the lowest value" if passing is None else
                         f"above {_fmt_value(passing, u)} (satisfied)")
                reason = (f"the first value that is not satisfied, "
                          f"{_fmt_value(found.upper, u)}, {where}, is an undetermined run: "
                          f"{upper_ev['reason'] if upper_ev else 'no verdict'}")
                if first_violated is not None:
                    reason += (f"; the lowest evaluated violation is at "
                               f"{_fmt_value(first_violated, u)}")
            else:
                reason = (f"the bracket ({_fmt_value(passing, u)}, "
                          f"{_fmt_value(found.upper, u)}] did not reach the tolerance "
                          f"{_fmt_value(tol, u)} in {iterations} iterations")
        notes = [
            "the response is not monotonic in general: the scan finds the first change "
            f"from satisfied to not satisfied at its step ({(b - a) / (scan - 1):.6g} {unit}); "
            "a violation narrower than the step can be missed",
            "an undetermined evaluation (a failed run, or one whose verdict cannot be given: "
            "the model left its range) is never taken as safe: it ends the satisfied stretch "
            "like a violation",
        ]
        if len(crossings) > 1:
            notes.append(f"the response is not monotonic in this range: {len(crossings)} "
                         "changes between scan points; the first is bracketed")
        if counts["undetermined"]:
            failed = sum(e["status"] == "failed" for e in ordered)
            notes.append(f"{counts['undetermined']} of {len(ordered)} evaluation(s) are "
                         f"undetermined ({failed} failed; see evaluations.csv)")
        events = [e for e in ordered if e.get("first_event") and e["state"] == "violated"]
        if events:
            notes.append(f"{len(events)} violated evaluation(s) left the model's range (e.g. "
                         f"{_event_text(events[0]['first_event'])} at "
                         f"{_fmt_value(events[0]['value'], u)}): a validity event is a "
                         "violation, never a pass")
        if status == "violated_at_low":
            notes.append("the lowest scanned value already violates the criterion: the "
                         "crossing is below the range; lower 'low'")
        if status == "undetermined" and reason:
            notes.append(f"undetermined: {reason}")
        if resumed is not None:
            notes.append(
                f"resumed an incomplete search in this folder (started "
                f"{resumed.get('started_utc', '?')}"
                + (f", failed: {resumed['error']}" if resumed.get("error") else
                   ", killed or interrupted") + f"; {resumed.get('evaluated', 0)} "
                "evaluation(s) recorded then): the cases it had evaluated were reused"
                if _same_request(resumed.get("request"), request) else
                "--force: the incomplete search this folder held (" +
                _request_text(resumed.get("request") or {}) + ") was discarded; its evaluated "
                "cases were reused where they match")
        validity, validity_notes = _search_validity(status, passing_ev, upper_ev, ordered, u)
        notes += validity_notes
        before = {i.get("file"): i.get("sha256") for i in previous.get("inputs") or []
                  if isinstance(i, dict)}
        for f, item in inputs.items():
            if f not in before or before[f] == item["sha256"]:
                continue
            n = sum(any(i["file"] == f for i in sc.inputs) for sc in recomputed)
            notes.append(f"the {_ROLE_WORD.get(item['role'], 'input file')} {f} changed since "
                         f"the last search in this folder: {n} evaluation(s) recomputed")
        result = SearchResult(parameter, u, criterion, a, b, tol, status, passing,
                              violating, iterations, ordered, crossings, notes,
                              None if own_dir else out, round(time.perf_counter() - t0, 3),
                              upper=found.upper, upper_state=found.upper_state,
                              reason=reason, first_violated=first_violated,
                              validity=validity, counts=counts)
        if not own_dir:  # the table first: a kill in between leaves search.json incomplete
            write_file_atomic(out / SEARCH_TABLE, _csv_text(list(EVALUATION_COLUMNS), ordered))
            write_file_atomic(out / SEARCH_MANIFEST, _json({
                **result.to_dict(), "complete": True, "request": request,
                "base": base.source, "fixed": fixed, "scan": scan,
                "per_iteration": per_iteration, "table": SEARCH_TABLE, "cases_folder": CASES,
                "executor": executor.describe(), "started_utc": started,
                "finished_utc": _now(), "inputs": list(inputs.values())}))
            (out / SEARCH_PARTIAL_TABLE).unlink(missing_ok=True)
            _seal(out, [SEARCH_TABLE, SEARCH_MANIFEST], "search")
        return result
    except BaseException as exc:
        if marked[0] and not own_dir:  # say why the folder holds no answer
            with contextlib.suppress(Exception):
                _mark(f"{type(exc).__name__}: {exc}" if str(exc) else type(exc).__name__)
                _seal(out, [SEARCH_PARTIAL_TABLE, SEARCH_MANIFEST], "search")
        raise
    finally:
        if own_exec:
            executor.close()
        store.unlock()
        if own_dir:
            shutil.rmtree(out, ignore_errors=True)
