"""The report of a ``railforce batch`` folder (a sweep) and of a ``railforce critical`` folder
(the search for a critical value): everything ``batch.html.j2`` and ``search.html.j2`` show.

Everything is read from the folder; nothing is simulated:

- a batch folder: ``batch.json`` (the sweep, its parameters, the published reference values,
  every case with its status and error, the runs), ``results.csv`` (one row per case: the
  swept values, the maxima per wheelset, the governing result of every criterion kind) and,
  for the units and comparisons of the criteria, the vehicle and the places of the
  wheelsets, the ``summary.json`` of the first computed case;
- a search folder: ``search.json`` (the bracket, every evaluation, the notes) and the
  ``summary.json`` of one evaluated case (title of the base case, vehicle).

The figures are drawn from those tables by :func:`railforce.report.figures.xy`, in the report's
language. The batch's own ``plots/*.svg`` (English labels) are listed with their sha256 in the
appendix; no file of the folder is embedded in the PDF, so the sandbox
(:mod:`railforce.report.fetcher`) serves the same things as for a simulate report. As in
:mod:`railforce.report.simulate`, every number leaves here as text in the report's language.
"""

from __future__ import annotations

import csv
import hashlib
import json
import math
import re
import shlex
from pathlib import Path
from typing import Any

from railforce.criteria import registry
from railforce.report import figures
from railforce.report.data import BATCH_MANIFEST, SEARCH_MANIFEST, ReportError
from railforce.report.i18n import NBSP, TEXTS, Lang
from railforce.report.simulate import (
    CriterionName,
    _versions,
    _wheelset_label,
    compact_json,
    criterion_value,
    source_text,
)

TABLE = "results.csv"           #: railforce.batch.TABLE
DERAILED = "derailed"           #: railforce.batch.states.DERAILED (contact.model: climb)
CASES = "cases"                 #: railforce.batch.CASES
# the criterion kinds, their order, units and comparisons: railforce.criteria.registry
#: sweep figures: name -> (wheelset column of results.csv, caption key, axis key)
SWEEP_FIGURES = {
    "frame_force": ("frame_force_max_kN", "b_fig_frame", "ax_max_frame"),
    "creep_force": ("creep_force_lateral_max_kN", "b_fig_creep", "ax_max_creep"),
    "directing_force": ("directing_force_max_kN", "b_fig_directing", "ax_max_directing"),
    "y_q": ("y_q_max", "b_fig_yq", "ax_max_yq"),
}
#: the paper's figure for (figure, x parameter) (railforce.plots.PAPER_FIGURE)
PAPER_FIGURE = {("frame_force", "speed"): 2, ("frame_force", "amplitude"): 3,
                ("creep_force", "speed"): 4, ("directing_force", "speed"): 6}
RESULT_FIELDS = ("frame_force_max_kN", "creep_force_lateral_max_kN",
                 "creep_force_longitudinal_max_kN", "directing_force_max_kN", "y_q_max",
                 "wheel_load_min_kN")
LIST_AT_MOST = 2  #: cases named in one sentence; the tables have them all
MAX_LINES = 8  #: lines of one figure (more series: the worst of them, and the caption says so)
LABEL_MAX = 70  #: characters of a legend label
NOT_SATISFIED_ROWS = 30  #: rows of the list of cases that are not satisfied
_CASE_ID = re.compile(r"[0-9a-f]{16}")
_LABEL_SUFFIX = re.compile(r"\s*\[[^\[\]]*\]\s*$")
#: the margin plot shows -150 % ... +150 % at most (values beyond: at the edge, written)
MARGIN_RANGE = (-150.0, 150.0)
_LINE_STYLES = ["-", "--", ":", "-."]
#: one colour per criterion kind (Okabe-Ito without its pale yellow, and black)
_KIND_COLOURS = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"]
_MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*"]


# -- reading -------------------------------------------------------------------------------

def _read_manifest(path: Path, kind: str) -> tuple[dict, str]:
    """A manifest (``batch.json``, ``search.json``) and the sha256 of its bytes."""
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise ReportError(f"{path}: not found") from None
    except OSError as error:
        raise ReportError(f"{path}: cannot be read: {error}") from None
    try:
        data = json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as error:
        raise ReportError(f"{path}: cannot be read as JSON: {error}") from None
    if not isinstance(data, dict) or data.get("kind") != kind:
        raise ReportError(f"{path}: not a manifest of kind '{kind}'")
    return data, hashlib.sha256(raw).hexdigest()


def read_table(path: str | Path) -> list[dict[str, str]]:
    """The rows of a CSV table (``results.csv``, ``evaluations.csv``) as written."""
    path = Path(path)
    try:
        with open(path, encoding="utf-8", newline="") as fh:
            return list(csv.DictReader(fh))
    except FileNotFoundError:
        raise ReportError(f"{path}: not found") from None
    except (OSError, UnicodeDecodeError, csv.Error) as error:
        raise ReportError(f"{path}: cannot be read: {error}") from None


def _num(text: Any) -> float | None:
    """A cell of results.csv as a number (None for an empty cell or text)."""
    if text is None or text == "" or isinstance(text, bool):
        return None
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def _flag(text: Any) -> bool | None:
    return {"true": True, "false": False}.get(str(text).strip().lower())


def _file_sha256(path: Path) -> str | None:
    try:
        return hashlib.sha256(path.read_bytes()).hexdigest()
    except OSError:
        return None


def _case_summary(folder: Path, case_id: Any) -> dict | None:
    """The summary.json of a case folder ``cases/<id>`` (None if absent or unreadable); the
    id must be a case id (16 hex digits), so no path from the manifest is followed."""
    if not isinstance(case_id, str) or not _CASE_ID.fullmatch(case_id):
        return None
    try:
        data = json.loads((folder / CASES / case_id / "summary.json").read_text("utf-8"))
    except (OSError, UnicodeDecodeError, ValueError):
        return None
    return data if isinstance(data, dict) else None


def base_title(case_name: str) -> str:
    """The title of the base case: a case's title without the label a sweep appended
    (``"... [amplitude=6 mm]"``)."""
    return _LABEL_SUFFIX.sub("", case_name or "")


# -- numbers and values as text ------------------------------------------------------------

def number(value: float | None, lang: Lang) -> str:
    """A value of a swept parameter: up to 6 significant digits, in the language's notation."""
    if value is None or not math.isfinite(value):
        return lang.num(value)
    text = f"{value:.6g}"
    if "e" in text:
        return lang.sig(value, 4)
    return text.replace(".", ",") if lang.code == "uk" else text


def quantity(value: float | None, unit: str, lang: Lang) -> str:
    """:func:`number` with its unit (in the language), joined by a no-break space."""
    text = number(value, lang)
    u = lang.unit(unit) if unit and unit != "-" else ""
    if not u:
        return text
    return f"{text}{u}" if u == "°" else f"{text}{NBSP}{u}"


def written(value: Any, lang: Lang) -> str:
    """A value as written in a sweep file (``"30 m/s"``, ``800``), in the report's notation:
    the number as written, its unit in the language (``2 mm`` -> ``2 мм``)."""
    from railforce.case.units import QuantityError, split_quantity

    if value is None or value == "":
        return "–"
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, int | float):
        return number(float(value), lang)
    text = str(value)
    try:
        n, unit = split_quantity(text)
    except (QuantityError, ValueError):
        return text
    return quantity(n, unit, lang)


def _names(labels: list[str], lang: Lang) -> str:
    """``a, b and c``; after :data:`LIST_AT_MOST` names, ``and N more``."""
    if len(labels) <= LIST_AT_MOST:
        return lang.join(labels)
    return ", ".join(labels[:LIST_AT_MOST]) + " " + lang.t("b_and_more",
                                                           n=len(labels) - LIST_AT_MOST)


def _kind_label(kind: str, lang: Lang) -> str:
    return CriterionName(kind, None, None).label(lang)


def _short(kind: str, lang: Lang) -> str:
    key = f"crit_short_{kind}"
    return lang.t(key) if key in TEXTS else kind


def _quantity_kind(kind: str | None, lang: Lang) -> str:
    key = f"q_{kind}" if kind else "q_none"
    return lang.t(key) if key in TEXTS else str(kind)


# -- human names of swept parameters ---------------------------------------------------------

#: a dotted path of a case -> the text key of its name in the report
_PATH_TITLES = {
    "speed": "p_speed", "distance": "p_distance", "duration": "p_duration",
    "contact.creep_gamma": "creep_gamma", "contact.friction_tread": "mu_tread",
    "contact.friction_flange": "mu_flange", "contact.creep_law": "creep_law",
    "contact.saturation": "saturation", "contact.kalker_reduction": "kalker_reduction",
    "track.gauge": "gauge", "track.rail_lateral_stiffness": "rail_k",
    "track.rail_lateral_damping": "rail_c",
}
#: the shortcuts that set a field of every irregularity (docs/batch.md, Parameters)
_EVERY_IRREGULARITY = ("amplitude", "wavelength", "phase")


def _field_name(name: str, lang: Lang) -> str:
    key = f"f_{name}"
    return lang.t(key) if key in TEXTS else name


