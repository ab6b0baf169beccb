"""Wheel and rail profiles as data: files, shipped profiles, validation (docs/profiles.md).

A :class:`Profile` is a curve z(y) in railforce's convention, described as the RIGHT wheel on
the RIGHT rail seen in the direction of travel (the left side is its mirror image):

- y [m] lateral, positive toward the FIELD side; z [m] vertical, positive UP;
- a wheel's origin is its tread datum (nominal rolling circle, 70 mm from the inner face of
  the wheel for S1002 and GOST 10791); its flange lies at negative y, the flange tip is the
  lowest point; the rolling radius at a point is r0 - z(y);
- a rail's origin is the top of its head on the (un-inclined) centre line; its gauge face lies
  at negative y. The inclination is applied by the contact geometry, not in the file.

Files are read in four formats (:func:`load_profile`): two-column text/CSV in mm, SIMPACK
``.prw`` (wheel) / ``.prr`` (rail) and MiniProf ``.whl`` (wheel) / ``.ban`` (rail). Every profile
read is validated (:func:`check_profile`); each failure is a :class:`~railforce.errors.CaseError`
naming the file, the line where there is one, and what is wrong.
"""

from __future__ import annotations

import hashlib
import math
import os
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Literal

import numpy as np

from railforce.errors import CaseError, Problem

__all__ = [
    "GAUGE_DEPTH", "MAX_GAP_MM", "MIN_POINTS", "Profile", "ProfileSet", "check_profile",
    "cone_wheel", "load_profile", "parse_inclination", "profile_from_data", "rail_dimensions",
    "resolve_profiles", "rounded_rail", "shipped_profile", "shipped_profiles",
    "wheel_dimensions",
]

#: Depth below the top of rail at which the gauge is measured [m] (EN 13848-1; GOST).
GAUGE_DEPTH = 0.014
#: Fewest points of a profile.
MIN_POINTS = 20
#: Largest distance between two consecutive points, in the y-z plane [mm].
MAX_GAP_MM = 5.0
#: Lateral extent a profile in mm must have [mm]: less is metres, inches or cm; more is not mm.
SPAN_MM = (20.0, 400.0)
#: The inner face of the wheel for the shipped wheels and by default [m].
FLANGE_BACK_Y = -0.070
#: Depth of a flange tip below the tread datum that railforce accepts [mm].
FLANGE_DEPTH_MM = (20.0, 45.0)
#: Largest offset of the origin from where the convention puts it [mm].
ORIGIN_TOL_MM = 1.0

Kind = Literal["wheel", "rail"]
STATUSES = ("standard-table", "built-from-dimensions", "measured", "synthetic")
_EXTENSIONS = {".csv": "text", ".txt": "text", ".dat": "text", ".prw": "simpack",
               ".prr": "simpack", ".whl": "miniprof", ".ban": "miniprof"}
_KIND_OF_EXT = {".prw": "wheel", ".whl": "wheel", ".prr": "rail", ".ban": "rail"}


@dataclass(frozen=True, eq=False)
class Profile:
    """A wheel or rail profile in railforce's convention (module docstring), in metres."""

    kind: Kind
    name: str
    y: np.ndarray
    z: np.ndarray
    source: str
    status: str
    path: str | None = None
    flange_back_y: float | None = None
    notes: tuple[str, ...] = field(default=())

    def __post_init__(self) -> None:
        y = np.ascontiguousarray(self.y, dtype=np.float64)
        z = np.ascontiguousarray(self.z, dtype=np.float64)
        y.setflags(write=False)
        z.setflags(write=False)
        object.__setattr__(self, "y", y)
        object.__setattr__(self, "z", z)

    @property
    def sha256(self) -> str:
        """Hex sha256 of the y then z arrays as float64 bytes (a cache key)."""
        h = hashlib.sha256(self.y.tobytes())
        h.update(self.z.tobytes())
        return h.hexdigest()

    def z_at(self, y: float | np.ndarray) -> float | np.ndarray:
        """z at lateral position(s) y [m], linear between the points (nan outside)."""
        return np.interp(y, self.y, self.z, left=np.nan, right=np.nan)

    def dimensions(self) -> dict[str, float]:
        """The key dimensions in mm (:func:`wheel_dimensions` / :func:`rail_dimensions`)."""
        return wheel_dimensions(self) if self.kind == "wheel" else rail_dimensions(self)


# -- key dimensions ------------------------------------------------------------------------

def _crossing(y: np.ndarray, z: np.ndarray, level: float, start: int, step: int) -> float:
    """y where z first crosses ``level`` walking from index ``start`` by ``step`` (nan if never)."""
    i = start
    n = len(y)
    while 0 <= i + step < n:
        a, b = z[i] - level, z[i + step] - level
        if a == 0.0:
            return float(y[i])
        if a * b < 0.0 or b == 0.0:
            t = a / (a - b)
            return float(y[i] + t * (y[i + step] - y[i]))
        i += step
    return math.nan


def wheel_dimensions(p: Profile) -> dict[str, float]:
    """Flange height Sh, flange thickness Sd and flange slope qR of a wheel [mm].

    As EN 15313 defines them: Sh is the depth of the flange tip below the tread datum; Sd is
    the lateral distance from the inner face (``flange_back_y``) to the flange's front face at
    10 mm below the tread datum; qR is the lateral distance between the front-face point 2 mm
    above the flange tip and the Sd point.
    """
    y, z = p.y * 1e3, p.z * 1e3
    flange = y < 0.0
    tip = int(np.argmin(np.where(flange, z, np.inf)))
    sh = -float(z[tip])
    back = (FLANGE_BACK_Y if p.flange_back_y is None else p.flange_back_y) * 1e3
    y_sd = _crossing(y, z, -10.0, tip, +1)
    y_qr = _crossing(y, z, -(sh - 2.0), tip, +1)
    return {"flange_height": sh, "flange_thickness": y_sd - back, "qR": y_sd - y_qr,
            "flange_tip_y": float(y[tip]), "inner_face_y": back}


