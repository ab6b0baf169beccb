"""Read a result folder of ``railforce simulate``: its files as written, nothing recomputed.

A folder written by :meth:`railforce.results.Result.write` holds ``summary.json``,
``case.resolved.json`` and (unless ``--no-histories``) ``histories.csv``. The report reads
them as they are: the numbers from ``summary.json``, the histories it plots from
``histories.csv`` (:func:`load_stored`, a :class:`StoredRun`), including the directing force
by the formulas (19)-(22), the flanging wheel, each wheelset's track position and the samples
the criteria were evaluated on, which the simulation writes there. No vehicle is assembled, no
:class:`~railforce.results.Result` rebuilt and no formula evaluated: a report made by a newer
railforce shows what the simulation produced.

What is checked before a report is drawn (``docs/report.md``): the folder against its
``manifest.json`` (:func:`check_folder`), ``summary.json`` for every key the report reads
(:func:`check_summary`), and the rows of ``histories.csv`` against the evaluated stretch of
``summary.json`` (:func:`stored_data_problems`, run by :func:`load_stored`).
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from railforce.errors import CaseError, Problem, RailforceError
from railforce.outputs import ManifestProblem, verify_manifest
from railforce.results import CLIMB_FIELDS, CURVE_FIELDS, HISTORY_FIELDS, WHEELS

SUMMARY = "summary.json"
HISTORIES = "histories.csv"
RESOLVED_CASE = "case.resolved.json"
BATCH_MANIFEST = "batch.json"      #: railforce.batch.MANIFEST
SEARCH_MANIFEST = "search.json"    #: railforce.batch.SEARCH_MANIFEST


class ReportError(RailforceError, ValueError):
    """A result folder cannot be reported on (missing or unreadable files, unknown kind)."""


class FolderError(ReportError, CaseError):
    """A result folder is refused, with every reason (:attr:`problems`): files changed since
    railforce wrote them, no manifest, keys the report needs missing from ``summary.json``."""


@dataclass
class RunFolder:
    """The files of one ``simulate`` result folder, read but not yet interpreted.

    Attributes
    ----------
    path : the folder
    summary : ``summary.json`` as a dict
    case_dump : ``case.resolved.json`` as a dict (values in SI)
    case : the :class:`railforce.case.ResolvedCase` read back from ``case_dump``
    has_histories : whether ``histories.csv`` exists
    """

    path: Path
    summary: dict
    case_dump: dict
    case: object
    has_histories: bool
    #: where histories.csv disagrees with summary.json (set by :func:`load_stored`; see
    #: :func:`stored_data_problems`)
    stored_problems: list[tuple[str, dict]] = field(default_factory=list)

    @property
    def hash_matches(self) -> bool:
        """True if ``case.resolved.json`` hashes to the sha256 that ``summary.json`` records:
        the two files belong to the same run and were not edited since."""
        return dump_sha256(self.case_dump) == self.summary.get("case", {}).get("sha256")


def _read_json(path: Path) -> dict:
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ReportError(f"{path}: not found (is {path.parent} a result folder of "
                          "'railforce simulate'?)") from None
    except (OSError, ValueError) as error:
        raise ReportError(f"{path}: cannot be read as JSON: {error}") from None


def dump_sha256(case_dump: dict) -> str:
    """The sha256 of a stored resolved case, as :func:`railforce.case.case_sha256` computes it
    (canonical JSON: sorted keys, no spaces). Hashing the stored dump itself, not a model
    read back from it, keeps the check valid for folders written before a field was added."""
    text = json.dumps(case_dump, sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def folder_kind(folder: str | Path) -> str:
    """What wrote a result folder: ``"simulate"`` (``summary.json`` and
    ``case.resolved.json``), ``"batch"`` (``batch.json`` of kind ``batch``, from
    ``railforce batch``) or ``"search"`` (``search.json`` of kind ``search``, from
    ``railforce critical``).

    Raises :class:`ReportError` for a folder railforce cannot report on.
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise ReportError(f"{folder}: not a folder")
    if (folder / SUMMARY).is_file() and (folder / RESOLVED_CASE).is_file():
        return "simulate"  # its contents are checked by read_folder, with what is missing
    for name, kind in ((BATCH_MANIFEST, "batch"), (SEARCH_MANIFEST, "search"),
                       ("uncertainty.json", "uncertainty")):
        if (folder / name).is_file():
            data = _read_json(folder / name)
            if isinstance(data, dict) and data.get("kind") == kind:
                if kind == "search" and data.get("complete") is False:
                    raise ReportError(  # a killed or failed search: no answer (docs/batch.md)
                        f"{folder}: an incomplete critical search ({SEARCH_MANIFEST} says "
                        f"\"complete\": false: {data.get('reason') or 'killed or failed'}); "
                        "there is no answer to report")
                return kind
    if any((folder / n).is_file() for n in ("evaluations.csv", "evaluations.partial.csv")):
        raise ReportError(f"{folder}: an incomplete critical search (its evaluations without "
                          f"{SEARCH_MANIFEST}: a search killed or failed before railforce "
                          "marked incomplete searches); "
                          "run the same 'railforce critical' again with this --out to finish it")
    raise ReportError(f"{folder}: not a result folder of 'railforce simulate' ({SUMMARY} "
                      f"and {RESOLVED_CASE}), 'railforce batch' ({BATCH_MANIFEST}) or "
                      f"'railforce critical' ({SEARCH_MANIFEST})")


