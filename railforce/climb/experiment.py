"""The flange-climb experiment: one wheelset pushed sideways by a slowly rising force at a fixed
angle of attack until its flange climbs the rail (docs/climb.md).

:func:`run_climb` simulates one angle of attack and friction and returns its history and the
climb it detects; :func:`climb_experiment` runs a list of them and compares the Y/Q at climb
with Nadal's limit for the largest flange angle reached (:func:`railforce.criteria.derailment.
nadal_limit`); :func:`write_climb_folder` writes ``climb.csv``, ``climb-yq.png`` and, if
asked, one history per run.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from railforce.climb import section as _section
from railforce.climb.model import (
    MAX_POINTS,
    REC,
    ClimbSetup,
    Prepared,
    integrate,
    kernel_args,
    prepare,
    rhs,
)
from railforce.criteria.derailment import nadal_limit

__all__ = ["ClimbRun", "RunOptions", "climb_experiment", "contact_setup", "free_run",
           "run_climb", "static_state", "write_climb_folder", "CSV_COLUMNS"]

_I = {name: k for k, name in enumerate(REC)}
#: Most rows a run stores (a slower force stores less often).
MAX_ROWS = 20000


@dataclass(frozen=True)
class RunOptions:
    """How a run is integrated and loaded.

    dt : RK4 step [s]; every : steps per stored row; hold : time at rest before the force
    starts [s]; rate : rise of the lateral force [N/s]; t_max : longest run [s] (None: until
    the force reaches ``y_max``, plus 1 s); y_max : the
    force at which a run that has not climbed stops [N]; start_y : initial lateral position of
    the wheelset [m] (left positive); force0 : a constant lateral force toward the right
    rail from the start [N]
    """

    dt: float = 2e-4
    every: int = 5
    hold: float = 0.05
    rate: float = 100e3
    t_max: float | None = None
    y_max: float = 400e3
    start_y: float = 0.0
    force0: float = 0.0


@dataclass
class ClimbRun:
    """One run: its history (one row per stored instant) and what was detected.

    t, y, z, phi, omega [s, m, m, rad, rad/s]; force: the lateral force on the axle toward
    the right rail [N]; Y, Q (n, 2): per wheel (0 left, 1 right) the lateral force on the rail
    toward its field side and the vertical force on the rail [N]; angle (n, 2): the largest
    contact angle of the points carrying load [rad]; flange_angle: the right wheel's largest
    angle among its points; lift (n, 2) [m]: rise of each wheel's tread datum point since the
    start; tip (n,) [m]: the right flange tip's height above its rail's crown; energy [J];
    points (n, 2, MAX_POINTS, len(REC)).
    """

    aoa: float
    mu: float
    setup: ClimbSetup
    t: np.ndarray
    state: np.ndarray
    force: np.ndarray
    Y: np.ndarray
    Q: np.ndarray
    angle: np.ndarray
    lift: np.ndarray
    tip: np.ndarray
    elastic: np.ndarray
    points: np.ndarray
    status: int
    flange_height: float
    climb: dict = field(default_factory=dict)
    sides: tuple = ()   # the profile_geometry sides of the run's wheelset (for the figures)

    @property
    def derailed(self) -> bool:
        """The right flange tip rose above its rail's crown, or the wheelset left the track
        (50 mm off the centre) after the right wheel had risen by half its flange height."""
        lifted = bool(np.nanmax(self.lift[:, 1], initial=0.0) > 0.5 * self.flange_height)
        return self.status == 1 or (self.status == 2 and lifted)

    @property
    def yq(self) -> np.ndarray:
        """Y/Q of the right (flanging) wheel."""
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(self.Q[:, 1] > 0, self.Y[:, 1] / self.Q[:, 1], np.inf)

    def energy(self) -> np.ndarray:
        """Kinetic + potential (weight and dead load) + elastic energy [J]."""
        s = self.setup
        x = self.state
        kin = 0.5 * s.mass * (x[:, 4] ** 2 + x[:, 5] ** 2) + 0.5 * s.roll_inertia * x[:, 6] ** 2 \
            + 0.5 * s.spin_inertia * x[:, 3] ** 2
        pot = 2.0 * s.wheel_load * x[:, 1]
        return kin + pot + self.elastic


def contact_setup(wheel, rail, *, gauge=1.435, back_to_back=1.360, inclination=1 / 40,
                  radius=0.46, gauge_depth=0.014):
    """A :class:`~railforce.contact.profile_geometry.ContactSetup` with both wheels ``wheel``
    and both rails ``rail`` (Profiles)."""
    from railforce.contact.profile_geometry import ContactSetup

    return ContactSetup(wheel, wheel, rail, rail, gauge=gauge, back_to_back=back_to_back,
                        inclination=inclination, radius_left=radius, radius_right=radius,
                        gauge_depth=gauge_depth)


def _accel(p: Prepared, x: np.ndarray, force: float) -> tuple[np.ndarray, float, np.ndarray]:
    from railforce.climb.model import N_REC

    gbuf = np.empty(int(max(p.nu)))
    rec = np.zeros((2, MAX_POINTS, N_REC))
    out = np.empty(7)
    en = rhs(*kernel_args(p), x, float(force), gbuf, rec, out)
    return out, en, rec


def static_state(p: Prepared, y: float, contact, force: float = 0.0) -> np.ndarray:
    """The state at rest at lateral position ``y``: height and roll at which the wheels carry
    the load (Newton on the vertical and roll accelerations), spin v / r."""
    from railforce.contact.profile_geometry import contact_table

    table = contact_table(contact, np.array([y]), yaw=p.yaw, cache=False)
    s = p.setup
    x = np.zeros(7)
    x[0], x[1], x[2] = y, float(table.centre_height[0]), float(table.roll[0])
    x[3] = s.speed / float(np.mean(table.rolling_radius[0, :, 0]))
    # first guess of the approach: Hertz on a 1:40 tread, 0.1 mm per 100 kN^(2/3)
    x[1] -= 1e-4 * (s.wheel_load / 1e5) ** (2 / 3)
    for _ in range(30):
        a, _, _ = _accel(p, x, force)
        f = np.array([a[5], a[6]])
        if np.max(np.abs(f)) < 1e-8:
            break
        jac = np.empty((2, 2))
        for j, (k, h) in enumerate(((1, 1e-7), (2, 1e-7))):
            xx = x.copy()
            xx[k] += h
            aa, _, _ = _accel(p, xx, force)
            jac[:, j] = (np.array([aa[5], aa[6]]) - f) / h
        step = np.linalg.solve(jac, -f)
        step = np.clip(step, -5e-5, 5e-5)
        x[1] += step[0]
        x[2] += step[1]
    return x


def _simulate(p: Prepared, x0: np.ndarray, opt: RunOptions, rate: float, t_max: float):
    n_steps = int(round(t_max / opt.dt))
    every = max(opt.every, -(-n_steps // MAX_ROWS))  # at most MAX_ROWS rows stored
    rows = n_steps // every + 2
    out_x = np.zeros((rows, 8))
    out_f = np.zeros(rows)
    out_rec = np.zeros((rows, 2, MAX_POINTS, len(REC)))
    out_e = np.zeros(rows)
    status = np.zeros(2)
    n = integrate(*kernel_args(p), np.ascontiguousarray(x0, float), opt.dt, n_steps,
                  every, opt.hold, rate, opt.force0, opt.y_max, p.tip[1].copy(),
                  float(p.crown[1]),
                  out_x, out_f, out_rec, out_e, status)
    return out_x[:n], out_f[:n], out_rec[:n], out_e[:n], int(status[0])


def _history(p: Prepared, aoa, mu, x, f, rec, e, status) -> ClimbRun:
    s = p.setup
    active = rec[..., _I["active"]] > 0
    fy = rec[..., _I["fy"]]
    fz = rec[..., _I["fz"]]
    sgn = np.array([1.0, -1.0])
    Y = -sgn[None, :] * np.sum(np.where(active, fy, 0.0), axis=2)
    Q = np.sum(np.where(active, fz, 0.0), axis=2)
    loaded = active & (rec[..., _I["normal"]] > 0.01 * s.wheel_load)
    angle = np.max(np.where(loaded, rec[..., _I["angle"]], -np.inf), axis=2)
    # tread datum (y_wheel = 0) of each wheel: its height
    lift = np.empty((len(x), 2))
    for k in range(2):
        sd = p.sides[k]
        ye0 = float(np.interp(0.0, sd.yw_fine, sd.ye_fine))
        be0 = float(np.interp(ye0, sd.ye_fine, sd.be_fine))
        ps = sgn[k] * x[:, 3]
        zd = (p.datum[k] + ye0) * np.sin(ps) + be0 * np.cos(ps) + x[:, 2]
        lift[:, k] = zd - zd[0]
    ps = -x[:, 3]
    tip = (p.datum[1] + p.tip[1, 0]) * np.sin(ps) + p.tip[1, 1] * np.cos(ps) + x[:, 2] \
        - p.crown[1]
    run = ClimbRun(aoa=aoa, mu=mu, setup=s, t=x[:, 0], state=x[:, 1:], force=-f, Y=Y, Q=Q,
                   angle=angle, lift=lift, tip=tip, elastic=e, points=rec, status=status,
                   flange_height=-float(p.sides[1].bw_fine[0] + p.sides[1].radius),
                   sides=tuple(p.sides))
    run.climb = detect_climb(run)
    return run


def detect_climb(run: ClimbRun) -> dict:
    """The climb of the right wheel: the row where its flange's contact angle is largest
    (before the flange tip reaches the crown), the Y/Q there, the largest Y/Q, the lateral
    force, and when the lift passed 5 mm."""
    ang = run.angle[:, 1]
    ok = np.isfinite(ang)
    out = {"derailed": run.derailed}
    if not ok.any():
        return out
    i = int(np.nanargmax(np.where(ok, ang, -np.inf)))
    yq = run.yq
    fin = np.isfinite(yq)
    j = int(np.argmax(np.where(fin, yq, -np.inf)))
    lift5 = np.nonzero(run.lift[:, 1] > 5e-3)[0]
    # the climb's start: the flange first carries load at its contact's flange angle (45 deg)
    # or more; its end: the run's (derailed: the flange tip over the crown); the wheelset
    # rolls on at the setup's speed
    on_flange = np.flatnonzero(np.where(ok, ang, -np.inf) >= run.setup.flange_angle)
    t_flange = float(run.t[on_flange[0]]) if on_flange.size else math.nan
    duration = float(run.t[-1]) - t_flange if run.derailed else math.nan
    out.update({
        "t_flange": t_flange, "climb_duration": duration,
        "climb_distance": duration * run.setup.speed,
        "i_max_angle": i, "max_flange_angle": float(ang[i]), "yq_climb": float(yq[i]),
        "t_climb": float(run.t[i]), "force_climb": float(run.force[i]),
        "Q_climb": float(run.Q[i, 1]), "Y_climb": float(run.Y[i, 1]),
        "lift_climb": float(run.lift[i, 1]),
        "yq_peak": float(yq[j]), "t_peak": float(run.t[j]),
        "t_lift5": float(run.t[lift5[0]]) if lift5.size else math.nan,
        "t_end": float(run.t[-1]), "lift_end": float(run.lift[-1, 1]),
    })
    return out


def run_climb(wheel, rail, aoa: float, mu: float, *, setup: ClimbSetup | None = None,
              options: RunOptions | None = None, contact=None, **geometry) -> ClimbRun:
    """One run at angle of attack ``aoa`` [rad] and friction ``mu`` (tread and flange)."""
    opt = options or RunOptions()
    base = setup or ClimbSetup()
    st = replace(base, aoa=float(aoa), friction_tread=float(mu), friction_flange=float(mu))
    contact = contact or contact_setup(wheel, rail, **geometry)
    p = prepare(st, contact)
    x0 = static_state(p, opt.start_y, contact)
    t_max = opt.t_max
    if t_max is None:
        t_max = opt.hold + (opt.y_max - opt.force0) / opt.rate + 1.0 if opt.rate > 0 else 1.0
    x, f, rec, e, status = _simulate(p, x0, opt, opt.rate, t_max)
    return _history(p, float(aoa), float(mu), x, f, rec, e, status)


def free_run(wheel, rail, *, lateral_velocity=0.05, t_end=0.2, setup: ClimbSetup | None = None,
             options: RunOptions | None = None, **geometry) -> ClimbRun:
    """No friction, no damping, no lateral force: the wheelset released at rest on its rails
    with a lateral velocity; its energy (:meth:`ClimbRun.energy`) must not grow."""
    opt = options or RunOptions()
    base = setup or ClimbSetup()
    st = replace(base, friction_tread=0.0, friction_flange=0.0, damping=0.0)
    contact = contact_setup(wheel, rail, **geometry)
    p = prepare(st, contact)
    x0 = static_state(p, opt.start_y, contact)
    x0[4] = lateral_velocity
    x, f, rec, e, status = _simulate(p, x0, replace(opt, hold=1e9), 0.0, t_end)
    return _history(p, 0.0, 0.0, x, f, rec, e, status)


def climb_experiment(wheel, rail, aoas, frictions, *, setup: ClimbSetup | None = None,
                     options: RunOptions | None = None, progress=None, contact=None,
                     **geometry):
    """Every angle of attack [rad] at every friction: (rows of climb.csv, runs).
    ``contact``: a ContactSetup (else one from ``wheel``, ``rail`` and ``geometry``)."""
    contact = contact or contact_setup(wheel, rail, **geometry)
    rows, runs = [], []
    for mu in frictions:
        for aoa in aoas:
            run = run_climb(wheel, rail, aoa, mu, setup=setup, options=options,
                            contact=contact)
            runs.append(run)
            rows.append(csv_row(run))
            if progress is not None:
                progress(rows[-1])
    return rows, runs


#: climb.csv's columns (docs/climb.md section 4).
CSV_COLUMNS = ("aoa_mrad", "mu", "yq_climb", "nadal", "ratio", "max_flange_angle_deg",
               "yq_peak", "force_climb_kN", "Y_climb_kN", "Q_climb_kN", "t_climb_s",
               "t_lift5_s", "derailed", "lift_end_mm", "t_flange_s", "climb_duration_s",
               "climb_distance_m")


def csv_row(run: ClimbRun) -> dict:
    c = run.climb
    row = {"aoa_mrad": run.aoa * 1e3, "mu": run.mu}
    if "max_flange_angle" not in c:
        row.update({k: math.nan for k in CSV_COLUMNS[2:]})
        row["derailed"] = int(bool(c.get("derailed")))
        return row
    nad = nadal_limit(min(max(c["max_flange_angle"], 1e-6), 0.5 * math.pi - 1e-6), run.mu)
    row.update({
        "yq_climb": c["yq_climb"], "nadal": nad, "ratio": c["yq_climb"] / nad,
        "max_flange_angle_deg": math.degrees(c["max_flange_angle"]), "yq_peak": c["yq_peak"],
        "force_climb_kN": c["force_climb"] / 1e3, "Y_climb_kN": c["Y_climb"] / 1e3,
        "Q_climb_kN": c["Q_climb"] / 1e3, "t_climb_s": c["t_climb"],
        "t_lift5_s": c["t_lift5"], "derailed": int(bool(c["derailed"])),
        "lift_end_mm": c["lift_end"] * 1e3, "t_flange_s": c["t_flange"],
        "climb_duration_s": c["climb_duration"], "climb_distance_m": c["climb_distance"],
    })
    return row


def history_columns(run: ClimbRun) -> dict[str, np.ndarray]:
    """A run's history as CSV columns (docs/climb.md section 4)."""
    x = run.state
    cols = {"t_s": run.t, "force_kN": run.force / 1e3, "y_mm": x[:, 0] * 1e3,
            "z_mm": x[:, 1] * 1e3, "roll_mrad": x[:, 2] * 1e3, "omega_rad_s": x[:, 3]}
    for k, side in enumerate(("left", "right")):
        cols[f"{side}_Y_kN"] = run.Y[:, k] / 1e3
        cols[f"{side}_Q_kN"] = run.Q[:, k] / 1e3
        cols[f"{side}_angle_deg"] = np.degrees(run.angle[:, k])
        cols[f"{side}_lift_mm"] = run.lift[:, k] * 1e3
        cols[f"{side}_points"] = np.sum(run.points[:, k, :, _I["active"]] > 0, axis=1) * 1.0
    cols["right_yq"] = run.yq
    cols["right_tip_above_crown_mm"] = run.tip * 1e3
    cols["energy_J"] = run.energy()
    return cols