def parameter_title(key: str, path: Any = None, lang: Lang | None = None,
                    label: str | None = None) -> str:
    """A swept parameter in words: the label the sweep gives it, else its dotted path read
    out (``track.irregularities.1.amplitude`` -> "amplitude of irregularity 2",
    ``vehicle.overrides.wheel.flange_angle`` -> "vehicle: flange angle γ_1"); a path the
    report has no words for stays as written."""
    lang = lang or Lang("en")
    if label:
        return str(label)
    if key in _EVERY_IRREGULARITY:
        return lang.t("p_every_irr", field=_field_name(key, lang))
    parts = [str(p) for p in path] if isinstance(path, list | tuple) and path else \
        key.split(".")
    if len(parts) == 4 and parts[:2] == ["track", "irregularities"]:
        if parts[2] == "*":
            return lang.t("p_every_irr", field=_field_name(parts[3], lang))
        if parts[2].isdigit():
            return lang.t("p_irr", field=_field_name(parts[3], lang), n=int(parts[2]) + 1)
    if len(parts) >= 3 and parts[:2] == ["vehicle", "overrides"]:
        name = ".".join(parts[2:]).strip('"')
        vp = f"vp_{name}"
        return lang.t("p_vehicle", name=lang.t(vp) if vp in TEXTS else name)
    dotted = ".".join(parts)
    if dotted in _PATH_TITLES:
        return lang.t(_PATH_TITLES[dotted])
    if parts[0] == "solver" and len(parts) > 1:
        return lang.t("p_solver", name=".".join(parts[1:]))
    if parts[0] == "criteria" and len(parts) > 1:
        return lang.t("p_criteria", name=".".join(parts[1:]))
    return key


# -- long texts ----------------------------------------------------------------------------

NOTE_MAX = 1200   #: characters of one note, description or error shown on the page
NOTES_MAX = 12    #: notes listed


def cut(text: Any, where: str, lang: Lang, most: int = NOTE_MAX) -> str:
    """A free text for the page: at most ``most`` characters, then how many more there are
    and the file that holds it all (a 20 000-character note would run for pages)."""
    text = str(text or "")
    if len(text) <= most:
        return text
    return text[:most].rstrip() + " " + lang.t("cut_note", n=lang.num(len(text) - most, 0),
                                               where=where)


def first_reason(text: Any, where: str, lang: Lang, most: int = 300) -> str:
    """The first of the reasons a run recorded (``"a; b; c"``), cut by :func:`cut`, and how
    many more there are (the same reason for every wheel would fill the page)."""
    parts = [p for p in str(text or "").split("; ") if p.strip()]
    if not parts:
        return ""
    head = cut(parts[0], where, lang, most)
    return head + (" " + lang.t("b_and_more", n=len(parts) - 1) if len(parts) > 1 else "")


def cut_list(items: list[Any], where: str, lang: Lang, most: int = NOTES_MAX) -> list[str]:
    """The first ``most`` texts of a list, each cut by :func:`cut`, and how many are left."""
    out = [cut(x, where, lang) for x in items[:most]]
    if len(items) > most:
        out.append(lang.t("cut_list", n=lang.num(len(items) - most, 0), where=where))
    return out


# -- the state of a case -------------------------------------------------------------------

STATES = ("satisfied", "violated", "undetermined")


def _case_summary_file(folder: Path, case_id: Any, name: str) -> dict | None:
    """A JSON file of a case folder ``cases/<id>`` (None if absent or unreadable); the id must
    be a case id (16 hex digits), so no path from the manifest is followed."""
    if not isinstance(case_id, str) or not _CASE_ID.fullmatch(case_id):
        return None
    try:
        data = json.loads((folder / CASES / case_id / name).read_text("utf-8"))
    except (OSError, UnicodeDecodeError, ValueError):
        return None
    return data if isinstance(data, dict) else None


def _event_of_row(row: dict[str, str]) -> dict | None:
    """The first validity event as results.csv records it (``first_event.*`` columns)."""
    kind = row.get("first_event.kind") or row.get("first_event_kind")
    if not kind:
        return None
    return {"kind": kind, "x_m": _num(row.get("first_event.x_m") or row.get("first_event_x_m")),
            "t_s": None, "wheelset": row.get("first_event.wheelset") or "?",
            "wheel": row.get("first_event.wheel") or None}


def _event_short(e: dict, lang: Lang) -> str:
    key = f"event_{e.get('kind')}"
    what = lang.t(key) if key in TEXTS else str(e.get("kind"))
    x = f" x = {lang.qty(e['x_m'], 'm', 2)}" if e.get("x_m") is not None else ""
    ws = e.get("wheelset")
    where = (lang.t("where_wheel", ws=ws, side=lang.t(e["wheel"]))
             if e.get("wheel") in ("left", "right") else lang.t("where_axle", ws=ws)
             if ws and ws != "?" else "")
    return f"{what},{x}" + (f", {where}" if where else "")


# -- the sweep's cases ---------------------------------------------------------------------

class _Case:
    """One case of a batch: the manifest's entry and its row of results.csv."""

    def __init__(self, entry: dict, row: dict[str, str] | None, keys: list[str], lang: Lang,
                 titles: dict[str, str] | None = None):
        self.entry = entry
        self.row = row or {}
        self.index = entry.get("index")
        self.id = entry.get("id")
        self.status = entry.get("status", "pending")
        self.values = entry.get("values") or {}
        self.scenario = entry.get("scenario")
        self.case_file = entry.get("case_file")
        titles = titles or {}
        parts = [f"{titles.get(k, k)} = {written(self.values.get(k), lang)}" for k in keys
                 if k in self.values]
        if self.scenario:
            parts.append(f"{lang.t('b_scenario')} {self.scenario}")
        if self.case_file:
            parts.append(Path(str(self.case_file)).name)
        self.label = ", ".join(parts) or entry.get("label") or f"#{self.index}"
        self.state = "pending"
        self.recorded: str | None = None  #: the verdict's reasons as the batch wrote them
        self.event: dict | None = None

    def value(self, column: str) -> float | None:
        return _num(self.row.get(column))

    def passed(self, kind: str) -> bool | None:
        return _flag(self.row.get(f"{kind}.passed"))

    def kind_state(self, kind: str) -> str | None:
        """The state of one criterion kind in this case (None: not evaluated): results.csv's
        ``<kind>.state``, else (a table written before it) ``passed``, undetermined when it
        passed on a run that left the model's range."""
        state = self.row.get(f"{kind}.state")
        if state in STATES:
            return state
        p = self.passed(kind)
        if p is None:
            return None
        return "violated" if not p else "undetermined" if self.event else "satisfied"

    def classify(self, kinds: list[str], folder: Path) -> None:
        """Set :attr:`state` (satisfied, violated, undetermined; none: no criterion was
        evaluated, speed 0; pending) from results.csv's ``verdict`` column, else from the
        criteria and the validity event (read from the case's summary.json for a table
        written before the column existed). A failed case is undetermined."""
        row = self.row
        if "first_event.kind" in row or "first_event_kind" in row:
            self.event = _event_of_row(row)
        elif self.status == "done":
            summary = _case_summary_file(folder, self.id, "summary.json") or {}
            block = summary.get("verdict") if isinstance(summary.get("verdict"), dict) else {}
            events = summary.get("events") or []
            self.event = block.get("first_event") or (events[0] if events else None)
        if self.status == "failed":
            self.state = "undetermined"
            return
        if self.status != "done":
            self.state = "pending"
            return
        verdict = row.get("verdict") or row.get("verdict_status") or self.entry.get("verdict")
        self.recorded = (row.get("verdict_reasons") or row.get("verdict_reason")
                         or self.entry.get("verdict_reasons") or None)
        if verdict in STATES:
            self.state = verdict
            return
        if verdict == "not_evaluated":
            self.state = "none"
            return
        states = [s for s in (self.kind_state(k) for k in kinds) if s]
        if "violated" in states:
            self.state = "violated"
        elif "undetermined" in states or self.event:
            self.state = "undetermined"
        elif states:
            self.state = "satisfied"
        else:
            self.state = "none"

    def creep_flag(self, kinds: list[str]) -> bool:
        """Whether some verdict of this case rests on creep forces above mu Q."""
        return bool(_flag(self.row.get("creep_above_friction"))) or any(
            _flag(self.row.get(f"{k}.creep_above_friction")) for k in kinds)

    def reason_text(self, kinds: list[str], lang: Lang) -> str:
        """Why this case is not satisfied, in the report's language (the batch's own words,
        English, where the data has no structure)."""
        t = lang.t
        if self.status == "failed":
            error = self.entry.get("error") or self.row.get("error") or "–"
            return t("b_reason_failed", error=cut(error, "error.json", lang, 300))
        parts = []
        bad = [k for k in kinds if self.kind_state(k) == "violated"
               and registry.decides_verdict(k)]  # an informative criterion is no reason
        if bad:
            parts.append(t("b_reason_violated", names=", ".join(_short(k, lang) for k in bad)))
        if self.event:  # a derailment on the climb contact is a violation, not a limit
            parts.append(t("b_reason_derailed" if self.event.get("kind") == "derailed"
                           else "b_reason_event", event=_event_short(self.event, lang)))
        if self.state == "none":
            parts.append(t("b_reason_none"))
        if self.state == "undetermined" and not self.event:
            why = self.recorded or "; ".join(
                str(self.row.get(f"{k}.state_reason")) for k in kinds
                if self.kind_state(k) == "undetermined" and self.row.get(f"{k}.state_reason"))
            if why:
                parts.append(first_reason(why, TABLE, lang))
        return "; ".join(parts) or t("b_reason_unknown")

    def validity_lines(self, kinds: list[str], lang: Lang) -> list[str]:
        """What the verdict of this case rests on, in short: the evaluated stretch of the
        leading wheelset, the first validity event and "> μQ" for creep above friction."""
        if self.status != "done":
            return ["–"]
        a = self.value("evaluated_from_x_m")
        b = self.value("evaluated_to_x_m")
        out = [f"{lang.num(a, 1)} … {lang.qty(b, 'm', 1)}" if a is not None and b is not None
               else "–"]
        if self.event:
            key = f"ev_short_{self.event.get('kind')}"
            what = lang.t(key) if key in TEXTS else str(self.event.get("kind"))
            x = self.event.get("x_m")
            out.append(f"{what} {lang.qty(x, 'm', 1)}" if x is not None else what)
        if self.creep_flag(kinds):
            out.append("> μQ")
        return out

    def series_key(self, x_key: str | None, keys: list[str]) -> tuple:
        return (tuple((k, str(self.values.get(k))) for k in keys
                      if k != x_key and k in self.values)
                + ((("scenario", self.scenario),) if self.scenario else ())
                + ((("file", self.case_file),) if self.case_file else ()))


