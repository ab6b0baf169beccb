"""A wheel on its rail in the track's cross-section: the one drawing of ``railforce climb
--animate`` and of the vehicle on ``contact.model: climb`` (its animation beside the result
files and the report's cross-sections; docs/climb.md sections 1 and 7.6).

:class:`WheelOnRail` draws one wheel's profile over its rail's into a matplotlib ``Axes``
where a state puts it: the wheelset's lateral position, centre height and roll relative to
that rail (the rail's irregularity, and in the vehicle the rail head's lateral deflection,
taken off), the loaded contact points on the rail, and a note (time, lift, contact angle,
forces). :meth:`WheelOnRail.draw` moves it to another state (one frame of an animation).

For the vehicle the histories hold each wheelset's coordinates counted from its static state
(docs/climb.md 7.1); :func:`vehicle_states` adds that static state (the centre height and roll
at which the elastic contact carries the static wheel loads, found again from the case by
:func:`railforce.climb.vehicle.climb_arrays`: the run does not store it) and takes off the
rails' displacements, so that each wheel is placed relative to its rail exactly as the
contact saw it. :func:`contact_points` finds the loaded contact regions of such a state on
the profiles (by :func:`railforce.climb.model.wheel_forces`: every run of grid points where
the wheel penetrates its rail is one region), :func:`climbing_wheel` the wheel that
climbed highest, :func:`key_instants` the instants a report shows and
:func:`write_vehicle_animation` the GIF (matplotlib.animation with Pillow).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["SECTION_TEXT", "VehicleStates", "WheelOnRail", "animation_rows", "climbing_wheel",
           "contact_points", "key_instants", "run_states", "static_state", "vehicle_states",
           "view_limits", "write_result_animation", "write_vehicle_animation",
           "ANIMATION_FRAMES", "ANIMATION_FPS", "flange_deg"]

#: the texts of a drawing (English: railforce climb's animation; the report passes its own)
SECTION_TEXT = {
    "rail": "rail {name}", "wheel": "wheel {name}", "points": "contact points",
    "rail_static": "rail head at its static place",
    "x": "lateral from the right rail's origin, toward the field side [mm]",
    "height": "height [mm]",
}
#: Frames of a climb's animation, and its frame rate [1/s].
ANIMATION_FRAMES = 48
ANIMATION_FPS = 8
SIDES = ("left", "right")


def _flange_angle() -> float:
    """The contact angle [rad] from which a wheel's contact counts as on its flange (the
    climb's start, as railforce climb's t_flange and the climb model's directing force): the
    climb contact's own threshold, :attr:`railforce.climb.model.ClimbSetup.flange_angle`
    (45 deg), read when it is needed, so that importing this module does not import the
    compiled contact."""
    from railforce.climb.model import ClimbSetup

    return float(ClimbSetup.flange_angle)


def flange_deg() -> float:
    """The climb contact's flange threshold in degrees (45; :func:`_flange_angle`)."""
    return math.degrees(_flange_angle())


def __getattr__(name: str):
    if name == "FLANGE_DEG":  # the threshold in degrees, as a module attribute (flange_deg)
        return flange_deg()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