#: what the report reads from summary.json: key -> type, a nested dict, or a one-element list
#: (every item of that shape); "*" stands for any key. Numbers may be null where the run had
#: no sample. Keys not listed are read with a default when absent.
_NUMBER = "number"
_WHEEL = {k: _NUMBER for k in (
    "creep_force_lateral_max_kN", "creep_force_longitudinal_max_kN", "directing_force_max_kN",
    "wheel_load_min_kN", "wheel_load_max_kN", "y_q_max", "y_q_flange_max",
    "flange_contact_fraction", "creep_to_friction_max")}
SUMMARY_REQUIRED: dict = {
    "case": {"name": str, "sha256": str},
    "solver": dict,
    "evaluation": {"from_x_m": _NUMBER, "samples": _NUMBER},
    "wheelsets": [{
        "name": str, "static_wheel_load_kN": list, "wheels": {"*": _WHEEL},
        **{k: _NUMBER for k in ("frame_force_max_kN", "frame_force_total_max_kN",
                                "creep_force_lateral_max_kN", "creep_force_longitudinal_max_kN",
                                "directing_force_max_kN", "y_q_max")}}],
}
#: lists the report reads when present; each item needs these keys
SUMMARY_ITEMS: dict = {
    "criteria": {"name": str, "value": _NUMBER, "limit": _NUMBER, "margin": _NUMBER,
                 "unit": str, "source": list},
    "directing_force": {"wheelset": str, "simulated_max_kN": _NUMBER, "contact_samples": _NUMBER,
                        "formulas": dict},
    # curved track only (railforce.curving.curve_block); a wheelset with no sample in the
    # curve has only its name and "samples", the others are read with .get
    "curves": {"from_m": _NUMBER, "to_m": _NUMBER, "radius_m": _NUMBER, "hand": str,
               "cant_mm": _NUMBER, "unbalanced_acceleration_m_s2": _NUMBER,
               "cant_deficiency_mm": _NUMBER, "wheelsets": [{"name": str, "samples": _NUMBER}]},
}


def _json_type(value) -> str:
    return {dict: "an object", list: "a list", str: "a string", bool: "true/false",
            type(None): "null"}.get(type(value), "a number")


def _check_shape(value, shape, where: str, out: list[tuple[str, str]]) -> None:
    if isinstance(shape, dict):
        if not isinstance(value, dict):
            out.append((where, f"expected an object, found {_json_type(value)}"))
            return
        for key, sub in shape.items():
            if key == "*":
                for k, v in value.items():
                    _check_shape(v, sub, f"{where}.{k}" if where else k, out)
            elif key not in value:
                out.append((f"{where}.{key}" if where else key,
                            "missing (the report needs it)"))
            else:
                _check_shape(value[key], sub, f"{where}.{key}" if where else key, out)
    elif isinstance(shape, list):
        if not isinstance(value, list) or not value:
            out.append((where, f"expected a non-empty list, found {_json_type(value)}"
                        + (" (empty)" if value == [] else "")))
            return
        for i, item in enumerate(value):
            _check_shape(item, shape[0], f"{where}[{i}]", out)
    elif shape == _NUMBER:
        if value is not None and (isinstance(value, bool) or not isinstance(value, int | float)):
            out.append((where, f"expected a number, found {_json_type(value)}"))
    elif not isinstance(value, shape):
        expected = {str: "a string", dict: "an object", list: "a list"}[shape]
        out.append((where, f"expected {expected}, found {_json_type(value)}"))