def _csv_text(columns: dict[str, np.ndarray] | list[dict], header: list[str]) -> str:
    lines = [f"# {h}" for h in header]
    if isinstance(columns, list):
        names = list(CSV_COLUMNS)
        lines.append(",".join(names))
        for r in columns:
            lines.append(",".join(_fmt(r[n]) for n in names))
    else:
        names = list(columns)
        lines.append(",".join(names))
        data = np.column_stack([np.asarray(columns[n], float) for n in names])
        for r in data:
            lines.append(",".join(_fmt(v) for v in r))
    return "\n".join(lines) + "\n"


def _fmt(v) -> str:
    v = float(v)
    return "" if not math.isfinite(v) else f"{v:.6g}"


#: the legend of the runs that did not derail (open markers in the figure)
NOT_DERAILED_LABEL = ("open: did not derail up to 400 kN (Y/Q at the largest flange angle "
                      "reached, not a climb)")


def _figure(rows: list[dict], title: str):
    """The figure of :func:`figure`: a run that did not derail is drawn with an open marker
    and said in the legend, since its Y/Q is not a climb's (at a negative angle of attack
    the flange can hold Y/Q 3.6 up to 400 kN and was drawn as 'Y/Q at climb' 3.6)."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(7.0, 4.6), dpi=110)
    ax = fig.subplots()
    open_drawn = False
    for k, mu in enumerate(sorted({r["mu"] for r in rows})):
        rr = sorted((r for r in rows if r["mu"] == mu), key=lambda r: r["aoa_mrad"])
        a = [r["aoa_mrad"] for r in rr]
        ax.plot(a, [r["yq_climb"] for r in rr], "-", color=f"C{k}")
        done = [r for r in rr if r.get("derailed")]
        held = [r for r in rr if not r.get("derailed")]
        ax.plot([r["aoa_mrad"] for r in done], [r["yq_climb"] for r in done], "o",
                color=f"C{k}", label=f"simulated, mu = {mu:g}")
        if held:
            ax.plot([r["aoa_mrad"] for r in held], [r["yq_climb"] for r in held], "o",
                    color=f"C{k}", markerfacecolor="white",
                    label=None if open_drawn else NOT_DERAILED_LABEL)
            open_drawn = True
        ax.plot(a, [r["nadal"] for r in rr], "--", color=f"C{k}", marker="_",
                markersize=12, label=f"Nadal, max flange angle, mu = {mu:g}")
    ax.set_xlabel("angle of attack [mrad] (flanging wheel toward its rail)")
    ax.set_ylabel("Y/Q of the flanging wheel at climb")
    ax.set_title(title, fontsize=9)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def figure(rows: list[dict], path, title: str) -> None:
    """Y/Q at climb against the angle of attack, with Nadal's value, per friction."""
    _figure(rows, title).savefig(path, format="png", metadata={"Software": None})