def _series_label(key: tuple, lang: Lang, titles: dict[str, str] | None = None) -> str:
    parts = []
    for name, value in key:
        if name == "scenario":
            parts.append(f"{lang.t('b_scenario')} {value}")
        elif name == "file":
            parts.append(Path(value).name)
        else:
            parts.append(f"{(titles or {}).get(name, name)} = {written(value, lang)}")
    return ", ".join(parts) or lang.t("b_series_base")


def _clip(text: str, most: int = LABEL_MAX) -> str:
    """A legend label of at most ``most`` characters."""
    return text if len(text) <= most else text[:most - 1].rstrip() + "…"


def _cell_word(state: str, lang: Lang) -> str:
    return {"satisfied": lang.t("passed"), "violated": lang.t("failed")}.get(
        state, lang.t("b_cell_undetermined"))


def _law(law: str | None, lang: Lang) -> str:
    key = f"law_short_{law}"
    return lang.t(key) if key in TEXTS else str(law or "–")


def _sat(sat: str | None, lang: Lang) -> str:
    key = f"sat_name_{sat}"
    return lang.t(key) if key in TEXTS else str(sat or "–")


def _assumptions(folder: Path, case_id: Any) -> tuple[str | None, str | None, int | None,
                                                      int | None]:
    """(creep law, saturation, parameters assumed, parameters in all) of one case: its
    summary.json's verdict block, else its case.resolved.json (the contact section and the
    status of every vehicle parameter)."""
    from railforce.report.simulate import parameter_counts

    summary = _case_summary_file(folder, case_id, "summary.json") or {}
    block = summary.get("verdict") if isinstance(summary.get("verdict"), dict) else {}
    a = block.get("assumptions") if isinstance(block.get("assumptions"), dict) else {}
    law, sat = a.get("creep_law"), a.get("saturation")
    n_assumed, n_total = a.get("parameters_assumed"), a.get("parameters_total")
    if None in (law, sat, n_assumed, n_total):
        dump = _case_summary_file(folder, case_id, "case.resolved.json") or {}
        contact = dump.get("contact") if isinstance(dump.get("contact"), dict) else {}
        law = law or contact.get("creep_law")
        # a case written before the saturation existed ran without one (simulate.as_run)
        sat = sat or contact.get("saturation", "none" if contact else None)
        if (n_assumed is None or n_total is None) and isinstance(dump.get("vehicle"), dict):
            n_assumed, n_total = parameter_counts(dump["vehicle"])
    return law, sat, n_assumed, n_total


def _display_unit(kind: str | None, values: list[Any]) -> str:
    """The unit the sweep file wrote the x values in (``mm`` for amplitudes), else SI."""
    from railforce.case.units import SI_UNIT, QuantityError, kind_of_unit, split_quantity

    if not kind:
        return ""
    for v in values:
        if isinstance(v, str):
            try:
                unit = split_quantity(v)[1]
            except (QuantityError, ValueError):
                continue
            if kind_of_unit(unit) == kind:
                return unit
    return SI_UNIT.get(kind, "")


def _x_of(value: Any, unit: str, kind: str | None) -> float | None:
    from railforce.case.sweep import value_si
    from railforce.case.units import to_unit

    si, _ = value_si(value)
    if si is None:
        return None
    return to_unit(si, unit, kind) if kind and unit else si


def _along_x(states: list[tuple[float, str, bool]], x_name: str, lang: Lang) -> list[str]:
    """Sentences on how a criterion's verdict changes along the x parameter (one series):
    ``states`` are (x, shown x, passed) of the cases where it was evaluated."""
    states = sorted(states, key=lambda s: s[0])
    out = []
    first = next((i for i, s in enumerate(states) if not s[2]), None)
    if first is None:
        return out
    if first == 0:
        out.append(lang.t("b_kind_first_low", x=x_name, fail=states[0][1]))
    else:
        out.append(lang.t("b_kind_first", x=x_name, fail=states[first][1],
                          passing=states[first - 1][1]))
    changes = sum(1 for a, b in zip(states, states[1:], strict=False) if a[2] != b[2])
    if changes > 1:
        out.append(lang.t("b_kind_changes", c=changes, x=x_name))
    return out


def _table_check(cases: list[dict], rows: list[dict[str, str]], lang: Lang) -> str | None:
    """A warning if results.csv does not list the manifest's cases (ids and status)."""
    by_index = {r.get("index"): r for r in rows}
    problems = []
    if len(rows) != len(cases):
        problems.append(f"{len(rows)} rows, {len(cases)} cases")
    for c in cases:
        r = by_index.get(str(c.get("index")))
        if r is None:
            problems.append(f"case {c.get('index')} missing")
        elif r.get("case_id") != c.get("id") or r.get("status") != c.get("status"):
            problems.append(f"case {c.get('index')}: {r.get('case_id')} {r.get('status')} "
                            f"against {c.get('id')} {c.get('status')}")
        if len(problems) >= 3:
            break
    return lang.t("b_table_mismatch", detail="; ".join(problems)) if problems else None


# -- the batch report ----------------------------------------------------------------------