def rail_dimensions(p: Profile, depth: float = GAUGE_DEPTH) -> dict[str, float]:
    """Head width, and the gauge point at ``depth`` below the top, of a rail [mm].

    The head width is the lateral extent of the profile (the shipped rails end at the head's
    widest point); the gauge point is where the gauge face (negative y) reaches ``depth``
    below the top, walking outward from the top.
    """
    y, z = p.y * 1e3, p.z * 1e3
    top = int(np.argmax(z))
    level = float(z[top]) - depth * 1e3
    return {"head_width": float(y[-1] - y[0]), "top_y": float(y[top]),
            "gauge_point_y": _crossing(y, z, level, top, -1),
            "field_point_y": _crossing(y, z, level, top, +1), "gauge_depth": depth * 1e3}


# -- validation ----------------------------------------------------------------------------

def _segments_cross(y: np.ndarray, z: np.ndarray) -> tuple[int, int] | None:
    """The first pair (i, j) of non-adjacent segments i->i+1 and j->j+1 that cross."""
    p0 = np.stack([y[:-1], z[:-1]], axis=1)
    p1 = np.stack([y[1:], z[1:]], axis=1)
    d = p1 - p0
    n = len(d)
    for i in range(n - 2):
        a, da = p0[i], d[i]
        b, db = p0[i + 2:], d[i + 2:]
        den = da[0] * db[:, 1] - da[1] * db[:, 0]
        ab = b - a
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (ab[:, 0] * db[:, 1] - ab[:, 1] * db[:, 0]) / den
            u = (ab[:, 0] * da[1] - ab[:, 1] * da[0]) / den
        hit = np.nonzero((den != 0) & (t > 0) & (t < 1) & (u > 0) & (u < 1))[0]
        if hit.size:
            return i, i + 2 + int(hit[0])
    return None


def _shape(y: np.ndarray, z: np.ndarray) -> tuple[float, float, float, float]:
    """(rise of the ends above the lowest interior point, both sides; fall of the ends below
    the highest interior point, both sides) [same unit as z]."""
    lo, hi = int(np.argmin(z)), int(np.argmax(z))
    rise = (float(z[:lo + 1].max() - z[lo]), float(z[lo:].max() - z[lo]))
    fall = (float(z[hi] - z[:hi + 1].min()), float(z[hi] - z[hi:].min()))
    return rise[0], rise[1], fall[0], fall[1]