class WheelOnRail:
    """One wheel over its rail in the track's cross-section, drawn into ``ax``.

    ``side``: the wheel over its rail (a :class:`railforce.contact.profile_geometry._Side`,
    as :func:`railforce.climb.model.prepare` and
    :func:`railforce.contact.profile_geometry.wheel_on_rail` give it). The lateral axis is the
    side coordinate from the rail's origin toward its field side [mm], the vertical the
    height above the rails' origin level [mm]. ``shifted``: also draw the rail head at its
    static place (dashed) when it is drawn deflected (:meth:`draw`'s ``shift``).
    ``legend_loc``, ``legend_kw``: where the legend goes (matplotlib's ``loc`` and further
    arguments, e.g. ``bbox_to_anchor`` to put it below the axes).
    """

    def __init__(self, ax, side, *, text=None, title: str = "", xlim=(-50.0, 40.0),
                 ylim=(-35.0, 45.0), shifted: bool = False, note_size: float = 8,
                 legend_size: float = 7, title_size: float = 9, marker_size: float = 4,
                 legend_loc: str = "lower right", legend_kw: dict | None = None):
        tx = {**SECTION_TEXT, **(text or {})}
        self.side = side
        self.u0 = side.rail_offset
        self.u = np.arange(side.u[0] - 0.035, side.u[-1] + 0.02, 5e-5)  # the whole wheel
        self._shift = 0.0
        if shifted:
            ax.plot((side.u - self.u0) * 1e3, side.zr * 1e3, color="0.6", linewidth=0.8,
                    linestyle="--", label=tx["rail_static"])
        (self.rail_line,) = ax.plot((side.u - self.u0) * 1e3, side.zr * 1e3, color="black",
                                    linewidth=1.3, label=tx["rail"].format(name=side.rail.name))
        (self.wheel_line,) = ax.plot([], [], color="C0", linewidth=1.3,
                                     label=tx["wheel"].format(name=side.wheel.name))
        (self.points,) = ax.plot([], [], "o", color="C3", markersize=marker_size,
                                 label=tx["points"])
        self.note = ax.text(0.02, 0.97, "", transform=ax.transAxes, ha="left", va="top",
                            fontsize=note_size,
                            bbox=dict(facecolor="white", alpha=0.85, edgecolor="0.8"))
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        ax.set_aspect("equal")
        ax.set_xlabel(tx["x"])
        ax.set_ylabel(tx["height"])
        ax.set_title(title, fontsize=title_size)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=legend_size, loc=legend_loc, **(legend_kw or {}))

    def draw(self, y: float, z: float, phi: float, points_u, note: str,
             shift: float = 0.0) -> tuple:
        """The wheel at lateral position ``y`` [m, left positive], centre height ``z`` [m]
        and roll ``phi`` [rad, left side up] of its wheelset relative to its rail's origin,
        its contact points at the side coordinates ``points_u`` [m] (drawn on the rail's
        surface), ``note`` in the corner. ``shift`` [m]: the rail head's lateral deflection
        toward its field side; the rail is drawn there and ``y``, ``points_u`` are taken
        relative to the deflected rail (as the contact sees it), so the wheel is drawn
        ``shift`` further out too. Returns the artists changed."""
        side = self.side
        if shift != self._shift:
            self.rail_line.set_data((side.u - self.u0 + shift) * 1e3, side.zr * 1e3)
            self._shift = shift
        zw, _ = side.wheel_height(np.array([[y]]), np.array([[phi]]), self.u[None, :])
        self.wheel_line.set_data((self.u - self.u0 + shift) * 1e3, (zw[0] + z) * 1e3)
        pu = np.asarray(points_u, float)
        self.points.set_data((pu - self.u0 + shift) * 1e3,
                             np.interp(pu, side.u, side.zr) * 1e3)
        self.note.set_text(note)
        return self.rail_line, self.wheel_line, self.points, self.note


def view_limits(side, y, shift=0.0, lift=0.0) -> tuple[tuple, tuple]:
    """The axis limits [mm] that show ``side``'s wheel over its rail at the lateral positions
    ``y`` [m] (any shape: every frame of an animation) with the rail heads' ``shift``: the
    rail's width, and the flange tip wherever it goes, 8 mm beyond; heights from 35 mm below
    the rail's origin (or below the lowest ``lift``: a wheel that dropped off its rail) to
    45 mm above it or 15 mm above the largest ``lift``."""
    y = np.nan_to_num(np.asarray(y, float))
    shift = np.nan_to_num(np.asarray(shift, float))
    u0 = side.rail_offset
    tip = (side.sign * y + side.datum + side.ye_fine[0] + shift - u0) * 1e3
    lo = min(-50.0, float(np.min(tip)) - 8.0, (side.u[0] - u0) * 1e3 - 8.0)
    hi = max(40.0, (side.u[-1] - u0) * 1e3 + 8.0)
    lift = np.asarray(lift, float)
    top = max(45.0, float(np.nanmax(lift, initial=0.0)) * 1e3 + 15.0)
    bottom = min(-35.0, float(np.nanmin(lift, initial=0.0)) * 1e3 - 35.0)
    return (lo, hi), (bottom, top)