def build_context(folder: str | Path, lang: Lang, *, command: str, report_date,
                  case_file: str | None = None) -> dict:  # noqa: ARG001 - same signature
    """Everything ``batch.html.j2`` shows for a batch folder, as text in ``lang``."""
    import railforce

    folder = Path(folder)
    manifest, sha = _read_manifest(folder / BATCH_MANIFEST, "batch")
    # the table's file name only: no path from the manifest is followed out of the folder
    rows = read_table(folder / Path(str(manifest.get("table") or TABLE)).name)
    t, L = lang.t, lang
    sweep = manifest.get("sweep") or {}
    params = list(sweep.get("parameters") or [])
    keys = [p["key"] for p in params]
    entries = list(manifest.get("cases") or [])
    by_index = {r.get("index"): r for r in rows}
    titles = {p["key"]: parameter_title(p["key"], p.get("path"), L, p.get("label"))
              for p in params}
    cases = [_Case(e, by_index.get(str(e.get("index"))), keys, L, titles) for e in entries]
    done = [c for c in cases if c.status == "done"]
    failed = [c for c in cases if c.status == "failed"]
    pending = [c for c in cases if c.status not in ("done", "failed")]
    counts = manifest.get("counts") or {}

    # one full summary: units and comparisons of the criteria, wheelsets, vehicle
    summary = next((s for s in (_case_summary(folder, c.id) for c in done) if s), None) or {}
    # the registry's, unless the computed case says otherwise (a summary of another version)
    units = {c.name: c.unit for c in registry.criteria()}
    comparisons = {c.name: c.comparison for c in registry.criteria()}
    for c in summary.get("criteria", []) or []:
        kind = str(c.get("name", "")).split(".")[0]
        units[kind] = c.get("unit", units.get(kind, "-"))
        comparisons[kind] = c.get("comparison", comparisons.get(kind, "<="))
    columns = list(rows[0]) if rows else []
    wheelsets = [c[:-len(".frame_force_max_kN")] for c in columns
                 if c.endswith(".frame_force_max_kN")]
    ws_info = {ws.get("name"): ws for ws in summary.get("wheelsets", []) or []}
    ws_labels = {ws: _wheelset_label(ws_info[ws], L) if ws in ws_info else ws
                 for ws in wheelsets}
    found = {c[:-len(".passed")] for c in columns if c.endswith(".passed")}
    known = registry.names()
    kinds = [k for k in known if k in found] + sorted(found - set(known))

    # -- title
    case_info = summary.get("case", {}) or {}
    title = {
        "case": manifest.get("title") or "–",
        "investigator": case_info.get("investigator") or t("not_stated"),
        "date": L.date(report_date),
        "version": f"{manifest.get('railforce_version', '?')} / {railforce.__version__}",
        "sha256": sha, "definition_sha256": sweep.get("sha256") or "–",
        "folder": str(folder.resolve()), "vehicle": case_info.get("vehicle", ""),
        "notes": cut(manifest.get("description") or "", "batch.json (description)", L),
        "hash_warning": None,
        "counts": t("b_counts", total=L.num(counts.get("total", len(cases)), 0),
                    done=L.num(counts.get("done", len(done)), 0),
                    failed=L.num(counts.get("failed", len(failed)), 0),
                    pending=L.num(counts.get("pending", len(pending)), 0)),
    }
    warnings = []
    mismatch = _table_check(entries, rows, L)
    if mismatch:
        warnings.append(mismatch)
    if pending:
        warnings.append(t("b_incomplete", m=L.num(len(pending), 0), n=L.num(len(cases), 0)))

    # -- the x parameter and the series
    x_key = sweep.get("x_parameter")
    xp = next((p for p in params if p["key"] == x_key), None) if x_key else None
    x_unit = _display_unit(xp.get("kind"), [c.values.get(x_key) for c in cases]) if xp else ""
    x_title = titles.get(x_key, x_key or "") if x_key else ""
    x_axis = f"{x_title} [{L.unit(x_unit)}]" if xp and x_unit else x_title
    series: dict[tuple, list[_Case]] = {}
    for c in done:
        series.setdefault(c.series_key(x_key, keys), []).append(c)
    x_of = {c.index: _x_of(c.values.get(x_key), x_unit, xp.get("kind")) if xp else None
            for c in cases}

    # -- the answer: every case satisfied, violated or undetermined, with its reason
    for c in cases:
        c.classify(kinds, folder)
    evaluated = [c for c in done if any(c.kind_state(k) is not None for k in kinds)]
    by_state = {s: [c for c in cases if c.state == s] for s in (*STATES, "none", "pending")}
    violating, open_cases = by_state["violated"], by_state["undetermined"]
    satisfied = by_state["satisfied"]
    if violating:
        state = "fail"
    elif open_cases or pending:
        state = "undetermined"
    elif satisfied:
        state = "pass"
    else:
        state = "none"
    gov = None  # (margin, case, kind): the smallest margin of any evaluated criterion
    for c in done:
        for k in kinds:
            m = c.value(f"{k}.margin")
            if c.kind_state(k) is not None and m is not None and (gov is None or m < gov[0]):
                gov = (m, c, k)
    paragraph = []
    if not done and not failed:
        paragraph.append(t("b_answer_nothing"))
    else:
        paragraph.append(t(
            "b_answer_counts", n=L.num(len(cases), 0), s=L.num(len(satisfied), 0),
            v=L.num(len(violating), 0), u=L.num(len(open_cases), 0),
            failed=t("b_answer_failed", f=L.num(len(failed), 0)) if failed else "",
            pending=t("b_answer_pending", m=L.num(len(pending), 0)) if pending else ""))
    if gov is not None:
        m, c, k = gov
        where = c.row.get(f"{k}.governing") or ""
        parts = where.split(".") if where else []
        name = CriterionName(k, parts[0] if parts else None, parts[1] if len(parts) > 1
                             else None)
        paragraph.append(t("b_answer_governing", case=c.label, criterion=_kind_label(k, L),
                           where=name.where(L) or "–", margin=L.pct(m, 1, sign=True),
                           state=t(f"b_state_{c.kind_state(k)}")))
    if not violating and open_cases:
        first = open_cases[0]
        paragraph.append(t("b_answer_undetermined", case=first.label,
                           reason=first.reason_text(kinds, L)))
    on_creep = [c for c in evaluated if c.creep_flag(kinds)]
    if gov is not None:
        law, sat, n_assumed, n_total = _assumptions(folder, gov[1].id)
        paragraph.append(t(
            "b_answer_rests", law=_law(law, L), saturation=_sat(sat, L),
            params=(t("b_answer_params", a=L.num(n_assumed, 0), n=L.num(n_total, 0))
                    if n_total else t("b_answer_params_unknown")),
            creep=(t("b_answer_creep", k=L.num(len(on_creep), 0), n=L.num(len(evaluated), 0))
                   if on_creep else t("b_answer_creep_none"))))
    overall = [" ".join(paragraph)]
    details = []
    if by_state["none"]:
        details.append(t("b_overall_none", z=L.num(len(by_state["none"]), 0)))
    if pending:
        details.append(t("b_overall_pending", m=L.num(len(pending), 0)))
    unconfirmed = [k for k in kinds
                   if any(_flag(c.row.get(f"{k}.confirmed")) is False for c in evaluated)]
    if unconfirmed:
        details.append(t("b_overall_unconfirmed",
                         names=L.join([_kind_label(k, L) for k in unconfirmed])))
    if on_creep:
        details.append(t("b_overall_creep", k=L.num(len(on_creep), 0),
                         n=L.num(len(evaluated), 0),
                         cases=_names([c.label for c in on_creep], L)))
    not_ok = [c for c in cases if c.state in ("violated", "undetermined")]
    not_ok_rows = [{"case": c.label, "state": c.state,
                    "word": t(f"b_state_{c.state}"), "reason": c.reason_text(kinds, L)}
                   for c in not_ok[:NOT_SATISFIED_ROWS]]
    not_ok_more = (t("cut_list", n=L.num(len(not_ok) - NOT_SATISFIED_ROWS, 0),
                     where=TABLE) if len(not_ok) > NOT_SATISFIED_ROWS else None)

    per_kind = []
    single = xp is not None and len(series) == 1
    for k in kinds:
        with_k = [c for c in done if c.kind_state(k) is not None]
        bad = [c for c in with_k if c.kind_state(k) == "violated"]
        undet = [c for c in with_k if c.kind_state(k) == "undetermined"]
        good = len(with_k) - len(bad) - len(undet)
        label = _kind_label(k, L)
        if not with_k:
            lines = [t("b_kind_none", criterion=label)]
        elif bad:
            lines = [t("b_kind_fail", criterion=label, k=L.num(len(bad), 0),
                       n=L.num(len(with_k), 0), cases=_names([c.label for c in bad], L),
                       p=L.num(good, 0))]
        elif undet:
            lines = [f"{label}:"]
        else:
            lines = [t("b_kind_pass", criterion=label, n=L.num(len(with_k), 0))]
        if undet:
            lines.append(t("b_kind_undetermined", u=L.num(len(undet), 0),
                           cases=_names([c.label for c in undet], L)))
        if with_k and len(with_k) < len(done):
            lines.append(t("b_kind_not_evaluated", z=L.num(len(done) - len(with_k), 0)))
        if single and (bad or undet):
            lines += _along_x([(x_of[c.index], written(c.values.get(x_key), L),
                                c.kind_state(k) == "satisfied") for c in with_k
                               if x_of[c.index] is not None], x_title, L)
        if k in unconfirmed:
            lines.append(t("b_kind_unconfirmed"))
        per_kind.append({"text": " ".join(lines), "failed": bool(bad) or bool(undet)})

    # one parameter: its values; more (or scenarios, case files): the cases' labels
    one = len(keys) == 1 and not any(c.scenario or c.case_file for c in cases)
    head = [titles[keys[0]] if one else t("b_col_case")]
    matrix_rows = []
    for c in cases:
        values = [written(c.values.get(keys[0]), L) if one else c.label]
        cells = []
        for k in kinds:
            st = c.kind_state(k) if c.status == "done" else None
            if st is None:
                cells.append({"word": "–", "margin": "", "state": "none"})
            else:
                cells.append({"word": _cell_word(st, L),
                              "margin": L.pct(c.value(f"{k}.margin"), 1, sign=True),
                              "state": {"satisfied": "pass", "violated": "fail"}.get(
                                  st, "undetermined")})
        if c.status == "failed":
            all_cell = {"word": t("b_status_failed"), "state": "undetermined"}
        elif c.status != "done":
            all_cell = {"word": t("b_status_pending"), "state": "none"}
        elif c.state in STATES:
            all_cell = {"word": _cell_word(c.state, L),
                        "state": {"satisfied": "pass", "violated": "fail"}.get(
                            c.state, "undetermined")}
        else:
            all_cell = {"word": "–", "state": "none"}
        matrix_rows.append({"values": values, "cells": cells, "all": all_cell,
                            "validity": c.validity_lines(kinds, L)})
    fig_margin = None
    if xp is not None and evaluated and kinds:
        lines = []
        caption = t("b_fig_margin", x=x_title)
        if len(series) == 1:
            members = sorted((c for c in next(iter(series.values()))
                              if x_of[c.index] is not None), key=lambda c: x_of[c.index])
            for k_i, k in enumerate(kinds):
                ys = [None if c.kind_state(k) is None else
                      (c.value(f"{k}.margin") or 0.0) * 100 for c in members]
                if all(y is None for y in ys):
                    continue
                lines.append({"x": [x_of[c.index] for c in members], "y": ys,
                              "label": _short(k, L),
                              "colour": _KIND_COLOURS[k_i % len(_KIND_COLOURS)],
                              "ls": "-", "marker": _MARKERS[k_i % len(_MARKERS)]})
        else:  # the governing margin of each series; the worst MAX_LINES of them
            ranked = []
            for key, members in series.items():
                members = sorted((c for c in members if x_of[c.index] is not None),
                                 key=lambda c: x_of[c.index])
                ys = []
                for c in members:
                    ms = [c.value(f"{k}.margin") for k in kinds
                          if c.kind_state(k) is not None and c.value(f"{k}.margin") is not None]
                    ys.append(min(ms) * 100 if ms else None)
                finite = [y for y in ys if y is not None]
                if finite:
                    ranked.append((min(finite), key, members, ys))
            ranked.sort(key=lambda r: r[0])
            order = {key: i for i, key in enumerate(series)}  # a series keeps its style
            for _, key, members, ys in ranked[:MAX_LINES]:
                s_i = order[key]
                lines.append({"x": [x_of[c.index] for c in members], "y": ys,
                              "label": _clip(_series_label(key, L, titles)),
                              "colour": figures.COLOURS[s_i % len(figures.COLOURS)],
                              "ls": _LINE_STYLES[s_i % len(_LINE_STYLES)],
                              "marker": _MARKERS[s_i % len(_MARKERS)]})
            shown = (t("b_shown_margin", k=L.num(MAX_LINES, 0), n=L.num(len(ranked), 0))
                     if len(ranked) > MAX_LINES else "")
            caption = t("b_fig_margin_series", x=x_title, shown=shown)
        if lines:
            fig_margin = {"id": "fig-margin", "caption": caption,
                          "uri": figures.xy(lines, L, x_label=x_axis, y_label=t("ax_margin"),
                                            zero_line=t("lg_margin_limit"),
                                            y_range=MARGIN_RANGE)}
    answer = {
        "overall": overall, "state": state, "details": details, "not_ok": not_ok_rows,
        "not_ok_more": not_ok_more, "per_kind": per_kind,
        "head": head, "labels": not one,
        "kinds": [{"short": _short(k, L), "label": _kind_label(k, L)} for k in kinds],
        "rows": matrix_rows, "fig": fig_margin,
    }

    # -- the sweep
    definition = sweep.get("definition") or {}
    base = definition.get("base")
    facts = []
    if isinstance(base, str):
        facts.append(("b_base", base))
    elif isinstance(base, dict):
        facts.append(("b_base", t("b_base_inline")))
    if definition.get("cases"):
        facts.append(("b_case_files", "; ".join(str(p) for p in definition["cases"])))
    if base is not None:
        facts.append(("b_base_title", base_title(case_info.get("name", "")) or
                      (base.get("title", "–") if isinstance(base, dict) else "–")))
        facts.append(("b_base_sha", t("b_base_sha_none")))
    facts += [("b_source", sweep.get("source") or "–"),
              ("b_definition_sha256", sweep.get("sha256") or "–"),
              ("b_n_cases", L.num(len(cases), 0)),
              ("b_x", f"{x_title} ({x_key})" if x_key and x_title != x_key
               else x_key or t("b_none_x"))]
    scenarios = sorted({c.scenario for c in cases if c.scenario})
    if scenarios:
        facts.append(("b_scenarios", "; ".join(scenarios)))
    facts.append(("b_histories", t("yes") if manifest.get("histories") else t("no")))
    param_rows = []
    for p in params:
        seen: list[str] = []
        for c in cases:
            shown = written(c.values.get(p["key"]), L)
            if p["key"] in c.values and shown not in seen:
                seen.append(shown)
        param_rows.append({
            "key": p["key"], "title": titles[p["key"]],
            "path": ".".join(str(s) for s in p.get("path", [])),
            "kind": _quantity_kind(p.get("kind"), L),
            "si": L.unit(p.get("si_unit", "-")) or "–",
            "values": "; ".join(seen)})
    sweep_ctx = {"facts": [{"label": t(k), "value": v} for k, v in facts],
                 "parameters": param_rows}

    # -- the sweep plots, from results.csv
    plots = []
    if xp is not None and done:
        refs = list(sweep.get("reference") or [])
        per_ws = len(series) * len(wheelsets) <= MAX_LINES
        for name, (field, caption, axis) in SWEEP_FIGURES.items():
            lines = []
            ranked = []
            for s_i, (key, members) in enumerate(series.items()):
                members = sorted((c for c in members if x_of[c.index] is not None),
                                 key=lambda c: x_of[c.index])
                xs = [x_of[c.index] for c in members]
                if not per_ws:  # the largest over the wheelsets, per series
                    ys = []
                    for c in members:
                        vals = [v for v in (c.value(f"{ws}.{field}") for ws in wheelsets)
                                if v is not None]
                        ys.append(max(vals) if vals else None)
                    finite = [y for y in ys if y is not None]
                    ranked.append((max(finite) if finite else -math.inf, key, xs, ys))
                    continue
                for w_i, ws in enumerate(wheelsets):
                    label = ws_labels[ws] + (f", {_series_label(key, L, titles)}"
                                             if len(series) > 1 else "")
                    lines.append({"x": xs,
                                  "y": [c.value(f"{ws}.{field}") for c in members],
                                  "label": _clip(label),
                                  "colour": figures.COLOURS[w_i % len(figures.COLOURS)],
                                  "ls": _LINE_STYLES[s_i % len(_LINE_STYLES)],
                                  "marker": _MARKERS[s_i % len(_MARKERS)]})
            shown = ""
            if not per_ws:
                ranked.sort(key=lambda r: -r[0])
                order = {key: i for i, key in enumerate(series)}  # a series keeps its style
                for _, key, xs, ys in ranked[:MAX_LINES]:
                    s_i = order[key]
                    lines.append({"x": xs, "y": ys, "label": _clip(_series_label(key, L, titles)),
                                  "colour": figures.COLOURS[s_i % len(figures.COLOURS)],
                                  "ls": _LINE_STYLES[s_i % len(_LINE_STYLES)],
                                  "marker": _MARKERS[s_i % len(_MARKERS)]})
                shown = t("b_over_ws", shown=t("b_shown_max", k=L.num(MAX_LINES, 0),
                                                n=L.num(len(ranked), 0))
                          if len(ranked) > MAX_LINES else "")
            points = []
            for r in refs:
                if r.get("quantity") != name:
                    continue
                xv = _x_of(r.get("at"), x_unit, xp.get("kind"))
                if xv is None or r.get("value") is None:
                    continue
                points.append({"x": xv, "y": float(r["value"]) * 1e-3,
                               "label": t("lg_published"),
                               "text": f"ws{r.get('wheelset')}: "
                                       f"{L.num(float(r['value']) * 1e-3, 2)}"})
            paper = PAPER_FIGURE.get((name, x_key))
            cf = t("b_cf", n=paper) if paper else ""
            plots.append({"id": f"fig-{name}", "caption": t(caption, x=x_title, cf=cf) + shown,
                          "uri": figures.xy(lines, L, x_label=x_axis, y_label=t(axis),
                                            points=points, y_from_zero=True)})

    # -- the results table
    kn = lambda v: L.num(v, 2)  # noqa: E731
    result_rows = []
    for c in done:
        for w_i, ws in enumerate(wheelsets):
            vals = {f: c.value(f"{ws}.{f}") for f in RESULT_FIELDS}
            result_rows.append({
                "case": c.label if w_i == 0 else "", "first": w_i == 0, "ws": ws_labels[ws],
                "frame": kn(vals["frame_force_max_kN"]),
                "creep_lat": kn(vals["creep_force_lateral_max_kN"]),
                "creep_long": kn(vals["creep_force_longitudinal_max_kN"]),
                "directing": kn(vals["directing_force_max_kN"]),
                "yq": L.num(vals["y_q_max"], 3), "qmin": kn(vals["wheel_load_min_kN"])})

    # -- published values
    ref_rows = []
    fields = {"frame_force": "frame_force_max_kN", "creep_force": "creep_force_lateral_max_kN",
              "directing_force": "directing_force_max_kN"}
    for r in sweep.get("reference") or []:
        n_ws = r.get("wheelset")
        ws = wheelsets[n_ws - 1] if isinstance(n_ws, int) and 0 < n_ws <= len(wheelsets) \
            else None
        published = float(r["value"]) * 1e-3 if r.get("value") is not None else None
        what = (t(f"ref_{r.get('quantity')}") if f"ref_{r.get('quantity')}" in TEXTS
                else str(r.get("quantity")))
        where = t("where_axle", ws=ws_labels.get(ws, ws) if ws else f"#{n_ws}")
        at = _x_of(r.get("at"), x_unit, xp.get("kind")) if xp else None
        matches = []
        if at is not None and ws is not None:
            for key, members in series.items():
                for c in members:
                    xv = x_of[c.index]
                    if xv is not None and abs(xv - at) <= 1e-9 * max(1.0, abs(at)):
                        matches.append((key, c))
        base_row = {"quantity": f"{what}, {where}", "published": kn(published),
                    "source": str(r.get("source", ""))}
        if not matches:
            ref_rows.append({**base_row, "at": written(r.get("at"), L),
                             "computed": t("b_ref_missing"), "difference": ""})
        for key, c in matches:
            computed = c.value(f"{ws}.{fields.get(r.get('quantity'), '')}")
            diff = (computed - published if computed is not None and published is not None
                    else None)
            pct = diff / published if diff is not None and published else None
            at_text = written(r.get("at"), L) + (f" ({_series_label(key, L, titles)})"
                                                 if len(series) > 1 else "")
            difference = ("–" if diff is None else
                          f"{L.num(diff, 2, sign=True)} ({L.pct(pct, 1, sign=True)})")
            ref_rows.append({**base_row, "at": at_text, "computed": kn(computed),
                             "difference": difference})
    reference = {"rows": ref_rows, "intro": t("b_ref_intro", x=x_title or "–")}

    # -- failed and pending cases
    failures = {
        "failed": [{"case": c.label, "error": cut(c.entry.get("error") or
                                                  c.row.get("error") or "–", "error.json", L)}
                   for c in failed],
        "pending": t("b_pending", cases=_names([c.label for c in pending], L)) if pending
        else None,
    }

    # -- appendices
    all_rows = []
    for c in done:
        first = True
        for k in kinds:
            st = c.kind_state(k)
            if st is None:
                continue
            gov = c.row.get(f"{k}.governing") or ""
            parts = gov.split(".") if gov else []
            name = CriterionName(k, parts[0] if parts else None,
                                 parts[1] if len(parts) > 1 else None)
            unit = units.get(k, "-")
            value, limit = c.value(f"{k}.value"), c.value(f"{k}.limit")
            all_rows.append({
                "case": c.label if first else "", "first": first, "criterion": _short(k, L),
                "where": name.where(L),
                "value": "–" if value is None else criterion_value(value, unit, L),
                "limit": "–" if limit is None else (
                    ("≥ " if comparisons.get(k) == ">=" else "≤ ")
                    + criterion_value(limit, unit, L)),
                "margin": L.pct(c.value(f"{k}.margin"), 1, sign=True),
                "passed": st == "satisfied", "state": st, "word": _cell_word(st, L)})
            first = False
    case_rows = [{"index": str(c.index), "case": c.label,
                  "sha256": str(c.entry.get("sha256") or c.id or "–"),
                  "status": t(f"b_status_{c.status}") if f"b_status_{c.status}" in TEXTS
                  else str(c.status), "failed": c.status == "failed",
                  "run": str(c.entry.get("computed_in_run") or "–")} for c in cases]
    run_rows = []
    for r in manifest.get("runs") or []:
        ex = r.get("executor") or {}
        run_rows.append({
            "run": str(r.get("run", "–")), "started": str(r.get("started") or "–"),
            "finished": str(r.get("finished") or t("b_not_finished")),
            "executor": f"{ex.get('kind', '–')} ({ex.get('workers', '–')})",
            "computed": L.num(r.get("computed"), 0), "reused": L.num(r.get("reused"), 0),
            "failed": L.num(r.get("failed"), 0),
            "wall": L.qty(r.get("wall_time_s"), "s", 1)})
    plot_files = []
    root = folder.resolve()
    for paths in (manifest.get("plots") or {}).values():
        for rel in (paths or {}).values():
            path = (folder / str(rel)).resolve()
            digest = _file_sha256(path) if path.is_relative_to(root) else None
            plot_files.append({"path": str(rel), "sha256": digest or t("b_plot_missing")})
    source = str(sweep.get("source") or "SWEEP")
    targets = ([str(p) for p in definition.get("cases") or []] if source.startswith("<")
               else [source])
    batch_cmd = shlex.join(["railforce", "batch", *(targets or ["SWEEP"]), "--out", str(folder)]
                           + (["--histories"] if manifest.get("histories") else []))
    appendix = {
        "definition": compact_json(definition), "criteria": all_rows, "cases": case_rows,
        "runs": run_rows,
        "notes": cut_list([str(n) for n in manifest.get("notes") or []]
                          + [str(n) for r in manifest.get("runs") or [] if isinstance(r, dict)
                             for n in r.get("notes") or []], "batch.json (notes, runs)", L),
        "plot_files": plot_files, "batch": batch_cmd, "command": command,
        "versions": _versions(),
        "sim_version": str(manifest.get("railforce_version", "?")),
    }
    return {"report_warnings": warnings, "title": title, "answer": answer, "sweep": sweep_ctx,
            "plots": plots, "has_x": xp is not None, "results": result_rows,
            "reference": reference, "failures": failures, "appendix": appendix,
            "sha_short": sha[:12]}