def check_profile(y_mm: Iterable[float], z_mm: Iterable[float], kind: Kind, *,
                  file: str = "<data>", lines: Iterable[int | None] | None = None,
                  name: str | None = None, source: str = "", status: str = "measured",
                  flange_back_mm: float | None = None, notes: Iterable[str] = ()) -> Profile:
    """Validate points in railforce's convention (in mm) and make a :class:`Profile`.

    ``lines`` gives the file's line of each point, for messages. Points may be given with
    y decreasing: they are reversed. Raises :class:`CaseError` with the first problem found
    (docs/profiles.md, "Validation" lists the rules in the order they are checked).
    """
    y = np.asarray(list(y_mm), dtype=float)
    z = np.asarray(list(z_mm), dtype=float)
    ln = list(lines) if lines is not None else [None] * len(y)
    if len(ln) != len(y) or len(z) != len(y):
        raise ValueError("y, z and lines must have the same length")

    def fail(message: str, line: int | None = None) -> CaseError:
        return CaseError([Problem(file, line, "", message)])

    if kind not in ("wheel", "rail"):
        raise fail(f"unknown profile kind '{kind}': give wheel or rail")
    if len(y) == 0:
        raise fail("no profile points: the file is empty (or holds only comments)")
    bad = np.nonzero(~(np.isfinite(y) & np.isfinite(z)))[0]
    if bad.size:
        i = int(bad[0])
        raise fail(f"point {i + 1} is not a finite number (y = {y[i]}, z = {z[i]})", ln[i])
    if len(y) < MIN_POINTS:
        raise fail(f"too few points: {len(y)}; a profile needs at least {MIN_POINTS} "
                   "(a measured profile has hundreds)", ln[-1])
    span = float(y.max() - y.min())
    if span < SPAN_MM[0]:
        unit = "metres" if span < 1.0 else "inches or centimetres"
        raise fail(f"wrong units: the lateral coordinates span {span:.4g}, which looks like "
                   f"{unit}; profile files are in millimetres (a wheel spans about 130 mm, a "
                   "rail head about 70 mm)", ln[0])
    if span > SPAN_MM[1]:
        raise fail(f"wrong units: the lateral coordinates span {span:.4g}, more than "
                   f"{SPAN_MM[1]:g} mm: not a profile in millimetres (micrometres?)", ln[0])
    same = np.nonzero((np.diff(y) == 0.0) & (np.diff(z) == 0.0))[0]
    if same.size:
        i = int(same[0])
        raise fail(f"duplicated point ({y[i]:g}, {z[i]:g}) at lines {ln[i]} and {ln[i + 1]}",
                   ln[i + 1])
    if y[-1] < y[0]:
        y, z, ln = y[::-1].copy(), z[::-1].copy(), ln[::-1]
    dy = np.diff(y)
    if np.any(dy <= 0.0):
        cross = _segments_cross(y, z)
        if cross is not None:
            i, j = cross
            raise fail(f"the profile intersects itself: the segment from line {ln[i]} to "
                       f"{ln[i + 1]} crosses the one from line {ln[j]} to {ln[j + 1]}",
                       ln[j + 1])
        i = int(np.nonzero(dy <= 0.0)[0][0])
        raise fail(f"the lateral coordinate is not monotonic: it goes from {y[i]:g} to "
                   f"{y[i + 1]:g} mm at line {ln[i + 1]}, against the direction of the "
                   "others; a profile must be a function z(y) (cut off a vertical or "
                   "overhanging part such as the back face of the flange)", ln[i + 1])
    gaps = np.hypot(dy, np.diff(z))
    g = int(np.argmax(gaps))
    if gaps[g] > MAX_GAP_MM:
        raise fail(f"a gap of {gaps[g]:.3g} mm between the points at lines {ln[g]} and "
                   f"{ln[g + 1]}, more than the {MAX_GAP_MM:g} mm railforce accepts "
                   "(missing data?)", ln[g + 1])
    rise_l, rise_r, fall_l, fall_r = _shape(y, z)
    if kind == "wheel":
        if fall_l > 5.0 and fall_r > 5.0 and min(rise_l, rise_r) < 5.0:
            raise fail(f"this looks like a rail, not a wheel: its highest point is inside "
                       f"the profile, {fall_l:.3g} and {fall_r:.3g} mm above its two ends "
                       "(a wheel's flange tip is its lowest point); or its vertical axis is "
                       "reversed (say '# z: down')", ln[int(np.argmax(z))])
        flange = y < 0.0
        if not flange.any() or not (y > 0.0).any():
            raise fail(f"the tread datum y = 0 is not inside the profile (y from {y[0]:g} to "
                       f"{y[-1]:g} mm): the origin must be on the tread datum, 70 mm from "
                       "the inner face", ln[0])
        lo = int(np.argmin(z))
        depth = -float(z[flange].min())
        tip_line = ln[int(np.argmin(np.where(flange, z, np.inf)))]
        if y[lo] > 0.0 and -z[lo] >= FLANGE_DEPTH_MM[0]:
            raise fail(f"the flange is at positive y (its tip at y = {y[lo]:g} mm): the file's "
                       "lateral axis points toward the gauge side; say '# y: gauge' (text) "
                       "or mirror it (SIMPACK mirror.y = 1)", ln[lo])
        z0 = float(np.interp(0.0, y, z))
        if abs(z0) > ORIGIN_TOL_MM:
            raise fail(f"the origin is not on the tread datum: z = {z0:.3g} mm at y = 0 "
                       f"(expected 0 within {ORIGIN_TOL_MM:g} mm)",
                       ln[int(np.argmin(np.abs(y)))])
        if depth < FLANGE_DEPTH_MM[0]:
            raise fail(f"flange missing: the deepest point on the flange side (y < 0) is "
                       f"{depth:.3g} mm below the tread datum; a wheel's flange reaches "
                       f"{FLANGE_DEPTH_MM[0]:g}-{FLANGE_DEPTH_MM[1]:g} mm (28 mm on a new "
                       "S1002 or GOST 10791 wheel)", tip_line)
        if depth > FLANGE_DEPTH_MM[1]:
            raise fail(f"the flange tip is {depth:.3g} mm below the tread datum, deeper than "
                       f"{FLANGE_DEPTH_MM[1]:g} mm: not a wheel in mm with its origin on "
                       "the tread datum?", tip_line)
        back = FLANGE_BACK_Y * 1e3 if flange_back_mm is None else flange_back_mm
        if y[0] < back - ORIGIN_TOL_MM:
            raise fail(f"the profile reaches y = {y[0]:g} mm, beyond the wheel's inner face "
                       f"at {back:g} mm", ln[0])
    else:
        if rise_l > 5.0 and rise_r > 5.0 and min(fall_l, fall_r) < 5.0:
            raise fail(f"this looks like a wheel, not a rail: its lowest point is inside the "
                       f"profile, {rise_l:.3g} and {rise_r:.3g} mm below its two ends (a "
                       "flange); a rail's top is its highest point; or its vertical axis is "
                       "reversed", ln[int(np.argmin(z))])
        top = int(np.argmax(z))
        if abs(z[top]) > ORIGIN_TOL_MM or abs(y[top]) > 20.0:
            raise fail(f"the origin is not on the top of the head: the highest point is at "
                       f"({y[top]:g}, {z[top]:g}) mm; expected z = 0 within "
                       f"{ORIGIN_TOL_MM:g} mm near y = 0", ln[top])
        if z[0] > z[top] - GAUGE_DEPTH * 1e3:
            raise fail(f"the gauge face (negative y) ends {z[top] - z[0]:.3g} mm below the "
                       f"top, less than the gauge depth {GAUGE_DEPTH * 1e3:g} mm: the gauge "
                       "point cannot be found", ln[0])
        back = None
    return Profile(kind=kind, name=name or Path(file).stem, y=y * 1e-3, z=z * 1e-3,
                   source=source or f"file {file}", status=status,
                   path=None if file.startswith("<") else file,
                   flange_back_y=None if back is None else back * 1e-3, notes=tuple(notes))


# -- readers -------------------------------------------------------------------------------

class _FileProblem(Exception):
    def __init__(self, message: str, line: int | None = None):
        self.message, self.line = message, line
        super().__init__(message)


_NUM = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$|^[+-]?(nan|inf)$", re.I)


def _number(text: str, line: int, what: str) -> float:
    t = text.strip()
    if not _NUM.match(t):
        raise _FileProblem(f"{what} '{t}' is not a number", line)
    return float(t)


def _read_text(lines: list[str]) -> tuple[list[float], list[float], list[int], dict[str, str]]:
    """Two-column text: ``# key: value`` directives, an optional header row, y z rows."""
    meta: dict[str, str] = {}
    ys: list[float] = []
    zs: list[float] = []
    nums: list[int] = []
    header_seen = False
    for i, raw in enumerate(lines, start=1):
        s = raw.strip()
        if not s:
            continue
        if s.startswith("#"):
            m = re.match(r"#\s*([A-Za-z_][A-Za-z0-9_ ]*?)\s*:\s*(.*)$", s)
            if m:
                meta.setdefault(m.group(1).strip().lower(), m.group(2).strip())
            continue
        parts = [p for p in re.split(r"[,;\t ]+", s) if p]
        if not ys and not header_seen and parts and not any(_NUM.match(p) for p in parts):
            header_seen = True  # a row of column names
            continue
        if len(parts) != 2:
            raise _FileProblem(f"expected two columns (lateral, vertical in mm), found "
                               f"{len(parts)}: '{s[:60]}'", i)
        ys.append(_number(parts[0], i, "lateral value"))
        zs.append(_number(parts[1], i, "vertical value"))
        nums.append(i)
    return ys, zs, nums, meta


