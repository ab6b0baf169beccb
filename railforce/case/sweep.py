"""Sweep files: many cases from one base case, validated like case files.

A sweep file (YAML, read with the same safe reader as case files) names a **base** case (a
path next to the sweep file, or the case written inline) or a list of **case files** (paths or
globs), and what to vary:

* ``grid``: parameter -> values; every combination is a case (a cartesian product);
* ``points``: a list of parameter -> value mappings, one case each;
* ``scenarios``: named sets of changes ("failed dampers"), each combined with every point.

A parameter is a shortcut (``speed``, ``amplitude``, ``wavelength``, ``phase``; the last three
set every irregularity of the base case) or a dotted path into the case file:
``contact.creep_gamma``, ``track.irregularities.0.amplitude``, ``track.irregularities.*.phase``
(``*``: every item of a list), ``vehicle.overrides."element_types.primary.stiffness.y"`` (a
vehicle override; the quotes are optional after ``vehicle.overrides.``). Values are written as
in case files: quantity strings with units, plain numbers for dimensionless values.

:func:`load_sweep` returns a :class:`SweepPlan`: every case resolved (SI values, vehicle
loaded) and identified by its sha256, or a :class:`~railforce.errors.CaseError` listing every
problem of the sweep file and of the cases it generates, each with its file, line and field
path (a bad value is reported at its line in the sweep file). The format is documented in
``docs/batch.md``.

The number of cases is counted from the sweep's structure (bases x grid points or points x
scenarios) **before** anything is expanded: every generated case is resolved (its vehicle
loaded, its measured files read) and held in memory, about 10-50 ms and 80 kB per case for
the DPKr-2, so a sweep above ``max_cases`` (default :data:`DEFAULT_MAX_CASES`) is refused
with its count at once instead of after minutes.
"""

from __future__ import annotations

import copy
import glob as _glob
import hashlib
import itertools
import json
import math
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import (
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Discriminator,
    Field,
    Tag,
    ValidationError,
    model_validator,
)
from pydantic_core import PydanticCustomError

from railforce.case.loader import resolve_case, validation_problems
from railforce.case.models import (
    PROFILE_CONTACT_UNUSED,
    FieldProblems,
    ResolvedCase,
    SourceText,
    Title,
)
from railforce.case.units import (
    SI_UNIT,
    Force,
    QuantityError,
    Time,
    describe_input,
    kind_of_unit,
    parse_quantity,
    split_quantity,
)
from railforce.case.yamlio import line_of, read_yaml_file
from railforce.errors import CaseError, Problem

__all__ = [
    "DEFAULT_MAX_CASES", "MAX_CASES", "SHORTCUTS", "BaseCase", "CaseCount", "Sweep",
    "SweepCase", "SweepParameter", "SweepPlan",
    "count_cases", "expand_cases", "load_plan", "load_sweep", "parse_parameter",
    "sweep_from_case_files", "sweep_from_data", "value_si",
]

MAX_CASES = 20_000  #: most values one grid axis, points list or cases list may hold
#: most cases a sweep may generate unless asked for more (``railforce batch --max-cases``):
#: expanding resolves and holds every case before anything runs (a 19,600-case sweep took
#: 181 s and 1.7 GB to expand)
DEFAULT_MAX_CASES = 5_000

#: Parameter shortcuts and the case-file paths they set (``*``: every item of the list).
SHORTCUTS: dict[str, tuple[str, ...]] = {
    "speed": ("speed",),
    "amplitude": ("track", "irregularities", "*", "amplitude"),
    "wavelength": ("track", "irregularities", "*", "wavelength"),
    "phase": ("track", "irregularities", "*", "phase"),
}

Path_ = tuple[str | int, ...]


# -- the sweep file model ------------------------------------------------------------------

class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, strict=True)


def _scalar(value: Any) -> Any:
    if isinstance(value, bool) or not isinstance(value, str | int | float):
        raise PydanticCustomError("rf_sweep_value", "{msg}", {
            "msg": "expected a value as in a case file (a quantity string such as '30 m/s', "
                   f"or a plain number), got {describe_input(value)}"})
    return value


#: One value of a parameter: a quantity string (``"30 m/s"``) or a plain number.
Value = Annotated[str | float | int, BeforeValidator(_scalar)]


class ValueRange(_Strict):
    """Evenly spaced values from ``from`` to ``to`` (both included): ``count`` values, or
    every ``step``."""

    from_: Value = Field(alias="from", description="First value, e.g. '0 m/s'.")
    to: Value = Field(description="Last value, in the unit of 'from', e.g. '50 m/s'.")
    count: int | None = Field(None, ge=2, le=MAX_CASES,
                              description="Number of values, 'from' and 'to' included.")
    step: Value | None = Field(None, description="Spacing of the values, in the unit of "
                                                 "'from'; 'to' is included if it falls on it.")

    @model_validator(mode="after")
    def _one_of(self) -> ValueRange:
        if (self.count is None) == (self.step is None):
            raise FieldProblems([((), "give exactly one of count and step")])
        return self


def _values_kind(value: Any) -> str:
    return "range" if isinstance(value, dict) else "list"


#: The values of a grid parameter: a list, or a range (a mapping with from, to, count|step).
Values = Annotated[
    Annotated[Annotated[list[Value], Field(min_length=1, max_length=MAX_CASES)], Tag("list")]
    | Annotated[ValueRange, Tag("range")],
    Discriminator(_values_kind)]
_VALUES_TAGS = ("list", "range")

_SCENARIO_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9 _.+-]{0,59}")


class Scenario(_Strict):
    """A named variant: a set of changes applied on top of every point of the sweep."""

    description: str = Field("", max_length=2000, description="What the scenario represents.")
    set: dict[str, Value] = Field(default_factory=dict, max_length=1000, description=(
        "Parameter (shortcut or dotted path, as in grid) -> value."))