# -- the search report ---------------------------------------------------------------------
def _crit_label(kind: str, lang: Lang) -> str:
    """A searched criterion's label: ``any``, ``derailed`` or a kind of the table."""
    if kind == "any":
        return lang.t("crit_any")
    if kind == DERAILED:
        return lang.t("cmp_derailed_label")
    return _kind_label(kind, lang)


def _sources_of(kind: str, summary: dict, lang: Lang) -> str:
    """The sources of a criterion kind as the simulate report lists them (``[U]``:
    unconfirmed): those of the case (its summary.json, which holds a limit the case set),
    else the table's."""
    if kind == DERAILED:
        return lang.t("cmp_derailed_source")
    if kind == "any":
        return "–"
    for c in summary.get("criteria_all") or summary.get("criteria") or []:
        if isinstance(c, dict) and str(c.get("name", "")).split(".")[0] == kind and \
                c.get("source"):
            return "; ".join(source_text(x) + ("" if x.get("confirmed") else " [U]")
                             for x in c["source"] if isinstance(x, dict))
    crit = registry.by_name(kind)
    if crit is None:
        return "–"
    return "; ".join(source_text({"standard": x.standard, "edition": x.edition})
                     + ("" if x.confirmed else " [U]") for x in crit.sources)


#: the verdict of each comparison: its word and the cell's class
_CMP_STATE = {"conservative": "pass", "no_margin": "fail", "not_conservative": "fail",
              "undetermined": "undetermined"}


