"""What a run says about a criterion: satisfied, undetermined or violated, with the validity
flags that go with it (:func:`evaluation_state`), read from a (compact) ``summary.json``."""

from __future__ import annotations

import math
from typing import Any

from railforce.criteria import registry
from railforce.verdict import EVENT_DECIDES

# -- what a run's verdict says (the verdict block of summary.json, docs/outputs.md) --------

#: The states of a run or criterion, from safe to dangerous; a search treats every state but
#: "satisfied" as not safe.
STATES = ("satisfied", "undetermined", "violated")
_RANK = {s: i for i, s in enumerate(STATES)}


def _first_event(summary: dict) -> dict | None:
    verdict = summary.get("verdict") or {}
    if isinstance(verdict, dict) and "first_event" in verdict:
        return verdict.get("first_event")
    events = summary.get("events") or []
    return events[0] if events else None


def _model_valid(summary: dict) -> bool | None:
    verdict = summary.get("verdict") or {}
    if isinstance(verdict, dict) and "model_valid" in verdict:
        return verdict.get("model_valid")
    return summary.get("model_valid")


def _event_text(event: dict | None) -> str:
    if not event:
        return ""
    where = f" at x = {event['x_m']:.2f} m" if isinstance(event.get("x_m"), int | float) else ""
    who = ", ".join(str(event[k]) for k in ("wheelset", "wheel") if event.get(k))
    return f"{event.get('kind', 'validity event')}{where}" + (f" ({who})" if who else "")


#: what summary.json writes in ``value_text`` for a value that is not finite (strict JSON:
#: the value itself is null; railforce.criteria.result)
_INFINITE_TEXTS = {"+inf": math.inf, "inf": math.inf, "-inf": -math.inf}


def criterion_value(c: dict | None) -> float | None:
    """A criterion result's value as a number. summary.json writes a value that is not
    finite as null with its ``value_text``: ``"+inf"`` is the Y/Q of a lifted wheel
    (docs/criteria.md section 5), the most dangerous value there is, not a missing one, so it
    comes back as ``inf``; a value not evaluated stays ``None``."""
    if not c:
        return None
    value = c.get("value")
    if value is not None:
        return value
    return _INFINITE_TEXTS.get(str(c.get("value_text") or "").strip())


def _margin_key(c: dict) -> float:
    """A criterion's margin for ordering; a criterion not evaluated (margin None or NaN)
    last."""
    m = c.get("margin")
    return float(m) if isinstance(m, int | float) and m == m else math.inf


def _criterion_state(c: dict, model_valid: bool | None, event: dict | None
                     ) -> tuple[str, str | None]:
    """The state of one criterion result: its ``state`` (the verdict block), else (a summary
    written before it) violated when it failed, undetermined when it passed on a run that left
    the model's range, satisfied otherwise."""
    state = c.get("state")
    if state in _RANK:
        return state, c.get("state_reason")
    if c.get("passed") is False:
        return "violated", None
    if model_valid is False:
        return "undetermined", (f"passed on what was evaluated, but the model left its range "
                                f"({_event_text(event)})")
    return "satisfied", None


def _stretch(summary: dict) -> tuple[float | None, float | None]:
    verdict = summary.get("verdict") or {}
    st = verdict.get("evaluated_stretch") if isinstance(verdict, dict) else None
    if isinstance(st, dict):
        return st.get("from_x_m"), st.get("to_x_m")
    ev = summary.get("evaluation") or {}
    return ev.get("from_x_m"), ev.get("to_x_m")


def _creep_flags(summary: dict, kind: str) -> tuple[bool | None, float | None]:
    """Whether verdicts of ``kind`` ("any": every kind) rest on creep above mu Q, and the
    largest creep / (mu Q) among them; None when the summary does not say."""
    checked = summary.get("verdict_creep_check")
    if checked is not None:
        hits = [f for f in checked if kind == "any"
                or str(f.get("criterion", "")).split(".")[0] == kind]
        ratios = [f["creep_to_friction_max"] for f in hits
                  if isinstance(f.get("creep_to_friction_max"), int | float)]
        return bool(hits), (max(ratios) if ratios else None)
    verdict = summary.get("verdict") or {}
    if isinstance(verdict, dict) and "creep_above_friction" in verdict:
        return bool(verdict["creep_above_friction"]), None
    return None, None