def contact_points(states: VehicleStates, row: int, wheelset: int, side: int, *,
                   angles: bool = False):
    """The side coordinates ``u`` [m] of the contact regions carrying load of one wheel at
    output row ``row``: :func:`railforce.climb.model.wheel_forces` (the contact of the
    dynamics) at the wheel's state relative to its rail, with the velocities left out (they
    enter only the normal damping, which moves a region's load centre, not the region; the
    histories do not store them). ``angles``: also each region's contact angle [rad]
    (``(u, angle)``)."""
    from railforce.climb.model import MAX_POINTS, N_REC, REC, wheel_forces
    from railforce.climb.vehicle import _M_DATUM, _M_HU, _M_HW, _M_R, _M_U0, _M_W0

    arr = states.arrays
    k = int(arr.pair[0, wheelset])
    meta, sizes = arr.meta[k], arr.sizes[k]
    prm = arr.params[0]
    rec = np.zeros((MAX_POINTS, N_REC))
    gbuf = np.empty(int(sizes[1].max()))
    args = (float(states.y[row, wheelset, side]), float(states.z[row, wheelset, side]),
            float(states.phi[row, wheelset, side]))
    om = float(prm[3] / arr.r_static[0, wheelset])
    wheel_forces(arr.wheel[k], meta[_M_W0], meta[_M_HW, 0], sizes[0], arr.rail[k],
                 meta[_M_U0], meta[_M_HU, 0], sizes[1], meta[_M_DATUM], meta[_M_R],
                 arr.hertz[k], prm, side, 0.0, 0.0, *args, om, 0.0, 0.0, 0.0, 0.0, 0.0,
                 0.0, gbuf, rec)
    live = (rec[:, REC.index("active")] > 0) & (rec[:, REC.index("normal")] > 0)
    u = rec[live, REC.index("u")].copy()
    return (u, rec[live, REC.index("angle")].copy()) if angles else u


@dataclass
class VehicleStates:
    """Each wheel of a vehicle on ``contact.model: climb`` relative to its rail, per output
    row: ``y``, ``z``, ``phi`` (n, nws, 2) [m, m, rad] (the wheelset's lateral position and
    centre height less the rail's lateral and vertical displacement and, laterally, its rail
    head's deflection; the wheelset's roll), ``shift`` (n, nws, 2) [m] the rail head's
    deflection toward its field side (0 where the run has none), ``sides`` per wheelset its
    two wheels over their rails, ``z0``, ``phi0`` (nws,) the static state."""

    y: np.ndarray
    z: np.ndarray
    phi: np.ndarray
    shift: np.ndarray
    sides: list
    z0: np.ndarray
    phi0: np.ndarray
    arrays: object = None  #: the case's railforce.climb.vehicle.ClimbArrays


def static_state(case):
    """Per wheelset of a case on ``contact.model: climb`` the static centre height and roll
    (the state its coordinates are counted from, docs/climb.md 7.1) and its two wheels over
    their rails: ``(z0, phi0, sides, arrays)``. Found as the simulation finds it
    (:func:`railforce.climb.vehicle.climb_arrays` on the case's vehicle; ``arrays`` its
    result)."""
    from railforce.article import equations_vehicle
    from railforce.climb.model import prepare
    from railforce.climb.vehicle import _setup_of, climb_arrays
    from railforce.contact.profiles import resolve_profiles
    from railforce.vehicle import assemble

    vehicle = assemble(equations_vehicle(case), free_wheelsets=True)
    arr = climb_arrays([case], [vehicle])
    ps = resolve_profiles(case)
    st = _setup_of(case)
    sides = [prepare(st, ps.setup(ws)).sides for ws in vehicle.wheelsets]
    return np.asarray(arr.z0[0], float), np.asarray(arr.phi0[0], float), sides, arr