#: the quasi-static / extreme pairs of a wheelset in a curve (railforce.curving.curve_block);
#: outer_y_q is null when the outer wheel had no finite Y/Q in the curve
CURVE_PAIRS = ("guiding_force_kN", "outer_y_q", "outer_wheel_load_kN", "inner_wheel_load_kN",
               "inner_unloading", "lateral_shift_outward_mm", "angle_of_attack_mrad")


def _curve_wheelset_problems(curves: list) -> list[tuple[str, str]]:
    """The pairs of every wheelset with samples in a curve: each an object with a number (or
    null) as ``quasi_static`` and ``extreme``."""
    found: list[tuple[str, str]] = []
    pair = {"quasi_static": _NUMBER, "extreme": _NUMBER}
    for k, curve in enumerate(curves):
        wheelsets = curve.get("wheelsets") if isinstance(curve, dict) else None
        for i, ws in enumerate(wheelsets if isinstance(wheelsets, list) else []):
            if not isinstance(ws, dict) or not ws.get("samples"):
                continue
            for name in CURVE_PAIRS:
                if name == "outer_y_q" and ws.get(name, 0) is None:
                    continue
                _check_shape(ws.get(name), pair, f"curves[{k}].wheelsets[{i}].{name}", found)
    return found


def check_summary(summary, path: str | Path) -> list[Problem]:
    """What the report needs from ``summary.json`` and does not find there (a hand-edited or
    foreign file): one :class:`~railforce.errors.Problem` per missing or mistyped key."""
    found: list[tuple[str, str]] = []
    _check_shape(summary, SUMMARY_REQUIRED, "", found)
    if isinstance(summary, dict):
        for key, item in SUMMARY_ITEMS.items():
            value = summary.get(key, [])
            if key == "curves" and value is None:  # straight track
                continue
            if not isinstance(value, list):
                found.append((key, f"expected a list, found {_json_type(value)}"))
                continue
            for i, entry in enumerate(value):
                _check_shape(entry, item, f"{key}[{i}]", found)
            if key == "curves":
                found += _curve_wheelset_problems(value)
            if key == "criteria":
                for i, entry in enumerate(value):
                    if isinstance(entry, dict) and "passed" not in entry \
                            and "state" not in entry:
                        found.append((f"{key}[{i}].passed", "missing (the report needs it)"))
    return [Problem(str(path), None, where, message) for where, message in found]


def check_folder(folder: str | Path, kind: str) -> list[ManifestProblem]:
    """The folder's files against its ``manifest.json`` (:func:`railforce.outputs.verify_manifest`).

    A ``simulate`` folder must have a manifest covering the files the report reads; so must a
    batch or search folder (its own files and, through their manifests, every case folder
    under ``cases/``, failed cases included). Folders written by railforce < 0.3 have no
    manifest and are refused unless the report is asked to allow it.
    """
    folder = Path(folder)
    if kind == "simulate":
        return verify_manifest(folder, required=(SUMMARY, RESOLVED_CASE, HISTORIES))
    table = {"batch": "results.csv", "uncertainty": "samples.csv"}.get(kind, "evaluations.csv")
    head = {"batch": BATCH_MANIFEST, "uncertainty": "uncertainty.json"}.get(kind,
                                                                          SEARCH_MANIFEST)
    problems = verify_manifest(folder, required=(head, table))
    seen = {(p.path, p.kind) for p in problems}
    cases = folder / "cases"
    if cases.is_dir():
        for case in sorted(cases.iterdir()):
            if case.is_dir() and not case.name.startswith("."):
                for p in verify_manifest(case, required=(RESOLVED_CASE,)):
                    if (p.path, p.kind) not in seen:
                        seen.add((p.path, p.kind))
                        problems.append(p)
    return problems