class ReferencePoint(_Strict):
    """A published value drawn on a sweep plot for comparison (e.g. the paper's §8 table)."""

    quantity: Literal["frame_force", "creep_force", "directing_force"] = Field(
        description="Which plot: frame force, lateral creep force or directing force.")
    wheelset: int = Field(ge=1, le=64, description="Wheelset in running order, 1 = leading.")
    at: Value = Field(description="Value of the x-axis parameter, e.g. '50 m/s'.")
    value: Force = Field(description="The published value, a force, e.g. '8.3 kN'.")
    source: SourceText = Field(description="Where it is published (1-1000 characters).")


class Plots(_Strict):
    """How ``railforce batch`` plots the sweep."""

    x: str | None = Field(None, description=(
        "The parameter on the x axis (a key of grid or points); default: the first one "
        "with more than one value."))
    reference: list[ReferencePoint] = Field(default_factory=list, max_length=1000,
                                            description="Published values to draw.")


class Sweep(_Strict):
    """A sweep file: a base case (or case files) and what to vary."""

    title: Title = Field(description="What the sweep is for; 1-200 characters.")
    description: str = Field("", max_length=20_000, description="Free text.")
    base: str | dict[str, Any] | None = Field(None, description=(
        "The base case: a case file relative to the sweep file's folder (inside it), or the "
        "case written inline. Exactly one of base and cases."))
    cases: list[Annotated[str, Field(min_length=1, max_length=500)]] | None = Field(
        None, min_length=1, max_length=MAX_CASES, description=(
            "Case files or glob patterns (e.g. 'cases/*.yaml') relative to the sweep file's "
            "folder, inside it. Exactly one of base and cases."))
    grid: dict[str, Values] | None = Field(None, min_length=1, max_length=16, description=(
        "Parameter -> list of values (or {from, to, count|step}); every combination is a "
        "case."))
    points: list[dict[str, Value]] | None = Field(None, min_length=1, max_length=MAX_CASES,
                                                 description=(
        "A list of parameter -> value mappings, one case each (instead of grid)."))
    scenarios: dict[str, Scenario] | None = Field(None, min_length=1, max_length=100,
                                                  description=(
        "Name -> scenario; every point is run in every scenario."))
    zero_speed_duration: Time = Field(1.0, ge=0.01, le=3600.0, description=(
        "At speed 0 a case cannot run a distance: a generated case with speed 0 gets this "
        "duration in place of the base case's distance (the static state does not depend on "
        "it). A quantity string [s, ms]. Default: 1 s."))
    plots: Plots = Field(default_factory=Plots, description="Plot settings.")

    @model_validator(mode="after")
    def _check(self) -> Sweep:
        problems: list[tuple[Path_, str]] = []
        if (self.base is None) == (self.cases is None):
            problems.append(((), "give exactly one of base (one case) and cases (case files)"))
        if self.grid is not None and self.points is not None:
            problems.append((("points",), "give grid or points, not both"))
        for name in self.scenarios or {}:
            if not _SCENARIO_NAME.fullmatch(name):
                problems.append((("scenarios", name), (
                    f"'{name[:60]}' is not a valid scenario name: 1-60 letters, digits, "
                    "spaces and _ . + -, starting with a letter or digit")))
        if problems:
            raise FieldProblems(problems)
        return self


# -- parameters ----------------------------------------------------------------------------

class _PathError(Exception):
    pass


def parse_parameter(key: str) -> tuple[str | int, ...]:
    """The case-file path a sweep parameter names.

    A shortcut (:data:`SHORTCUTS`) or a dotted path; a segment in double quotes may contain
    dots; a segment of digits is a list index, ``*`` every item. Everything after
    ``vehicle.overrides.`` is one override key (quotes optional).

    Raises ``ValueError`` for a malformed path.
    """
    if key in SHORTCUTS:
        return SHORTCUTS[key]
    segments: list[str] = []
    quoted: list[bool] = []
    i = 0
    while i <= len(key):
        if i < len(key) and key[i] == '"':
            end = key.find('"', i + 1)
            if end < 0:
                raise ValueError(f"unclosed quote in '{key}'")
            segments.append(key[i + 1:end])
            quoted.append(True)
            i = end + 1
            if i < len(key) and key[i] != ".":
                raise ValueError(f"expected '.' after the quoted segment in '{key}'")
            i += 1
        else:
            end = key.find(".", i)
            end = len(key) if end < 0 else end
            segments.append(key[i:end])
            quoted.append(False)
            i = end + 1
    if any(not s for s in segments):
        raise ValueError(f"'{key}' is not a dotted path (an empty segment); use a shortcut "
                         f"({', '.join(SHORTCUTS)}) or e.g. contact.creep_gamma")
    if segments[:2] == ["vehicle", "overrides"] and len(segments) > 2:
        rest = segments[2:]
        override = rest[0] if len(rest) == 1 else ".".join(rest)
        return ("vehicle", "overrides", override)
    out: list[str | int] = []
    for seg, q in zip(segments, quoted, strict=True):
        out.append(int(seg) if seg.isdigit() and not q else seg)
    return tuple(out)


def _display(path: Path_) -> str:
    return ".".join(str(p) for p in path)