def vehicle_states(case, coordinates: dict, rail_lateral, rail_vertical,
                   rail_shift=None, static=None) -> VehicleStates:
    """The wheels of a run on ``contact.model: climb`` relative to their rails.

    ``coordinates``: "ws.y", "ws.z", "ws.phi" -> (n,) arrays as the histories hold them
    (counted from the static state); ``rail_lateral``, ``rail_vertical`` (n, nws, 2) the
    rails' displacements under each wheelset; ``rail_shift`` (n, nws, 2) each rail head's
    lateral deflection toward its field side (None: 0); ``static``: :func:`static_state`'s
    result (found from ``case`` when None)."""
    z0, phi0, sides, arr = static if static is not None else static_state(case)
    names = list(case.vehicle.wheelsets)
    n = len(np.asarray(coordinates[f"{names[0]}.y"]))
    shape = (n, len(names), 2)
    shift = np.zeros(shape) if rail_shift is None else np.nan_to_num(
        np.asarray(rail_shift, float))
    eta_y = np.asarray(rail_lateral, float)
    eta_z = np.asarray(rail_vertical, float)
    sgn = np.array([1.0, -1.0])
    y, z, phi = (np.zeros(shape) for _ in range(3))
    for i, ws in enumerate(names):
        wy = np.asarray(coordinates[f"{ws}.y"], float)
        wz = z0[i] + np.asarray(coordinates[f"{ws}.z"], float)
        wp = phi0[i] + np.asarray(coordinates[f"{ws}.phi"], float)
        for j in range(2):  # as railforce.climb.vehicle.wheelset_climb places each wheel
            y[:, i, j] = wy - eta_y[:, i, j] - sgn[j] * shift[:, i, j]
            z[:, i, j] = wz - eta_z[:, i, j]
            phi[:, i, j] = wp
    return VehicleStates(y, z, phi, shift, sides, z0, phi0, arr)


def climbing_wheel(lift: np.ndarray, events=(), wheelsets=()) -> tuple[int, int]:
    """The wheel that climbed highest: the derailed one if an event ``derailed`` names it
    (``wheelsets``: the names in the histories' order), else the largest lift of ``lift``
    (n, nws, 2). Returns (wheelset index, side index: 0 left, 1 right)."""
    for e in events or ():
        if e.get("kind") == "derailed" and e.get("wheelset") in list(wheelsets) \
                and e.get("wheel") in SIDES:
            return list(wheelsets).index(e["wheelset"]), SIDES.index(e["wheel"])
    a = np.nan_to_num(np.asarray(lift, float), nan=-np.inf)
    i, j = np.unravel_index(int(np.argmax(a.max(axis=0))), a.shape[1:])
    return int(i), int(j)


def key_instants(angle: np.ndarray, lift: np.ndarray,
                 derailed: bool) -> list[tuple[tuple[str, ...], int]]:
    """The rows a report draws of one wheel's histories (``angle`` [rad], ``lift`` [m], (n,)),
    each with what it is, in time order: ``flange`` its contact angle first at
    :func:`flange_deg` or more, ``angle`` the largest contact angle, ``lift`` the largest
    lift or drop (the largest ``|lift|``: a wheel that falls off its rail has a negative
    lift), and ``derailed`` (the run stopped after it) or ``end``, the last row. A row that
    is several of these is drawn once with all its names; a wheel that never touched its
    flange has no ``flange`` row."""
    ang = np.nan_to_num(np.asarray(angle, float), nan=-np.inf)
    lft = np.nan_to_num(np.asarray(lift, float), nan=-np.inf)
    named: list[tuple[str, int]] = []
    on = np.flatnonzero(ang >= _flange_angle())
    if on.size:
        named.append(("flange", int(on[0])))
    if np.isfinite(ang).any():
        named.append(("angle", int(np.argmax(ang))))
    if np.isfinite(lft).any():  # the farthest from its rail: risen, or fallen (wheel drop)
        named.append(("lift", int(np.argmax(np.nan_to_num(np.abs(np.asarray(lift, float)),
                                                          nan=-np.inf)))))
    named.append(("derailed" if derailed else "end", len(ang) - 1))
    rows: dict[int, list[str]] = {}
    for name, k in named:
        rows.setdefault(k, []).append(name)
    return [(tuple(rows[k]), k) for k in sorted(rows)]