_SIMPACK_APPLIED = {"shift.y", "shift.z", "mirror.y", "mirror.z", "inversion", "units.len.f",
                    "bound.y.min", "bound.y.max"}
_SIMPACK_IGNORED = {"approx.smooth", "file", "file.mtime", "comment", "type", "version",
                    "units.len", "units.ang", "units.ang.f", "point.dist.min"}


def _read_simpack(lines: list[str]) -> tuple[list[float], list[float], list[int], dict[str, str]]:
    """SIMPACK profile: header/spline/point sections, ``key = value``, '!' comments."""
    meta: dict[str, str] = {}
    ys: list[float] = []
    zs: list[float] = []
    nums: list[int] = []
    section: list[str] = []
    seen_point = False
    for i, raw in enumerate(lines, start=1):
        s = raw.split("!", 1)[0].strip()
        if not s:
            continue
        low = s.lower()
        m = re.match(r"^([a-z_]+)\.(begin|end)$", low)
        if m:
            name, what = m.groups()
            if name not in ("header", "spline", "point"):
                raise _FileProblem(f"unknown SIMPACK section '{name}'", i)
            if what == "begin":
                section.append(name)
                seen_point |= name == "point"
            elif not section or section[-1] != name:
                raise _FileProblem(f"'{s}' closes a section that is not open", i)
            else:
                section.pop()
            continue
        if "=" in s:
            key, value = (t.strip() for t in s.split("=", 1))
            key = key.lower()
            if not section:
                raise _FileProblem(f"keyword '{key}' outside a section", i)
            if key in _SIMPACK_APPLIED or key in _SIMPACK_IGNORED:
                meta[key] = value
                meta[key + "@line"] = str(i)
            elif key in ("rotate", "bound.z.min", "bound.z.max"):
                if _number(value, i, key) != 0.0:
                    raise _FileProblem(f"SIMPACK option {key} = {value} is not supported "
                                       "(railforce does not rotate or clip profiles); give "
                                       "the points as they are", i)
            else:
                raise _FileProblem(f"unknown SIMPACK keyword '{key}'", i)
            continue
        if section[-1:] != ["point"]:
            raise _FileProblem(f"data outside a point section: '{s[:60]}'", i)
        parts = s.replace(",", " ").split()
        if len(parts) < 2 or len(parts) > 3:
            raise _FileProblem(f"expected 'y z' or 'y z weight', found {len(parts)} values", i)
        ys.append(_number(parts[0], i, "y value"))
        zs.append(_number(parts[1], i, "z value"))
        nums.append(i)
    if not seen_point:
        raise _FileProblem("no point.begin section: not a SIMPACK profile file")
    if section:
        raise _FileProblem(f"section '{section[-1]}' is not closed ({section[-1]}.end)",
                           len(lines))
    return ys, zs, nums, meta


def _read_miniprof(lines: list[str]) -> tuple[list[float], list[float], list[int], dict[str, str]]:
    """MiniProf .whl/.ban: ``Key=Value`` header lines, then data rows (ColumnDef)."""
    meta: dict[str, str] = {}
    rows: list[tuple[int, list[str]]] = []
    for i, raw in enumerate(lines, start=1):
        if i <= 3 and "[FileInfo]" in raw:
            raise _FileProblem("a multi-part MiniProf file ([FileInfo] sections) is not read: "
                               "export the profile as a single .whl or .ban file", i)
        if i <= 3 and "MINIPROF" in raw.upper() and "=" not in raw:
            raise _FileProblem("an old-style MiniProf file (MINIPROF header) is not read: "
                               "export it again as a current .whl or .ban file", i)
        s = re.split(r'["!%]', raw, maxsplit=1)[0].strip()
        if not s:
            continue
        if "=" in s:
            key, value = (t.strip() for t in s.split("=", 1))
            meta[key.lower()] = value
            continue
        rows.append((i, [p for p in re.split(r"[,\s]+", s) if p]))
    cols = [c.strip().upper() for c in meta.get("columndef", "X,Y").split(",")]
    if "X" not in cols or "Y" not in cols:
        raise _FileProblem(f"ColumnDef '{meta.get('columndef')}' has no X and Y columns")
    ix, iy = cols.index("X"), cols.index("Y")
    ys: list[float] = []
    zs: list[float] = []
    nums: list[int] = []
    for i, parts in rows:
        if len(parts) < max(ix, iy) + 1:
            raise _FileProblem(f"expected {len(cols)} columns ({','.join(cols)}), found "
                               f"{len(parts)}", i)
        ys.append(_number(parts[ix], i, "X value"))
        zs.append(_number(parts[iy], i, "Y value"))
        nums.append(i)
    return ys, zs, nums, meta


def _choose_kind(ext: str, asked: str | None, stated: str | None, file: str) -> Kind:
    by_ext = _KIND_OF_EXT.get(ext)
    if asked is not None and asked not in ("wheel", "rail"):
        raise CaseError.single(file, f"unknown profile kind '{asked}': give wheel or rail")
    if stated is not None and stated not in ("wheel", "rail"):
        raise CaseError.single(file, f"'# kind: {stated}': give wheel or rail")
    for known, how in ((by_ext, f"a {ext} file is a {by_ext} profile"),
                       (stated, f"the file says '# kind: {stated}'")):
        if known is not None and asked is not None and known != asked:
            raise CaseError.single(file, f"{how}, but it was given as a {asked}: a "
                                         f"{known} cannot be used as a {asked}")
    kind = asked or by_ext or stated
    if kind is None:
        raise CaseError.single(file, "say whether this is a wheel or a rail: a '# kind: "
                                     "wheel' line in the file, or --kind")
    return kind  # type: ignore[return-value]