def read_folder(folder: str | Path) -> RunFolder:
    """Read ``summary.json`` and ``case.resolved.json`` of a ``simulate`` folder.

    Raises :class:`FolderError` naming every key the report needs and ``summary.json`` lacks
    (:func:`check_summary`), :class:`ReportError` for a file that is not JSON.
    """
    from pydantic import ValidationError

    from railforce.case import ResolvedCase

    folder = Path(folder)
    summary = _read_json(folder / SUMMARY)
    problems = check_summary(summary, folder / SUMMARY)
    if problems:
        raise FolderError(problems)
    dump = _read_json(folder / RESOLVED_CASE)
    if not isinstance(dump, dict):
        raise FolderError([Problem(str(folder / RESOLVED_CASE), None, "",
                                   f"expected a JSON object, found {_json_type(dump)}")])
    try:
        case = ResolvedCase.from_dump(dump)
    except ValidationError as error:
        raise ReportError(f"{folder / RESOLVED_CASE}: not a resolved case of this railforce "
                          f"version ({error.error_count()} problems; first: "
                          f"{error.errors()[0]['msg']})") from None
    return RunFolder(folder, summary, dump, case, (folder / HISTORIES).is_file())


def read_histories(path: str | Path) -> dict[str, np.ndarray]:
    """The columns of a ``histories.csv``: header name -> 1-D float array."""
    path = Path(path)
    try:
        with open(path, encoding="utf-8") as fh:
            header = fh.readline().strip().split(",")
            data = np.loadtxt(fh, delimiter=",", ndmin=2)
    except (OSError, ValueError) as error:
        raise ReportError(f"{path}: cannot be read: {error}") from None
    if data.shape[1] != len(header):
        raise ReportError(f"{path}: {len(header)} column names but {data.shape[1]} columns")
    return {name: data[:, k] for k, name in enumerate(header)}


def stored_data_problems(summary: dict, t: np.ndarray) -> list[tuple[str, dict]]:
    """Where the rows of ``histories.csv`` (their times ``t``) disagree with the evaluated
    stretch ``summary.json`` records: the number of samples in it and the times of its first
    and last sample. Each problem is ``(text key, values)`` for :mod:`railforce.report.i18n`
    (``stored_rows``, ``stored_no_row_first``, ``stored_no_row_last``); an empty list if they
    agree. A cut or foreign ``histories.csv`` does not."""
    ev = summary.get("evaluation") or {}
    t0, t1, samples = ev.get("from_t_s"), ev.get("to_t_s"), ev.get("samples")
    if t0 is None or t1 is None or samples is None:
        return []
    tol = 2e-8 * max(abs(float(t1)), 1e-3)  # the CSV keeps 9 significant digits
    inside = int(np.count_nonzero((t >= t0 - tol) & (t <= t1 + tol)))
    last = float(t[-1]) if t.size else float("nan")
    problems = []
    if inside != int(samples):
        problems.append(("stored_rows", {"n": inside, "m": int(samples), "t0": float(t0),
                                         "t1": float(t1), "last": last}))
    for key, ref in (("stored_no_row_first", t0), ("stored_no_row_last", t1)):
        if t.size == 0 or np.min(np.abs(t - ref)) > tol:
            problems.append((key, {"t": float(ref)}))
    return problems


def stored_problem_text(problem: tuple[str, dict], lang=None) -> str:
    """One problem of :func:`stored_data_problems` as a sentence (English by default)."""
    from railforce.report.i18n import Lang

    lang = lang or Lang("en")
    key, v = problem
    def time(x: float) -> str:  # 6 significant digits, no trailing zeros
        text = f"{x:.6g}"
        return lang.num(x, len(text.split(".")[1]) if "." in text and "e" not in text else 0)

    values = {k: (lang.num(x, 0) if k in ("n", "m") else time(x)) for k, x in v.items()}
    return lang.t(key, **values)


def _column(cols: dict[str, np.ndarray], name: str, path: Path) -> np.ndarray:
    try:
        return cols[name]
    except KeyError:
        raise ReportError(f"{path}: column '{name}' is missing") from None


