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
from collections.abc import Callable, Iterable, Sequence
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
    criteria : the answer for each criterion searched (``criterion``, ``status``,
        ``passing``, ``violating``, ``upper``, ``upper_state``, ``reason``,
        ``first_violated``, ``width``, ``iterations``, ``crossings``, ``counts``,
        ``validity``, ``notes``), in the order given; the first is also the top level's
    comparison : with ``derailed`` among several criteria, for every other criterion how
        conservative it was against the derailment (:func:`compare_to_derailed`)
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
    criteria: list[dict] = field(default_factory=list)
    comparison: list[dict] = field(default_factory=list)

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
    return bracket_first_crossings(
        lambda values, it: {v: {"": st} for v, st in evaluate(values, it).items()}, low, high,
        ("",), tolerance=tolerance, scan=scan, per_iteration=per_iteration,
        max_iterations=max_iterations)[""]


def bracket_first_crossings(evaluate: Callable[[list[float], int], dict[float, dict]],
                            low: float, high: float, criteria: Sequence[str], *,
                            tolerance: float, scan: int = 7, per_iteration: int = 3,
                            max_iterations: int = 30) -> dict[str, Bracket]:
    """:func:`bracket_first_crossing` of several criteria over one shared pool of
    evaluations: ``evaluate(values, iteration)`` returns value -> {criterion: state} (one
    run answers every criterion). The scan is common; then, per iteration, every criterion
    whose bracket is still wider than ``tolerance`` adds ``per_iteration`` values inside it,
    all of them evaluated as one batch (a value two criteria need is evaluated once). Every
    value evaluated for one criterion narrows the bracket of another it falls in, so the
    brackets of two criteria are read on the same values: one never lies strictly inside the
    other's. The first change is taken among every value evaluated, for any criterion: a
    value evaluated for one criterion below another's bracket (or where the scan saw no
    change of the other) that is not satisfied for the other moves that bracket down to it,
    and "not_violated" means not violated at any value evaluated.
    """
    seen: dict[float, dict[str, str]] = {}

    def run(values: list[float], it: int) -> None:
        new = list(dict.fromkeys(v for v in values if v not in seen))
        if new:
            got = evaluate(new, it)
            seen.update({v: {c: _as_state(got[v][c]) for c in criteria} for v in new})

    def first_change(points: list[float], c: str) -> tuple[float, float] | str | None:
        for i, p in enumerate(points):
            if seen[p][c] != "satisfied":
                return "low" if i == 0 else (points[i - 1], p)
        return None

    def wide(b: list) -> bool:
        return b[1] - b[0] > tolerance * (1 + 1e-9)

    scan_points = [low + (high - low) * i / (scan - 1) for i in range(scan)]
    run(scan_points, 0)
    out: dict[str, Bracket] = {}
    crossings: dict[str, list[dict]] = {}
    open_: dict[str, int] = {}  # criterion -> its iterations; not yet answered at the low end
    for c in criteria:
        crossings[c] = [{"from": p, "to": q,
                         "change": f"{_WORD[seen[p][c]]}->{_WORD[seen[q][c]]}"}
                        for p, q in zip(scan_points, scan_points[1:], strict=False)
                        if seen[p][c] != seen[q][c]]
        if seen[scan_points[0]][c] != "satisfied":
            state = seen[scan_points[0]][c]
            out[c] = Bracket("violated_at_low" if state == "violated" else "undetermined",
                             None, scan_points[0] if state == "violated" else None, 0,
                             crossings[c], upper=scan_points[0], upper_state=state,
                             converged=True)
        else:
            open_[c] = 0
    iteration = 0
    while True:
        # each bracket: the first change among every value evaluated so far, for any
        # criterion (a value evaluated for another one below a bracket, or where the scan saw
        # no change, is evidence too: the first change is never taken above it)
        ordered = sorted(seen)
        brackets = {c: first_change(ordered, c) for c in open_}
        need = [c for c, b in brackets.items() if b is not None and wide(list(b))
                and open_[c] < max_iterations]
        if not need:
            break
        iteration += 1
        values = []
        for c in need:
            p, q = brackets[c]
            open_[c] += 1
            values += [p + (q - p) * (i + 1) / (per_iteration + 1)
                       for i in range(per_iteration)]
        run(values, iteration)
    for c, iterations in open_.items():
        b = brackets[c]
        if b is None:
            out[c] = Bracket("not_violated", None, None, iterations, crossings[c],
                             converged=True)
            continue
        passing, upper = b
        done = not wide([passing, upper])
        state = seen[upper][c]
        out[c] = Bracket("bracketed" if done and state == "violated" else "undetermined",
                         passing, upper if state == "violated" else None, iterations,
                         crossings[c], upper=upper, upper_state=state, converged=done)
    return {c: out[c] for c in criteria}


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