def _conservative_section(data: dict, answers: list[dict], evaluations: list[dict],
                          summary: dict, L: Lang, q, step: float | None) -> dict:
    """Section "How conservative each criterion was": per criterion its first exceedance
    against the derailment (search.json ``comparison``), in the report's language, with the
    criterion's sources, the caveats of first crossings at the scan's step."""
    t = L.t
    low, high = data.get("low"), data.get("high")
    by_kind = {str(a.get("criterion")): a for a in answers}
    comp = {str(c.get("criterion")): c for c in data.get("comparison") or []
            if isinstance(c, dict)}
    d = by_kind.get(DERAILED)

    def span(a: dict | None) -> str:
        if a is None:
            return "–"
        status = a.get("status")
        if status == "violated_at_low":
            return f"≤ {q(a.get('upper'))}"  # the same in both languages
        if status == "not_violated":
            return t("cmp_none_up_to", high=q(high))
        if _num(a.get("passing")) is not None and _num(a.get("upper")) is not None:
            return f"{q(a.get('passing'))} … {q(a.get('upper'))}"
        return "–"

    def reason(text: Any) -> str:
        return first_reason(text or t("b_reason_unknown"), "search.json", L)

    rows = []
    for a in answers:
        kind = str(a.get("criterion"))
        label = _crit_label(kind, L)
        if kind == DERAILED:
            rows.append({"kind": kind, "criterion": label, "first": span(a),
                         "derailed": span(a), "margin": "–", "verdict": t("cmp_reference"),
                         "state": "reference", "sources": _sources_of(kind, summary, L),
                         "text": ""})
            continue
        c = comp.get(kind)
        if c is None:  # no derailed criterion searched: the answers side by side
            rows.append({"kind": kind, "criterion": label, "first": span(a), "derailed": "–",
                         "margin": "–", "verdict": "–", "state": "undetermined",
                         "sources": _sources_of(kind, summary, L), "text": ""})
            continue
        m, m_low, pct = _num(c.get("margin")), _num(c.get("margin_low")), c.get(
            "margin_percent")
        pct_text = L.pct(pct / 100, 0) if _num(pct) is not None else "–"
        if m is not None:
            margin = f"{q(m)} ({pct_text})"
        elif m_low is not None:
            margin = t("cmp_at_least", m=q(m_low)) + f" ({pct_text})"
        else:
            margin = "–"
        values = {"criterion": label, "x": span(a), "d": span(d), "m": q(m if m is not None
                                                                         else m_low),
                  "pct": pct_text, "lo": q(c.get("margin_low")), "hi": q(c.get("margin_high")),
                  "low": q(low), "high": q(high), "u": q(c.get("criterion_upper")),
                  "reason": reason(c.get("reason") or a.get("reason"))}
        case = str(c.get("case") or "")
        key = f"cmp_{case}" if f"cmp_{case}" in TEXTS else None
        text = t(key, **values) if key else str(c.get("text") or "")
        rows.append({"kind": kind, "criterion": label, "first": span(a), "derailed": span(d),
                     "margin": margin, "verdict": t(f"cmp_{c.get('status')}")
                     if f"cmp_{c.get('status')}" in TEXTS else str(c.get("status")),
                     "state": _CMP_STATE.get(str(c.get("status")), "undetermined"),
                     "sources": _sources_of(kind, summary, L), "text": text})
    lines = []
    if d is None:
        lines.append(t("cmp_no_derailed"))
    else:
        lines.append(t("cmp_intro"))
        if _num(step) is not None:
            lines.append(t("cmp_caveat", step=q(step), tol=q(data.get("tolerance"))))
        if len(d.get("crossings") or []) > 1:
            lines.append(t("cmp_not_monotonic", n=L.num(len(d["crossings"]), 0)))
    answers_text = []
    for a in answers:
        status = a.get("status")
        key = {"bracketed": "cmp_ans_bracketed", "not_violated": "cmp_ans_not_violated",
               "violated_at_low": "cmp_ans_at_low"}.get(str(status), "cmp_ans_undetermined")
        answers_text.append(t(key, criterion=_crit_label(str(a.get("criterion")), L),
                              x=span(a), low=q(low), high=q(high),
                              reason=reason(a.get("reason"))))
    return {"title": t("cmp_sec"), "rows": rows, "lines": lines, "answers": answers_text,
            "loud": [r["text"] for r in rows if r["state"] == "fail" and r["text"]]}