@dataclass(frozen=True, eq=False)
class StoredFormulas:
    """The directing force of one wheelset by (19)-(22) as ``histories.csv`` stores it, on the
    samples the criteria were evaluated on [N] (the columns of
    :meth:`railforce.results.Result.history_columns`)."""

    wheelset: str
    side: np.ndarray  #: +1 left flange in contact, -1 right, 0 none
    contact: np.ndarray  #: side != 0
    simulated: np.ndarray  #: the simulated directing force of the flanging wheel
    flanging_load: np.ndarray  #: Q of the flanging wheel
    formulas: dict[str, np.ndarray]  #: eq19 ... eq22
    #: per formula, its largest value in flange contact over the whole window after the run-in
    #: (what summary.json's ``directing_force[].formulas.*.maximum_kN`` records, in N): a
    #: check of the stored files against each other
    window_maxima: dict[str, float]


@dataclass(frozen=True, eq=False)
class StoredRun:
    """The histories of a ``simulate`` folder, as written: what the report's plots show.

    Read from ``histories.csv`` and ``summary.json`` only; nothing is recomputed (no vehicle
    is assembled, no formula evaluated). Arrays as in :class:`railforce.results.Histories`:
    ``histories`` holds every field of :data:`railforce.results.HISTORY_FIELDS` and
    ``rail_lateral``, ``rail_vertical`` (n, nws, 2) under every wheelset; ``positions`` (n, nws)
    the track position of each wheelset; ``window`` the samples after the run-in;
    ``criteria_mask`` the samples the criteria were evaluated on; ``formulas`` (19)-(22) on
    those samples.
    """

    t: np.ndarray
    x: np.ndarray
    coordinate_names: list[str]
    histories: dict[str, np.ndarray]
    wheelsets: list[str]
    positions: np.ndarray
    window: np.ndarray
    criteria_mask: np.ndarray
    formulas: tuple[StoredFormulas, ...]
    summary: dict
    speed: float
    output_step: float
    #: curved track only (None on straight track): the columns of
    #: :data:`railforce.results.CURVE_FIELDS` per wheelset (n, nws), as written: curvature
    #: [1/m, + left], roll of the track plane by the cant [rad, + left rail up], unbalanced
    #: lateral acceleration [m/s^2, + cant deficiency]
    curvature: np.ndarray | None = None
    cant_angle: np.ndarray | None = None
    unbalanced_acceleration: np.ndarray | None = None
    #: summary.json's ``curves`` block (one entry per circular curve; empty on straight track)
    curves: list = field(default_factory=list)
    #: the cant base of the resolved case [m] (cant in mm = roll angle x base, as
    #: railforce.curving writes ``cant_mm``)
    cant_base: float | None = None
    #: the transitions of the resolved case's ``track.alignment``: (from, to) track positions
    #: [m], as specified (the stored curvature is not exactly zero on a tangent)
    transitions: list = field(default_factory=list)
    #: the free coordinates as written ("ws1.y" -> (n,) [m, rad]; counted from the static
    #: state), for the climb model's cross-sections (railforce.climb.section)
    coordinates: dict = field(default_factory=dict)


def alignment_stretches(alignment) -> list[tuple[str, float, float]]:
    """Every section of a ``track.alignment`` (the resolved case) as ``(type, from, to)`` in
    track position [m]: ``start`` plus the lengths before it, as the case file specifies."""
    out, s = [], float(alignment.start)
    for sec in alignment.sections:
        out.append((sec.type, s, s + float(sec.length)))
        s += float(sec.length)
    return out