def _assign(data: dict[str, Any], path: tuple[str | int, ...], value: Any) -> list[Path_]:
    """Set ``value`` at ``path`` in case data (``*`` expands over a list); the concrete paths.

    Missing mappings on the way are created (``contact`` of a base case that leaves it out);
    list items must exist.
    """
    def walk(node: Any, rest: tuple, done: Path_) -> list[Path_]:
        seg, tail = rest[0], rest[1:]
        if seg == "*":
            if not isinstance(node, list):
                raise _PathError(f"'{_display(done) or 'the case'}' is not a list, so '*' "
                                 "does not apply")
            if not node:
                raise _PathError(f"the base case has no items in '{_display(done)}' "
                                 "(an empty list)" + _irregularity_hint(done))
            out: list[Path_] = []
            for i in range(len(node)):
                out += walk(node, (i,) + tail, done)
            return out
        if isinstance(seg, int):
            if not isinstance(node, list):
                raise _PathError(f"'{_display(done) or 'the case'}' is not a list, so the "
                                 f"index {seg} does not apply")
            if seg >= len(node):
                raise _PathError(f"the base case has {len(node)} item(s) in "
                                 f"'{_display(done)}', so there is no index {seg}")
        elif isinstance(node, list):  # a key or a negative index where an index belongs
            where = f"0 to {len(node) - 1}" if node else "it is empty in the base case"
            raise _PathError(f"'{_display(done)}' is a list of {len(node)} item(s): give an "
                             f"index counted from 0 ({where}) or '*' for every item, "
                             f"not '{seg}'")
        elif not isinstance(node, dict):
            raise _PathError(f"'{_display(done) or 'the case'}' is not a mapping, so it has no "
                             f"key '{seg}'")
        here = done + (seg,)
        if not tail:
            node[seg] = value
            return [here]
        if isinstance(seg, str) and seg not in node:
            node[seg] = [] if tail[0] == "*" or isinstance(tail[0], int) else {}
        return walk(node[seg], tail, here)

    return walk(data, tuple(path), ())


def _irregularity_fields() -> dict[str, set[str]]:
    """Irregularity type (its ``type`` tag) -> the keys a case file may write in it."""
    import typing

    from railforce.case.models import Defect, Measured, RandomTrack, Sinusoid

    out = {}
    for model in (Sinusoid, Defect, RandomTrack, Measured):
        tag = typing.get_args(model.model_fields["type"].annotation)[0]
        out[tag] = {k for k, f in model.model_fields.items()
                    if not any(type(m).__name__ == "SkipJsonSchema" for m in f.metadata)}
    return out


def _assign_parameter(data: dict[str, Any], key: str, value: Any) -> list[Path_]:
    """:func:`_assign` for a sweep parameter. The shortcuts ``amplitude``, ``wavelength`` and
    ``phase`` set that field of every irregularity that has one (a sinusoid has all three, a
    defect an amplitude; random and measured track none of them); none having it is an error
    that says which types do."""
    path = parse_parameter(key)
    track = data.get("track")
    irregularities = track.get("irregularities") if isinstance(track, dict) else None
    if (len(path) == 4 and path[:2] == ("track", "irregularities") and isinstance(path[2], int)
            and isinstance(path[3], str) and isinstance(irregularities, list)
            and path[2] < len(irregularities) and isinstance(irregularities[path[2]], dict)):
        kind = irregularities[path[2]].get("type")
        keys = _irregularity_fields().get(kind)
        if keys is not None and path[3] not in keys:
            raise _PathError(
                f"track.irregularities.{path[2]} is of type '{kind}', which has no "
                f"'{path[3]}'; its keys: {', '.join(sorted(keys))}"
                + ("; a measured file is used as recorded" if kind == "measured" else ""))
    if key not in SHORTCUTS or "*" not in path:
        return _assign(data, path, value)
    field_name = path[-1]
    if not isinstance(irregularities, list) or not irregularities:
        return _assign(data, path, value)  # the error names the missing list
    fields = _irregularity_fields()
    targets = [i for i, irr in enumerate(irregularities)
               if not isinstance(irr, dict) or irr.get("type") not in fields
               or field_name in fields[irr["type"]]]
    if not targets:
        kinds = ", ".join(f"{i}: {irr.get('type')}" for i, irr in enumerate(irregularities))
        having = ", ".join(t for t, f in fields.items() if field_name in f)
        measured = any(irr.get("type") == "measured" for irr in irregularities)
        raise _PathError(
            f"'{key}' sets the {field_name} of every irregularity that has one, and none of "
            f"the base case's irregularities ({kinds}) has one ({having} irregularities "
            "have one)" + (
                "; a measured file is used as recorded (to vary a defect on measured track, "
                "add a defect irregularity to the base case and vary its amplitude)"
                if measured else ""))
    out: list[Path_] = []
    for i in targets:
        out += _assign(data, path[:2] + (i,) + path[3:], value)
    return out


def _irregularity_hint(done: Path_) -> str:
    if done == ("track", "irregularities"):
        return ": amplitude, wavelength and phase set the base case's irregularities"
    return ""


@dataclass(frozen=True)
class SweepParameter:
    """A parameter of a sweep: its key as written, the case paths it sets, its SI unit."""

    key: str
    path: tuple[str | int, ...]
    kind: str | None = None   #: quantity kind of its values (None: dimensionless or mixed)

    @property
    def si_unit(self) -> str:
        return SI_UNIT.get(self.kind, "-") if self.kind else "-"


def value_si(value: Any) -> tuple[float | None, str | None]:
    """A sweep value in SI and its kind: ``"108 km/h"`` -> ``(30.0, "speed")``; a plain number
    is returned as is (kind ``None``); a string that is not a quantity gives ``(None, None)``."""
    if isinstance(value, int | float) and not isinstance(value, bool):
        return float(value), None
    if isinstance(value, str):
        try:
            _, unit = split_quantity(value)
            kind = kind_of_unit(unit)
            if kind is None:
                return None, None
            return parse_quantity(value, kind), kind
        except QuantityError:
            return None, None
    return None, None


# -- expanded cases ------------------------------------------------------------------------

@dataclass(frozen=True)
class BaseCase:
    """A case file's data as read, where it came from, and the folder its paths are relative to."""

    data: dict[str, Any]
    source: str                      #: file name in messages
    lines: dict[Path_, int]
    base_dir: Path
    inline_prefix: Path_ = ()        #: ("base",) when written inside the sweep file
    file_sha256: str | None = None   #: sha256 of the case file's bytes (None: inline)

    @classmethod
    def from_file(cls, path: str | os.PathLike[str], display: str | None = None) -> BaseCase:
        doc = read_yaml_file(path, display=display)
        try:
            digest = hashlib.sha256(Path(path).read_bytes()).hexdigest()
        except OSError:  # pragma: no cover - read a moment ago
            digest = None
        return cls(doc.data, doc.source, doc.lines, Path(path).parent, file_sha256=digest)