def _evaluation_state(e: dict) -> tuple[str, str | None]:
    """The state of one evaluation of a search and its reason: its ``state`` (search.json
    since the run verdict exists), else a failed run is undetermined, ``violated`` decides
    the rest."""
    state = e.get("state")
    if state in STATES:
        return state, e.get("reason")
    if e.get("status") != "done":
        return "undetermined", e.get("error")
    return ("violated" if e.get("violated") else "satisfied"), None


def build_search_context(folder: str | Path, lang: Lang, *, command: str, report_date,
                         case_file: str | None = None) -> dict:  # noqa: ARG001
    """Everything ``search.html.j2`` shows for a folder of ``railforce critical``."""
    import railforce

    folder = Path(folder)
    data, sha = _read_manifest(folder / SEARCH_MANIFEST, "search")
    t, L = lang.t, lang
    unit = str(data.get("unit") or "-")
    parameter = str(data.get("parameter", "?"))
    criterion = str(data.get("criterion", "any"))

    def q(v: Any) -> str:
        return quantity(_num(v), unit, L) if _num(v) is not None else "–"

    crit_label = _crit_label(criterion, L)
    answers = [a for a in data.get("criteria") or [] if isinstance(a, dict)]
    several = len(answers) > 1
    p_title = parameter_title(parameter, None, L)
    evaluations = sorted((e for e in data.get("evaluations") or [] if isinstance(e, dict)),
                         key=lambda e: _num(e.get("value")) or 0.0)
    summary = next((s for s in (_case_summary(folder, e.get("case_id")) for e in evaluations
                                if e.get("status") == "done") if s), None) or {}
    case_info = summary.get("case", {}) or {}
    title = {
        "case": t("sr_title", parameter=p_title, criterion=crit_label if not several else
                  "; ".join(_crit_label(str(a.get("criterion")), L) for a in answers)),
        "investigator": case_info.get("investigator") or t("not_stated"),
        "date": L.date(report_date),
        "version": f"{data.get('railforce_version', '?')} / {railforce.__version__}",
        "sha256": sha, "folder": str(folder.resolve()), "vehicle": case_info.get("vehicle", ""),
        "base": str(data.get("base") or "–"),
        "base_title": base_title(case_info.get("name", "")) or "–",
        "notes": "", "hash_warning": None,
    }

    # -- the answer: an evaluation that is not satisfied is never safe
    status = data.get("status")
    low, high, tol = data.get("low"), data.get("high"), data.get("tolerance")
    passing, violating = data.get("passing"), data.get("violating")
    upper, upper_state = data.get("upper"), data.get("upper_state")
    if upper is None:
        upper = violating
    width = data.get("width")
    if width is None and _num(passing) is not None and _num(upper) is not None:
        width = abs(float(upper) - float(passing))
    states = [_evaluation_state(e) for e in evaluations]
    open_evals = [(e, st) for e, st in zip(evaluations, states, strict=True)
                  if st[0] == "undetermined"]
    reason_of = (lambda e: first_reason(  # noqa: E731
        e.get("reason") or e.get("error") or t("b_reason_unknown"), "search.json", L))
    upper_ev = next((e for e, _ in open_evals if _num(e.get("value")) is not None
                     and _num(upper) is not None
                     and abs(float(e["value"]) - float(upper)) <= 1e-12 * max(
                         1.0, abs(float(upper)))), None)
    if status == "bracketed":
        answer = t("sr_bracketed", parameter=p_title, passing=q(passing),
                   violating=q(upper), width=q(width), tol=q(tol),
                   iterations=L.num(data.get("iterations"), 0))
        state = "fail"
    elif status == "not_violated" and not open_evals:
        answer, state = t("sr_not_violated", parameter=p_title, low=q(low), high=q(high)), \
            "pass"
    elif status == "not_violated":  # a search that did not count its undetermined runs
        answer = t("sr_undetermined_evals", parameter=p_title, low=q(low), high=q(high),
                   k=L.num(len(open_evals), 0), n=L.num(len(evaluations), 0),
                   values=", ".join(q(e.get("value")) for e, _ in open_evals[:LIST_AT_MOST])
                   + ("" if len(open_evals) <= LIST_AT_MOST else
                      " " + t("b_and_more", n=len(open_evals) - LIST_AT_MOST)),
                   first=q(open_evals[0][0].get("value")))
        state = "undetermined"
    elif status == "violated_at_low":
        answer, state = t("sr_violated_at_low", parameter=p_title, low=q(violating if
                                                                         violating is not None
                                                                         else low)), "fail"
    elif upper_state == "undetermined" and _num(passing) is not None:
        answer = t("sr_bracket_undetermined", parameter=p_title, passing=q(passing),
                   upper=q(upper), reason=reason_of(upper_ev) if upper_ev else
                   first_reason(data.get("reason") or t("b_reason_unknown"), "search.json", L))
        state = "undetermined"
    elif upper_state == "undetermined":
        answer = t("sr_undetermined_at_low", parameter=p_title, low=q(upper if upper is not None
                                                                      else low),
                   reason=reason_of(upper_ev) if upper_ev else
                   first_reason(data.get("reason") or t("b_reason_unknown"), "search.json", L))
        state = "undetermined"
    elif passing is not None and upper is not None:
        answer, state = t("sr_undetermined_iter", iterations=L.num(data.get("iterations"), 0),
                          passing=q(passing), violating=q(upper), tol=q(tol)), "undetermined"
    else:
        answer, state = t("sr_undetermined_failed"), "undetermined"
    if several:  # the top level is the first criterion's answer: say whose
        answer = f"{crit_label}: {answer}"
    scan = int(_num(data.get("scan")) or 0)
    step = ((float(high) - float(low)) / (scan - 1) if scan > 1 and _num(low) is not None
            and _num(high) is not None else None)
    lines = []
    if open_evals:
        lines.append(t("sr_not_satisfied", items="; ".join(
            f"{q(e.get('value'))}: {reason_of(e)}" for e, _ in open_evals[:LIST_AT_MOST])
            + ("" if len(open_evals) <= LIST_AT_MOST else
               "; " + t("b_and_more", n=len(open_evals) - LIST_AT_MOST))))
    n_creep = sum(1 for e in evaluations if _flag(e.get("creep_above_friction")))
    done_evals = [e for e in evaluations if e.get("status") == "done"]
    base_id = next((e.get("case_id") for e in done_evals), None)
    law, sat, n_assumed, n_total = _assumptions(folder, base_id)
    lines.append(t(
        "sr_rests", law=_law(law, L), saturation=_sat(sat, L),
        params=(t("b_answer_params", a=L.num(n_assumed, 0), n=L.num(n_total, 0))
                if n_total else t("b_answer_params_unknown")),
        creep=(t("b_answer_creep", k=L.num(n_creep, 0), n=L.num(len(done_evals), 0))
               if n_creep else t("b_answer_creep_none"))))
    # the deciding evaluations that left the model's range (search.json validity), as the
    # command line warns: a validity event is a violation or undetermined, never a pass
    for g in ((data.get("validity") or {}).get("governing") or []):
        ev = g.get("first_event") if isinstance(g, dict) else None
        if not isinstance(g, dict) or g.get("model_valid") is not False or \
                not isinstance(ev, dict):
            continue
        key = f"ev_short_{ev.get('kind')}"
        where = ", ".join(t(str(ev[k])) if k == "wheel" and str(ev[k]) in TEXTS
                          else str(ev[k]) for k in ("wheelset", "wheel") if ev.get(k))
        lines.append(t("sr_outside_range", role=t(f"sr_role_{g.get('role')}")
                       if f"sr_role_{g.get('role')}" in TEXTS else str(g.get("role")),
                       value=q(g.get("value")),
                       event=(f"{t(key) if key in TEXTS else ev.get('kind')} "
                              f"{L.qty(_num(ev.get('x_m')), 'm', 1)}"
                              + (f" ({where})" if where else ""))))
    lines.append(t("sr_caveat", scan=L.num(scan, 0), step=q(step),
                   per=L.num(_num(data.get("per_iteration")), 0)))
    crossings = []
    for c in data.get("crossings") or []:
        if not isinstance(c, dict):
            continue
        change = str(c.get("change", ""))
        a, _, b = change.partition("->")
        if change == "pass->violated":
            crossings.append(t("sr_change_pv", a=q(c.get("from")), b=q(c.get("to"))))
        elif change == "violated->pass":
            crossings.append(t("sr_change_vp", a=q(c.get("from")), b=q(c.get("to"))))
        else:
            words = {"pass": t("lg_satisfied"), "violated": t("lg_violated"),
                     "undetermined": t("sr_eval_undetermined")}
            crossings.append(t("sr_change", a=q(c.get("from")), b=q(c.get("to")),
                               before=words.get(a, a), after=words.get(b, b)))
    if len(crossings) > 1:
        lines.append(t("sr_not_monotonic", n=L.num(len(crossings), 0)))
    n_failed = sum(1 for e in evaluations if e.get("status") != "done")
    if n_failed:
        lines.append(t("sr_failed_evals_counted", n=L.num(n_failed, 0)))

    # -- the evaluations
    rows = []
    for e, (st_name, _) in zip(evaluations, states, strict=True):
        if e.get("status") != "done":
            result, st = t("sr_eval_failed"), "undetermined"
        elif st_name == "violated":
            result, st = t("failed"), "fail"
        elif st_name == "undetermined":
            result, st = t("undetermined"), "undetermined"
        else:
            result, st = t("passed"), "pass"
        gov = e.get("governing")
        if gov:
            name = CriterionName.parse(str(gov))
            where = name.where(L)
            governing = (f"{_short(name.kind, L)}, {where}" if criterion == "any" else where)
        else:
            governing = "–"
        it = e.get("iteration")
        note = (e.get("error") or "") if e.get("status") != "done" else (
            e.get("reason") or "" if st_name != "satisfied" else "")
        ev = e.get("first_event")
        if not isinstance(ev, dict) and e.get("first_event_kind"):
            ev = {"kind": e.get("first_event_kind"), "x_m": _num(e.get("first_event_x_m"))}
        a_x, b_x = _num(e.get("evaluated_from_x_m")), _num(e.get("evaluated_to_x_m"))
        validity = [f"{L.num(a_x, 1)} … {L.qty(b_x, 'm', 1)}"
                    if a_x is not None and b_x is not None else "–"]
        if isinstance(ev, dict) and ev.get("kind"):
            key = f"ev_short_{ev.get('kind')}"
            validity.append(f"{t(key) if key in TEXTS else ev.get('kind')} "
                            f"{L.qty(_num(ev.get('x_m')), 'm', 1)}")
        if _flag(e.get("creep_above_friction")):
            validity.append("> μQ")
        rows.append({"value": q(e.get("value")), "result": result, "state": st,
                     "validity": validity, "states": [],
                     "margin": L.pct(_num(e.get("margin")), 1, sign=True)
                     if _num(e.get("margin")) is not None else "–",
                     "governing": governing or "–",
                     "iteration": t("sr_scan_iteration") if it == 0 else L.num(_num(it), 0),
                     "case_id": str(e.get("case_id") or "–"),
                     "error": (cut(note, "search.json", L, 500) if e.get("status") != "done"
                               else first_reason(note, "search.json", L))})
    fig = None
    pts = [(float(e["value"]), float(e["margin"]) * 100, st[0])
           for e, st in zip(evaluations, states, strict=True)
           if e.get("status") == "done" and _num(e.get("margin")) is not None
           and _num(e.get("value")) is not None]
    if pts:
        x_label = f"{p_title} [{L.unit(unit)}]" if unit != "-" else p_title
        series = [
            {"x": [p[0] for p in pts], "y": [p[1] for p in pts], "label": t("ax_margin"),
             "colour": "#777777", "marker": ""},
            {"x": [p[0] for p in pts if p[2] == "satisfied"],
             "y": [p[1] for p in pts if p[2] == "satisfied"],
             "label": t("lg_satisfied"), "colour": "#009E73", "ls": "none", "marker": "o"},
            {"x": [p[0] for p in pts if p[2] == "violated"],
             "y": [p[1] for p in pts if p[2] == "violated"],
             "label": t("lg_violated"), "colour": "#D55E00", "ls": "none", "marker": "s"},
            {"x": [p[0] for p in pts if p[2] == "undetermined"],
             "y": [p[1] for p in pts if p[2] == "undetermined"],
             "label": t("lg_undetermined"), "colour": "#b36b00", "ls": "none", "marker": "D"},
        ]
        series = [s for s in series if s["x"]]
        span = ((float(passing), float(upper), t("lg_bracket"))
                if _num(passing) is not None and _num(upper) is not None else None)
        fig = {"id": "fig-search", "caption": t("sr_fig_margin", parameter=p_title),
               "uri": figures.xy(series, L, x_label=x_label, y_label=t("ax_margin"),
                                 zero_line=t("lg_margin_limit"), span=span)}

    # -- the definition
    fixed = data.get("fixed") or {}
    facts = [("sr_parameter", f"{p_title} ({parameter})" if p_title != parameter
              else parameter), ("sr_criterion", crit_label),
             ("sr_range", f"{q(low)} … {q(high)}"), ("sr_tolerance", q(tol)),
             ("sr_scan", t("sr_scan_text", n=L.num(scan, 0), step=q(step))),
             ("sr_per", L.num(_num(data.get("per_iteration")), 0)),
             ("sr_iterations", L.num(_num(data.get("iterations")), 0)),
             ("sr_evaluations", L.num(len(evaluations), 0)),
             ("sr_fixed", "; ".join(f"{k} = {written(v, L)}" for k, v in fixed.items())
              or t("none")),
             ("b_base", title["base"]), ("b_base_title", title["base_title"]),
             ("sr_wall", L.qty(_num(data.get("wall_time_s")), "s", 1))]

    def raw(v: Any) -> str:
        text = f"{float(v):.12g}"
        return f"{text} {unit}" if unit != "-" else text

    search_cmd = ["railforce", "critical", title["base"], "--vary", parameter]
    if _num(low) is not None and _num(high) is not None:
        search_cmd += ["--from", raw(low), "--to", raw(high)]
    if _num(tol) is not None:
        search_cmd += ["--tol", raw(tol)]
    search_cmd += ["--scan", str(scan), "--per-iteration",
                   str(int(_num(data.get("per_iteration")) or 3))]
    for name in ([str(a.get("criterion")) for a in answers] if several else [criterion]):
        search_cmd += ["--criterion", name]
    for k, v in fixed.items():
        search_cmd += ["--set", f"{k}={v}"]
    search_cmd += ["--out", str(folder)]
    appendix = {"json": compact_json(data),
                "notes": cut_list([str(n) for n in data.get("notes") or []] + [
                    f"{a.get('criterion')}: {n}" for a in (answers if several else [])
                    for n in a.get("notes") or []], "search.json", L),
                "search": shlex.join(search_cmd), "command": command, "versions": _versions(),
                "sim_version": str(data.get("railforce_version", "?"))}
    conservative = (_conservative_section(data, answers, evaluations, summary, L, q, step)
                    if several else None)
    if several:  # every criterion's state in the table of evaluations
        for row, e in zip(rows, evaluations, strict=True):
            row["states"] = []
            for a in answers:
                st = ((e.get("states") or {}).get(str(a.get("criterion"))) or {})
                name = st.get("state")
                row["states"].append({
                    "result": {"satisfied": t("passed"), "violated": t("failed")}.get(
                        name, t("undetermined")) + (" " + t("cmp_by_derailment_short")
                                                    if st.get("decided_by_derailment")
                                                    else ""),
                    "state": {"satisfied": "pass", "violated": "fail"}.get(name,
                                                                           "undetermined"),
                    "margin": L.pct(_num(st.get("margin")), 1, sign=True)
                    if _num(st.get("margin")) is not None else "–"})
    return {"report_warnings": [], "title": title, "conservative": conservative,
            "criteria_labels": [_crit_label(str(a.get("criterion")), L) for a in answers]
            if several else [],
            "answer": {"text": answer, "state": state, "lines": lines,
                       "crossings": crossings},
            "evaluations": rows, "fig": fig,
            "definition": [{"label": t(k), "value": v} for k, v in facts],
            "appendix": appendix, "sha_short": sha[:12]}