def load_profile(path: str | os.PathLike[str], kind: str | None = None, *,
                 name: str | None = None, display: str | None = None) -> Profile:
    """Read and validate a profile file (docs/profiles.md, "Formats").

    ``kind`` (``"wheel"``/``"rail"``) is required for text files without a ``# kind:`` line;
    a SIMPACK or MiniProf file's extension says it, and a contradicting ``kind`` is refused.
    ``display`` names the file in messages (default: ``path`` as given). Raises
    :class:`CaseError` naming file, line and problem.
    """
    path = Path(path)
    file = display or str(path)
    ext = path.suffix.lower()
    fmt = _EXTENSIONS.get(ext)
    if fmt is None:
        raise CaseError.single(file, f"unknown profile format '{ext or '(no extension)'}': "
                                     "give .csv/.txt/.dat (two columns in mm), SIMPACK .prw/"
                                     ".prr or MiniProf .whl/.ban")
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise CaseError.single(file, "no such profile file") from None
    except OSError as exc:
        raise CaseError.single(file, f"cannot read the profile file: {exc.strerror}") from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        try:
            text = raw.decode("cp1252")  # MiniProf writes Windows text
        except UnicodeDecodeError:
            raise CaseError.single(file, "not a text file") from None
    lines = text.splitlines()
    reader = {"text": _read_text, "simpack": _read_simpack, "miniprof": _read_miniprof}[fmt]
    try:
        ys, zs, nums, meta = reader(lines)
    except _FileProblem as exc:
        raise CaseError.single(file, exc.message, line=exc.line) from None
    kind_ = _choose_kind(ext, kind, meta.get("kind") if fmt == "text" else None, file)
    y = np.asarray(ys, dtype=float)
    z = np.asarray(zs, dtype=float)
    notes: list[str] = []
    back: float | None = None
    if fmt == "text":
        y, z, back = _text_convention(y, z, meta, kind_, file, lines)
    elif fmt == "simpack":
        y, z, nums = _simpack_convention(y, z, nums, meta, file)
    else:
        y, z, notes = _miniprof_convention(y, z, kind_)
    status = meta.get("status", "measured") if fmt == "text" else "measured"
    if fmt == "text" and meta.get("assumptions"):
        notes.append(f"assumed: {meta['assumptions']}")
    if status not in STATUSES:
        raise CaseError.single(file, f"'# status: {status}': give one of {', '.join(STATUSES)}")
    return check_profile(y, z, kind_, file=file, lines=nums,
                         name=name or meta.get("name") or path.stem,
                         source=meta.get("source", "") or f"file {path.name}",
                         status=status, flange_back_mm=back, notes=notes)


def _directive_line(lines: list[str], key: str) -> int | None:
    for i, s in enumerate(lines, start=1):
        if re.match(rf"\s*#\s*{key}\s*:", s, re.I):
            return i
    return None


def _text_convention(y, z, meta, kind, file, lines):
    def bad(key: str, expected: str) -> CaseError:
        return CaseError.single(file, f"'# {key}: {meta[key]}': expected {expected}",
                                line=_directive_line(lines, key))

    units = meta.get("units", "mm").lower()
    if units not in ("mm", "m"):
        raise bad("units", "mm or m")
    if units == "m":
        y, z = y * 1e3, z * 1e3
    zdir = meta.get("z", "up").lower()
    if zdir not in ("up", "down"):
        raise bad("z", "up or down")
    if zdir == "down":
        z = -z
    ydir = meta.get("y", "field").lower()
    if ydir not in ("field", "gauge"):
        raise bad("y", "field (y grows toward the field side) or gauge")
    if ydir == "gauge":
        y = -y
    back = None
    if "flange_back" in meta:
        if kind != "wheel":
            raise bad("flange_back", "nothing: a rail has no flange back")
        try:
            back = float(meta["flange_back"])
        except ValueError:
            raise bad("flange_back", "the lateral position of the inner face in mm, e.g. "
                                     "-70") from None
        if not -90.0 <= back <= -50.0:
            raise bad("flange_back", "a position between -90 and -50 mm")
    origin = meta.get("origin", "tread-datum" if kind == "wheel" else "top-centre").lower()
    wheel_origins = ("tread-datum", "inner-face")
    rail_origins = ("top-centre", "top-center")
    if origin not in (wheel_origins if kind == "wheel" else rail_origins):
        raise bad("origin", " or ".join(wheel_origins if kind == "wheel" else rail_origins[:1]))
    if origin == "inner-face":
        # y measured from the wheel's inner face: the tread datum is 70 mm from it
        b = FLANGE_BACK_Y * 1e3 if back is None else back
        y = y + b
        if y.size and (y.min() <= 0.0 <= y.max()):
            z = z - np.interp(0.0, *(_sorted(y, z)))
    return y, z, back


def _sorted(y, z):
    order = np.argsort(y, kind="stable")
    return y[order], z[order]


def _simpack_convention(y, z, nums, meta, file):
    def num(key: str, default: float) -> float:
        if key not in meta:
            return default
        line = int(meta[key + "@line"])
        try:
            return _number(meta[key], line, key)
        except _FileProblem as exc:
            raise CaseError.single(file, exc.message, line=exc.line) from None

    y = y + num("shift.y", 0.0)
    z = z + num("shift.z", 0.0)
    lo, hi = num("bound.y.min", 0.0), num("bound.y.max", 0.0)
    if lo < hi:
        keep = (y >= lo) & (y <= hi)
        y, z, nums = y[keep], z[keep], [n for n, k in zip(nums, keep, strict=True) if k]
    if num("mirror.y", 0.0) == 1.0:
        y = -y
    if num("mirror.z", 0.0) == 1.0:
        z = -z
    factor = num("units.len.f", 1000.0)
    if factor <= 0.0:
        raise CaseError.single(file, f"units.len.f = {factor:g}: must be above 0",
                               line=int(meta["units.len.f@line"]))
    scale = 1000.0 / factor  # to mm
    # SIMPACK's profile z points down
    return y * scale, -z * scale, nums


