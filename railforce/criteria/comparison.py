"""Where the flange-climb criteria of one case disagree: summary.json's ``criteria_comparison``.

The criteria against flange climb answer one question by different rules: Nadal's limit on
the 2 m mean of Y/Q (criterion (23), deciding the verdict), the 1520 mm coefficient of
stability K, Weinstock's axle sum, the JNR duration of Y/Q and the US flange-climb distance
(the last three informative). :func:`comparison_block` puts their governing results (the
worst wheel or axle of each kind, as ``summary["criteria"]`` holds them) side by side: value,
limit, margin and state, with a flag on each one whose state differs from the reference
(``derailment_yq_2m``) and ``disagree`` true when one of them is satisfied and another
violated. It also states which flange angle and flange friction entered Nadal's limit and
where they came from (docs/criteria.md, "Where the criteria disagree").

Which criteria are compared: the three built in (:data:`BUILT_IN`) and every kind a criterion
module lists in its module-level tuple ``FLANGE_CLIMB_CRITERIA`` (a new criterion module
joins the table without editing this one). This module holds no criterion of its own.
"""

from __future__ import annotations

import importlib
import math

from railforce.criteria import registry

__all__ = ["BUILT_IN", "REFERENCE", "compared_kinds", "comparison_block"]

#: the flange-climb criteria older than the comparison, compared with every later one
BUILT_IN = ("derailment_yq_2m", "gost1520_stability_coefficient", "weinstock_axle_sum_yq")
#: the criterion each row is compared with: Nadal's (Y/Q)2m, which decides the verdict
REFERENCE = "derailment_yq_2m"

_PROFILE_BASIS = ("profile contact: the smallest flange contact angle of the case's wheels "
                  "where they touch their rails (the profiles' contact tables)")
_FILE_BASIS = "the vehicle file: wheel.flange_angle"


def compared_kinds() -> tuple[str, ...]:
    """The kinds of the comparison, in the order of the table of criteria."""
    listed = set(BUILT_IN)
    for c in registry.criteria():
        module = importlib.import_module(c.module) if c.module else None
        listed |= set(getattr(module, "FLANGE_CLIMB_CRITERIA", ()))
    return tuple(n for n in registry.names() if n in listed)


def _number(c: dict) -> float | None:
    v = c.get("value")
    return float(v) if isinstance(v, int | float) else None


def _detail(c: dict) -> dict:
    """What the row shows beside value and limit: what entered the limit (SI)."""
    kind = c["name"].split(".")[0]
    d, inputs = c.get("details") or {}, c.get("inputs") or {}
    out: dict = {}
    if "flange_angle_rad" in inputs:
        out["flange_angle_deg"] = math.degrees(float(inputs["flange_angle_rad"]))
    for key in ("mu", "mu_flange", "mu_tread"):
        if key in inputs:
            out[key] = float(inputs[key])
    if "radius_rule" in inputs:
        out["radius_rule"] = inputs["radius_rule"]
    if "limit_fixed" in inputs:
        out["limit_fixed"] = inputs["limit_fixed"]
    if kind == "yq_duration_jnr" and "duration_s" in d:
        out["duration_s"] = d["duration_s"]
    if kind == "flange_climb_distance":
        g = d.get("governing_run") or {}
        out["aoa_mrad"] = g.get("aoa_max_mrad", d.get("aoa_max_mrad"))
        out["nadal_limit"] = d.get("nadal_limit")
    if isinstance(d.get("decided_by_event"), dict):
        out["decided_by_event"] = d["decided_by_event"].get("kind")
    return out


def comparison_block(summary: dict, case) -> dict | None:
    """The ``criteria_comparison`` block of ``summary`` (its ``criteria`` and ``settings``, as
    :meth:`railforce.verdict.Verdict.to_dict` writes them) of a run of ``case``; None
    without criteria (zero speed)."""
    governing = {c["name"].split(".")[0]: c for c in summary.get("criteria") or []}
    kinds = [k for k in compared_kinds() if k in governing]
    if not kinds:
        return None
    ref = governing.get(REFERENCE)
    rows = []
    for kind in kinds:
        c = governing[kind]
        rows.append({
            "kind": kind, "name": c["name"], "where": c["name"][len(kind) + 1:],
            "decides_verdict": c.get("decides_verdict", True),
            "value": _number(c), "value_text": c.get("value_text"), "limit": c["limit"],
            "unit": c["unit"], "comparison": c["comparison"], "margin": c.get("margin"),
            "state": c["state"], "state_reason": c.get("state_reason"),
            "confirmed": bool(c.get("confirmed", False)),
            "differs_from_reference": ref is not None and kind != REFERENCE
            and c["state"] != ref["state"],
            "entered": _detail(c)})
    by_state = {s: [r["kind"] for r in rows if r["state"] == s]
                for s in ("satisfied", "violated", "undetermined")}
    st = summary.get("settings") or {}
    from railforce.contact.tables import reads_profiles

    profile = reads_profiles(case)
    return {
        "reference": REFERENCE if ref is not None else None,
        "rows": rows,
        "by_state": by_state,
        "disagree": bool(by_state["satisfied"] and by_state["violated"]),
        "flange_angle_deg": st.get("flange_angle_deg"),
        "flange_angle_basis": _PROFILE_BASIS if profile else _FILE_BASIS,
        "friction_flange": st.get("friction_flange"),
        "friction_flange_basis": "the case: contact.friction_flange" + (
            "; the model applies it at the flange contact too (Polach's saturation at "
            "friction_flange N, docs/model.md)" if profile else
            "; it enters the criteria only: the conicity model applies no friction on the "
            "flange"),
        "friction_tread": float(case.contact.friction_tread),
        "nadal_limit": st.get("nadal_limit"),
        "derailment_limit": st.get("derailment_limit"),
        "note": "the governing result of each flange-climb criterion (the worst wheel or "
                "axle); differs_from_reference: its state is not the one of "
                f"{REFERENCE}; disagree: one is satisfied and another violated",
    }