@dataclass
class SweepCase:
    """One case of a sweep.

    Attributes
    ----------
    index : position in the sweep (0-based, the table's order)
    label : ``"speed=30 m/s, amplitude=6 mm"`` (and the scenario, the case file)
    values : parameter key -> value as written
    scenario : scenario name, or None
    case_file : the case file it comes from (a ``cases`` sweep), or None
    case : the resolved case
    case_id : the first 16 hex digits of the case's sha256 (its folder name in a batch)
    inputs : the files the case was made from, each ``{"role", "file", "sha256"}``: role
        ``case`` (the base case file), ``vehicle`` (a vehicle file named by path) or
        ``measured`` (a measured geometry file); a batch compares them with its last run
    """

    index: int
    label: str
    values: dict[str, Any]
    scenario: str | None
    case_file: str | None
    case: ResolvedCase
    sha256: str = ""
    inputs: tuple[dict[str, str], ...] = ()

    @property
    def case_id(self) -> str:
        return self.sha256[:16]


@dataclass
class SweepPlan:
    """A validated sweep: its definition, its parameters and every case, resolved."""

    title: str
    source: str
    definition: dict[str, Any]
    parameters: list[SweepParameter]
    cases: list[SweepCase]
    plots: Plots = field(default_factory=Plots)
    description: str = ""

    @property
    def sha256(self) -> str:
        """sha256 of the canonical JSON of the definition as written."""
        text = json.dumps(self.definition, sort_keys=True, separators=(",", ":"), default=str)
        return hashlib.sha256(text.encode("utf-8")).hexdigest()

    def x_parameter(self) -> SweepParameter | None:
        """The parameter for the x axis of plots: ``plots.x``, else the first parameter with
        more than one numeric value."""
        by_key = {p.key: p for p in self.parameters}
        if self.plots.x is not None:
            return by_key.get(self.plots.x)
        for p in self.parameters:
            values = {value_si(c.values.get(p.key))[0] for c in self.cases}
            values.discard(None)
            if len(values) > 1:
                return p
        return None


# -- loading -------------------------------------------------------------------------------

def load_sweep(path: str | os.PathLike[str], *,
               max_cases: int = DEFAULT_MAX_CASES) -> SweepPlan:
    """Read, validate and expand a sweep file; every case is resolved.

    Raises
    ------
    CaseError
        With every problem of the sweep file, of its base case and of the generated cases;
        or the count of cases when it is above ``max_cases`` (nothing is expanded then).
    """
    doc = read_yaml_file(path)
    return sweep_from_data(doc.data, base_dir=Path(path).parent, source=doc.source,
                           lines=doc.lines, max_cases=max_cases)


def is_sweep_data(data: Any) -> bool:
    """Whether a YAML document is a sweep file (a top-level ``base`` or ``cases``), not a case."""
    return isinstance(data, dict) and ("base" in data or "cases" in data)


def load_plan(paths: list[str | os.PathLike[str]], *,
              max_cases: int = DEFAULT_MAX_CASES) -> SweepPlan:
    """One sweep file, or case files (each a case of its own): what ``railforce batch`` takes.

    Raises
    ------
    CaseError
        For any problem of the files; a sweep file among several files is refused.
    """
    if not paths:
        raise CaseError.single("<command line>", "give a sweep file or case files")
    docs = []
    for p in paths:
        doc = read_yaml_file(p)
        is_sweep = is_sweep_data(doc.data)
        docs.append((p, doc, is_sweep))
    if len(docs) == 1 and docs[0][2]:
        p, doc, _ = docs[0]
        return sweep_from_data(doc.data, base_dir=Path(p).parent, source=doc.source,
                               lines=doc.lines, max_cases=max_cases)
    sweeps = [str(p) for p, _, is_sweep in docs if is_sweep]
    if sweeps:
        raise CaseError.single(sweeps[0], "a sweep file must be given alone (it names its "
                                          "own cases)")
    return sweep_from_case_files(list(paths), max_cases=max_cases)