def animation_rows(t: np.ndarray, angle: np.ndarray, frames: int = ANIMATION_FRAMES,
                   start: float | None = None) -> np.ndarray:
    """The rows an animation shows: evenly in time from shortly before the wheel's contact
    angle ``angle`` (n,) [rad] first reaches ``start`` degrees (the climb's start, by default
    :func:`flange_deg`; the first row if it never does) to the last row (railforce climb's
    rule)."""
    t = np.asarray(t, float)
    ang = np.nan_to_num(np.asarray(angle, float), nan=-np.inf)
    on = np.flatnonzero(ang >= (_flange_angle() if start is None else math.radians(start)))
    t0 = t[on[0]] if on.size else t[0]
    t0 = max(t[0], t0 - 0.1 * (t[-1] - t0))
    times = np.linspace(t0, t[-1], frames)
    return np.unique(np.clip(np.searchsorted(t, times), 0, len(t) - 1))


def _mm(v: float, nd: int = 2) -> str:
    return "-" if not math.isfinite(v) else f"{v * 1e3:.{nd}f} mm"


def _deg(v: float) -> str:
    return "-" if not math.isfinite(v) else f"{math.degrees(v):.1f} deg"


def vehicle_note(t: float, x: float, lift: float, angle: float, y_force: float, q: float,
                 yq: float, shift: float) -> str:
    """The English note of a frame of the vehicle's animation (``yq`` in the flange-climbing
    sense, as the histories' y_q)."""
    lines = [f"t = {t:.3f} s, x = {x:.2f} m",
             f"lift {_mm(lift)}, contact angle {_deg(angle)}",
             f"Y {y_force / 1e3:.1f} kN, Q {q / 1e3:.1f} kN, Y/Q {yq:.3f}"]
    if shift:
        lines.append(f"rail head shifted {_mm(shift)}")
    return "\n".join(lines)


