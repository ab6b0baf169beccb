"""The results table: the compact summary a batch keeps per case, the columns of
``results.csv`` (:func:`summary_row`, :func:`verdict_row`) and the CSV text."""

from __future__ import annotations

import csv
import io
import math
from typing import Any

from railforce.batch.common import CASES
from railforce.batch.states import criterion_value, evaluation_state
from railforce.case.sweep import SweepCase, SweepPlan, value_si
from railforce.criteria import registry

# -- the results table ---------------------------------------------------------------------

WHEELSET_FIELDS = ("frame_force_max_kN", "creep_force_lateral_max_kN",
                   "creep_force_longitudinal_max_kN", "directing_force_max_kN", "y_q_max")


def _cell(v: Any) -> Any:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else ("inf" if v > 0 else "-inf" if v < 0 else "nan")
    return "" if v is None else v


def compact_summary(summary: dict) -> dict:
    """The part of a summary.json the table, the plots and the searches use (a full summary
    is about 100 kB; a batch keeps this for every case)."""
    verdict = summary.get("verdict")
    return {
        "case": summary.get("case", {}),
        "wheelsets": [{**{k: ws.get(k) for k in ("name", "bogie_frame", "position_in_bogie",
                                                  *WHEELSET_FIELDS)},
                       "wheels": {side: {"wheel_load_min_kN": w.get("wheel_load_min_kN")}
                                  for side, w in ws.get("wheels", {}).items()}}
                      for ws in summary.get("wheelsets", [])],
        "criteria": [{k: c.get(k) for k in ("name", "value", "value_text", "limit", "margin",
                                            "passed", "confirmed", "state", "state_reason")}
                     for c in summary.get("criteria", []) or []],
        "criteria_all": [{k: c.get(k) for k in ("name", "margin", "passed", "state",
                                                "state_reason")}
                         for c in summary.get("criteria_all", []) or []
                         if isinstance(c, dict)] if "criteria_all" in summary else None,
        "warnings": list(summary.get("warnings", [])),
        "verdict_creep_check": summary.get("verdict_creep_check"),
        "verdict": dict(verdict) if isinstance(verdict, dict) else None,
        # the first event, and a derailed one (contact.model: climb) wherever it is: the
        # search's derailed criterion reads it (a wheel lift on the other wheel may come first)
        "events": [e for i, e in enumerate(summary.get("events") or [])
                   if i == 0 or (isinstance(e, dict) and e.get("kind") == "derailed")],
        "model_valid": summary.get("model_valid"),
        "model_valid_until_x_m": summary.get("model_valid_until_x_m"),
        "evaluation": {k: (summary.get("evaluation") or {}).get(k)
                       for k in ("from_x_m", "to_x_m", "from_t_s", "to_t_s")},
        "curves": summary.get("curves"),
        # the contact model: the search's derailed criterion can only be satisfied on climb
        "contact": {"contact_model": (summary.get("contact") or {}).get("contact_model")},
    }


#: the per-curve columns of results.csv (``curve<k>.<field>``, k from 1 in the alignment's
#: order), from summary.json's curves block (docs/batch.md, "Curves")
CURVE_FIELDS = ("from_m", "to_m", "radius_m", "hand", "cant_mm",
                "unbalanced_acceleration_m_s2", "cant_deficiency_mm")
#: per wheelset in a curve: ``curve<k>.<ws>.<quantity>.quasi_static`` and ``.extreme``
CURVE_WHEELSET_PAIRS = ("guiding_force_kN", "outer_guiding_force_kN", "outer_y_q",
                        "outer_wheel_load_kN", "inner_wheel_load_kN", "inner_unloading",
                        "lateral_shift_outward_mm", "angle_of_attack_mrad")


def curve_columns(curves: list[dict] | None) -> dict[str, Any]:
    """The curves block of a summary as results.csv columns: per circular curve its place,
    radius, hand, cant, unbalanced acceleration and cant deficiency (and, on 1520 mm track,
    whether a_u exceeds the informative 0.7 m/s^2), and per wheelset the quasi-static (50 %)
    and extreme value of each quantity; empty on straight track."""
    row: dict[str, Any] = {}
    for k, curve in enumerate(curves or [], start=1):
        pre = f"curve{k}"
        for f in CURVE_FIELDS:
            row[f"{pre}.{f}"] = curve.get(f)
        yq = (curve.get("limits") or {}).get("derailment_yq_2m") or {}
        row[f"{pre}.derailment_yq_limit"] = yq.get("limit")
        limit = curve.get("unbalanced_acceleration_limit_1520")
        if limit is not None:
            row[f"{pre}.unbalanced_acceleration_exceeds_0.7"] = limit.get("exceeded")
        for ws in curve.get("wheelsets", []):
            row[f"{pre}.{ws['name']}.samples"] = ws.get("samples")
            for q in CURVE_WHEELSET_PAIRS:
                pair = ws.get(q) or {}
                for part in ("quasi_static", "extreme"):
                    row[f"{pre}.{ws['name']}.{q}.{part}"] = pair.get(part)
    return row


#: the run-level verdict columns of results.csv (docs/batch.md)
VERDICT_COLUMNS = ("verdict", "verdict_reasons", "creep_above_friction",
                   "creep_to_friction_max", "model_valid", "first_event.kind",
                   "first_event.x_m", "first_event.wheelset", "first_event.wheel",
                   "evaluated_from_x_m", "evaluated_to_x_m")
#: the columns of each criterion kind in results.csv (the registry's)
KIND_COLUMNS = registry.CSV_FIELDS