def sweep_from_data(data: dict[str, Any], *, base_dir: Path | None = None,
                    source: str = "<dict>", lines: dict[Path_, int] | None = None,
                    max_cases: int = DEFAULT_MAX_CASES) -> SweepPlan:
    """Validate sweep data (as read from YAML) and expand it into resolved cases.

    ``base_dir``: the folder the base case and case files are relative to (and must stay
    inside); default the current folder. The cases are counted from the sweep's structure
    first (:func:`count_cases`); above ``max_cases`` nothing is expanded and a CaseError
    gives the count.
    """
    lines = lines or {}
    base_dir = Path.cwd() if base_dir is None else Path(base_dir)
    if isinstance(data, dict) and "title" in data and "vehicle" in data and \
            "base" not in data and "cases" not in data:
        raise CaseError.single(source, "this is a case file, not a sweep file (it has a "
                                       "vehicle and no base or cases); run it with 'railforce "
                                       "simulate', or name it as the base of a sweep",
                               line=line_of(lines, ("vehicle",)))
    try:
        sweep = Sweep.model_validate(data)
    except ValidationError as exc:
        raise CaseError(_sweep_problems(exc, data, source, lines)) from None

    problems: list[Problem] = []
    bases: list[tuple[BaseCase, str | None]] = []
    if sweep.base is not None:
        if isinstance(sweep.base, str):
            try:
                target = _inside(base_dir, sweep.base, "the base case")
                bases.append((BaseCase.from_file(target, os.path.normpath(base_dir / sweep.base)),
                              None))
            except _PathError as exc:
                problems.append(Problem(source, line_of(lines, ("base",)), "base", str(exc)))
            except CaseError as exc:
                problems += exc.problems
        else:
            sub = {p[1:]: ln for p, ln in lines.items() if p[:1] == ("base",)}
            bases.append((BaseCase(copy.deepcopy(sweep.base), source, sub, base_dir,
                                   ("base",)), None))
    else:
        listed: dict[str, Path] = {}
        for i, pattern in enumerate(sweep.cases or []):
            try:
                files = _expand_case_pattern(base_dir, pattern)
            except _PathError as exc:
                problems.append(Problem(source, line_of(lines, ("cases", i)), f"cases.{i}",
                                        str(exc)))
                continue
            for f in files:
                shown = os.path.normpath(base_dir / f.relative_to(base_dir.resolve())) \
                    if f.is_relative_to(base_dir.resolve()) else str(f)
                listed.setdefault(shown, f)
        if not problems:
            _refuse_above(count_cases(sweep, len(listed)), max_cases, source, lines)
        for shown, f in listed.items():
            try:
                bases.append((BaseCase.from_file(f, shown), shown))
            except CaseError as exc:
                problems += exc.problems
    if problems:
        raise CaseError(problems)
    _refuse_above(count_cases(sweep, len(bases)), max_cases, source, lines)

    points, point_lines = _points(sweep, source, lines)
    parameters = _parameters(sweep, points, source, lines)
    scenarios: list[tuple[str | None, dict[str, Any]]] = (
        [(name, dict(s.set)) for name, s in sweep.scenarios.items()]
        if sweep.scenarios else [(None, {})])
    cases = expand_cases(
        bases, points, scenarios, sweep_source=source, point_lines=point_lines,
        scenario_lines={name: {k: (f"scenarios.{name}.set.{k}",
                                   line_of(lines, ("scenarios", name, "set", k)))
                               for k in setting}
                        for name, setting in scenarios if name is not None},
        zero_speed_duration=sweep.zero_speed_duration)
    plots = sweep.plots
    if plots.x is not None and plots.x not in {p.key for p in parameters}:
        raise CaseError.single(source, f"'{plots.x}' is not a parameter of this sweep; "
                                       f"parameters: {', '.join(p.key for p in parameters)}",
                               line=line_of(lines, ("plots", "x")), path="plots.x")
    return SweepPlan(title=sweep.title, source=source, definition=copy.deepcopy(data),
                     parameters=parameters, cases=cases, plots=plots,
                     description=sweep.description)


@dataclass(frozen=True)
class CaseCount:
    """How many cases a sweep generates, counted from its structure (nothing expanded)."""

    bases: int
    points: int
    scenarios: int
    axes: tuple[tuple[str, int], ...] = ()   #: grid parameter -> number of values

    @property
    def total(self) -> int:
        return self.bases * self.points * self.scenarios

    def describe(self) -> str:
        """``"2 base cases x 980 grid points (speed 20 x amplitude 49) x 1 scenario"``."""
        def n(k: int, word: str) -> str:
            return f"{k} {word}{'s' * (k != 1)}"

        grid = (" (" + " x ".join(f"{key} {k}" for key, k in self.axes) + ")"
                if len(self.axes) > 1 else "")
        return (f"{n(self.bases, 'base case')} x "
                f"{n(self.points, 'grid point' if self.axes else 'point')}{grid} x "
                f"{n(self.scenarios, 'scenario')}")


def count_cases(sweep: Sweep, n_bases: int) -> CaseCount:
    """The number of cases of a validated sweep with ``n_bases`` base cases, from its
    structure alone: bases x (grid product, or the points) x scenarios. A range whose ends do
    not fit counts one value (its problem is reported when it is expanded)."""
    axes: list[tuple[str, int]] = []
    if sweep.points is not None:
        n_points = len(sweep.points)
    elif sweep.grid is not None:
        for key, values in sweep.grid.items():
            if isinstance(values, ValueRange):
                try:
                    k = _range_length(values)
                except _PathError:
                    k = 1
            else:
                k = len(values)
            axes.append((key, k))
        n_points = math.prod(k for _, k in axes)
    else:
        n_points = 1
    return CaseCount(n_bases, n_points, len(sweep.scenarios or {}) or 1, tuple(axes))


def _refuse_above(count: CaseCount, max_cases: int, source: str,
                  lines: dict[Path_, int]) -> None:
    if count.total <= max_cases:
        return
    where = next((k for k in ("grid", "points", "cases", "scenarios") if (k,) in lines), "")
    raise CaseError.single(source, (
        f"the sweep generates {count.total} cases ({count.describe()}), more than the limit "
        f"of {max_cases}: every case is resolved and held in memory before the first one "
        f"runs (about 80 kB each); give --max-cases {count.total} to run it, or split the "
        "sweep"), line=line_of(lines, (where,)) if where else None, path=where)


def _sweep_problems(exc: ValidationError, data: Any, source: str,
                    lines: dict[Path_, int]) -> list[Problem]:
    """validation_problems of a Sweep, without the list/range tags of grid values in paths."""
    grid = data.get("grid") if isinstance(data, dict) else None
    keys = [k for k in grid if isinstance(k, str)] if isinstance(grid, dict) else []
    lines = dict(lines)
    for path, line in list(lines.items()):
        if path[:1] == ("grid",) and len(path) >= 2:
            for tag in _VALUES_TAGS:
                lines.setdefault(path[:2] + (tag,) + path[2:], line)
    out = []
    for p in validation_problems(exc, Sweep, source, lines, data):
        path = p.path
        for k in keys:
            for tag in _VALUES_TAGS:
                head = f"grid.{k}.{tag}"
                if path == head or path.startswith(head + "."):
                    path = f"grid.{k}" + path[len(head):]
        out.append(Problem(p.file, p.line, path, p.message))
    return out