def write_vehicle_animation(path, case, t, x, states: VehicleStates, histories: dict,
                            wheel: tuple[int, int], *, frames: int = ANIMATION_FRAMES,
                            fps: int = ANIMATION_FPS, derailed: bool = False) -> int:
    """An animated GIF of wheel ``wheel`` (wheelset index, side) of a run on
    ``contact.model: climb`` on its rail through its climb (the rows of
    :func:`animation_rows`): its profile where the histories put it relative to its rail
    (:func:`vehicle_states`), its loaded contact points (:func:`contact_points`), and the
    time, position, lift, contact angle, Y, Q and the rail head's deflection. ``histories``:
    name -> (n, nws, 2) with ``lift``, ``contact_angle``, ``lateral_force``, ``wheel_load``,
    ``y_q``.
    Returns the number of frames written."""
    from matplotlib.animation import FuncAnimation, PillowWriter
    from matplotlib.figure import Figure

    i, j = wheel
    ws = list(case.vehicle.wheelsets)[i]
    side = states.sides[i][j]
    angle = histories["contact_angle"][:, i, j]
    rows = animation_rows(t, angle, frames)
    shifted = bool(np.any(states.shift[:, i, j] != 0.0))
    fig = Figure(figsize=(6.4, 4.4), dpi=90)
    ax = fig.subplots()
    title = (f"{ws} {SIDES[j]} wheel on its rail"
             + (" (derailed)" if derailed else ""))
    text = {"x": f"lateral from the {SIDES[j]} rail's origin, toward the field side [mm]"}
    lift = histories["lift"][:, i, j]
    xlim, ylim = view_limits(side, states.y[rows, i, j], states.shift[rows, i, j], lift[rows])
    view = WheelOnRail(ax, side, text=text, title=title, shifted=shifted, xlim=xlim, ylim=ylim,
                       legend_loc="upper right")
    fy = histories["lateral_force"][:, i, j]
    q = histories["wheel_load"][:, i, j]
    yq = histories["y_q"][:, i, j]

    def draw(n):
        k = int(rows[n])
        y, z, phi = (float(a[k, i, j]) for a in (states.y, states.z, states.phi))
        sh = float(states.shift[k, i, j])
        note = vehicle_note(float(t[k]), float(x[k]), float(lift[k]), float(angle[k]),
                            float(fy[k]), float(q[k]), float(yq[k]), sh)
        return view.draw(y, z, phi, contact_points(states, k, i, j), note, shift=sh)

    anim = FuncAnimation(fig, draw, frames=len(rows), blit=False)
    anim.save(str(path), writer=PillowWriter(fps=fps))
    return len(rows)


def animation_name(wheelsets, wheel: tuple[int, int]) -> str:
    """The animation's file name in a result folder: ``climb-ws1-right.gif``."""
    return f"climb-{list(wheelsets)[wheel[0]]}-{SIDES[wheel[1]]}.gif"


def run_states(case, coordinate_names, coordinates, histories: dict,
               static=None) -> VehicleStates:
    """:func:`vehicle_states` of a run's histories: ``coordinate_names`` ("ws1.y", ...) and
    ``coordinates`` (n, nf) as :class:`railforce.results.Histories` holds them (or a mapping
    name -> (n,)), ``histories`` with ``rail_lateral``, ``rail_vertical`` and, when the run
    has it, ``rail_shift``."""
    if isinstance(coordinates, dict):
        coords = coordinates
    else:
        coords = {name: coordinates[:, k] for k, name in enumerate(coordinate_names)}
    return vehicle_states(case, coords, histories["rail_lateral"], histories["rail_vertical"],
                          histories.get("rail_shift"), static=static)


def write_result_animation(result, folder, *, frames: int = ANIMATION_FRAMES) -> str | None:
    """Write the animation of a run on ``contact.model: climb`` into ``folder`` (a
    :class:`railforce.results.Result`'s folder while it is written): the wheel that climbed
    highest (:func:`climbing_wheel`) on its rail, ``climb-{wheelset}-{side}.gif``. Returns the
    file's name; None (nothing written) when the result has no rows or no climb histories.
    A failure to draw it is a warning, not a lost result: the folder is written without it."""
    import warnings
    from pathlib import Path

    h = result.histories
    if len(result.t) < 1 or "lift" not in h or "contact_angle" not in h:
        return None
    try:
        events = list(result.events)
        wheel = climbing_wheel(h["lift"], events, result.wheelsets)
        derailed = any(e.get("kind") == "derailed" for e in events)
        states = run_states(result.case, result.coordinate_names, result.coordinates, h)
        name = animation_name(result.wheelsets, wheel)
        lag = np.asarray(result.wheelset_lag, float)
        x = np.asarray(result.x, float) - (lag[wheel[0]] if lag.size else 0.0)
        write_vehicle_animation(Path(folder) / name, result.case, result.t, x, states, h,
                                wheel, derailed=derailed, frames=frames)
    except Exception as error:  # noqa: BLE001 (the result files matter more than a figure)
        for leftover in Path(folder).glob("climb-*.gif"):
            leftover.unlink()
        warnings.warn(f"the climb animation was not written: {type(error).__name__}: {error}",
                      stacklevel=2)
        return None
    return name