def load_stored(folder: str | Path, run: RunFolder | None = None) -> StoredRun:
    """The histories of a ``simulate`` folder (:class:`StoredRun`), as written.

    ``run``: the folder already read by :func:`read_folder` (read here when omitted). A
    ``histories.csv`` without a column the report draws (written by a railforce that did not
    store the formulas (19)-(22)) is refused, naming the column: the report shows what the
    simulation wrote, never a recomputation.
    """
    from railforce.results import CRITERIA_STRETCH_COLUMN, FORMULA_COLUMNS

    run = run or read_folder(folder)
    path = run.path / HISTORIES
    if not run.has_histories:
        raise ReportError(f"{path}: not found; the report needs the histories (simulate "
                          "without --no-histories)")
    cols = read_histories(path)
    summary = run.summary
    wheelsets = [w["name"] for w in summary["wheelsets"]]
    histories: dict[str, np.ndarray] = {}
    for hname, (_, unit, _) in HISTORY_FIELDS.items():
        if f"{wheelsets[0]}.{hname}_{unit}" in cols:
            histories[hname] = np.column_stack(
                [_column(cols, f"{ws}.{hname}_{unit}", path) for ws in wheelsets])
        else:
            histories[hname] = np.stack(
                [np.column_stack([_column(cols, f"{ws}.{side}.{hname}_{unit}", path)
                                  for side in WHEELS]) for ws in wheelsets], axis=1)
    x = _column(cols, "x_m", path)
    t = _column(cols, "t_s", path)
    run.stored_problems = stored_data_problems(summary, t)
    samples = (summary.get("evaluation") or {}).get("samples") or 0
    from_x = float(summary["evaluation"]["from_x_m"])
    if samples and not np.any(x >= from_x - 1e-6):
        ev = summary["evaluation"]
        raise ReportError(
            f"{path}: none of its rows lies in the evaluated stretch (x >= {ev['from_x_m']:.6g} "
            f"m, from t = {ev.get('from_t_s') or 0:.6g} s; {samples} samples in {SUMMARY}); its "
            f"last row is at t = {t[-1] if t.size else 0:.6g} s: the file is cut or belongs to "
            "another run, and no report can be drawn from it")
    for plane in ("lateral", "vertical"):
        histories[f"rail_{plane}"] = np.stack(
            [np.column_stack([_column(cols, f"{ws}.rail_{side}.{plane}_m", path)
                              for side in WHEELS]) for ws in wheelsets], axis=1)
    positions = np.column_stack([_column(cols, f"{ws}.position_m", path) for ws in wheelsets])
    mask = _column(cols, CRITERIA_STRETCH_COLUMN, path) > 0.5
    window = x >= from_x - 1e-9
    formulas = []
    for ws in wheelsets:
        side = np.rint(_column(cols, f"{ws}.flanging_side_-", path)).astype(int)
        eq = {k: _column(cols, f"{ws}.{name}", path) for k, name in FORMULA_COLUMNS.items()}
        formulas.append(StoredFormulas(
            wheelset=ws, side=side[mask], contact=side[mask] != 0,
            simulated=_column(cols, f"{ws}.directing_force_flanging_N", path)[mask],
            flanging_load=_column(cols, f"{ws}.wheel_load_flanging_N", path)[mask],
            formulas={k: v[mask] for k, v in eq.items()},
            window_maxima={k: float(np.max(np.where(side[window] != 0, v[window], 0.0),
                                           initial=0.0)) for k, v in eq.items()}))
    # the free coordinates: the columns between x_m and the first force history, as
    # Histories.history_columns writes them
    names = list(cols)
    first = names.index(f"{wheelsets[0]}.frame_force_N") if \
        f"{wheelsets[0]}.frame_force_N" in names else 2
    coords = [n.rsplit("_", 1)[0] for n in names[2:first]]
    # contact.model: climb: the per-wheel climb histories, those the run wrote
    for hname, (unit, _) in CLIMB_FIELDS.items():
        if f"{wheelsets[0]}.L.{hname}_{unit}" in cols:
            histories[hname] = np.stack(
                [np.column_stack([_column(cols, f"{ws}.{side}.{hname}_{unit}", path)
                                  for side in WHEELS]) for ws in wheelsets], axis=1)
    curves = summary.get("curves") or []
    curve_columns: dict[str, np.ndarray] = {}
    if curves:  # a curved case must have stored its track geometry: refused otherwise
        for hname, (unit, _) in CURVE_FIELDS.items():
            curve_columns[hname] = np.column_stack(
                [_column(cols, f"{ws}.{hname}_{unit}", path) for ws in wheelsets])
    return StoredRun(
        t=t, x=x, coordinate_names=coords, histories=histories, wheelsets=wheelsets,
        positions=positions, window=window, criteria_mask=mask,
        formulas=tuple(formulas), summary=summary,
        speed=float(summary["case"].get("speed_m_s", run.case.speed)),
        output_step=float(summary["solver"]["output_step_s"]),
        curvature=curve_columns.get("curvature"), cant_angle=curve_columns.get("cant_angle"),
        unbalanced_acceleration=curve_columns.get("unbalanced_acceleration"),
        curves=list(curves), cant_base=float(run.case.track.cant_base) if curves else None,
        transitions=[(a, b) for kind, a, b in alignment_stretches(run.case.track.alignment)
                     if kind == "transition"] if curves else [],
        coordinates={c: cols[n] for c, n in zip(coords, names[2:first], strict=True)})