def sweep_from_case_files(paths: list[str | os.PathLike[str]],
                          title: str | None = None, *,
                          max_cases: int = DEFAULT_MAX_CASES) -> SweepPlan:
    """A sweep of case files named directly (on the command line): no folder restriction."""
    if len(paths) > max_cases:
        raise CaseError.single("<command line>", (
            f"{len(paths)} case files, more than the limit of {max_cases}: give --max-cases "
            f"{len(paths)} to run them"))
    problems: list[Problem] = []
    bases = []
    for p in paths:
        try:
            bases.append((BaseCase.from_file(p), str(p)))
        except CaseError as exc:
            problems += exc.problems
    if problems:
        raise CaseError(problems)
    shown = ", ".join(str(p) for p in paths)
    title = title or (f"case files: {shown}" if len(shown) <= 180 else
                      f"{len(paths)} case files")
    cases = expand_cases(bases, [{}], [(None, {})], sweep_source="<command line>",
                         point_lines=[{}], scenario_lines={})
    return SweepPlan(title=title, source="<command line>",
                     definition={"title": title, "cases": [str(p) for p in paths]},
                     parameters=[], cases=cases)


def _inside(folder: Path, relative: str, what: str) -> Path:
    folder_real = folder.resolve()
    if os.path.isabs(relative):
        target = Path(relative).resolve()
    else:
        target = (folder / relative).resolve()
    if not target.is_relative_to(folder_real):
        raise _PathError(f"{what} '{relative}' is outside the sweep file's folder ({folder}); "
                         "put it in that folder")
    if not target.exists():
        raise _PathError(f"{what} '{relative}' not found (looked in {folder})")
    return target


def _expand_case_pattern(folder: Path, pattern: str) -> list[Path]:
    if os.path.isabs(pattern) or ".." in Path(pattern).parts:
        raise _PathError(f"'{pattern}' must be relative to the sweep file's folder, without "
                         "'..'")
    if not _glob.has_magic(pattern):
        return [_inside(folder, pattern, "case file")]
    folder_real = folder.resolve()
    found = sorted({(folder / p).resolve() for p in _glob.glob(pattern, root_dir=folder,
                                                               recursive=True)})
    found = [p for p in found if p.is_file() and p.is_relative_to(folder_real)]
    if not found:
        raise _PathError(f"no case file matches '{pattern}' in {folder}")
    return found


def _points(sweep: Sweep, source: str, lines: dict[Path_, int]
            ) -> tuple[list[dict[str, Any]], list[dict[str, tuple[str, int | None]]]]:
    """The points (parameter -> value) and, for each, parameter -> (sweep field, line)."""
    if sweep.points is not None:
        pts = [dict(p) for p in sweep.points]
        where = [{k: (f"points.{i}.{k}", line_of(lines, ("points", i, k))) for k in p}
                 for i, p in enumerate(pts)]
        return pts, where
    if sweep.grid is None:
        return [{}], [{}]
    axes: list[list[tuple[Any, str, int | None]]] = []
    problems: list[Problem] = []
    for key, values in sweep.grid.items():
        if isinstance(values, ValueRange):
            try:
                expanded = _expand_range(values)
            except _PathError as exc:
                problems.append(Problem(source, line_of(lines, ("grid", key)), f"grid.{key}",
                                        str(exc)))
                continue
            axes.append([(v, f"grid.{key}", line_of(lines, ("grid", key)))
                         for v in expanded])
        else:
            axes.append([(v, f"grid.{key}.{i}", line_of(lines, ("grid", key, i)))
                         for i, v in enumerate(values)])
    if problems:
        raise CaseError(problems)
    keys = list(sweep.grid)
    pts, where = [], []
    for combo in itertools.product(*axes):
        pts.append({k: c[0] for k, c in zip(keys, combo, strict=True)})
        where.append({k: (c[1], c[2]) for k, c in zip(keys, combo, strict=True)})
    return pts, where


def _fmt(number: float, unit: str) -> Any:
    text = f"{number:.12g}"
    if text == "-0":
        text = "0"
    return f"{text} {unit}" if unit else float(text)


def _range_length(r: ValueRange) -> int:
    """The number of values of a range, without making them."""
    if r.count is not None:
        return r.count
    a, b, step, _ = _range_numbers(r)
    return int(math.floor((b - a) / step + 1e-9)) + 1


def _range_numbers(r: ValueRange) -> tuple[float, float, float, str]:
    """from, to, step (0 with count) and the unit of a range; _PathError if they do not fit."""
    def split(v: Any, what: str) -> tuple[float, str]:
        if isinstance(v, int | float):
            return float(v), ""
        try:
            return split_quantity(v)
        except QuantityError as exc:
            raise _PathError(f"{what}: {exc}") from None

    a, unit = split(r.from_, "from")
    b, unit_b = split(r.to, "to")
    if unit_b != unit:
        raise _PathError(f"from ('{r.from_}') and to ('{r.to}') must be written in the same "
                         "unit")
    if r.count is not None:
        return a, b, 0.0, unit
    step, unit_s = split(r.step, "step")
    if unit_s != unit:
        raise _PathError(f"step ('{r.step}') must be written in the unit of from ('{r.from_}')")
    if step == 0 or (b - a) * step < 0:
        raise _PathError(f"step {r.step!r} does not lead from {r.from_!r} to {r.to!r}")
    return a, b, step, unit


def _expand_range(r: ValueRange) -> list[Any]:
    a, b, step, unit = _range_numbers(r)
    if r.count is not None:
        return [_fmt(a + (b - a) * i / (r.count - 1), unit) for i in range(r.count)]
    n = _range_length(r)
    if n > MAX_CASES:
        raise _PathError(f"the range has {n} values; the limit is {MAX_CASES}")
    return [_fmt(a + i * step, unit) for i in range(n)]