#: the values of an evaluation that says nothing beyond its state and reason
_NOTHING = {"margin": None, "governing": None, "value": None, "limit": None,
            "verdict_status": None, "creep_above_friction": None,
            "creep_to_friction_max": None, "model_valid": None, "first_event": None,
            "evaluated_from_x_m": None, "evaluated_to_x_m": None, "error": None,
            "decided_by_derailment": None}

#: the pseudo-criterion "the wheel actually derailed in the simulation" (contact.model: climb,
#: docs/climb.md): violated at the run's derailed event, satisfied when the run reached its
#: end without one; a run on another contact model cannot say (undetermined)
DERAILED = "derailed"


def _derailed_state(summary: dict) -> dict[str, Any]:
    """:func:`evaluation_state` of the :data:`DERAILED` pseudo-criterion. The event is looked
    for among the run's events and as the verdict's first event (a summary that lists only
    its first event, as a batch keeps it, still says that the wheel derailed)."""
    model = (summary.get("contact") or {}).get("contact_model")
    first = (summary.get("verdict") or {}).get("first_event")
    event = next((e for e in [*(summary.get("events") or []), first]
                  if isinstance(e, dict) and e.get("kind") == DERAILED), None)
    start, end = _stretch(summary)
    out = {**_NOTHING, "verdict_status": (summary.get("verdict") or {}).get("status"),
           "first_event": event, "evaluated_from_x_m": start, "evaluated_to_x_m": end}
    if event is not None:
        return {**out, "state": "violated", "reason": event.get("message"),
                "governing": f"{DERAILED}.{event.get('wheelset')}.{event.get('wheel')}",
                "value": event.get("x_m"), "model_valid": True}
    if model != "climb":
        return {**out, "state": "undetermined", "reason": (
            f"the derailed criterion needs contact.model: climb (the only model that follows "
            f"a wheel off its rail); this run is on {model or 'an unknown model'}")}
    return {**out, "state": "satisfied", "model_valid": True,
            "reason": "no wheel derailed over the whole run"}