def verdict_row(summary: dict | None, error: dict | None = None) -> dict[str, Any]:
    """The run-level verdict columns (:data:`VERDICT_COLUMNS`) of one case: its verdict
    ("satisfied", "violated", "undetermined"; "not_evaluated" when no criterion was, at
    speed 0), the reasons, the validity flags. A failed run is undetermined, its error the
    reason."""
    ev = evaluation_state(summary, "any", error)
    status = ev["state"]
    if summary is not None and not (summary.get("criteria") or []) and ev["model_valid"] \
            is not False and not isinstance(summary.get("verdict"), dict):
        status = "not_evaluated"
    event = ev["first_event"] or {}
    return {"verdict": status, "verdict_reasons": ev["reason"],
            "creep_above_friction": ev["creep_above_friction"],
            "creep_to_friction_max": ev["creep_to_friction_max"],
            "model_valid": ev["model_valid"], "first_event.kind": event.get("kind"),
            "first_event.x_m": event.get("x_m"), "first_event.wheelset": event.get("wheelset"),
            "first_event.wheel": event.get("wheel"),
            "evaluated_from_x_m": ev["evaluated_from_x_m"],
            "evaluated_to_x_m": ev["evaluated_to_x_m"]}


def summary_row(summary: dict | None) -> dict[str, Any]:
    """The table columns of one summary.json: maxima per wheelset, the state and governing
    result of each criterion kind, whether all are satisfied, and the verdict with its
    validity flags (:func:`verdict_row`)."""
    if not summary:
        return {}
    row: dict[str, Any] = {"speed_m_s": summary["case"]["speed_m_s"]}
    for ws in summary.get("wheelsets", []):
        for k in WHEELSET_FIELDS:
            row[f"{ws['name']}.{k}"] = ws[k]
        loads = [w["wheel_load_min_kN"] for w in ws["wheels"].values()
                 if w["wheel_load_min_kN"] is not None]
        row[f"{ws['name']}.wheel_load_min_kN"] = min(loads) if loads else None
    crit = summary.get("criteria", [])
    checked = summary.get("verdict_creep_check")  # None: a summary written before it existed
    on_creep = {f["criterion"] for f in checked or []}
    states = []
    for c in crit:
        kind, _, where = c["name"].partition(".")
        ev = evaluation_state(summary, kind)
        if c.get("decides_verdict", registry.decides_verdict(kind)):
            states.append(ev["state"])  # an informative criterion is not one of "all"
        row[f"{kind}.state"] = ev["state"]
        row[f"{kind}.state_reason"] = ev["reason"]
        # "passed" only when the state is satisfied: an undetermined criterion passed on
        # what was evaluated, which is not a pass (summary.json keeps that "passed")
        row[f"{kind}.passed"] = ev["state"] == "satisfied"
        row[f"{kind}.value"] = criterion_value(c)  # a lifted wheel's Y/Q: inf
        row[f"{kind}.limit"] = c["limit"]
        row[f"{kind}.margin"] = c["margin"]
        row[f"{kind}.governing"] = where
        row[f"{kind}.confirmed"] = c["confirmed"]
        row[f"{kind}.creep_above_friction"] = None if checked is None else c["name"] in on_creep
    row.update(curve_columns(summary.get("curves")))
    row["all_criteria_passed"] = all(st == "satisfied" for st in states) if crit else None
    row["warnings"] = len(summary.get("warnings", []))
    row.update(verdict_row(summary))
    return row


def _param_columns(plan: SweepPlan, sc: SweepCase) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for p in plan.parameters:
        v = sc.values.get(p.key)
        out[p.key] = v
        out[f"{p.key} [{p.si_unit}]"] = value_si(v)[0] if v is not None else None
    return out


def _table(plan: SweepPlan, entries: list[dict]) -> tuple[list[str], list[dict]]:
    rows = []
    for sc, e in zip(plan.cases, entries, strict=True):
        row = {"index": sc.index, "case_id": sc.case_id, "label": sc.label,
               "scenario": sc.scenario, "case_file": sc.case_file, "status": e["status"],
               **_param_columns(plan, sc), **summary_row(e.get("summary")),
               **(verdict_row(None, e.get("error")) if e["status"] == "failed" else {}),
               "error": (e.get("error") or {}).get("message", "").splitlines()[0][:300]
               if e.get("error") else None,
               "folder": f"{CASES}/{sc.case_id}"}
        rows.append(row)
    head = ["index", "case_id", "label", "scenario", "case_file", "status"]
    params = [c for p in plan.parameters for c in (p.key, f"{p.key} [{p.si_unit}]")]
    seen: dict[str, None] = {}
    for r in rows:
        for k in r:
            seen.setdefault(k, None)
    rest = [k for k in seen if k not in head and k not in params and k not in
            ("error", "folder", "all_criteria_passed", "warnings", *VERDICT_COLUMNS)]
    found = {k[:-len(".passed")] for k in rest if k.endswith(".passed")}
    known = registry.names()
    kinds = [c for c in known if c in found] + sorted(found - set(known))
    ws_cols = [k for k in rest if not any(k.startswith(c + ".") for c in kinds)]
    crit_cols = [f"{c}.{f}" for c in kinds for f in KIND_COLUMNS]
    columns = head + params + list(VERDICT_COLUMNS) + ws_cols + crit_cols + [
        "all_criteria_passed", "warnings", "error", "folder"]
    if not any(sc.scenario for sc in plan.cases):
        columns.remove("scenario")
    if not any(sc.case_file for sc in plan.cases):
        columns.remove("case_file")
    return columns, rows


def _csv_text(columns: list[str], rows: list[dict]) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    for r in rows:
        w.writerow([_cell(r.get(c)) for c in columns])
    return buf.getvalue()