#: Frames of a climb's animation, and its frame rate [1/s].
ANIMATION_FRAMES = _section.ANIMATION_FRAMES
ANIMATION_FPS = _section.ANIMATION_FPS


def animation_rows(run: ClimbRun, frames: int = ANIMATION_FRAMES) -> np.ndarray:
    """The rows of a run an animation shows: evenly in time from shortly before the right
    flange first carries load at its setup's flange angle (45 deg) or more (the climb's
    start) to the run's end (:func:`railforce.climb.section.animation_rows`)."""
    return _section.animation_rows(run.t, run.angle[:, 1], frames,
                                   start=math.degrees(run.setup.flange_angle))


def animate(run: ClimbRun, path, *, frames: int = ANIMATION_FRAMES, fps: int = ANIMATION_FPS,
            title: str = "") -> int:
    """An animated GIF of the flanging (right) wheel on its rail through the climb: the
    profiles where the run's state puts them (lateral shift, centre height and roll of the
    wheelset, the yaw of its angle of attack in the wheel's silhouette), the contact points
    carrying load, and the time, the lateral force, Y/Q, the contact angle and the lift
    (matplotlib.animation with Pillow; the drawing is :class:`railforce.climb.section.
    WheelOnRail`, the vehicle's too). Returns the number of frames written."""
    from matplotlib.animation import FuncAnimation, PillowWriter
    from matplotlib.figure import Figure

    side = run.sides[1]
    rows = animation_rows(run, frames)
    fig = Figure(figsize=(6.4, 4.4), dpi=90)
    ax = fig.subplots()
    title = title or f"flange climb, angle of attack {run.aoa * 1e3:g} mrad, mu {run.mu:g}"
    view = _section.WheelOnRail(ax, side, title=title)
    act, uu = _I["active"], _I["u"]

    def draw(n):
        i = int(rows[n])
        y, z, phi = run.state[i, 0], run.state[i, 1], run.state[i, 2]
        live = run.points[i, 1, :, act] > 0
        angle = math.degrees(run.angle[i, 1]) if np.isfinite(run.angle[i, 1]) else math.nan
        note = (f"t = {run.t[i]:.3f} s, lateral force {run.force[i] / 1e3:.1f} kN\n"
                f"Y/Q {run.yq[i]:.3f}, contact angle {angle:.1f} deg\n"
                f"lift {run.lift[i, 1] * 1e3:.2f} mm")
        return view.draw(y, z, phi, run.points[i, 1, live, uu], note)

    anim = FuncAnimation(fig, draw, frames=len(rows), blit=False)
    anim.save(str(path), writer=PillowWriter(fps=fps))
    return len(rows)


def write_climb_folder(out, rows, runs, header: list[str], *, histories: bool = False,
                       force: bool = False, title: str = "", animations: bool = False):
    """Write climb.csv, climb-yq.png (and histories/, animations/) atomically with a
    manifest."""
    from railforce.outputs import write_folder_atomic

    def fill(tmp):
        (tmp / "climb.csv").write_text(_csv_text(rows, header), encoding="utf-8")
        figure(rows, tmp / "climb-yq.png", title)
        if histories:
            (tmp / "histories").mkdir()
            for run in runs:
                name = f"run-aoa{run.aoa * 1e3:g}-mu{run.mu:g}.csv"
                (tmp / "histories" / name).write_text(
                    _csv_text(history_columns(run), header), encoding="utf-8")
        if animations:
            (tmp / "animations").mkdir()
            for run in runs:
                animate(run, tmp / "animations" / f"run-aoa{run.aoa * 1e3:g}-mu{run.mu:g}.gif")

    return write_folder_atomic(out, fill, force=force, kind="climb")