def _miniprof_convention(y, z, kind):
    # MiniProf: X lateral, Y vertical pointing down [mm]
    z = -z
    notes: list[str] = []
    if kind == "wheel" and y.size >= 2:
        # aligned on the flange back as the instrument references it: the first point of the
        # flange side is the inner face, the tread datum 70 mm from it
        y_s, z_s = _sorted(y, z)
        shift = FLANGE_BACK_Y * 1e3 - float(y_s[0])
        y = y + shift
        if y.min() <= 0.0 <= y.max():
            dz = float(np.interp(0.0, y_s + shift, z_s))
            z = z - dz
            notes.append(f"aligned on the flange back: y shifted by {shift:+.3f} mm and z by "
                         f"{-dz:+.3f} mm so that the inner face is at -70 mm and the tread "
                         "datum at (0, 0)")
    return y, z, notes


# -- built profiles ------------------------------------------------------------------------

def _profile_dir():
    from railforce.resources import configs_dir

    return configs_dir() / "profiles"


#: Shipped profiles: name -> file in configs/profiles/.
_SHIPPED = {"S1002": "S1002.csv", "60E1": "60E1.csv", "GOST-10791-new": "GOST-10791-new.csv",
            "R65": "R65.csv"}
_ALIASES = {"UIC60": "60E1", "GOST10791": "GOST-10791-new", "GOST-10791": "GOST-10791-new",
            "P65": "R65"}


def _shipped_name(name: str) -> str | None:
    for key in (*_SHIPPED, *_ALIASES):
        if key.lower() == name.strip().lower():
            return _ALIASES.get(key, key)
    return None


def shipped_profile(name: str) -> Profile:
    """A profile shipped with railforce by name (:func:`shipped_profiles` lists them)."""
    key = _shipped_name(name)
    if key is None:
        raise CaseError.single(name, f"no shipped profile named '{name}'; shipped: "
                                     f"{', '.join(_SHIPPED)}")
    entry = _profile_dir() / _SHIPPED[key]
    from importlib.resources import as_file

    with as_file(entry) as real:
        p = load_profile(real, name=key, display=f"{key} (shipped, {_SHIPPED[key]})")
    return replace(p, path=None)  # built in: no user file


def _header(entry) -> dict[str, str]:
    meta: dict[str, str] = {}
    for s in entry.read_text(encoding="utf-8").splitlines():
        m = re.match(r"#\s*([A-Za-z_]+)\s*:\s*(.*)$", s.strip())
        if m:
            meta.setdefault(m.group(1).lower(), m.group(2).strip())
        elif s.strip() and not s.startswith("#"):
            break
    return meta


def shipped_profiles() -> dict[str, str]:
    """Names of the shipped profiles -> 'kind, status: source' (one line each)."""
    out = {}
    for key, fname in _SHIPPED.items():
        meta = _header(_profile_dir() / fname)
        out[key] = f"{meta.get('kind', '?')}, {meta.get('status', '?')}: {meta.get('source', '')}"
    return out


def cone_wheel(conicity: float, *, flange_conicity: float | None = None,
               kink_y: float = -0.010, flange_root_y: float = -0.032,
               flange_angle: float = math.radians(70.0), flange_height: float = 0.028,
               flange_back_y: float = FLANGE_BACK_Y, field_y: float = 0.060,
               step: float = 0.0005, name: str | None = None) -> Profile:
    """A synthetic wheel: a cone of ``conicity`` on the tread, for checks (status synthetic).

    z = conicity * y from ``kink_y`` to ``field_y``; ``flange_conicity`` (default: the same)
    from ``flange_root_y`` to ``kink_y``; then a straight flange flank at ``flange_angle`` to
    the tip at ``-flange_height``, a 2 mm flat tip and a flank of the same angle up the back,
    ending at ``flange_back_y``. All lengths in m.
    """
    fc = conicity if flange_conicity is None else flange_conicity
    if not (flange_back_y < flange_root_y < kink_y <= 0.0 < field_y):
        raise ValueError("need flange_back_y < flange_root_y < kink_y <= 0 < field_y")
    z_root = conicity * kink_y + fc * (flange_root_y - kink_y)
    slope = math.tan(flange_angle)
    y_tip_front = flange_root_y - (z_root + flange_height) / slope
    y_tip_back = y_tip_front - 0.002
    if y_tip_back <= flange_back_y:
        raise ValueError("the flange does not fit between flange_back_y and flange_root_y")
    ys = np.unique(np.concatenate([
        np.arange(flange_back_y, y_tip_back, step / 4), [y_tip_back],
        np.arange(y_tip_back, y_tip_front, step / 4), [y_tip_front],
        np.arange(y_tip_front, flange_root_y, step / 4), [flange_root_y],
        np.arange(flange_root_y, field_y, step), [field_y]]))

    def zf(y: float) -> float:
        if y >= kink_y:
            return conicity * y
        if y >= flange_root_y:
            return conicity * kink_y + fc * (y - kink_y)
        if y >= y_tip_front:
            return z_root - slope * (flange_root_y - y)
        if y >= y_tip_back:
            return -flange_height
        return -flange_height + slope * (y_tip_back - y)

    zs = np.array([zf(v) for v in ys])
    label = name or (f"cone {conicity:g}" + (f"/{fc:g}" if flange_conicity is not None else ""))
    return Profile(kind="wheel", name=label, y=ys, z=zs,
                   source=f"synthetic cone wheel, conicity {conicity:g}, flange-side "
                          f"conicity {fc:g} from y = {kink_y * 1e3:g} mm",
                   status="synthetic", path=None, flange_back_y=flange_back_y)