def _parameters(sweep: Sweep, points: list[dict[str, Any]], source: str,
                lines: dict[Path_, int]) -> list[SweepParameter]:
    keys: dict[str, tuple[str, int | None]] = {}
    for k in sweep.grid or {}:
        keys.setdefault(k, (f"grid.{k}", line_of(lines, ("grid", k))))
    for i, p in enumerate(sweep.points or []):
        for k in p:
            keys.setdefault(k, (f"points.{i}.{k}", line_of(lines, ("points", i, k))))
    scenario_keys: dict[str, tuple[str, int | None]] = {}
    for name, s in (sweep.scenarios or {}).items():
        for k in s.set:
            scenario_keys.setdefault(k, (f"scenarios.{name}.set.{k}",
                                         line_of(lines, ("scenarios", name, "set", k))))
    problems: list[Problem] = []
    params: list[SweepParameter] = []
    for k, (where, line) in {**keys, **scenario_keys}.items():
        try:
            path = parse_parameter(k)
        except ValueError as exc:
            problems.append(Problem(source, line, where, str(exc)))
            continue
        if k in keys:
            kinds = {value_si(p.get(k))[1] for p in points if k in p}
            params.append(SweepParameter(k, path, kinds.pop() if len(kinds) == 1 else None))
    # the same target set by a point and a scenario: refuse (which one wins would be a guess)
    point_targets = {k: _target_key(parse_parameter(k)) for k in keys if _parses(k)}
    for k, (where, line) in scenario_keys.items():
        if not _parses(k):
            continue
        t = _target_key(parse_parameter(k))
        for pk, pt in point_targets.items():
            if _overlap(t, pt):
                problems.append(Problem(source, line, where, (
                    f"'{k}' is also varied by '{pk}' in {'grid' if sweep.grid else 'points'}; "
                    "a scenario may not change a swept parameter")))
    if problems:
        raise CaseError(problems)
    return params


def _parses(key: str) -> bool:
    try:
        parse_parameter(key)
    except ValueError:
        return False
    return True


def _target_key(path: tuple) -> tuple:
    return tuple(path)


def _overlap(a: tuple, b: tuple) -> bool:
    for x, y in zip(a, b, strict=False):
        if x != y and "*" not in (x, y):
            return False
    return True


def expand_cases(bases: list[tuple[BaseCase, str | None]], points: list[dict[str, Any]],
                 scenarios: list[tuple[str | None, dict[str, Any]]], *, sweep_source: str,
                 point_lines: list[dict[str, tuple[str, int | None]]],
                 scenario_lines: dict[str, dict[str, tuple[str, int | None]]],
                 zero_speed_duration: float = 1.0) -> list[SweepCase]:
    """Every base x point x scenario as a resolved :class:`SweepCase`.

    ``point_lines[i][key]`` and ``scenario_lines[name][key]`` give the sweep-file field and
    line of each value, so that a value the case model refuses is reported there.

    Raises
    ------
    CaseError
        With every problem of every generated case (the same problem in many cases once).
    """
    found: dict[tuple, list[int]] = {}
    cases: list[SweepCase] = []
    digests: dict[str, str | None] = {}
    own: dict[int, set[str]] = {}  # id(base) -> the paths of the base case's own problems
    index = 0
    for base, case_file in bases:
        for pt, where in zip(points, point_lines, strict=True):
            for name, setting in scenarios:
                data = copy.deepcopy(base.data)
                origin: dict[str, tuple[str, int | None]] = {}
                created: dict[str, tuple[str, int | None]] = {}
                bad = False
                for values, places in ((pt, where),
                                       (setting, scenario_lines.get(name or "", {}))):
                    for key, value in values.items():
                        place = places.get(key, (key, None))
                        try:
                            paths = _assign_parameter(data, key, value)
                        except (_PathError, ValueError) as exc:
                            found.setdefault(_key(Problem(sweep_source, place[1], place[0],
                                                          str(exc))), []).append(index)
                            bad = True
                            continue
                        for p in paths:
                            origin[_display(p)] = place
                            for k in range(1, len(p)):  # mappings the sweep made: its problems
                                if not _has_path(base.data, p[:k]):
                                    created.setdefault(_display(p[:k]), place)
                                    break
                label = _label(pt, name, case_file)
                _zero_speed(data, zero_speed_duration)
                if label and isinstance(data.get("title"), str):
                    data["title"] = _clip(f"{data['title']} [{label}]", 200)
                resolved = None
                try:
                    resolved = resolve_case(data, base_dir=base.base_dir, source=base.source,
                                            lines=base.lines)
                except CaseError as exc:
                    for problem in exc.problems:
                        moved = _relocate(problem, base, origin, sweep_source, created)
                        if moved is problem and problem.file == base.source and \
                                problem.path not in _own_problem_paths(base, own):
                            moved = _at_point(problem, pt, where, setting,
                                              scenario_lines.get(name or "", {}), label,
                                              sweep_source)
                        found.setdefault(_key(moved), []).append(index)
                    bad = True
                if not bad and resolved.contact.model in ("profile", "climb"):
                    for values, places in ((pt, where),
                                           (setting, scenario_lines.get(name or "", {}))):
                        for key in values:
                            if _unused_by_profile_contact(key):
                                place = places.get(key, (key, None))
                                found.setdefault(_key(Problem(sweep_source, place[1], place[0], (
                                    f"{key} is not used by the case's profile contact (the "
                                    "profiles give the contact): every case would give the "
                                    "same answer; name contact.model: conicity to vary the "
                                    "article's wheel, or vary the profiles"))), []).append(index)
                                bad = True
                if bad:
                    index += 1
                    continue
                cases.append(SweepCase(index, label, dict(pt), name, case_file, resolved,
                                       resolved.sha256, _inputs(base, data, resolved, digests)))
                index += 1
    if found:
        problems = []
        for (file, line, path, message), where in found.items():
            if len(where) == 1:
                message += f" (case {where[0]})" if index > 1 else ""
            elif len(where) < index:
                shown = ", ".join(map(str, where[:8])) + (", ..." if len(where) > 8 else "")
                message += f" (in {len(where)} cases: {shown})"
            problems.append(Problem(file, line, path, message))
        problems.sort(key=lambda p: (p.file != sweep_source, p.file, p.line or 0))
        raise CaseError(problems)
    return cases


def profile_contact_unused() -> frozenset[tuple]:
    """The parameters (as :func:`parse_parameter` gives them) of the vehicle wheel values that
    profile contact does not use (:data:`railforce.case.models.PROFILE_CONTACT_UNUSED`): a
    sweep refuses them, the uncertainty ranges leave them out, on a profile-contact case."""
    return frozenset(parse_parameter(f"vehicle.overrides.{k}") for k in PROFILE_CONTACT_UNUSED)