def evaluation_state(summary: dict | None, criterion: str = "any",
                     error: dict | None = None) -> dict[str, Any]:
    """What one run says about ``criterion`` (a kind of :data:`CRITERIA`, or "any"), with the
    validity flags that go with it wherever the verdict is shown.

    ``state`` is "satisfied", "violated" or "undetermined": a failed run (``error``, from
    error.json) is undetermined with its error as the reason; a criterion's ``state`` in
    summary.json is used as written (a summary without the verdict block: ``passed``, and
    undetermined when it passed on a run with a validity event). For one kind the worst of
    its results decides (violated > undetermined > satisfied); a run whose verdict is
    undetermined for a reason that concerns the whole run (the model left its range) makes a
    satisfied kind undetermined. A kind that was not evaluated (eq19-eq22 without flange
    contact) counts as satisfied on a run whose verdict is satisfied; at speed 0 nothing is
    evaluated and the core's verdict is undetermined, so is every kind.

    Returns a dict: state, reason, margin, governing, value, limit, verdict_status,
    creep_above_friction, creep_to_friction_max, model_valid, first_event, evaluated_from_x_m,
    evaluated_to_x_m, error, decided_by_derailment (violated only by results the run's
    derailed event decided, contact.model: climb: not by the criterion's own value).
    """
    if summary is None:
        message = (error or {}).get("message") or (error or {}).get("type") or "unknown error"
        return {"state": "undetermined", "reason": f"the run failed: {message}", **_NOTHING,
                "verdict_status": "undetermined", "error": message}
    if criterion == DERAILED:
        return _derailed_state(summary)
    valid = _model_valid(summary)
    event = _first_event(summary)
    verdict = summary.get("verdict") if isinstance(summary.get("verdict"), dict) else None
    def counts(c: dict) -> bool:
        """Whether result ``c`` speaks for ``criterion``; for "any", an informative criterion
        does not (it never decides the verdict)."""
        if criterion == "any":
            return bool(c.get("decides_verdict", registry.decides_verdict(c["name"])))
        return c["name"].split(".")[0] == criterion

    governing_list = [c for c in summary.get("criteria", []) or [] if counts(c)]
    every = summary.get("criteria_all")
    pool = [c for c in every if counts(c)] if every else governing_list
    pool = pool or governing_list
    rated = [(c, *_criterion_state(c, valid, event)) for c in pool]
    if rated:
        state = max((r[1] for r in rated), key=_RANK.__getitem__)
        worst = [r for r in rated if r[1] == state]
        reasons = list(dict.fromkeys(r[2] for r in worst if r[2]))
    else:
        state, worst, reasons = "satisfied", [], []
    if state != "violated" and verdict is not None and verdict.get("status") == "undetermined":
        # undetermined for other kinds only (their stretch too short): this kind keeps its
        # state; a run with no result of this kind at all (speed 0) stays undetermined
        names = verdict.get("undetermined")
        others_only = (valid is not False and isinstance(names, list) and bool(rated) and
                       criterion != "any" and
                       all(str(n).split(".")[0] != criterion for n in names))
        if not others_only:
            state = "undetermined"
            reasons = reasons or list(verdict.get("reasons") or [])
    if state != "violated" and valid is False and state == "satisfied":
        state = "undetermined"
        reasons = reasons or [f"the model left its range ({_event_text(event)})"]
    if criterion == "any" and verdict is not None and verdict.get("status") in _RANK:
        if _RANK[verdict["status"]] > _RANK[state]:
            state = verdict["status"]
            reasons = list(verdict.get("reasons") or []) or reasons
    if state == "violated" and not reasons and verdict is not None:
        reasons = [r for r in verdict.get("reasons") or []]
    # the governing result: the one summary.json names for the kind, if it has the worst
    # state; else the worst-state result with the smallest margin
    gov = None
    for c in governing_list:
        if _criterion_state(c, valid, event)[0] == state:
            gov = c if gov is None or _margin_key(c) < _margin_key(gov) else gov
    if gov is None and worst:
        gov = min((r[0] for r in worst), key=_margin_key)
    if gov is None and governing_list:
        gov = min(governing_list, key=_margin_key)
    creep, ratio = _creep_flags(summary, criterion)
    start, end = _stretch(summary)
    # violated only because the wheel derailed (a result the derailed event decided: Y/Q =
    # inf of a wheel off its rail, railforce.verdict), not by the criterion's own value
    derailment = EVENT_DECIDES[DERAILED]
    by_derailment = (state == "violated" and bool(worst) and
                     all(str(r[2] or "").startswith(derailment) for r in worst))
    return {"state": state, "reason": "; ".join(reasons) if reasons else None,
            "margin": (float(gov["margin"]) if gov and isinstance(gov.get("margin"), int | float)
                       and gov["margin"] == gov["margin"] else None),
            "governing": gov["name"] if gov else None,
            "value": criterion_value(gov),
            "limit": gov.get("limit") if gov else None,
            "verdict_status": (verdict or {}).get("status"),
            "creep_above_friction": creep, "creep_to_friction_max": ratio,
            "model_valid": valid, "first_event": event,
            "evaluated_from_x_m": start, "evaluated_to_x_m": end, "error": None,
            "decided_by_derailment": by_derailment}


def criterion_state(summary: dict, criterion: str) -> tuple[bool, float | None, str | None]:
    """Whether a summary **violates** ``criterion`` (a kind of :data:`CRITERIA`, or "any"),
    the governing margin and the governing result's name. ``False`` is not "safe": an
    undetermined run is not violated either; read :func:`evaluation_state` for the state."""
    ev = evaluation_state(summary, criterion)
    return ev["state"] == "violated", ev["margin"], ev["governing"]