def arc_chain_head(radii: tuple[float, ...], ends: tuple[float, ...], *, side_slope: float,
                   half_width: float, step: float = 0.00025) -> tuple[np.ndarray, np.ndarray]:
    """A symmetric rail head from tangent arcs and a straight side face (lengths in m).

    The crown arc of ``radii[0]`` is centred on the axis below the top; each next arc is
    tangent to the previous one where that ends at lateral position ``ends[k]`` (one fewer
    end than radii: the last arc ends where it is tangent to the side face). The side face
    is a straight line falling outward with lateral run ``side_slope`` per unit depth
    (1/20: the head widens by 1 mm per 20 mm of depth), tangent to the last arc, down to
    ``half_width``. Returns (y, z) over the whole head, y increasing, z(0) = 0.
    """
    if len(ends) != len(radii) - 1:
        raise ValueError("give one end fewer than radii")
    centres: list[tuple[float, float]] = [(0.0, -radii[0])]
    angles = [0.0]  # polar angle (from the vertical) where each arc starts
    for k, ye in enumerate(ends):
        cy, cz = centres[-1]
        a = math.asin((ye - cy) / radii[k])
        angles.append(a)
        # next centre on the common normal, radius radii[k + 1]
        centres.append((cy + (radii[k] - radii[k + 1]) * math.sin(a),
                        cz + (radii[k] - radii[k + 1]) * math.cos(a)))
    # last arc: tangent to a line whose outward normal makes angle (pi/2 - atan(side_slope))
    # with the vertical, i.e. the arc ends at polar angle a_end
    a_end = math.pi / 2 + math.atan(side_slope)
    r = radii[-1]
    cy, cz = centres[-1]
    yt, zt = cy + r * math.sin(a_end), cz + r * math.cos(a_end)
    if yt > half_width:
        raise ValueError("the side face lies outside half_width")
    pieces_y: list[np.ndarray] = []
    pieces_z: list[np.ndarray] = []
    bounds = [*angles, a_end]
    for k in range(len(radii)):
        cy, cz = centres[k]
        n = max(4, int(radii[k] * (bounds[k + 1] - bounds[k]) / step) + 1)
        a = np.linspace(bounds[k], bounds[k + 1], n, endpoint=False)
        pieces_y.append(cy + radii[k] * np.sin(a))
        pieces_z.append(cz + radii[k] * np.cos(a))
    depth = (half_width - yt) / side_slope
    n = max(4, int(math.hypot(depth, half_width - yt) / step) + 1)
    t = np.linspace(0.0, 1.0, n)
    pieces_y.append(yt + t * (half_width - yt))
    pieces_z.append(zt - t * depth)
    yh = np.concatenate(pieces_y)
    zh = np.concatenate(pieces_z)
    yh, idx = np.unique(np.round(yh, 12), return_index=True)
    zh = zh[idx]
    y = np.concatenate([-yh[::-1], yh[1:]]) if yh[0] == 0.0 else np.concatenate([-yh[::-1],
                                                                                  yh])
    z = np.concatenate([zh[::-1], zh[1:]]) if yh[0] == 0.0 else np.concatenate([zh[::-1], zh])
    return y, z


def rounded_rail(head_radius: float = 0.300, *, corner_radius: float = 0.013,
                 half_width: float = 0.036, side_slope: float = 1 / 20,
                 name: str | None = None) -> Profile:
    """A synthetic rail: a crown of ``head_radius`` and gauge corners of ``corner_radius``
    (tangent), straight side faces (``side_slope``) down to ``half_width``; for checks."""
    # the crown ends where the corner arc, tangent to it, turns into a side face 10 mm deep
    a_end = math.pi / 2 + math.atan(side_slope)
    y_side = half_width - 0.010 * side_slope
    sin_a = (y_side - corner_radius * math.sin(a_end)) / (head_radius - corner_radius)
    if not 0.0 < sin_a < 1.0:
        raise ValueError("the corner radius does not fit the half width")
    y, z = arc_chain_head((head_radius, corner_radius), (head_radius * sin_a,),
                          side_slope=side_slope, half_width=half_width)
    return Profile(kind="rail", name=name or f"rounded rail R{head_radius * 1e3:g}",
                   y=y, z=z, source=f"synthetic rail head: crown R{head_radius * 1e3:g} mm, "
                   f"corners R{corner_radius * 1e3:g} mm, sides {side_slope:g}",
                   status="synthetic")


# -- the case file's section ---------------------------------------------------------------

def parse_inclination(value: Any) -> float:
    """A rail inclination as its tangent: ``"1:40"``, ``"1/20"``, ``0``, ``0.025``.

    Raises ``ValueError`` with what is expected.
    """
    if isinstance(value, bool):
        raise ValueError("expected '1:n' (e.g. '1:40', '1:20') or 0")
    if isinstance(value, int | float):
        v = float(value)
    elif isinstance(value, str):
        m = re.fullmatch(r"\s*1\s*[:/]\s*(\d+(?:\.\d*)?)\s*", value)
        if m:
            n = float(m.group(1))
            if n <= 0.0:
                raise ValueError(f"'{value}': n of 1:n must be above 0")
            v = 1.0 / n
        else:
            try:
                v = float(value)
            except ValueError:
                raise ValueError(f"'{value}': expected '1:n' (e.g. '1:40', '1:20') or 0"
                                 ) from None
    else:
        raise ValueError("expected '1:n' (e.g. '1:40', '1:20') or 0")
    if not (0.0 <= v <= 0.1) or not math.isfinite(v):
        raise ValueError(f"inclination {v:.6g} is outside 0 .. 1:10")
    return v


def profile_from_data(data: Mapping[str, Any]) -> Profile:
    """A Profile from the data a resolved case carries (``contact.profiles.loaded``)."""
    return Profile(kind=data["kind"], name=data["name"], y=np.asarray(data["y"]),
                   z=np.asarray(data["z"]), source=data["source"], status=data["status"],
                   path=data.get("file"), flange_back_y=data.get("flange_back_y"))


