"""The report of one ``railforce simulate`` result folder: everything the template shows.

:func:`build_context` reads the folder (:mod:`railforce.report.data`), recomputes the
directing-force formula histories, draws the figures and turns every number into text in the
report's language. The template (``templates/simulate.html.j2``) only lays it out: no number
is computed or formatted there.

Pure helpers, tested on their own: :func:`criterion_sentence` (one sentence per criterion,
from its data), :func:`formula_conclusion` (which formula is lower and by how much, as data),
:func:`vehicle_parameters` (every Param of the resolved vehicle with its provenance),
:func:`contact_summary` (summary.json's ``contact`` block, recomputed from the case for older
folders), :func:`contact_rows` and :func:`creep_law_texts` (the creep law as inputs and as
model text).
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from railforce.case.provenance import status_counts, vehicle_parameters
from railforce.contact.creep import creep_coefficient_paper
from railforce.contact.tables import contact_model
from railforce.criteria.result import STATES, state_of
from railforce.report import figures
from railforce.report.article import article_section
from railforce.report.criteria_table import comparison_section
from railforce.report.data import (
    RunFolder,
    alignment_stretches,
    dump_sha256,
    load_stored,
    read_folder,
)
from railforce.report.i18n import NBSP, Lang, effect
from railforce.results import CREEP_FRICTION_TOLERANCE

FORMULA_KEYS = ("eq19", "eq20", "eq21", "eq22")
COMPARED = ("eq19", "eq21", "eq22")  # the formulas of the paper's Fig. 7


# -- criteria ------------------------------------------------------------------------------

@dataclass(frozen=True)
class CriterionName:
    """``derailment_yq_2m.ws1.right`` split into its kind, wheelset and wheel."""

    kind: str
    wheelset: str | None
    side: str | None

    @classmethod
    def parse(cls, name: str) -> CriterionName:
        parts = name.split(".")
        return cls(parts[0], parts[1] if len(parts) > 1 else None,
                   parts[2] if len(parts) > 2 else None)

    def label(self, lang: Lang) -> str:
        key = f"crit_{self.kind}"
        return lang.t(key) if key in _texts() else self.kind

    def where(self, lang: Lang) -> str:
        if self.wheelset is None:
            return ""
        if self.side in ("left", "right"):
            return lang.t("where_wheel", ws=self.wheelset, side=lang.t(self.side))
        if self.kind.startswith("derailment_yq_eq"):
            return lang.t("where_flanging", ws=self.wheelset)
        return lang.t("where_axle", ws=self.wheelset)


def _texts():
    from railforce.report.i18n import TEXTS

    return TEXTS


def criterion_value(value: float | None, unit: str, lang: Lang) -> str:
    """A criterion value or limit: forces in kN with 2 decimals, ratios with 3."""
    if unit == "N":
        return lang.qty(None if value is None else value * 1e-3, "kN", 2)
    return lang.num(value, 3)


def criterion_number(c: dict) -> float:
    """A criterion's value as a number: summary.json writes a value that is not finite as
    null with ``value_text`` (``"+inf"`` for a lifted wheel's Y/Q; ``"not evaluated"``)."""
    value = c.get("value")
    if isinstance(value, int | float):
        return float(value)
    text = str(c.get("value_text") or "").strip().lower()
    return {"+inf": math.inf, "inf": math.inf, "-inf": -math.inf}.get(text, math.nan)


def shown_value(c: dict, lang: Lang) -> str:
    """A criterion's value as the verdict table shows it (∞ for +inf, "not evaluated")."""
    if c.get("value") is None and c.get("value_text"):
        number = criterion_number(c)
        if math.isnan(number):
            return lang.t("not_evaluated") if "not" in str(c["value_text"]) else str(
                c["value_text"])
        return lang.num(number)
    return criterion_value(c.get("value"), c["unit"], lang)


def source_text(source: dict) -> str:
    """``EN 14363, 2016 (supersedes 2005)``: a source as written in the library's data."""
    parts = [source.get("standard", "")]
    if source.get("edition"):
        parts.append(source["edition"])
    return ", ".join(p for p in parts if p)


def criterion_sentence(c: dict, lang: Lang) -> str:
    """One sentence (three clauses) about a criterion, generated from its ``to_dict()``.

    Says what was assessed where, the value against the limit, satisfied or violated with the
    margin, and whether its sources are confirmed (naming the unconfirmed ones).
    """
    name = CriterionName.parse(c["name"])
    value = shown_value(c, lang)
    limit = criterion_value(c["limit"], c["unit"], lang)
    key = "s_lower" if c.get("comparison") == ">=" else "s_upper"
    parts = [lang.t(key, criterion=name.label(lang), where=name.where(lang), value=value,
                    limit=limit)]
    lift = bool(c.get("details", {}).get("wheel_lift_off"))
    event = (c.get("details") or {}).get("decided_by_event")
    state = criterion_state(c)
    if state == "violated" and isinstance(event, dict):
        key = f"event_{event.get('kind')}"
        before = (c.get("details") or {}).get("value_before_event")
        parts.append(lang.t(
            "s_event", event=lang.t(key) if key in _texts() else str(event.get("kind")),
            x=lang.qty(event.get("x_m"), "m", 2),
            before=criterion_value(before, c["unit"], lang)))
    elif state == "undetermined":
        reason = c.get("state_reason")
        parts.append(lang.t("s_undetermined", margin=lang.pct(c["margin"]), reason=lang.t(
            "s_undetermined_reason", reason=str(reason).rstrip(".")) if reason else ""))
    elif state == "satisfied":
        parts.append(lang.t("s_pass", margin=lang.pct(c["margin"])))
    elif lift:
        parts.append(lang.t("s_lift"))
    else:
        fail = "s_fail_lower" if c.get("comparison") == ">=" else "s_fail"
        margin = c.get("margin")
        parts.append(lang.t(fail, margin=lang.pct(None if margin is None else -margin)))
    if c.get("confirmed", False):
        parts.append(lang.t("s_confirmed", sources="; ".join(source_text(s)
                                                             for s in c["source"])))
    else:
        unconfirmed = c.get("unconfirmed_sources") or [s for s in c["source"]
                                                       if not s.get("confirmed")]
        parts.append(lang.t("s_unconfirmed", sources="; ".join(
            f"{source_text(s)} ({s['clause']})" if s.get("clause") else source_text(s)
            for s in unconfirmed)))
    return " ".join(parts)


def criterion_row(c: dict, lang: Lang) -> dict:
    """A row of the verdict table, every cell as text."""
    name = CriterionName.parse(c["name"])
    lift = bool(c.get("details", {}).get("wheel_lift_off"))
    return {
        "id": c["name"],
        "criterion": name.label(lang),
        "where": name.where(lang),
        "value": "Q ≤ 0" if lift else shown_value(c, lang),
        "limit": ("≥ " if c.get("comparison") == ">=" else "≤ ")
        + criterion_value(c["limit"], c["unit"], lang),
        "margin": lang.pct(c.get("margin"), sign=True),
        "passed": criterion_state(c) == "satisfied",
        "state": criterion_state(c),
        "confirmed": bool(c.get("confirmed", False)),
        "sources": "; ".join(source_text(s) + ("" if s.get("confirmed") else " [U]")
                             for s in c["source"]),
    }


def _label_where(name: str, lang: Lang) -> str:
    """A criterion's label and where it governs: "Derailment, ... (wheelset ws3, left wheel)"."""
    parsed = CriterionName.parse(name)
    return f"{parsed.label(lang)} ({parsed.where(lang)})"


def overall(criteria: list[dict], lang: Lang, creep_flagged: list | None = None,
            status: str | None = None) -> list[str]:
    """The verdict in one to three sentences; ``creep_flagged`` is summary.json's
    ``verdict_creep_check`` (verdicts that rest on creep forces above mu Q). ``status``: the
    run verdict (:func:`run_verdict`); "all satisfied" is said only when it is satisfied."""
    # informative criteria (decides_verdict false: Weinstock, the JNR duration, the climb
    # distance) are told apart: an exceeded one does not make the run violated
    informative = [c for c in criteria if c.get("decides_verdict") is False]
    criteria = [c for c in criteria if c.get("decides_verdict") is not False]
    n = len(criteria)
    failed = [c for c in criteria if criterion_state(c) == "violated"]
    open_ = [c for c in criteria if criterion_state(c) == "undetermined"]
    lines = []
    if failed:
        lines.append(lang.t("overall_fail", k=len(failed), n=n,
                            names=_names_of([c["name"] for c in failed], lang, 3)))
    if open_:
        lines.append(lang.t("overall_undetermined", k=len(open_), n=n,
                            names=_names_of([c["name"] for c in open_], lang, 3)))
    if not failed and not open_ and status in (None, "satisfied"):
        lines.append(lang.t("overall_pass", n=n))
    exceeded = [c for c in informative if criterion_state(c) != "satisfied"]
    if exceeded:
        lines.append(lang.t("overall_informative", k=len(exceeded), n=len(informative),
                            names=_names_of([c["name"] for c in exceeded], lang, 3)))
    unconfirmed = [c for c in criteria if not c.get("confirmed", False)]
    if unconfirmed:
        lines.append(lang.t("overall_unconfirmed", k=len(unconfirmed), n=n))
    if creep_flagged:
        lines.append(lang.t("overall_creep", k=len(creep_flagged), n=n))
    return lines


# -- formula comparison --------------------------------------------------------------------

@dataclass
class FormulaConclusion:
    """Which of the formulas (19), (21), (22) gives the lowest directing force, and its effect.

    For the wheelset with the largest simulated directing force (where the comparison of the
    paper's Fig. 7 matters most). Forces in kN, relative differences as fractions.

    Attributes
    ----------
    wheelset : its name
    simulated_kN : the largest simulated directing force
    maxima_kN : formula key -> maximum over the contact samples
    lowest, highest : formula keys of the lowest and highest maximum among (19), (21), (22)
    below_eq19_kN, below_eq19 : how far the lowest is below (19), absolute and relative to (19)
    below_simulated_kN, below_simulated : the same against the simulated maximum
    yq : formula key -> (assessed (N_d/Q)2m, passed) of criterion (23) with that formula
    limit : the Y/Q limit
    passing, failing : formula keys whose criterion (23) is satisfied / violated
    """

    wheelset: str
    simulated_kN: float
    maxima_kN: dict[str, float]
    lowest: str
    highest: str
    below_eq19_kN: float
    below_eq19: float
    below_simulated_kN: float
    below_simulated: float
    yq: dict[str, tuple[float, bool]] = field(default_factory=dict)
    limit: float | None = None
    passing: list[str] = field(default_factory=list)
    failing: list[str] = field(default_factory=list)

    @property
    def verdicts_differ(self) -> bool:
        """True if the formulas lead to different verdicts of criterion (23)."""
        return bool(self.passing) and bool(self.failing)

    def to_dict(self) -> dict[str, Any]:
        return {**{k: getattr(self, k) for k in self.__dataclass_fields__},
                "verdicts_differ": self.verdicts_differ}


def formula_conclusion(summary: dict) -> FormulaConclusion | None:
    """The formula comparison of ``summary.json`` reduced to its conclusion (None: no contact).

    Uses only the summary (``directing_force`` and ``criteria_all``), so the conclusion is the
    one of the data the verdict rests on.
    """
    rows = [d for d in summary.get("directing_force", []) if d.get("contact_samples", 0) > 0]
    if not rows:
        return None
    d = max(rows, key=lambda r: r["simulated_max_kN"])
    maxima = {k: float(d["formulas"][k]["maximum_kN"]) for k in FORMULA_KEYS
              if k in d["formulas"]}
    compared = {k: maxima[k] for k in COMPARED if k in maxima}
    lowest = min(compared, key=compared.get)
    highest = max(compared, key=compared.get)
    sim = float(d["simulated_max_kN"])
    eq19 = compared.get("eq19", math.nan)
    crit = {c["name"]: c for c in summary.get("criteria_all", [])}
    yq, passing, failing = {}, [], []
    limit = None
    for k in COMPARED:
        c = crit.get(f"derailment_yq_{k}.{d['wheelset']}")
        if c is None:
            continue
        yq[k] = (criterion_number(c), criterion_state(c) == "satisfied")
        limit = float(c["limit"])
        state = criterion_state(c)
        if state != "undetermined":
            (passing if state == "satisfied" else failing).append(k)
    low = compared[lowest]
    return FormulaConclusion(
        wheelset=d["wheelset"], simulated_kN=sim, maxima_kN=maxima, lowest=lowest,
        highest=highest, below_eq19_kN=eq19 - low,
        below_eq19=(eq19 - low) / eq19 if eq19 else math.nan,
        below_simulated_kN=sim - low, below_simulated=(sim - low) / sim if sim else math.nan,
        yq=yq, limit=limit, passing=passing, failing=failing)


def _eq(key: str) -> str:
    return f"({key[2:]})"


def conclusion_text(fc: FormulaConclusion, lang: Lang, terms: dict | None = None) -> list[str]:
    """The conclusion of the comparison in sentences.

    ``terms``: ``summary["directing_force_terms"]`` (what each formula neglects); with it, a
    disagreement where every passing formula neglects the creep forces is said so.
    """
    terms = terms or {}
    kn = lambda v: lang.qty(v, "kN", 2)  # noqa: E731
    out = [lang.t("f_conclusion", ws=fc.wheelset, sim=kn(fc.simulated_kN), low=fc.lowest[2:],
                  low_val=kn(fc.maxima_kN[fc.lowest]), diff=kn(fc.below_eq19_kN),
                  pct=lang.pct(fc.below_eq19), eq19=kn(fc.maxima_kN.get("eq19", math.nan)),
                  diff_sim=kn(fc.below_simulated_kN), pct_sim=lang.pct(fc.below_simulated),
                  high=fc.highest[2:], high_val=kn(fc.maxima_kN[fc.highest]))]
    if fc.yq:
        def word(k: str, ok: bool) -> str:
            return lang.t("passed" if ok else "failed" if k in fc.failing else "undetermined")

        values = lang.join([f"{lang.num(v, 3)} {_eq(k)} ({word(k, ok)})"
                            for k, (v, ok) in fc.yq.items()])
        out.append(lang.t("f_conclusion_yq", values=values,
                          limit=lang.num(fc.limit, 3) if fc.limit is not None else "–"))
        if fc.verdicts_differ:
            out.append(lang.t("f_disagree", passing=lang.join([_eq(k) for k in fc.passing]),
                              failing=lang.join([_eq(k) for k in fc.failing])))
            if all(any("creep forces" in e for e in terms.get(k, {}).get("neglects", []))
                   for k in fc.passing):
                out.append(lang.t("f_disagree_creep"))
        elif fc.failing:
            out.append(lang.t("f_agree_fail"))
        else:
            out.append(lang.t("f_agree_pass"))
    return out


# -- inputs --------------------------------------------------------------------------------

_WRITTEN = re.compile(r"^\s*([+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?)\s*(.*?)\s*$")


def written_value(written: str, lang: Lang) -> str:
    """A value as written in the vehicle file, in the report's notation (no rounding)."""
    from railforce.case.units import normalize_unit

    m = _WRITTEN.match(written)
    if m is None:
        return written
    number, unit = m.group(1), normalize_unit(m.group(2)) if m.group(2) else ""
    if lang.code == "uk":
        number = number.replace(".", ",")
    u = lang.unit(unit) if unit else ""
    if not u:
        return number
    return f"{number}{u}" if u == "°" else f"{number}\u00a0{u}"


def compact_json(data: Any, indent: int = 0) -> str:
    """JSON text with every object or array of plain values on one line (a Param is one line).

    ``json.loads(compact_json(d)) == d``; keys sorted, as in ``case.resolved.json``.
    """
    pad = " " * indent

    def plain(v: Any) -> bool:
        return not isinstance(v, dict | list) or (
            not v or all(not isinstance(x, dict | list) for x in
                         (v.values() if isinstance(v, dict) else v)))

    if plain(data):
        return json.dumps(data, sort_keys=True, ensure_ascii=False, separators=(", ", ": "))
    inner = " " * (indent + 1)
    if isinstance(data, dict):
        items = [f"{inner}{json.dumps(k, ensure_ascii=False)}: "
                 f"{compact_json(data[k], indent + 1).lstrip()}" for k in sorted(data)]
        return pad + "{\n" + ",\n".join(items) + "\n" + pad + "}"
    items = [inner + compact_json(v, indent + 1).lstrip() for v in data]
    return pad + "[\n" + ",\n".join(items) + "\n" + pad + "]"


#: values of a measured file's sample arrays shown in appendix A (the rest: case.resolved.json)
SAMPLES_SHOWN = 4


def appendix_dump(dump: dict) -> tuple[dict, bool]:
    """The resolved case as appendix A shows it: the sample arrays of a measured file (a
    value per row of the file, thousands) and a profile's points cut to their first values,
    the count and the last value; the file stays identified by its sha256 and row count, a
    profile by its sha256. Returns (dump, cut)."""
    out = json.loads(json.dumps(dump))
    cut = False
    for irr in (out.get("track") or {}).get("irregularities") or []:
        samples = irr.get("samples") if isinstance(irr, dict) else None
        if not isinstance(samples, dict):
            continue
        for key, values in samples.items():
            if isinstance(values, list) and len(values) > SAMPLES_SHOWN + 1:
                samples[key] = values[:SAMPLES_SHOWN] + [
                    f"... {len(values) - SAMPLES_SHOWN - 1} more ...", values[-1]]
                cut = True
    # a profile's points (hundreds), identified by its sha256 in the table of profiles
    loaded = (((out.get("contact") or {}).get("profiles") or {}).get("loaded") or {})
    for prof in loaded.values() if isinstance(loaded, dict) else ():
        for key in ("y", "z"):
            values = prof.get(key) if isinstance(prof, dict) else None
            if isinstance(values, list) and len(values) > SAMPLES_SHOWN + 1:
                prof[key] = values[:SAMPLES_SHOWN] + [
                    f"... {len(values) - SAMPLES_SHOWN - 1} more ...", values[-1]]
                cut = True
    return out, cut


def _rows(lang: Lang, pairs: list[tuple[str, str]]) -> list[dict]:
    return [{"label": lang.t(k) if k in _texts() else k, "value": v} for k, v in pairs]


# -- irregularities ------------------------------------------------------------------------

def _signed(lang: Lang, value_m: float) -> str:
    """A signed length in mm (``+10.00 mm``, ``−5.00 mm``): the sign says the direction."""
    text = lang.num(value_m * 1e3, 2, sign=True)
    return f"{text}{NBSP}{lang.unit('mm')}"


def _m(lang: Lang, value: float | None, decimals: int = 1) -> str:
    return lang.qty(value, "m", decimals)


def _range(lang: Lang, limits) -> str:
    """``3 … 70 m`` (a None end: no limit, 0 or ∞)."""
    short, long_ = (limits or (None, None))[:2]
    return (f"{lang.num(short, 1) if short else '0'} … "
            f"{lang.qty(long_, 'm', 1) if long_ else '∞'}")


def _band_text(irr, lang: Lang) -> str:
    """How a measured file was filtered and resampled: its wavelength band (EN 13848-1 D1,
    D2, D3 and their sums, explicit limits, or none), versine columns with their chord, the
    interpolation and what was done with glitch rows (fields of newer case models only)."""
    t = lang.t
    band = getattr(irr, "band", None)
    short = getattr(irr, "shortest_wavelength", None)
    long_ = getattr(irr, "longest_wavelength", None)
    if short is not None or long_ is not None:
        text = t("band_limits", shortest=_m(lang, short, 1) if short else "0",
                 longest=_m(lang, long_, 1) if long_ else "∞")
    elif band is None or band == "none":
        text = t("band_none")
    else:
        try:
            from railforce.track.measured import BANDS

            lat, ver = BANDS[band]
        except (ImportError, KeyError):
            text = t("band_other", text=str(band))
        else:
            text = t("band_en", band=str(band), lat=_range(lang, lat), ver=_range(lang, ver))
    versine = getattr(irr, "versine", None)
    if versine is not None:
        chords: dict[float, list[str]] = {}
        for key, chord in versine.model_dump().items():
            if chord is not None:
                chords.setdefault(float(chord), []).append(key)
        for chord, keys in chords.items():
            text += "; " + t("versine_text", chord=_m(lang, chord, 1), columns=", ".join(keys))
    interp, spikes = getattr(irr, "interpolation", None), getattr(irr, "spikes", None)
    if interp is not None and spikes is not None:
        ik, sk = f"interp_{interp}", f"spikes_{spikes}"
        text += "; " + t("interp_text", method=t(ik) if ik in _texts() else str(interp),
                         spikes=t(sk) if sk in _texts() else str(spikes))
    return text


def _ramps(irr, lang: Lang) -> tuple[str, str]:
    """The ramp length and the plateau clause of a cosine, twist or gauge defect."""
    base = float(irr.base)
    plateau = float(irr.length) - 2.0 * base
    clause = (lang.t("shape_plateau", plateau=_m(lang, plateau, 2))
              if plateau > 1e-9 else "")
    return _m(lang, base, 2), clause


def defect_shape(irr, lang: Lang) -> str:
    """What an isolated defect is, in words: its shape with what sets it (rounding, ramps)."""
    t = lang.t
    shape, amp = irr.shape, float(irr.amplitude)
    if shape in ("kink", "cusp"):
        return t(f"shape_{shape}", rounding=_m(lang, irr.rounding, 2))
    base, plateau = _ramps(irr, lang)
    if shape == "cosine":
        if irr.plane == "vertical":
            sense = t("sense_dip" if amp < 0 else "sense_bump")
        else:
            sense = t("sense_right" if amp < 0 else "sense_left")
        return t("shape_cosine", sense=sense, base=base, plateau=plateau)
    if shape == "twist":
        return t("shape_twist", amplitude=_signed(lang, amp), base=base, plateau=plateau)
    if shape == "gauge":
        return t("shape_gauge", sense=t("sense_narrowing" if amp < 0 else "sense_widening"),
                 size=lang.qty(abs(amp) * 1e3, "mm", 2), base=base, plateau=plateau)
    return str(shape)


def irregularity_row(irr, lang: Lang) -> dict[str, str]:
    """One irregularity of any type as a row of the inputs table: its type, plane(s), rail(s)
    and a sentence with everything that defines it (amplitude, length, position; the
    spectrum and its grade; the measured file with its sha256 and band)."""
    t = lang.t
    kind = irr.type
    type_key = f"type_{kind}"
    row = {"type": t(type_key) if type_key in _texts() else str(kind), "plane": "",
           "rail": "", "what": ""}
    if kind == "sinusoid":
        row["plane"], row["rail"] = t(f"plane_{irr.plane}"), t(f"rail_{irr.rail}")
        if irr.length is None:
            end = t("irr_sinusoid_open")
        else:
            full_to = float(irr.start) + float(irr.length)
            end = t("irr_sinusoid_end", full_to=_m(lang, full_to), length=_m(lang, irr.length),
                    end=_m(lang, full_to + float(irr.fade_in)))
        row["what"] = t("irr_sinusoid", amplitude=lang.qty(irr.amplitude * 1e3, "mm", 2),
                        wavelength=_m(lang, irr.wavelength, 2),
                        phase=lang.qty(math.degrees(irr.phase), "deg", 1),
                        start=_m(lang, irr.start), fade_in=_m(lang, irr.fade_in), end=end)
    elif kind == "defect":
        row["plane"] = t(f"plane_{irr.plane}") if irr.plane else "–"
        split = irr.shape in ("twist", "gauge") and irr.rail == "both"
        row["rail"] = t("rail_split") if split else t(f"rail_{irr.rail}")
        half = 0.5 * float(irr.length)
        row["what"] = t("irr_defect", shape=defect_shape(irr, lang),
                        amplitude=_signed(lang, float(irr.amplitude)),
                        length=_m(lang, irr.length), position=_m(lang, irr.position),
                        begin=_m(lang, float(irr.position) - half),
                        end=_m(lang, float(irr.position) + half))
    elif kind == "psd":
        comps = list(irr.components)
        planes = ({"lateral"} if {"alignment", "gauge"} & set(comps) else set()) | (
            {"vertical"} if {"level", "cross_level"} & set(comps) else set())
        row["plane"] = (t("plane_both") if len(planes) == 2 else
                        t(f"plane_{planes.pop()}") if planes else "–")
        row["rail"] = t("rail_both")
        if irr.spectrum == "fra":
            spectrum = t("psd_fra", grade=str(irr.fra_class))
        else:
            spectrum = t(f"psd_erri_{irr.erri_disturbance}")
        start = float(irr.start)
        row["what"] = t("irr_psd", spectrum=spectrum,
                        components=", ".join(t(f"comp_{c}") for c in comps),
                        shortest=_m(lang, irr.shortest_wavelength, 3),
                        longest=_m(lang, irr.longest_wavelength, 1), seed=str(irr.seed),
                        start=_m(lang, start), end=_m(lang, start + float(irr.length)),
                        length=_m(lang, irr.length), fade_in=_m(lang, irr.fade_in))
    elif kind == "measured":
        cols = {k: v for k, v in irr.columns.model_dump().items() if v is not None}
        lateral = any(k.startswith("alignment") or k == "gauge" for k in cols)
        vertical = any(k.startswith("level") or k == "cross_level" for k in cols)
        row["plane"] = (t("plane_both") if lateral and vertical else
                        t("plane_lateral") if lateral else t("plane_vertical"))
        row["rail"] = t("rail_both")
        samples = irr.samples
        start = float(irr.start)
        extent = (float(samples.distance[-1] - samples.distance[0])
                  if samples is not None and samples.distance else math.nan)
        negated = (t("measured_negated", names=", ".join(irr.negate)) if irr.negate else "")
        row["what"] = t(
            "irr_measured", file=str(irr.file),
            sha256=samples.sha256 if samples is not None else "–",
            rows=lang.num(samples.rows if samples is not None else None, 0),
            start=_m(lang, start), end=_m(lang, start + extent),
            columns=", ".join(f"{k} = {v} [{getattr(irr.units, k, '') or ''}]"
                              for k, v in cols.items()),
            negated=negated, max_gap=_m(lang, irr.max_gap, 2), fade_in=_m(lang, irr.fade_in),
            band=_band_text(irr, lang))
    return row


# -- creep law -----------------------------------------------------------------------------



def contact_summary(summary: dict, case, radius: float | None = None,
                    static_load_kN: float | None = None) -> tuple[dict | None, str]:
    """summary.json's ``contact`` block, as the simulation wrote it.

    Returns ``(block, "summary")``, or ``(None, reason)`` when the folder does not record the
    block of the creep law it ran (an older railforce wrote it): the report then says so and
    recomputes nothing. ``radius`` and ``static_load_kN`` are not used (kept for callers).
    """
    law = case.contact.creep_law
    block = summary.get("contact")
    if isinstance(block, dict) and block.get("creep_law") == law and (
            law == "paper" or "kalker_c11" in block):
        return block, "summary"
    return None, "not recorded in summary.json"


def _short(lang: Lang, value: float, unit: str = "", decimals: int = 4) -> str:
    """A case-file input with no more decimals than it needs (up to ``decimals``)."""
    d = next((k for k in range(decimals + 1) if round(value, k) == round(value, decimals)),
             decimals)
    return lang.qty(value, unit, d) if unit else lang.num(value, d)


def _provenance(value: float, default: float, assumed: str, lang: Lang,
                given: bool | None = None) -> str:
    """The default's provenance for a default value, else "as given in the case".

    ``given``: whether the case file wrote the value (summary.json's
    ``contact.hertz_given_in_case``); unknown (older folders): judged by the value.
    """
    if given is None:
        given = not math.isclose(value, default, rel_tol=1e-9, abs_tol=0.0)
    return lang.t("prov_case" if given else assumed)


def contact_rows(contact, lang: Lang, block: dict | None = None) -> list[tuple[str, str]]:
    """The inputs of the creep law actually used, as (label key, text) rows.

    ``contact`` is a resolved case's ``contact`` section. The paper's law shows gamma; Kalker's
    law its reduction factor and the Hertz inputs with units and provenance. Then the
    saturation and the friction coefficients.
    """
    from railforce.case.models import HertzContact

    L = lang
    if contact.creep_law == "paper":
        rows = [("creep_law", L.t("creep_law_paper")),
                ("creep_gamma", L.num(contact.creep_gamma, 0))]
    else:
        h = contact.hertz
        default = {k: f.default for k, f in HertzContact.model_fields.items()}
        written = (block or {}).get("hertz_given_in_case")

        def with_provenance(text: str, key: str, assumed: str) -> str:
            given = None if written is None else key in written
            return f"{text} ({_provenance(getattr(h, key), default[key], assumed, L, given)})"

        if h.wheel_tread_radius is None:
            tread = L.t("tread_conical")
        else:
            hollow = L.t("tread_hollow", value=_short(L, h.wheel_tread_radius * 1e3, "mm", 2))
            tread = f"{hollow} ({L.t('prov_case')})"
        rows = [
            ("creep_law", L.t("creep_law_kalker")),
            ("kalker_reduction", L.t("kalker_reduction_text",
                                     value=_short(L, contact.kalker_reduction, "", 4))),
            ("hertz_young", with_provenance(_short(L, h.young_modulus / 1e9, "GPa", 3),
                                            "young_modulus", "prov_steel")),
            ("hertz_poisson", with_provenance(_short(L, h.poisson_ratio, "", 4),
                                              "poisson_ratio", "prov_steel")),
            ("hertz_rail_radius", with_provenance(_short(L, h.rail_crown_radius * 1e3, "mm", 2),
                                                  "rail_crown_radius", "prov_crown")),
            ("hertz_wheel_radius", tread),
        ]
    sat_key = f"sat_row_{contact.saturation}"
    rows += [("saturation", L.t(sat_key) if sat_key in _texts() else contact.saturation),
             ("mu_tread", L.num(contact.friction_tread, 2)),
             ("mu_flange", L.num(contact.friction_flange, 2))]
    return rows


def _get(block: dict, *path: str) -> float:
    """A number of the contact block, NaN where it is missing (never a crash)."""
    node: Any = block
    for key in path:
        node = node.get(key) if isinstance(node, dict) else None
    return float(node) if isinstance(node, int | float) else math.nan


def model_texts(case, summary: dict, lang: Lang) -> dict[str, str]:
    """The model section's scope, flange contact and what the model does not cover, for the
    case as it ran: on curved track the scope is the design geometry and curves are not
    among what is not covered; with profile contact the flange is the profiles' (its contact
    angle as the criteria took it, its creep forces limited by the flange friction), not the
    vehicle file's flange angle without friction (docs/model.md §4.2, §5)."""
    t = lang.t
    trk = case.track
    from railforce.contact.tables import reads_profiles

    profile = reads_profiles(case)
    climb = contact_model(case) == "climb"
    k = lang.qty(trk.rail_lateral_stiffness * 1e-6, "MN/m", 1)
    c = lang.qty(trk.rail_lateral_damping * 1e-3, "kN s/m", 1)
    if climb:
        from railforce.climb.vehicle import rail_head  # (the compiled module: climb only)

        angle = (summary.get("settings") or {}).get("flange_angle_deg")
        flange = t("m_flange_climb", k=k, c=c, m=lang.qty(rail_head(trk)[0], "kg", 0),
                   g1=lang.qty(angle, "deg", 1) if angle is not None else "–",
                   mu=lang.num(case.contact.friction_flange, 2))
    elif profile:
        angle = (summary.get("settings") or {}).get("flange_angle_deg")
        flange = t("m_flange_profile", k=k, c=c,
                   g1=lang.qty(angle, "deg", 1) if angle is not None else "–",
                   mu=lang.num(case.contact.friction_flange, 2))
    else:
        flange = t("m_flange", k=k, c=c,
                   g1=lang.qty(math.degrees(case.vehicle.wheel.flange_angle.value), "deg", 1))
    # the items of what is not covered, in m_not's order: curves; traction; bump stops;
    # spin; slip-dependent friction; flange friction; climb and lift
    items = t("m_not").split("; ")
    if len(items) == 7:
        block = summary.get("contact") or {}
        fastsim = (block.get("profiles") or {}).get("flange_creep") == "fastsim"
        keep = [item for i, item in enumerate(items)
                if not (i == 0 and trk.alignment is not None) and not (i == 5 and profile)
                and not (i in (3, 6) and climb)]  # the climb contact: tread spin, climb, lift
        if profile and fastsim and not climb:
            keep = [t("m_not_spin_tread") if item == items[3] else item for item in keep]
        not_covered = "; ".join(keep)
        not_covered = not_covered[:1].upper() + not_covered[1:]
    else:  # a translation that does not list the seven items: the text as written
        not_covered = t("m_not")
    return {"scope": t("m_scope_curved" if trk.alignment is not None else "m_scope"),
            "flange": flange, "not_covered": not_covered}


def creep_law_texts(contact, block: dict | None, origin: str, radius: float,
                    static_load_kN: float, lang: Lang) -> dict[str, Any]:
    """What the model section says about the creep law and its saturation.

    ``block``/``origin`` from :func:`contact_summary`. Returns ``forces`` (the creep force
    law in one sentence, with the spin), ``law`` (paragraphs: the reading of the units of (18)
    for the paper's law; Kalker's coefficients at the static load for the kalker law, with the
    K (18) would give; both as summary.json's contact block records them, or a sentence that
    the folder does not record them) and ``saturation`` (one paragraph),
    ``saturation_confirmed``.
    """
    L = lang
    t = lang.t
    law = contact.creep_law
    gamma = contact.creep_gamma
    spin = ("m_spin_flange" if block is not None and (block.get("profiles") or {}).get(
        "flange_creep") == "fastsim" else "m_spin")
    forces = t("m_forces_paper" if law == "paper" else "m_forces_kalker") + " " + t(spin)
    paragraphs = []
    if block is None:  # not recorded by the simulation: not recomputed here
        paragraphs.append(t("m_contact_unavailable", error=origin))
    elif law == "paper":
        k_kn = _get(block, "k_longitudinal_static_MN") * 1e3
        paragraphs.append(t("m_units18", gamma=L.num(gamma, 0),
                            rk=L.qty(_get(block, "static_wheel_load_kN"), "kN", 2),
                            r=L.qty(radius, "m", 3),
                            k=f"{L.qty(k_kn, 'kN', 0)} = {L.qty(k_kn * 1e-3, 'MN', 2)}"))
    else:
        q = _get(block, "static_wheel_load_kN")
        q = static_load_kN if math.isnan(q) else q
        k_mn = (float(creep_coefficient_paper(q * 1e3, radius, gamma)) / 1e6 if q >= 0
                else math.nan)  # what (18) would give at this load
        f11, f22 = _get(block, "k_longitudinal_static_MN"), _get(block, "k_lateral_static_MN")
        ratio = (lambda f: f / k_mn if k_mn else math.nan)  # noqa: E731
        paragraphs.append(t(
            "m_kalker", q=L.qty(q, "kN", 2),
            a=L.qty(_get(block, "ellipse_static", "a_mm"), "mm", 2),
            b=L.qty(_get(block, "ellipse_static", "b_mm"), "mm", 2),
            ab=L.num(_get(block, "ellipse_static", "a_over_b"), 3),
            p0=L.qty(_get(block, "ellipse_static", "max_pressure_MPa"), "MPa", 0),
            e=_short(L, _get(block, "young_modulus_GPa"), "GPa", 3),
            nu=_short(L, _get(block, "poisson_ratio"), "", 4),
            g=L.qty(_get(block, "shear_modulus_GPa"), "GPa", 2),
            c11=L.num(_get(block, "kalker_c11"), 3), c22=L.num(_get(block, "kalker_c22"), 3),
            red=_short(L, _get(block, "kalker_reduction"), "", 4),
            f11=L.qty(f11, "MN", 2), f22=L.qty(f22, "MN", 2),
            gamma=L.num(gamma, 0), r=L.qty(radius, "m", 3), k=L.qty(k_mn, "MN", 2),
            r11=L.num(ratio(f11), 2), r22=L.num(ratio(f22), 2)))
    sat = contact.saturation
    sat_key = f"m_sat_{sat}"
    saturation = (t(sat_key, mu=L.num(contact.friction_tread, 2)) if sat_key in _texts()
                  else sat)
    return {"forces": forces, "law": paragraphs, "saturation": saturation,
            "saturation_confirmed": sat != "shen-hedrick-elkins"}


# -- the run verdict -----------------------------------------------------------------------

VERDICT_STATES = STATES
criterion_state = state_of


def parameter_counts(vehicle_dump: dict) -> tuple[int, int]:
    """(assumed, total): how many Params of a resolved vehicle have status ``assumed``."""
    counts = status_counts(vehicle_dump)
    return counts.get("assumed", 0), sum(counts.values())


def run_verdict(summary: dict, *, contact=None, counts: tuple[int, int] | None = None,
                lag=None, to_x: float | None = None) -> dict:
    """The run verdict of a summary: ``summary["verdict"]`` (docs/outputs.md), or the same
    block derived from an older summary that lacks it.

    Derived: violated if a criterion is violated; else undetermined if a criterion is
    undetermined, a validity event was recorded (the small-displacement model left its range:
    what follows describes nothing) or no criterion was evaluated; else satisfied.
    ``contact`` (the case's contact section), ``counts`` (:func:`parameter_counts`), ``lag``
    (each wheelset's distance behind the leading one [m]) and ``to_x`` (the leading
    wheelset's last evaluated position [m]) fill in what an older summary does not record.
    Missing keys of a stored block are filled in the same way; a stored value is never
    replaced.
    """
    criteria = summary.get("criteria") or []
    events = summary.get("events")
    violated = [c["name"] for c in criteria if criterion_state(c) == "violated"]
    undetermined = [c["name"] for c in criteria if criterion_state(c) == "undetermined"]
    first = events[0] if events else None
    if violated:
        status = "violated"
    elif undetermined or first is not None or not criteria:
        status = "undetermined"
    else:
        status = "satisfied"
    ev = summary.get("evaluation") or {}
    from_x = ev.get("from_x_m")
    stretch = None
    if criteria and from_x is not None:
        stretch = {"from_x_m": float(from_x), "to_x_m": to_x}
        if lag is not None and to_x is not None:
            names = [w.get("name", f"ws{i + 1}") for i, w in
                     enumerate(summary.get("wheelsets") or [])]
            stretch["per_wheelset"] = [
                {"wheelset": n, "from_x_m": float(from_x) - float(d),
                 "to_x_m": float(to_x) - float(d)} for n, d in zip(names, lag, strict=False)]
    checked = summary.get("verdict_creep_check")
    derived = {
        "status": status, "reasons": [], "violated": violated, "undetermined": undetermined,
        "model_valid": None if events is None else not events, "first_event": first,
        "creep_above_friction": None if checked is None else bool(checked),
        "evaluated_stretch": stretch,
        "assumptions": {
            "creep_law": getattr(contact, "creep_law", None),
            "saturation": getattr(contact, "saturation", None),
            "parameters_assumed": counts[0] if counts else None,
            "parameters_total": counts[1] if counts else None},
        "derived": True,
    }
    block = summary.get("verdict")
    if not (isinstance(block, dict) and block.get("status") in VERDICT_STATES):
        return derived
    out = {**derived, **{k: v for k, v in block.items() if v is not None or k == "first_event"},
           "derived": False}
    out["assumptions"] = {**derived["assumptions"],
                          **{k: v for k, v in (block.get("assumptions") or {}).items()
                             if v is not None}}
    stored = block.get("evaluated_stretch")
    if isinstance(stored, dict):
        out["evaluated_stretch"] = {**(derived["evaluated_stretch"] or {}), **stored}
    return out


def event_text(e: dict, lang: Lang) -> str:
    """A validity event in words: what, where on the track and in time, which wheel."""
    key = f"event_{e.get('kind')}"
    if e.get("kind") == "derailed":  # how: by flange climb or by wheel drop (its mode)
        mode = f"{key}_{str(e.get('mode', '')).replace(' ', '_')}"
        key = mode if mode in _texts() else key
    what = lang.t(key) if key in _texts() else str(e.get("kind"))
    ws = e.get("wheelset", "?")
    where = (lang.t("where_wheel", ws=ws, side=lang.t(e["wheel"]))
             if e.get("wheel") in ("left", "right") else lang.t("where_axle", ws=ws))
    return lang.t("event_at", what=what, x=lang.qty(e.get("x_m"), "m", 2),
                  t=lang.qty(e.get("t_s"), "s", 3), where=where)


def law_text(creep_law: str | None, saturation: str | None, lang: Lang) -> str:
    """``the paper's linear creep law (6), (7); saturation: none (...)``."""
    law_key, sat_key = f"law_short_{creep_law}", f"sat_name_{saturation}"
    return lang.t("v_law_text",
                  law=lang.t(law_key) if law_key in _texts() else str(creep_law or "–"),
                  saturation=lang.t(sat_key) if sat_key in _texts() else str(saturation or "–"))


def params_text(assumed: int | None, total: int | None, lang: Lang) -> str:
    if assumed is None or not total:
        return lang.t("v_params_unknown")
    return lang.t("v_params_text", a=lang.num(assumed, 0), n=lang.num(total, 0))


def _names_of(names: list[str], lang: Lang, most: int = 4) -> str:
    shown = [_label_where(n, lang) for n in names[:most]]
    if len(names) > most:
        shown.append(lang.t("b_and_more", n=len(names) - most))
    return "; ".join(shown)


def verdict_texts(block: dict, lang: Lang, *, n_criteria: int) -> dict:
    """What page 1 says about the run verdict (:func:`run_verdict`): the headline in its
    state, the reasons (built from the block's data in the report's language, then the
    simulation's own sentences as written) and what the answer rests on."""
    t, L = lang.t, lang
    status = block["status"]
    reasons = []
    if block.get("violated"):
        reasons.append(t("v_reason_violated", k=L.num(len(block["violated"]), 0),
                         names=_names_of(block["violated"], L)))
    if block.get("undetermined"):
        reasons.append(t("v_reason_undetermined", k=L.num(len(block["undetermined"]), 0),
                         names=_names_of(block["undetermined"], L)))
    first = block.get("first_event")
    if first:
        reasons.append(t("v_reason_derailed" if first.get("kind") == "derailed"
                         else "v_reason_event", event=event_text(first, L)))
    if not n_criteria:
        reasons.append(t("v_reason_no_criteria"))
    recorded = [str(r) for r in block.get("reasons") or []]
    facts = []
    if first:
        validity = t("v_first_event_derailed" if first.get("kind") == "derailed"
                     else "v_first_event", event=event_text(first, L))
    elif block.get("model_valid") is None:
        validity = t("v_validity_unknown")
    else:
        validity = t("v_validity_ok")
    facts.append(("v_validity", validity))
    stretch = block.get("evaluated_stretch")
    if stretch and stretch.get("from_x_m") is not None:
        text = t("v_stretch_text", a=L.qty(stretch["from_x_m"], "m", 1),
                 b=L.qty(stretch.get("to_x_m"), "m", 1))
        per = stretch.get("per_wheelset") or []
        if per and any(abs((p.get("from_x_m") or 0) - stretch["from_x_m"]) > 1e-6 or
                       abs((p.get("to_x_m") or 0) - (stretch.get("to_x_m") or 0)) > 1e-6
                       for p in per):
            items = ", ".join(f"{p.get('wheelset', '?')} s = {L.num(p.get('from_x_m'), 1)} … "
                              f"{L.qty(p.get('to_x_m'), 'm', 1)}" for p in per)
            text += "; " + t("v_stretch_track", items=items)
        facts.append(("v_stretch", text))
    else:
        facts.append(("v_stretch", t("v_stretch_none")))
    creep = block.get("creep_above_friction")
    flagged = block.get("creep_flagged")
    facts.append(("v_creep", t("v_creep_unknown") if creep is None else
                  t("v_creep_yes", k=L.num(flagged, 0)) if creep and flagged else
                  t("v_creep_flag") if creep else t("v_creep_no")))
    a = block.get("assumptions") or {}
    facts.append(("v_law", law_text(a.get("creep_law"), a.get("saturation"), L)))
    # what the vehicle's numbers rest on before the contact's and friction's details: page 1
    # promises it, and a violated run's reasons can push the block's last lines to page 2
    facts.append(("v_params", params_text(a.get("parameters_assumed"),
                                          a.get("parameters_total"), L)))
    prof = a.get("profiles")
    if prof:  # since 0.6.0: the contact model the verdict rests on
        incl = prof.get("inclination") or 0.0
        others = ", ".join(f"{k}: {v}" for k, v in {**(prof.get("wheels") or {}),
                                                     **(prof.get("rails") or {})}.items())
        facts.append(("v_contact", t(
            "v_contact_profiles", wheel=prof["wheel"], rail=prof["rail"],
            incl=f"1:{L.num(1 / incl, 0)}" if incl > 0 else "0",
            others=f" ({others})" if others else "")
            + (" " + t("v_contact_default") if prof.get("default_for_gauge") else "")
            # a summary from before 0.7.0 has no flange_creep: its flange had no spin
            + "; " + t("v_flange_fastsim" if prof.get("flange_creep") == "fastsim"
                       else "v_flange_polach")))
    elif a.get("contact_model") == "conicity":
        facts.append(("v_contact", t("v_contact_conicity")))
    if a.get("friction_flange") is not None:  # older summaries do not record these
        # with profile contact the flange's friction also limits its own creep forces
        key = ("v_friction_text_profile" if a.get("contact_model") == "profile"
               else "v_friction_text")
        facts.append(("v_friction", t(key, tread=L.num(a["friction_tread"], 2),
                                      flange=L.num(a["friction_flange"], 2))))
    if isinstance(a.get("eq20"), dict):
        e = a["eq20"]
        xi_why = "v_eq20_case" if e.get("xi_basis") == "case" else "v_eq20_xi_default"
        b3_why = ("v_eq20_case" if e.get("frame_force_arm_basis") == "case"
                  else "v_eq20_b3_default")
        facts.append(("v_eq20", t("v_eq20_text", xi=_short(L, e["xi"]),
                                  b3=_short(L, e["frame_force_arm_m"] * 1e3, "mm", 1),
                                  xi_why=t(xi_why), b3_why=t(b3_why))))
    return {"status": status, "headline": t(f"v_{status}"), "reasons": reasons,
            "recorded": (t("v_recorded", text="; ".join(r.rstrip(".;") for r in recorded))
                         if recorded else None),
            "facts": [{"label": t(k), "value": v} for k, v in facts]}


# -- the context ---------------------------------------------------------------------------

def _versions() -> list[tuple[str, str]]:
    import platform
    from importlib import metadata

    import railforce

    out = [("railforce", railforce.__version__), ("Python", platform.python_version())]
    for dist in ("numpy", "scipy", "matplotlib", "weasyprint", "jinja2", "pydantic"):
        try:
            out.append((dist, metadata.version(dist)))
        except metadata.PackageNotFoundError:  # pragma: no cover
            out.append((dist, "not installed"))
    out.append(("platform", platform.platform()))
    return out


def _warnings(summary: dict, lang: Lang, contact) -> list[str]:
    """The simulation's warnings rebuilt from its data, in the report's language.

    ``contact``: the case's ``contact`` section (the creep law and saturation used, mu).
    """
    mu = contact.friction_tread
    out = []
    flagged = summary.get("verdict_creep_check") or []
    if flagged:
        names = ", ".join(_label_where(f["criterion"], lang) for f in flagged)
        out.append(lang.t("warn_verdict_creep", names=names, ratio=lang.num(
            max(f["creep_to_friction_max"] for f in flagged), 2)))
    if contact.saturation == "shen-hedrick-elkins":
        out.append(lang.t("warn_she"))
    check = summary.get("accuracy_check")
    if check and not check.get("passed", True):
        out.append(lang.t("warn_accuracy",
                          dev=lang.pct(check["max_relative_change_of_peak_forces"], 2),
                          tol=lang.pct(check["tolerance"], 1)))
    limit = 1.0  # on the climb contact, each region against FASTSIM's own bound of mu N
    if getattr(contact, "model", None) == "climb":
        from railforce.evaluation import climb_creep_limit

        limit = climb_creep_limit(contact)
    for ws in summary["wheelsets"]:
        for side, w in ws["wheels"].items():
            where = lang.t("where_wheel", ws=ws["name"], side=lang.t(side))
            if w.get("creep_to_friction_max", 0.0) > limit + CREEP_FRICTION_TOLERANCE:
                ratio = lang.num(w["creep_to_friction_max"], 2)
                sat_key = f"sat_short_{contact.saturation}"
                if contact.saturation == "none" or sat_key not in _texts():
                    law_key = f"law_short_{contact.creep_law}"
                    law = lang.t(law_key) if law_key in _texts() else contact.creep_law
                    out.append(lang.t("warn_creep", where=where, law=law, ratio=ratio,
                                      mu=lang.num(mu, 2)))
                else:
                    out.append(lang.t("warn_creep_saturated", where=where, ratio=ratio,
                                      mu=lang.num(mu, 2), sat=lang.t(sat_key)))
            if w.get("wheel_load_min_kN") is not None and w["wheel_load_min_kN"] <= 0:
                out.append(lang.t("warn_lift", where=where))
    return out


def _events(summary: dict, lang: Lang) -> dict:
    if "events" not in summary:
        return {"state": "unknown", "text": lang.t("validity_unknown"), "events": []}
    events = summary["events"]
    if not events:
        return {"state": "ok", "text": lang.t("validity_ok"), "events": []}
    if any(e.get("kind") == "derailed" for e in events):  # the climb contact followed it
        text = lang.t("validity_derailed")
    else:
        text = lang.t("validity_events_cut" if isinstance(summary.get("verdict"), dict)
                      else "validity_events")
    return {"state": "invalid", "text": text, "events": [event_text(e, lang) for e in events]}


def as_run(case, dump: dict):
    """The resolved case as it was run: a case.resolved.json written before the saturation
    of the creep force existed has no ``contact.saturation`` and ran without one, whatever
    the default of the railforce reading it (Polach since issue 11)."""
    contact = dump.get("contact") if isinstance(dump, dict) else None
    if isinstance(contact, dict) and "saturation" not in contact \
            and case.contact.saturation != "none":
        case = case.model_copy(update={"contact": case.contact.model_copy(
            update={"saturation": "none"})})
    return case


# -- curved track (issue 14): the design geometry as specified, the curves block as written --

def alignment_rows(alignment, lang: Lang) -> list[dict[str, str]]:
    """One row per section of ``track.alignment`` (the resolved case, SI): its kind, where it
    lies, its length, and a curve's radius, hand, cant and widening, as specified."""
    sections = list(alignment.sections)

    def cells(sec) -> dict[str, str]:  # a curve's values; a tangent (or no section): none
        if sec is None or sec.type != "curve":
            return {"radius": "∞", "hand": "–", "cant": lang.num(0.0, 0),
                    "widening": lang.num(0.0, 0)}
        return {"radius": lang.num(float(sec.radius), 0), "hand": lang.t(f"hand_{sec.hand}"),
                "cant": lang.num(float(sec.cant) * 1e3, 0),
                "widening": lang.num(float(sec.widening) * 1e3, 0)}

    units = {"radius": "m", "cant": "mm", "widening": "mm"}
    rows = []
    for k, (sec, (_, a, s)) in enumerate(zip(sections, alignment_stretches(alignment),
                                             strict=True)):
        if sec.type == "transition":  # from the section before to the one after
            kind = lang.t("al_transition", shape=lang.t(f"al_{sec.shape or 'clothoid'}"))
            before = cells(sections[k - 1] if k > 0 else None)
            after = cells(sections[k + 1] if k + 1 < len(sections) else None)
            values = {key: f"{before[key]} → {after[key]}" for key in before}
        else:
            kind = lang.t(f"al_{sec.type}")
            values = cells(sec) if sec.type == "curve" else dict.fromkeys(
                ("radius", "hand", "cant", "widening"), "–")
        for key, unit in units.items():
            if values[key] != "–":
                values[key] += NBSP + lang.unit(unit)
        rows.append({"n": str(k + 1), "type": kind,
                     "where": f"{lang.num(a, 1)} – {lang.qty(s, 'm', 1)}",
                     "length": lang.qty(float(sec.length), "m", 1), **values})
    return rows


def _pair_cells(pair, decimals: int, lang: Lang, scale: float = 1.0) -> list[str]:
    """The quasi-static and extreme value of a curves-block pair as text (– where null)."""
    if not isinstance(pair, dict):
        return ["–", "–"]
    return [lang.num(None if pair.get(k) is None else float(pair[k]) * scale, decimals)
            for k in ("quasi_static", "extreme")]


#: the rows of a curve's table: (key of summary.json, text key, unit or None, decimals)
CURVE_ROWS = (("guiding_force_kN", "cq_guiding", "kN", 2),
              ("outer_y_q", "cq_yq", None, 3),
              ("outer_wheel_load_kN", "cq_q_outer", "kN", 2),
              ("inner_wheel_load_kN", "cq_q_inner", "kN", 2),
              ("inner_unloading", "cq_unloading", None, 3),
              ("lateral_shift_outward_mm", "cq_shift", "mm", 2),
              ("angle_of_attack_mrad", "cq_aoa", "mrad", 2))


def curve_sections(result, lang: Lang) -> list[dict]:
    """Every circular curve of summary.json's ``curves`` block as text: its own numbers (a
    key-value table) and per wheelset the quasi-static (50 %) and extreme values. Read as
    written (railforce.curving computes them once, in the simulation); the only thing taken
    from histories.csv is the stretch of the curve the leading wheelset ran through in the
    samples the criteria were evaluated on. The 0.7 m/s^2 line is shown where the block has
    it (1520 mm track). Empty on straight track."""
    out = []
    pos = result.positions[:, 0]
    for n, c in enumerate(result.curves, start=1):
        a, b = float(c["from_m"]), float(c["to_m"])
        inside = result.criteria_mask & (pos >= a) & (pos < b)  # as the block counts
        run = (f"{lang.num(float(pos[inside].min()), 2)} – "
               f"{lang.qty(float(pos[inside].max()), 'm', 2)}" if inside.any()
               else lang.t("curve_not_reached"))
        hand = str(c["hand"])
        outer = "right" if hand == "left" else "left"
        limit = c.get("unbalanced_acceleration_limit_1520") or {}
        facts = [
            ("curve_stretch", f"{lang.num(a, 2)} – {lang.qty(b, 'm', 2)}"),
            ("curve_run", run),
            ("curve_radius", lang.qty(c["radius_m"], "m", 1)),
            ("curve_hand", lang.t("curve_hand_value", hand=lang.t(f"hand_{hand}"),
                                  outer=lang.t(outer))),
            ("curve_cant", lang.qty(c["cant_mm"], "mm", 1)),
            ("curve_au", lang.qty(c["unbalanced_acceleration_m_s2"], "m/s2", 3)),
            ("curve_deficiency", lang.qty(c["cant_deficiency_mm"], "mm", 1)),
        ]
        if limit.get("limit_m_s2") is not None:
            status = str(limit.get("status", ""))
            facts.append((lang.t("curve_limit", limit=lang.qty(limit["limit_m_s2"], "m/s2", 1)),
                          lang.t("curve_limit_exceeded" if limit.get("exceeded")
                                 else "curve_limit_kept",
                                 status=lang.t(f"status_{status}") if f"status_{status}"
                                 in _texts() else status, source=limit.get("source", ""))))
        wheelsets = [{"name": w["name"], "samples": lang.num(w.get("samples") or 0, 0),
                      "empty": not w.get("samples")} for w in c["wheelsets"]]
        rows = []
        for key, text, unit, decimals in CURVE_ROWS:
            cells = []
            for w in c["wheelsets"]:
                cells += _pair_cells(w.get(key), decimals, lang) if w.get("samples") \
                    else ["", ""]
            rows.append({"label": lang.t(text, u=lang.unit(unit)) if unit else lang.t(text),
                         "cells": cells})
        out.append({
            "title": lang.t("curve_title", n=n, hand=lang.t(f"hand_{hand}"),
                            radius=lang.qty(c["radius_m"], "m", 0)),
            "facts": _rows(lang, facts), "caption": lang.t("cap_curve", n=n),
            "wheelsets": wheelsets, "rows": rows,
            "exceeded": bool(limit.get("exceeded")),
        })
    return out


#: Largest lateral displacement of the report's contact-geometry figures [m]: a table that
#: reaches the end of a profile (a worn flange climbing, a short rail) is drawn to 0.5 mm
#: below where it did (at least 1 mm less), down to PROFILE_Y_MIN.
PROFILE_Y_MAX = 0.020
PROFILE_Y_MIN = 0.005
PROFILE_Y_STEP = 1e-4


def _profile_table(setup):
    """The rigid contact table of ``setup`` over the widest y range that stays on the
    profiles (from PROFILE_Y_MAX down by 1 mm); None when not even PROFILE_Y_MIN does."""
    from railforce.contact.profile_geometry import contact_table
    from railforce.errors import CaseError

    y_max = PROFILE_Y_MAX
    while y_max >= PROFILE_Y_MIN - 1e-12:
        n = int(round(y_max / PROFILE_Y_STEP))
        try:
            return contact_table(setup, np.arange(-n, n + 1) * PROFILE_Y_STEP)
        except CaseError as error:
            # the table names where it left the profiles: go below that at once
            at = re.search(r"at y = (-?[0-9.]+) mm", str(error))
            below = abs(float(at.group(1))) * 1e-3 - 0.5e-3 if at else y_max
            y_max = math.floor(min(y_max - 1e-3, below) * 2e3) / 2e3
    return None


def _flange_touch(table, k: int) -> float | None:
    """The smallest |y| at which wheel ``k`` (0 left, 1 right) has its contact on the flange
    (contact angle 45 deg or more, the flank's slope of tables.FLANGE_SLOPE) [m]."""
    sense = 1.0 if k == 0 else -1.0
    on = (sense * table.y > 0.0) & (np.degrees(table.contact_angle[:, k, 0]) >= 45.0)
    return float(np.min(np.abs(table.y[on]))) if on.any() else None


def profile_contact_section(case, lang: Lang) -> dict | None:
    """The wheel and rail profiles of a case with ``contact.model: profile`` (None for the
    conicity model): which profile each wheel and rail has, each profile's status, source,
    file and sha256 as the resolved case holds them (``contact.profiles.loaded``), and the
    contact geometry of each distinct wheelset (its two wheels on the two rails), computed
    from those profiles only (railforce.contact.profile_geometry; no simulation is re-run)."""
    from railforce.contact.profile_geometry import figure_sides
    from railforce.contact.profiles import resolve_profiles
    from railforce.contact.tables import reads_profiles

    if not reads_profiles(case):
        return None
    ps = resolve_profiles(case)
    if ps is None:
        return None
    t, L = lang.t, lang
    loaded = case.contact.profiles.loaded or {}
    profiles: dict[str, dict] = {}  # sha256 -> row, in the order first named
    for key, value in loaded.items():
        data = value.model_dump() if hasattr(value, "model_dump") else dict(value)
        row = profiles.setdefault(data["sha256"], {
            "name": data["name"], "kind": t(f"pr_kind_{data['kind']}"),
            "status": t(f"pr_status_{data['status']}") if f"pr_status_{data['status']}"
            in _texts() else data["status"],
            "raw_status": data["status"], "source": data["source"],
            "file": data.get("file") or t("pr_shipped"), "sha256": data["sha256"],
            "keys": []})
        row["keys"].append(key)
    label = {p["sha256"]: p["name"] for p in profiles.values()}
    wheelsets = case.vehicle.wheelsets  # every wheelset has its wheels in ps.wheels
    rows = []
    for ws in wheelsets:
        cells = []
        for side in ("left", "right"):
            w = ps.wheels[(ws, side)]
            cells.append(f"{label.get(w.sha256, w.name)}, r0 = "
                         f"{L.qty(ps.radii[(ws, side)] * 1e3, 'mm', 1)}")
        rows.append({"what": ws, "left": cells[0], "right": cells[1]})
    rows.append({"what": t("pr_rails"), "left": label.get(ps.rails["left"].sha256,
                                                           ps.rails["left"].name),
                 "right": label.get(ps.rails["right"].sha256, ps.rails["right"].name)})
    synthetic = [p["name"] for p in profiles.values() if p["raw_status"] == "synthetic"]
    measured = [p["name"] for p in profiles.values() if p["raw_status"] == "measured"]
    notes = [t("pr_setup", gauge=L.qty(ps.gauge * 1e3, "mm", 1),
               depth=L.qty(ps.gauge_depth * 1e3, "mm", 1),
               b2b=L.qty(ps.back_to_back * 1e3, "mm", 1),
               incl=(f"1:{L.num(1 / ps.inclination, 0)}" if ps.inclination > 0 else "0"))]
    if case.contact.profiles.default:
        notes.append(t("pr_default", gauge=L.qty(case.track.gauge * 1e3, "mm", 0)))
    if measured:
        notes.append(t("pr_measured", names=", ".join(measured)))
    if synthetic:
        notes.append(t("pr_synthetic", names=", ".join(synthetic)))
    notes += list(ps.notes)
    # one contact geometry per distinct wheelset (its wheels, radii and the rails)
    groups: dict[tuple, list[str]] = {}
    for ws in wheelsets:
        key = tuple((ps.wheels[(ws, s)].sha256, ps.radii[(ws, s)]) for s in ("left", "right"))
        groups.setdefault(key, []).append(ws)
    geometry = []
    for n, names in enumerate(groups.values()):
        ws = names[0]
        setup = ps.setup(ws)
        pair = t("pr_pair", wl=ps.wheels[(ws, "left")].name, wr=ps.wheels[(ws, "right")].name,
                 rl=ps.rails["left"].name, rr=ps.rails["right"].name)
        table = _profile_table(setup)
        if table is None:
            geometry.append({"wheelsets": ", ".join(names), "pair": pair,
                             "text": t("pr_no_table"), "figures": []})
            continue
        y_max = float(np.max(np.abs(table.y)))
        touch = [_flange_touch(table, k) for k in (0, 1)]

        def mm(v, y_max=y_max):
            return t("pr_no_touch", y=L.qty(y_max * 1e3, "mm", 1)) if v is None \
                else L.qty(v * 1e3, "mm", 1)

        i3 = int(np.argmin(np.abs(table.y - 0.003)))
        text = t("pr_table", y=L.qty(y_max * 1e3, "mm", 1), left=mm(touch[0]),
                 right=mm(touch[1]), dr=L.qty(table.delta_r[i3] * 1e3, "mm", 3),
                 angle=L.qty(math.degrees(table.contact_angle[len(table.y) // 2, 0, 0]),
                             "deg", 2))
        uri_points, uri_geometry = figures.profile_contact(table, figure_sides(table, setup), L)
        geometry.append({
            "wheelsets": ", ".join(names), "pair": pair, "text": text, "figures": [
                {"id": f"fig-profile-points-{n + 1}", "uri": uri_points,
                 "caption": t("fig_profile_points", ws=", ".join(names), pair=pair)},
                {"id": f"fig-profile-geometry-{n + 1}", "uri": uri_geometry,
                 "caption": t("fig_profile_geometry", ws=", ".join(names), pair=pair)}]})
    return {"profiles": list(profiles.values()), "rows": rows, "notes": notes,
            "geometry": geometry}


def key_instant_section(case, summary: dict, result, lang: Lang) -> dict | None:
    """The wheels on the rails at the key instant of a case on profile contact (None on the
    conicity model, or when the histories lack what it needs): the wheelset and time of the
    largest raw Y/Q of the wheel that governs (Y/Q)2m, both wheels drawn on their rails as the
    stored histories put them (outward displacement, the flange's penetration pressing the
    rail aside past its touch), with the forces at that instant. Read from the result files;
    the geometry is the case's profiles (railforce.contact.profile_geometry)."""
    if contact_model(case) != "profile":
        return None
    h = result.histories
    if not all(k in h for k in ("y_q", "outward", "directing_force", "wheel_load",
                                "lateral_force")) or not result.t.size:
        return None
    from railforce.contact.profile_geometry import (
        CROSS_SECTION_TEXT,
        cross_section_figure,
        wheel_on_rail,
    )
    from railforce.contact.profiles import resolve_profiles
    from railforce.contact.tables import tables_for_cases, tread_roll

    names = list(result.wheelsets)
    gov = next((c["name"] for c in summary.get("criteria", [])
                if c["name"].startswith("derailment_yq_2m.")), None)
    if gov is not None and gov.split(".")[1] in names:
        i, j = names.index(gov.split(".")[1]), ("left", "right").index(gov.split(".")[2])
    else:  # the largest raw Y/Q of any wheel
        i, j = np.unravel_index(int(np.nanargmax(np.abs(h["y_q"]).max(axis=0))), (len(names), 2))
    ev = summary.get("evaluation") or {}
    window = (result.t >= (ev.get("from_t_s") or 0.0) - 1e-12) & (
        result.t <= (ev.get("to_t_s") if ev.get("to_t_s") is not None else np.inf) + 1e-12)
    if not window.any():
        return None
    k = int(np.flatnonzero(window)[np.nanargmax(np.abs(h["y_q"][window, i, j]))])
    ws = names[i]
    setup = resolve_profiles(case).setup(ws)
    tables = tables_for_cases([case], flange=False)
    touch = tables.touch[tables.index[0, case.vehicle.wheelsets.index(ws)], 0]  # two w_fc
    w = h["outward"][k, i]
    held = np.minimum(w, touch)  # past its touch the wheel stays against the pressed rail
    pen = np.maximum(w - touch, 0.0)
    sides = [wheel_on_rail(setup, side) for side in ("left", "right")]
    y_min, y_max = -touch[1], touch[0]
    roll = tread_roll(*sides, np.clip(np.array([held[0], -held[1]]), y_min, y_max))
    t = lang.t
    notes = []
    for side in (0, 1):
        notes.append("\n".join([
            t("ki_w", w=lang.qty(w[side] * 1e3, "mm", 2)),
            t("ki_pen", pen=lang.qty(pen[side] * 1e3, "mm", 2)) if pen[side] > 0 else
            t("ki_gap", gap=lang.qty((touch[side] - w[side]) * 1e3, "mm", 2)),
            t("ki_forces", y=lang.qty(h["lateral_force"][k, i, side] * 1e-3, "kN", 1),
              q=lang.qty(h["wheel_load"][k, i, side] * 1e-3, "kN", 1),
              d=lang.qty(h["directing_force"][k, i, side] * 1e-3, "kN", 1),
              yq=lang.num(h["y_q"][k, i, side], 3))]))
    text = {key: t(f"ki_fig_{key}") for key in CROSS_SECTION_TEXT}
    with figures.matplotlib.rc_context(figures.RC):
        fig = cross_section_figure(setup, held, roll, penetration=pen, notes=notes, text=text,
                                   figsize=(figures.WIDTH_IN, 3.3), dpi=100,
                                   margins=dict(left=0.08, right=0.98, top=0.90, bottom=0.16,
                                                wspace=0.25))
        uri = figures.to_data_uri(fig, lang)
    return {"text": t("ki_text", ws=ws, side=t(("left", "right")[j]),
                      x=lang.qty(float(result.x[k]), "m", 2), time=lang.qty(float(result.t[k]),
                                                                          "s", 3)),
            "figure": {"id": "fig-key-instant", "uri": uri,
                       "caption": t("ki_caption", ws=ws,
                                    x=lang.qty(float(result.x[k]), "m", 2))}}


def climb_section(case, summary: dict, result, lang: Lang,
                  folder: Path | None = None) -> dict | None:
    """The cross-sections of a case on ``contact.model: climb`` (None on the other models, or
    when the histories lack what they need): the wheelset of the wheel that climbed highest
    (the derailed one, else the largest lift; railforce.climb.section.climbing_wheel), both
    its wheels drawn on their rails at the key instants of that wheel's climb (its flange
    first at 45 deg or more, its largest contact angle and lift, the derailment or the
    end), placed by the stored coordinates relative to the rails, with the stored lift,
    contact angle, Y, Q and Y/Q written on each (railforce.climb.section.WheelOnRail, the
    drawing of the animation beside the result files; named when ``folder`` holds it)."""
    if contact_model(case) != "climb":
        return None
    h = result.histories
    names = list(result.wheelsets)
    need = [f"{ws}.{c}" for ws in names for c in ("y", "z", "phi")]
    if not all(k in h for k in ("lift", "contact_angle", "lateral_force", "wheel_load",
                                "y_q")) or not all(k in result.coordinates for k in need) \
            or not result.t.size:
        return None
    from railforce.climb.section import (
        SIDES,
        WheelOnRail,
        animation_name,
        climbing_wheel,
        contact_points,
        key_instants,
        run_states,
        view_limits,
    )

    t, L = lang.t, lang
    events = summary.get("events") or []
    i, j = climbing_wheel(h["lift"], events, names)
    derailed_event = next((e for e in events if e.get("kind") == "derailed"
                           and e.get("wheelset") == names[i] and e.get("wheel") == SIDES[j]),
                          None)
    derailed = derailed_event is not None
    states = run_states(case, result.coordinate_names, result.coordinates, h)
    ws, side_name = names[i], t(SIDES[j])
    x_ws = result.positions[:, i]
    instants = key_instants(h["contact_angle"][:, i, j], h["lift"][:, i, j], derailed)
    has_shift = "rail_shift" in h
    shifted = has_shift and bool(np.any(states.shift[:, i, :] != 0.0))
    text = {key: t(f"cs_fig_{key}") for key in ("rail", "wheel", "points", "rail_static",
                                                 "height", "x")}
    rows = [k for _, k in instants]
    limits = [view_limits(states.sides[i][s], states.y[rows, i, s], states.shift[rows, i, s],
                          h["lift"][rows, i, s]) for s in (0, 1)]
    xlim = (min(a[0][0] for a in limits), max(a[0][1] for a in limits))
    ylim = (min(a[1][0] for a in limits), max(a[1][1] for a in limits))
    out = []
    for n, (what, k) in enumerate(instants):
        with figures.matplotlib.rc_context(figures.RC):
            fig = figures.Figure(figsize=(figures.WIDTH_IN, 3.9), dpi=100)
            fig.subplots_adjust(left=0.08, right=0.98, top=0.93, bottom=0.36, wspace=0.25)
            axes = fig.subplots(1, 2)
            for s, ax in enumerate(axes):
                view = WheelOnRail(
                    ax, states.sides[i][s], text=text,
                    title=t("cs_fig_title", side=t(SIDES[s])), shifted=shifted,
                    xlim=xlim, ylim=ylim, note_size=6.5, legend_size=6, title_size=8,
                    marker_size=4, legend_loc="upper center",
                    legend_kw=dict(bbox_to_anchor=(0.5, -0.2), ncol=1, frameon=False))
                lines = [t("cs_note_lift", lift=L.qty(h["lift"][k, i, s] * 1e3, "mm", 2),
                           angle=L.qty(math.degrees(h["contact_angle"][k, i, s]), "deg", 1)),
                         # the symbols are the same in both languages
                         f"Y {L.qty(h['lateral_force'][k, i, s] * 1e-3, 'kN', 1)}, "
                         f"Q {L.qty(h['wheel_load'][k, i, s] * 1e-3, 'kN', 1)}, "
                         f"Y/Q {L.num(h['y_q'][k, i, s], 3)}"]
                if has_shift:
                    lines.append(t("cs_note_shift",
                                   shift=L.qty(states.shift[k, i, s] * 1e3, "mm", 2)))
                view.draw(float(states.y[k, i, s]), float(states.z[k, i, s]),
                          float(states.phi[k, i, s]), contact_points(states, k, i, s),
                          "\n".join(lines), shift=float(states.shift[k, i, s]))
            uri = figures.to_data_uri(fig, lang)
        out.append({"id": f"fig-climb-section-{n + 1}", "uri": uri,
                    "caption": t("cs_caption", ws=ws,
                                 what=L.join([t(f"cs_at_{w}") for w in what]),
                                 time=L.qty(float(result.t[k]), "s", 3),
                                 x=L.qty(float(x_ws[k]), "m", 2))})
    if not derailed:
        why = t("cs_why_lift", lift=L.qty(float(np.nanmax(h["lift"][:, i, j])) * 1e3, "mm", 2))
    elif derailed_event.get("mode") == "wheel drop":
        why = t("cs_why_derailed_wheel_drop")
    else:
        why = t("cs_why_derailed")
    text = t("cs_text", ws=ws, side=side_name, why=why,
             taken=t("cs_shift") if has_shift else t("cs_no_shift"))
    gif = animation_name(names, (i, j))
    if folder is not None and (Path(folder) / gif).is_file():
        text += " " + t("cs_gif", name=gif)
    return {"text": text,
            "figures": out}


def _wheelset_label(ws: dict, lang: Lang) -> str:
    """``ws1 (leading, frame1)``: the wheelset, its place in the bogie and its bogie frame."""
    extras = []
    if f"pos_{ws.get('position_in_bogie')}" in _texts():
        extras.append(lang.t(f"pos_{ws['position_in_bogie']}"))
    if ws.get("bogie_frame"):
        extras.append(ws["bogie_frame"])
    return f"{ws['name']} ({', '.join(extras)})" if extras else ws["name"]


def _consistency(summary: dict, formulas) -> float:
    """Largest relative difference of the formula maxima of histories.csv from summary.json
    (``formulas``: :attr:`railforce.report.data.StoredRun.formulas`)."""
    stored = {d["wheelset"]: d for d in summary.get("directing_force", [])}
    dev = 0.0
    for f in formulas:
        d = stored.get(f.wheelset)
        if d is None:
            continue
        for k in FORMULA_KEYS:
            ref = d["formulas"][k]["maximum_kN"]
            mine = f.window_maxima[k] * 1e-3
            if ref is None or mine is None:
                continue
            dev = max(dev, abs(mine - ref) / max(abs(ref), 1e-6))
    return dev


def build_context(folder: str | Path, lang: Lang, *, command: str, report_date,
                  case_file: str | None = None, run: RunFolder | None = None) -> dict:
    """Everything ``simulate.html.j2`` shows, as text in ``lang`` (and figure data URIs)."""
    import railforce

    run = run or read_folder(folder)
    summary, case, dump = run.summary, run.case, run.case_dump
    case = as_run(case, dump)
    result = load_stored(run.path, run)  # the histories as written: nothing is recomputed
    formulas = result.formulas
    t = lang.t
    L = lang

    # -- title
    title = {
        "case": summary["case"]["name"], "investigator": summary["case"].get("investigator")
        or t("not_stated"), "date": L.date(report_date),
        "version": f"{summary.get('railforce_version', '?')} / {railforce.__version__}",
        "sha256": summary["case"]["sha256"], "folder": str(run.path.resolve()),
        "vehicle": summary["case"].get("vehicle", ""), "notes": case.notes,
        "hash_warning": None if run.hash_matches else t("hash_mismatch",
                                                        actual=dump_sha256(dump)),
    }

    # -- inputs (the parameter counts enter the run verdict)
    params = vehicle_parameters(case.vehicle.model_dump(mode="json"))  # file order

    # -- verdict
    criteria = summary.get("criteria", [])
    ev = summary["evaluation"]
    to_t = ev.get("to_t_s")
    to_x = (float(np.interp(to_t, result.t, result.x)) if to_t is not None and result.t.size
            else None)
    block = run_verdict(summary, contact=case.contact,
                        counts=(sum(1 for p in params if p["status"] == "assumed"),
                                len(params)),
                        lag=result.x[0] - result.positions[0] if result.t.size else None,
                        to_x=to_x)
    block["creep_flagged"] = len(summary.get("verdict_creep_check") or [])
    run_block = verdict_texts(block, L, n_criteria=len(criteria))
    if criteria:
        lines = overall(criteria, L, summary.get("verdict_creep_check"), block["status"])
    else:
        lines = [t("no_criteria_static") if case.speed == 0 else
                 t("no_criteria", note=summary.get("criteria_note", ""))]
    if block.get("first_event"):
        first = block["first_event"]
        lines.append(t("v_reason_derailed" if first.get("kind") == "derailed"
                       else "v_reason_event", event=event_text(first, L)))
    state = {"satisfied": "pass", "violated": "fail"}.get(block["status"], "undetermined")
    verdict = {
        "overall": lines, "state": state, "failed": state == "fail", "run": run_block,
        "rows": [criterion_row(c, L) for c in criteria],
        "sentences": [criterion_sentence(c, L) for c in criteria],
        "validity": _events(summary, L),
        "warnings": _warnings(summary, L, case.contact),
    }

    # -- inputs
    counts: dict[str, int] = {}
    for p in params:
        counts[p["status"]] = counts.get(p["status"], 0) + 1
    for p in params:
        p["shown"] = written_value(p["written"], L)
        p["status_text"] = t(f"status_{p['status']}")
    overrides = case.vehicle_overrides
    trk = case.track
    irr_rows = [{"n": str(i + 1), **irregularity_row(irr, L)}
                for i, irr in enumerate(trk.irregularities)]
    # under the leading wheelset, which runs over all the track the others see later
    lat = np.nanmax(np.abs(result.histories["rail_lateral"][:, 0])) * 1e3
    ver = np.nanmax(np.abs(result.histories["rail_vertical"][:, 0])) * 1e3
    run_rows = [("speed", f"{L.qty(case.speed, 'm/s', 2)} ({L.qty(case.speed * 3.6, 'km/h', 1)})")]
    if case.distance is not None:
        run_rows.append(("distance", L.qty(case.distance, "m", 1)))
    run_rows.append(("duration", L.qty(case.simulated_duration, "s", 3)))
    run_rows.append(("evaluated_from", f"x = {L.qty(ev['from_x_m'], 'm', 2)}, "
                                       f"t = {L.qty(ev['from_t_s'], 's', 3)}"
                     if ev.get("from_t_s") is not None else "–"))
    run_rows += contact_rows(case.contact, L, summary.get("contact"))
    st = summary.get("settings", {})
    cr = case.criteria
    if cr.derailment_limit == "nadal":
        lim = t("limit_nadal", value=L.num(st.get("nadal_limit"), 3),
                beta=L.qty(st.get("flange_angle_deg"), "deg", 1),
                mu=L.num(st.get("friction_flange"), 2))
    elif cr.derailment_limit == "en14363":  # the limit of the radius (docs/criteria.md)
        lim = t("limit_en14363")
    else:
        lim = t("limit_fixed", value=L.num(cr.derailment_limit_value, 3),
                source=cr.derailment_limit_source or "")
    crit_rows = [("derailment_limit", lim), ("vehicle_class", t(f"class_{cr.vehicle_class}")),
                 ("unloading_limit", L.num(cr.unloading_limit, 2)),
                 ("overturning_limit", L.num(cr.overturning_limit, 2)),
                 ("stability_limit", L.num(cr.stability_limit, 2)),
                 ("processing", t("processing_text", cutoff=L.qty(cr.lowpass_cutoff, "Hz", 0),
                                  window=L.qty(cr.window, "m", 1),
                                  step=L.qty(cr.step, "m", 1)))]
    inputs = {
        "params": params,
        "counts": ", ".join(f"{t('status_' + k)}: {v}" for k, v in counts.items()),
        "preset": case.vehicle_preset,
        "overrides": [f"{k}: {v}" for k, v in overrides.items()],
        "track": _rows(L, [
            ("gauge", L.qty(trk.gauge * 1e3, "mm", 0)),
            ("clearance", f"{L.num(trk.flange_clearance.left * 1e3, 1)} / "
                          f"{L.qty(trk.flange_clearance.right * 1e3, 'mm', 1)}"),
            ("rail_k", L.qty(trk.rail_lateral_stiffness * 1e-6, "MN/m", 1)),
            ("rail_c", L.qty(trk.rail_lateral_damping * 1e-3, "kN s/m", 1))]),
        "irregularities": irr_rows,
        "applied": t("applied_max", lat=L.qty(lat, "mm", 2), ver=L.qty(ver, "mm", 2)),
        "fig_irr": figures.irregularity(result, L),
        "alignment": None if trk.alignment is None else {
            "note": t("al_note", start=L.qty(float(trk.alignment.start), "m", 1),
                      base=L.qty(trk.cant_base * 1e3, "mm", 0)),
            "rows": alignment_rows(trk.alignment, L)},
        "fig_track_plan": figures.track_plan(result, L, (
            (result.curves[0].get("unbalanced_acceleration_limit_1520") or {}).get("limit_m_s2")
        )) if result.curves else None,
        "run": _rows(L, run_rows),
        "criteria": _rows(L, crit_rows),
        "profiles": profile_contact_section(case, L),
    }

    # -- model
    wheel = case.vehicle.wheel
    sol = summary["solver"]
    r0 = float(wheel.radius.value)
    statics = [q for ws in summary["wheelsets"] for q in ws["static_wheel_load_kN"]]
    rk = float(np.mean(statics)) if statics else math.nan
    block, origin = contact_summary(summary, case, r0, rk)
    creep = creep_law_texts(case.contact, block, origin, r0, rk, L)
    if block is not None and case.contact.creep_law == "kalker" and getattr(
            case.contact, "model", "conicity") == "profile":
        creep["law"].append(t("m_kalker_profile"))  # the ellipse above is not the model's
    def sv(key: str, scale: float = 1.0) -> float:
        value = sol.get(key)
        return math.nan if value is None else float(value) * scale

    if sol.get("method") == "dopri5":
        solver_text = t("m_solver_dopri5", rtol=L.sig(sv("rtol"), 2), atol=L.sig(sv("atol"), 2),
                        max_step=L.qty(sv("max_step_s", 1e3), "ms", 2),
                        out_step=L.qty(sv("output_step_s", 1e3), "ms", 2),
                        steps=L.num(sv("steps"), 0), rejected=L.num(sv("rejected_steps"), 0),
                        min_step=L.sqty(sv("min_step_s", 1e3), "ms", 3),
                        wall=L.qty(sv("wall_time_s"), "s", 2))
    elif sol.get("method") == "rk4":
        solver_text = t("m_solver_rk4", step=L.qty(sv("step_s", 1e3), "ms", 3),
                        out_step=L.qty(sv("output_step_s", 1e3), "ms", 2),
                        wall=L.qty(sv("wall_time_s"), "s", 2))
    else:
        solver_text = t("m_solver_other", method=sol.get("method"), note=sol.get("note", ""))
    if sol.get("backend"):
        solver_text += " " + t("m_backend", backend=sol["backend"],
                               control=sol.get("step_control", "–"))
    check = summary.get("accuracy_check")
    if check is None:
        check_text = t("m_check_none")
    else:
        ref = ", ".join(f"{k} = {L.sig(v, 2) if isinstance(v, float) else v}"
                        for k, v in check.get("reference_solver", {}).items())
        check_text = t("m_check_passed" if check.get("passed") else "m_check_failed", ref=ref,
                       dev=L.pct(check["max_relative_change_of_peak_forces"], 2),
                       tol=L.pct(check["tolerance"], 1))
    model = {
        **model_texts(case, summary, L),
        "dof": t("m_dof", n=len(result.coordinate_names),
                 names=", ".join(result.coordinate_names)),
        "eq": t("m_eq"),
        "contact": ({"profile": t("m_contact_profile"), "climb": t("m_contact_climb")}.get(
                        contact_model(case))
                    or t("m_contact", n2=L.num(wheel.tread_conicity.value, 3),
                         n1=L.num(wheel.flange_conicity.value, 3)))
        + " " + creep["forces"],
        "creep_law": creep["law"],
        "saturation": creep["saturation"],
        "solver": solver_text,
        "check": check_text,
        "consistency": t("m_consistency", dev=L.sig(max(_consistency(summary, formulas),
                                                         1e-12), 2)),
        "signs": t("m_signs"),
    }

    # -- results
    kn = lambda v: L.num(v, 2)  # noqa: E731
    maxima = [{
        "name": _wheelset_label(ws, L),
        "frame": kn(ws["frame_force_max_kN"]), "frame_total": kn(ws["frame_force_total_max_kN"]),
        "creep_lat": kn(ws["creep_force_lateral_max_kN"]),
        "creep_long": kn(ws["creep_force_longitudinal_max_kN"]),
        "directing": kn(ws["directing_force_max_kN"]), "yq": L.num(ws["y_q_max"], 3),
        # null when no sample counted (a run on contact.model: climb that derailed before
        # its results count)
        "qmin": kn(min((w["wheel_load_min_kN"] for w in ws["wheels"].values()
                        if w["wheel_load_min_kN"] is not None), default=None)),
    } for ws in summary["wheelsets"]]
    wheels = []
    for ws in summary["wheelsets"]:
        for j, (side, w) in enumerate(ws["wheels"].items()):
            wheels.append({
                "name": f"{ws['name']} {t(side)}", "creep_lat": kn(w["creep_force_lateral_max_kN"]),
                "creep_long": kn(w["creep_force_longitudinal_max_kN"]),
                "directing": kn(w["directing_force_max_kN"]),
                "qstatic": kn(ws["static_wheel_load_kN"][j]), "qmin": kn(w["wheel_load_min_kN"]),
                "qmax": kn(w["wheel_load_max_kN"]), "yq": L.num(w["y_q_max"], 3),
                "yq_flange": L.num(w["y_q_flange_max"], 3),
                "flange": L.pct(w["flange_contact_fraction"], 1),
                "creep_mu": L.num(w["creep_to_friction_max"], 2),
                "creep_mu_high": w["creep_to_friction_max"]
                > 1.0 + CREEP_FRICTION_TOLERANCE})
    results = {
        "note": t("r_maxima_note", n=L.num(ev["samples"], 0),
                  t0=L.qty(ev.get("from_t_s"), "s", 3), t1=L.qty(ev.get("to_t_s"), "s", 3)),
        "maxima": maxima, "wheels": wheels,
        "key_instant": key_instant_section(case, summary, result, L),
        "climb_sections": climb_section(case, summary, result, L, run.path),
        "curves": curve_sections(result, L),
        "curve_shading": t("r_curve_shading", ws=result.wheelsets[0]) if result.curves
        else None,
        "figures": [
            {"id": "fig-frame", "caption": t("fig_frame"),
             "uri": figures.frame_force(result, L)},
            {"id": "fig-creep", "caption": t("fig_creep"),
             "uri": figures.creep_forces(result, L)},
            {"id": "fig-directing", "caption": t("fig_directing"),
             "uri": figures.directing_force(result, formulas, L)},
            {"id": "fig-yq", "caption": t("fig_yq"), "uri": figures.y_over_q(result, L)},
        ],
    }

    # -- formulas
    fc = formula_conclusion(summary)
    terms = summary.get("directing_force_terms", {})
    formula_rows = []
    for d in summary.get("directing_force", []):
        crit = {c["name"]: c for c in summary.get("criteria_all", [])}
        for k in ("simulated", *FORMULA_KEYS):
            if k == "simulated":
                formula_rows.append({"ws": d["wheelset"], "formula": t("f_simulated"),
                                     "max": kn(d["simulated_max_kN"]), "at_peak": "",
                                     "err": "", "contact": L.num(d["contact_samples"], 0),
                                     "yq": "", "yq_passed": None, "yq_state": None,
                                     "first": True})
                continue
            f = d["formulas"][k]
            c = crit.get(f"derailment_yq_{k}.{d['wheelset']}")
            formula_rows.append({
                "ws": d["wheelset"], "formula": _eq(k), "max": kn(f["maximum_kN"]),
                "at_peak": kn(f["at_simulated_peak_kN"]),
                "err": L.pct(f["relative_error_at_peak"], 1, sign=True),
                "contact": "", "yq": shown_value(c, L) if c else "",
                "yq_passed": None if c is None else criterion_state(c) == "satisfied",
                "yq_state": None if c is None else criterion_state(c), "first": False})
    best = max(range(len(formulas)), key=lambda i: float(formulas[i].simulated.max(initial=0)))
    formulas_ctx = {
        "terms": [{"formula": _eq(k), "expression": v["expression"],
                   "neglects": "; ".join(effect(e, L) for e in v["neglects"])}
                  for k, v in terms.items()],
        "rows": formula_rows,
        "conclusion": conclusion_text(fc, L, terms) if fc else [t("f_no_contact")],
        "conclusion_data": fc.to_dict() if fc else None,
        "fig": ({"id": "fig-yq-formulas", "caption": t("fig_yq_formulas",
                                                       ws=formulas[best].wheelset),
                 "uri": figures.y_over_q_formulas(result, formulas, best, L)}
                if fc else None),
    }

    # -- appendix
    shown_dump, abbreviated = appendix_dump(dump)
    case_text = compact_json(shown_dump)
    appendix = {
        "case_json": case_text, "abbreviated": abbreviated,
        "all": [criterion_row(c, L) for c in summary.get("criteria_all", criteria)],
        "messages": list(summary.get("warnings", [])),
        "command": command,
        "simulate": (f"railforce simulate {case_file} --out {run.path}" if case_file
                     else f"railforce simulate CASE --out {run.path}"),
        "versions": _versions(),
    }
    return {"report_warnings": [title["hash_warning"]] if title["hash_warning"] else [],
            "title": title, "verdict": verdict, "inputs": inputs, "model": model,
            "results": results, "formulas": formulas_ctx, "appendix": appendix,
            "sha_short": summary["case"]["sha256"][:12],
            "article": article_section(summary, L),  # model: article (railforce.report.article)
            # where the flange-climb criteria disagree (railforce.report.criteria_table)
            "comparison": comparison_section(summary, L)}