def _unused_by_profile_contact(key: str) -> bool:
    """Whether a sweep parameter names a vehicle wheel value profile contact does not use."""
    try:
        return parse_parameter(str(key)) in profile_contact_unused()
    except ValueError:
        return False


def _key(p: Problem) -> tuple:
    return (p.file, p.line, p.path, p.message)


def _file_sha256(path: Path, digests: dict[str, str | None]) -> str | None:
    key = str(path)
    if key not in digests:
        try:
            digests[key] = hashlib.sha256(path.read_bytes()).hexdigest()
        except OSError:
            digests[key] = None
    return digests[key]


def _inputs(base: BaseCase, data: dict[str, Any], resolved: ResolvedCase,
            digests: dict[str, str | None]) -> tuple[dict[str, str], ...]:
    """The files a generated case was made from: its base case file, a vehicle file named by
    path, every measured geometry file (with the sha256 of the bytes that were read)."""
    out: list[dict[str, str]] = []
    if base.file_sha256 is not None:
        out.append({"role": "case", "file": base.source, "sha256": base.file_sha256})
    ref = data.get("vehicle")
    preset = ref.get("preset") if isinstance(ref, dict) else None
    if isinstance(preset, str) and ("/" in preset or "\\" in preset
                                    or preset.endswith((".yaml", ".yml"))):
        path = base.base_dir / preset
        digest = _file_sha256(path, digests)
        if digest is not None:
            out.append({"role": "vehicle", "file": os.path.normpath(path), "sha256": digest})
    for irr in resolved.track.irregularities:
        if getattr(irr, "type", None) != "measured":
            continue
        path = base.base_dir / irr.file
        samples = getattr(irr, "samples", None)
        digest = getattr(samples, "sha256", None) or _file_sha256(path, digests)
        if digest is not None:
            out.append({"role": "measured", "file": os.path.normpath(path), "sha256": digest})
    return tuple(out)


def _own_problem_paths(base: BaseCase, cache: dict[int, set[str]]) -> set[str]:
    """The field paths of the problems the base case has on its own (resolved once)."""
    if id(base) not in cache:
        try:
            resolve_case(copy.deepcopy(base.data), base_dir=base.base_dir, source=base.source,
                         lines=base.lines)
            cache[id(base)] = set()
        except CaseError as exc:
            cache[id(base)] = {p.path for p in exc.problems if p.file == base.source}
    return cache[id(base)]


def _at_point(problem: Problem, point: dict, point_places: dict, setting: dict,
              setting_places: dict, label: str, sweep_source: str) -> Problem:
    """A problem of a generated case that its base case does not have (a distance of a sweep
    point too short for the base's defect): the sweep point's, at its first value's line,
    with the case's field in the message."""
    key = next(iter(point), None) or next(iter(setting), None)
    where, line = (point_places.get(key) or setting_places.get(key) or (key or "", None)) \
        if key is not None else ("", None)
    return Problem(sweep_source, line, where, (
        f"{problem.path}: {problem.message} (the base case alone has no such problem: it comes "
        f"from this case's sweep values, {label})"))


def _has_path(data: Any, path: Path_) -> bool:
    """Whether case data holds ``path`` (mapping keys and list indices)."""
    node = data
    for seg in path:
        if isinstance(node, dict) and seg in node:
            node = node[seg]
        elif isinstance(node, list) and isinstance(seg, int) and 0 <= seg < len(node):
            node = node[seg]
        else:
            return False
    return True


def _relocate(problem: Problem, base: BaseCase, origin: dict[str, tuple[str, int | None]],
              sweep_source: str,
              created: dict[str, tuple[str, int | None]] | None = None) -> Problem:
    """A problem of a generated case: at the sweep value that caused it, or in the base. A
    problem inside a mapping that the base case does not have and the sweep made (``created``:
    a sweep over ``contact.profiles.back_to_back`` on a base without ``contact.profiles``) is
    the sweep value's too, with the case's field and what happened."""
    if problem.file != base.source:
        return problem  # in the vehicle file
    for target, (where, line) in origin.items():
        if problem.path == target or problem.path.startswith(target + "."):
            return Problem(sweep_source, line, where, problem.message)
    for target, (where, line) in (created or {}).items():
        if problem.path == target or problem.path.startswith(target + "."):
            return Problem(sweep_source, line, where, (
                f"{problem.path}: {problem.message} (the base case has no '{target}': this "
                "sweep value makes it, with nothing else in it; write the section in the "
                "base case)"))
    if base.inline_prefix:
        path = ".".join([*map(str, base.inline_prefix), *([problem.path] if problem.path
                                                          else [])])
        return Problem(problem.file, problem.line, path, problem.message)
    return problem


def _label(point: dict[str, Any], scenario: str | None, case_file: str | None) -> str:
    parts = [f"{k}={v}" for k, v in point.items()]
    if scenario is not None:
        parts.append(f"scenario={scenario}")
    if case_file is not None:
        parts.insert(0, f"file={case_file}")
    return ", ".join(parts)


def _clip(text: str, limit: int) -> str:
    return text if len(text) <= limit else text[:limit - 3] + "..."


def _zero_speed(data: dict[str, Any], duration: float) -> None:
    """At speed 0 a distance cannot be run: give the static case a duration instead."""
    speed = data.get("speed")
    try:
        v = parse_quantity(speed, "speed") if isinstance(speed, str) else None
    except QuantityError:
        return
    if v == 0.0 and "distance" in data and "duration" not in data:
        del data["distance"]
        data["duration"] = f"{duration:.12g} s"
        note = (f"[railforce batch] speed 0: the distance was replaced by a duration of "
                f"{duration:.12g} s (the static state does not depend on it).")
        notes = data.get("notes")
        data["notes"] = f"{notes}\n{note}" if isinstance(notes, str) and notes else note