def load_named(name: str, kind: Kind, base_dir: str | os.PathLike[str] | None) -> Profile:
    """A shipped profile by name, or a file relative to ``base_dir`` (the case's folder)."""
    if _shipped_name(name) is not None and not re.search(r"[/\\.]", name):
        p = shipped_profile(name)
        if p.kind != kind:
            raise CaseError.single(name, f"the shipped profile {p.name} is a {p.kind}, not a "
                                         f"{kind}")
        return p
    base = Path.cwd() if base_dir is None else Path(base_dir)
    display = os.path.normpath(base / name)
    if not re.search(r"[/\\.]", name):
        raise CaseError.single(name, f"no shipped profile named '{name}' (shipped: "
                                     f"{', '.join(_SHIPPED)}), and not a file name")
    target = (base / name).resolve()
    if not target.is_relative_to(base.resolve()):
        raise CaseError.single(display, f"the profile file is outside the case file's folder "
                                        f"({base}); copy it next to the case file")
    return load_profile(target, kind, display=display)


@dataclass(frozen=True, eq=False)
class ProfileSet:
    """The profiles and numbers of a case's ``contact.profiles`` (docs/profiles.md).

    ``wheels[(wheelset, side)]`` and ``radii[(wheelset, side)]`` per wheel (side ``"left"`` /
    ``"right"``), ``rails[side]``; gauge, gauge depth and back-to-back distance in m, the
    inclination as a tangent (1/40 = 0.025).
    """

    wheels: dict[tuple[str, str], Profile]
    radii: dict[tuple[str, str], float]
    rails: dict[str, Profile]
    gauge: float
    gauge_depth: float
    back_to_back: float
    inclination: float
    notes: tuple[str, ...] = ()

    def setup(self, wheelset: str):
        """The :class:`~railforce.contact.profile_geometry.ContactSetup` of one wheelset: its
        two wheels with their radii on the two rails, at this set's gauge, back-to-back
        distance and inclination."""
        from railforce.contact.profile_geometry import ContactSetup

        return ContactSetup(
            wheel_left=self.wheels[(wheelset, "left")],
            wheel_right=self.wheels[(wheelset, "right")], rail_left=self.rails["left"],
            rail_right=self.rails["right"], gauge=self.gauge, back_to_back=self.back_to_back,
            inclination=self.inclination, radius_left=self.radii[(wheelset, "left")],
            radius_right=self.radii[(wheelset, "right")], gauge_depth=self.gauge_depth)


def chosen_profiles(contact: Any) -> dict | None:
    """The profiles a case's ``contact`` section uses, as summary.json states them (its
    ``contact`` block and the verdict's assumptions): the names per wheel and rail, the
    inclination (a tangent), whether railforce chose them as its gauge's default, and the
    flange contact's creep model (``contact.flange_creep``); None on the conicity model."""
    from railforce.contact.tables import reads_profiles

    if not reads_profiles(contact):
        return None
    p = contact.profiles
    return {"wheel": p.wheel, "wheels": dict(p.wheels), "rail": p.rail, "rails": dict(p.rails),
            "inclination": float(p.inclination), "default_for_gauge": bool(p.default),
            "flange_creep": getattr(contact, "flange_creep", "fastsim")}


def resolve_profiles(case: Any) -> ProfileSet | None:
    """The :class:`ProfileSet` of a resolved case, or None without ``contact.profiles``.

    The profiles come from the data the resolved case carries (read and validated when the
    case was loaded), so a case read back from an output folder gives the same profiles.
    """
    section = getattr(case.contact, "profiles", None)
    if section is None:
        return None
    loaded = section.loaded or {}
    profiles = {key: profile_from_data(value.model_dump() if hasattr(value, "model_dump")
                                       else value) for key, value in loaded.items()}
    wheelsets = case.vehicle.wheelsets
    r0 = float(case.vehicle.wheel.radius.value)
    wheels: dict[tuple[str, str], Profile] = {}
    radii: dict[tuple[str, str], float] = {}
    for ws in wheelsets:
        for side in ("left", "right"):
            key = f"{ws}.{side}"
            wheels[(ws, side)] = profiles.get(f"wheels.{key}", profiles["wheel"])
            radii[(ws, side)] = float(section.radii.get(key, section.radius or r0))
    rails = {side: profiles.get(f"rails.{side}", profiles["rail"]) for side in ("left", "right")}
    gauge = float(section.gauge if section.gauge is not None else case.track.gauge)
    notes: list[str] = []
    b2b = section.back_to_back
    if b2b is None:
        b2b = default_back_to_back(gauge)
        notes.append(f"back_to_back not given: {b2b * 1e3:g} mm, the nominal value for "
                     f"{gauge * 1e3:g} mm gauge")
    return ProfileSet(wheels=wheels, radii=radii, rails=rails, gauge=gauge,
                      gauge_depth=float(section.gauge_depth), back_to_back=float(b2b),
                      inclination=float(section.inclination), notes=tuple(notes))


def default_back_to_back(gauge: float) -> float:
    """Nominal back-to-back distance [m] for a track gauge [m]: 1360 mm (EN 13260) on
    1435 mm, 1440 mm (GOST 11018) on 1520 mm (within 10 mm of these gauges)."""
    if abs(gauge - 1.435) <= 0.010:
        return 1.360
    if abs(gauge - 1.520) <= 0.010:
        return 1.440
    raise ValueError(f"no nominal back-to-back distance for {gauge * 1e3:g} mm gauge")


def wheel_key_problems(section: Any, vehicle: Any) -> list[tuple[tuple[str, ...], str]]:
    """Per-wheel keys of ``contact.profiles`` (wheels, radii) that name no wheelset of the
    vehicle: ``[(field path, message)]``."""
    names = sorted(n for n, b in vehicle.bodies.items() if b.kind == "wheelset")
    out = []
    for field_name in ("wheels", "radii"):
        for key in getattr(section, field_name):
            if key.rsplit(".", 1)[0] not in names:
                out.append((("contact", "profiles", field_name, key),
                            f"'{key}' names no wheelset of the vehicle: expected "
                            f"<wheelset>.left or .right with a wheelset of "
                            f"{', '.join(names)}"))
    return out