def _left_range(ev: dict) -> bool:
    """Whether an evaluation's first event ended the model's range: a ``derailed`` event
    (contact.model: climb) does not, the climb contact followed the wheel there and the
    event is the result (docs/climb.md section 7)."""
    first = ev.get("first_event")
    return bool(first) and not (isinstance(first, dict) and first.get("kind") == "derailed")


def _flags_text(ev: dict) -> list[str]:
    """Sentences for the validity flags of one evaluation."""
    out = []
    if ev.get("creep_above_friction"):
        ratio = ev.get("creep_to_friction_max")
        out.append("its verdict rests on creep forces above mu Q" +
                   (f" (up to {ratio:.3g} x mu Q)" if ratio else "") +
                   " under a linear creep law without saturation")
    if _left_range(ev):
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
    outside = any(_left_range(e) or e.get("status") == "failed" for e, _ in governing)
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
    names = request.get("criteria") or [request.get("criterion")]
    return (f"--vary {request.get('parameter')} "
            + "".join(f"--criterion {c} " for c in names) +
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


#: the per-criterion fields of an evaluation (search.json ``evaluations[].states``)
_STATE_KEYS = ("state", "reason", "margin", "governing", "creep_above_friction",
               "creep_to_friction_max", "model_valid", "first_event", "decided_by_derailment")
#: the per-criterion columns of evaluations.csv of a search of several criteria
_STATE_COLUMNS = ("state", "reason", "margin", "governing", "decided_by_derailment")


def _table_text(criteria: Sequence[str], ordered: list[dict]) -> str:
    """evaluations.csv: the columns of the first criterion; with several criteria,
    ``<criterion>.state``, ``.reason``, ``.margin``, ``.governing``,
    ``.decided_by_derailment`` of each after them."""
    columns = list(EVALUATION_COLUMNS)
    rows = ordered
    if len(criteria) > 1:
        columns += [f"{c}.{k}" for c in criteria for k in _STATE_COLUMNS]
        rows = [{**e, **{f"{c}.{k}": (e.get("states") or {}).get(c, {}).get(k)
                         for c in criteria for k in _STATE_COLUMNS}} for e in ordered]
    return _csv_text(columns, rows)


def _view(e: dict, criterion: str) -> dict:
    """Evaluation ``e`` as a search of ``criterion`` alone would have written it."""
    own = (e.get("states") or {}).get(criterion)
    return {**e, **own} if own else e


def _answer(criterion: str, found: Bracket, ordered: list[dict], u: str, tol: float) -> dict:
    """The answer for one criterion from its bracket and the shared evaluations: the status,
    the bracket, the reason when undetermined, the counts, what it rests on and its notes
    (``_own_notes`` and ``_validity_notes``, both in ``notes``)."""
    views = [_view(e, criterion) for e in ordered]
    by_value = {e["value"]: e for e in views}
    status, passing = found.status, found.passing
    counts = {st: sum(e["state"] == st for e in views) for st in STATES}
    upper_ev = by_value.get(found.upper) if found.upper is not None else None
    passing_ev = by_value.get(passing) if passing is not None else None
    violated_values = [e["value"] for e in views if e["state"] == "violated"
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
                      f"{_fmt_value(tol, u)} in {found.iterations} iterations")
    own = []
    first_scan = found.crossings[0] if found.crossings else None
    if found.upper is not None and passing is not None and (
            first_scan is None or found.upper <= first_scan["from"]):
        own.append("the first change lies below "
                   + (f"the scan's first change ({_fmt_value(first_scan['from'], u)}-"
                      f"{_fmt_value(first_scan['to'], u)})" if first_scan else
                      "every change the scan saw (none)")
                   + f": a value evaluated for another criterion, {_fmt_value(found.upper, u)}, "
                   "is not satisfied for this one (a window narrower than the scan step)")
    if len(found.crossings) > 1:
        own.append(f"the response is not monotonic in this range: {len(found.crossings)} "
                   "changes between scan points; the first is bracketed")
    if counts["undetermined"]:
        failed = sum(e["status"] == "failed" for e in views)
        own.append(f"{counts['undetermined']} of {len(views)} evaluation(s) are "
                   f"undetermined ({failed} failed; see evaluations.csv)")
    events = [e for e in views if _left_range(e) and e["state"] == "violated"]
    if events:
        own.append(f"{len(events)} violated evaluation(s) left the model's range (e.g. "
                   f"{_event_text(events[0]['first_event'])} at "
                   f"{_fmt_value(events[0]['value'], u)}): a validity event is a "
                   "violation, never a pass")
    derailed = [e for e in views if e["state"] == "violated" and e.get("first_event")
                and not _left_range(e)]
    if derailed and criterion != "derailed":
        own.append(f"{len(derailed)} violated evaluation(s) derailed (e.g. "
                   f"{_event_text(derailed[0]['first_event'])} at "
                   f"{_fmt_value(derailed[0]['value'], u)}): the derailed wheel's criteria "
                   "are violated, as a lifted wheel's (Y/Q = inf)")
    if status == "violated_at_low":
        own.append("the lowest scanned value already violates the criterion: the "
                   "crossing is below the range; lower 'low'")
    if status == "undetermined" and reason:
        own.append(f"undetermined: {reason}")
    validity, validity_notes = _search_validity(status, passing_ev, upper_ev, views, u)
    width = (abs(found.upper - passing) if passing is not None and found.upper is not None
             else None)
    return {"criterion": criterion, "status": status, "passing": passing,
            "violating": found.violating, "upper": found.upper,
            "upper_state": found.upper_state, "reason": reason,
            "first_violated": first_violated, "width": width,
            "iterations": found.iterations, "crossings": found.crossings, "counts": counts,
            "validity": validity,
            "decided_by_derailment": (upper_ev or {}).get("decided_by_derailment"),
            "notes": own + validity_notes, "_own_notes": own,
            "_validity_notes": validity_notes}


# -- how conservative each criterion was (issue 15, item 4) -----------------------------

#: the verdicts of :func:`compare_to_derailed`, from safe to dangerous
COMPARISON_STATUSES = ("conservative", "no_margin", "not_conservative", "undetermined")


def _between(p: float | None, q: float | None, u: str) -> str:
    """``62-63 mm``: a bracket (p, q] in words."""
    unit = f" {u}" if u and u != "-" else ""
    return f"{p:.6g}-{q:.6g}{unit}"


def compare_to_derailed(x: dict, d: dict, low: float, high: float, u: str) -> dict:
    """How conservative criterion ``x`` was against the derailment ``d`` (both answers of
    one search, :func:`_answer`): the first crossings compared on the shared evaluations.

    status: "conservative" (``x`` was first exceeded at a value at which the wheel stayed on
    its rail: its bracket ends at or below the derailment's), "no_margin" (``x`` is first
    not satisfied in the derailment's own bracket, e.g. only in the run that derailed: it
    flagged nothing below the derailment at the search's resolution), "not_conservative"
    (``x`` was satisfied where the wheel derailed, or never exceeded: the dangerous case),
    "undetermined" (either answer is undetermined, or neither crossed in the range).
    ``margin`` (> 0: below the derailment) is the difference of the brackets' middles,
    ``margin_low`` / ``margin_high`` its bounds from the brackets' ends (``margin_low``
    alone: "at least"), ``margin_percent`` the margin over the derailment value (the middle
    of its bracket; ``high`` when the wheel did not derail in the range). ``text`` says it
    in one sentence.
    """
    name = x["criterion"]
    xs, ds = x["status"], d["status"]
    xp, xu = x.get("passing"), x.get("upper")
    dp, du = d.get("passing"), d.get("upper")
    out = {"criterion": name, "status": "undetermined", "criterion_status": xs,
           "criterion_passing": xp, "criterion_upper": xu,
           "criterion_upper_state": x.get("upper_state"), "derailed_status": ds,
           "derailed_passing": dp, "derailed_upper": du, "margin": None,
           "margin_low": None, "margin_high": None, "margin_percent": None,
           "at_derailment": None, "decided_by_derailment": x.get("decided_by_derailment"),
           "case": None, "reason": None, "text": ""}

    def first_x() -> str:
        if xs == "violated_at_low":
            return f"{name} was exceeded already at the lowest value, {_fmt_value(xu, u)}"
        word = ("violated, by the derailment itself," if x.get("decided_by_derailment") else
                "exceeded" if x.get("upper_state") == "violated" else "not satisfied")
        return f"{name} was first {word} at {_between(xp, xu, u)}"

    def derail() -> str:
        if ds == "violated_at_low":
            return f"the wheel derailed already at the lowest value, {_fmt_value(du, u)}"
        if ds == "not_violated":
            return f"the wheel did not derail up to {_fmt_value(high, u)}"
        return f"the wheel derailed at {_between(dp, du, u)}"

    def pct(m: float | None, ref: float | None) -> float | None:
        return None if m is None or not ref else 100.0 * m / abs(ref)

    def ptxt(m: float | None, ref: float | None) -> str:
        p = pct(m, ref)
        return "" if p is None else f" ({p:.3g} %)"

    def done(case: str, status: str, text: str, **kw) -> dict:
        out.update(case=case, status=status, text=text, **kw)
        return out

    if ds == "undetermined":
        return done("derailed_undetermined", "undetermined",
                    f"undetermined: the derailment's own answer is "
                    f"undetermined ({d.get('reason')})", reason=d.get("reason"))
    if ds == "not_violated":
        if xs in ("bracketed", "violated_at_low"):
            m = high - xu
            return done("below_no_derailment", "conservative",
                        f"{first_x()}, {derail()}: {name} flagged the danger "
                        f"at least {_fmt_value(m, u)}{ptxt(m, high)} below the "
                        "highest value searched", margin_low=m, margin_percent=pct(m, high))
        if xs == "not_violated":
            reason = (f"neither was {name} exceeded nor did the wheel derail in "
                      f"{_fmt_value(low, u)}-{_fmt_value(high, u)}: widen the range")
            return done("neither", "undetermined", f"undetermined: {reason}", reason=reason)
        return done("criterion_undetermined", "undetermined",
                    f"undetermined: {name}'s answer is undetermined "
                    f"({x.get('reason')}); {derail()}", reason=x.get("reason"))
    if ds == "violated_at_low":
        if xs == "violated_at_low":
            reason = (f"{name} is exceeded and the wheel derails already at the lowest value "
                      f"{_fmt_value(low, u)}: lower the lowest value")
            return done("both_at_low", "undetermined", f"undetermined: {reason}", reason=reason)
        if xs in ("bracketed", "not_violated") or xp is not None:
            return done("satisfied_at_low", "not_conservative",
                        f"NOT CONSERVATIVE: {name} was satisfied at "
                        f"the lowest value, {_fmt_value(low, u)}, where the wheel derailed "
                        "already: it did not flag the danger", at_derailment=False)
        return done("criterion_undetermined", "undetermined",
                    f"undetermined: {name}'s answer is undetermined "
                    f"({x.get('reason')}); {derail()}", reason=x.get("reason"))
    # the wheel derailed in (dp, du]
    if xs == "not_violated":
        return done("never", "not_conservative", f"NOT CONSERVATIVE: {name} was satisfied at every "
                    f"evaluated value up to {_fmt_value(high, u)}, {derail()}: it never "
                    "flagged the danger", at_derailment=False)
    if xp is not None and xp >= du:
        return done("above", "not_conservative", f"NOT CONSERVATIVE: {first_x()}, above the "
                    f"derailment: {derail()} ({name} was satisfied at {_fmt_value(xp, u)}, "
                    f"where the wheel had derailed at {_fmt_value(du, u)})",
                    at_derailment=False)
    if xs == "violated_at_low":
        m = dp - xu
        return done("below_at_low", "conservative",
                    f"{first_x()}, {derail()}: {name} flagged the danger at "
                    f"least {_fmt_value(m, u)}{ptxt(m, (dp + du) / 2)} below the "
                    "derailment", margin_low=m, margin_percent=pct(m, (dp + du) / 2))
    if xu is not None and xu <= dp:
        if xs != "bracketed":
            return done("criterion_undetermined", "undetermined",
                        f"undetermined: {name}'s answer is undetermined "
                        f"({x.get('reason')}); {derail()}", reason=x.get("reason"))
        mid_d = (dp + du) / 2
        m, lo, hi = mid_d - (xp + xu) / 2, dp - xu, du - xp
        return done("below", "conservative", f"{first_x()}, {derail()}: {name} flagged the danger "
                    f"{_fmt_value(m, u)}{ptxt(m, mid_d)} below the derailment "
                    f"(between {_fmt_value(lo, u)} and {_fmt_value(hi, u)} from the brackets' "
                    "ends)", margin=m, margin_low=lo, margin_high=hi,
                    margin_percent=pct(m, mid_d))
    # the brackets overlap: on shared evaluations, the same bracket (dp, du]
    at = xu is not None and abs(xu - du) <= 1e-12 * max(1.0, abs(du))
    case = "overlap"
    if at and x.get("upper_state") == "violated" and x.get("decided_by_derailment"):
        case = "by_derailment"
        how = (f"its violation at {_fmt_value(xu, u)} is the derailment's own (a wheel off "
               "its rail), not its value's")
    elif at and x.get("upper_state") == "violated":
        case = "exceeded_at_derailment"
        how = f"it was first exceeded in the run that derailed, at {_fmt_value(xu, u)}"
    elif at:
        case = "undetermined_at_derailment"
        how = (f"at {_fmt_value(xu, u)}, the run that derailed, it is undetermined "
               f"({x.get('reason')})")
    else:
        how = "its bracket overlaps the derailment's"
    return done(case, "no_margin", f"NO MARGIN: {first_x()}, {derail()}: {name} was satisfied at "
                f"every evaluated value at which the wheel stayed on its rail; {how}: it "
                "flagged no danger below the derailment at this search's resolution"
                + ("" if case == "by_derailment" else
                   " (narrow --tol to resolve which comes first)"), at_derailment=bool(at),
                margin_high=(du - xp) if xp is not None else None)


def _comparison_notes(d: dict, step: float, u: str) -> list[str]:
    """The caveats of a comparison with the derailment: first crossings at the scan's step."""
    unit = f" {u}" if u and u != "-" else ""
    notes = [f"how conservative each criterion was compares first crossings at the scan's "
             f"step ({step:.6g}{unit}): a derailment in a window narrower than the step can be "
             "missed, so a criterion called conservative is so at that resolution only; "
             "above a first crossing the response may pass again"]
    if len(d.get("crossings") or []) > 1:
        notes.append(f"the derailment is not monotonic in this range: "
                     f"{len(d['crossings'])} changes between scan points; the first "
                     "derailment is compared")
    return notes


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
    criteria = [criterion] if isinstance(criterion, str) else list(criterion)
    if not criteria:
        raise BatchError("no criterion given: name at least one (--criterion)")
    for c in criteria:
        if c not in ("any", DERAILED) and c not in known:
            raise BatchError(f"unknown criterion '{c}'; one of: any, {DERAILED} (contact."
                             f"model: climb), {', '.join(known)}")
    twice = sorted({c for c in criteria if criteria.count(c) > 1})
    if twice:
        raise BatchError(f"criterion {', '.join(twice)} given twice: name each criterion once")
    multi = len(criteria) > 1
    criterion = criteria[0]  # the first: its answer is also at the top level of search.json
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
    if multi:
        request["criteria"] = list(criteria)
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
            every = {c: evaluation_state(payload if status == "done" else None, c,
                                         None if status == "done" else (payload or {}))
                     for c in criteria}
            state = every[criterion]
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
                  "iteration": iteration, "case_id": sc.case_id, "error": state["error"],
                  "decided_by_derailment": state["decided_by_derailment"],
                  "states": {c: {k: st[k] for k in _STATE_KEYS} | {
                      "violated": {"violated": True, "satisfied": False}.get(st["state"])}
                      for c, st in every.items()}}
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
            "unit": unit or "-", "criterion": criterion,
            **({"criteria": list(criteria)} if multi else {}), "low": a, "high": b,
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
        write_file_atomic(out / SEARCH_PARTIAL_TABLE, _table_text(criteria, ordered))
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
        found = bracket_first_crossings(
            lambda values, it: {v: {c: cache[v]["states"][c]["state"] for c in criteria}
                                for v in _evaluated(values, it)},
            a, b, criteria, tolerance=tol, scan=scan, per_iteration=per_iteration,
            max_iterations=max_iterations)
        ordered = sorted(evaluations, key=lambda e: e["value"])
        u = unit or "-"
        answers = {c: _answer(c, found[c], ordered, u, tol) for c in criteria}
        main = answers[criterion]
        step = (b - a) / (scan - 1)
        notes = [
            "the response is not monotonic in general: the scan finds the first change "
            f"from satisfied to not satisfied at its step ({step:.6g} {unit}); "
            "a violation narrower than the step can be missed",
            "an undetermined evaluation (a failed run, or one whose verdict cannot be given: "
            "the model left its range) is never taken as safe: it ends the satisfied stretch "
            "like a violation",
        ]
        if not multi:
            notes += main["_own_notes"]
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
        if not multi:
            notes += main["_validity_notes"]
        before = {i.get("file"): i.get("sha256") for i in previous.get("inputs") or []
                  if isinstance(i, dict)}
        for f, item in inputs.items():
            if f not in before or before[f] == item["sha256"]:
                continue
            n = sum(any(i["file"] == f for i in sc.inputs) for sc in recomputed)
            notes.append(f"the {_ROLE_WORD.get(item['role'], 'input file')} {f} changed since "
                         f"the last search in this folder: {n} evaluation(s) recomputed")
        comparison = []
        if multi and DERAILED in criteria:
            comparison = [compare_to_derailed(answers[c], answers[DERAILED], a, b, u)
                          for c in criteria if c != DERAILED]
            notes += _comparison_notes(answers[DERAILED], step, u)
        elif multi:
            notes.append(f"no comparison: '{DERAILED}' is not among the criteria; the "
                         "answers stand side by side (add --criterion derailed on contact."
                         "model: climb to say how conservative each criterion was)")
        entries = [{k: v for k, v in ans.items() if not k.startswith("_")}
                   for ans in answers.values()]
        result = SearchResult(parameter, u, criterion, a, b, tol, main["status"],
                              main["passing"], main["violating"], main["iterations"], ordered,
                              main["crossings"], notes,
                              None if own_dir else out, round(time.perf_counter() - t0, 3),
                              upper=main["upper"], upper_state=main["upper_state"],
                              reason=main["reason"], first_violated=main["first_violated"],
                              validity=main["validity"], counts=main["counts"],
                              criteria=entries, comparison=comparison)
        if not own_dir:  # the table first: a kill in between leaves search.json incomplete
            write_file_atomic(out / SEARCH_TABLE, _table_text(criteria, ordered))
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
