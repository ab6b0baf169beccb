"""The evaluation step of the pipeline: histories (SI) -> maxima, events, criteria, verdict.

``integrate -> histories -> evaluate -> Result -> files``: :func:`evaluate` takes the SI
histories of one run (:class:`railforce.results.Histories`) and computes, once, everything
that is said about them: the maxima of the forces per wheel and wheelset, the validity events
(:mod:`railforce.events`), the criteria and the verdict (:mod:`railforce.verdict`), the
directing force by the formulas (19)-(22) with their comparison, the creep-law summary at the
static load and the warnings. It returns a frozen :class:`Evaluation`, in SI (N, m, s).

Nothing after this step computes a number: :class:`railforce.results.Result` only holds the
evaluation, :func:`railforce.results.to_summary` converts it to engineering units when
``summary.json`` is written, and the report reads the result files (docs/outputs.md,
docs/report.md).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

#: creep / (mu Q) above 1 + this is "above the friction limit" (a saturated law reaches 1)
CREEP_FRICTION_TOLERANCE = 1e-9

SIDES = ("left", "right")


@dataclass(frozen=True)
class WheelMaxima:
    """One wheel over the evaluation window (after the run-in) [N, -]."""

    creep_lateral_max: float  #: largest |lateral creep force|
    creep_longitudinal_max: float  #: largest |longitudinal creep force|
    directing_force_max: float  #: largest simulated directing force (flange normal force)
    wheel_load_min: float | None  #: smallest Q (None without a sample)
    wheel_load_max: float | None  #: largest Q
    y_q_max: float  #: largest |Y/Q| (finite samples)
    y_q_flange_max: float  #: largest Y/Q in the climbing sense
    flange_contact_fraction: float  #: share of the samples with the flange gap closed
    creep_to_friction_max: float  #: largest |creep force| / (mu Q_tread)


@dataclass(frozen=True)
class WheelsetMaxima:
    """One wheelset over the evaluation window [N]."""

    name: str
    bogie_frame: str
    position_in_bogie: str  #: "leading" or "trailing" in its bogie
    frame_force_max: float  #: largest |frame force (3)|
    frame_force_total_max: float  #: the same with the primary dampers
    static_wheel_load: tuple[float, float]  #: static Q of the left and right wheel
    wheels: Mapping[str, WheelMaxima]  #: "left", "right"

    def largest(self, field: str) -> float:
        """The larger of the two wheels' ``field``."""
        return max(getattr(w, field) for w in self.wheels.values())


@dataclass(frozen=True)
class Window:
    """The samples the maxima count: after the run-in (leading wheelset from ``from_x``)."""

    from_x: float
    from_t: float | None
    to_t: float | None
    samples: int


@dataclass(frozen=True)
class CreepCheck:
    """A governing criterion whose wheel (or axle) carried a creep force above mu Q."""

    criterion: str
    creep_to_friction_max: float


@dataclass(frozen=True, eq=False)
class Evaluation:
    """Everything the run's histories say, computed once by :func:`evaluate` (SI units).

    Attributes
    ----------
    window : the samples that count (after the run-in)
    maxima : per wheelset, in running order
    contact : the creep law and its numbers at the mean static wheel load
        (:func:`railforce.contact.creep.creep_law_summary`; its keys name their units)
    events : validity events (:func:`railforce.events.detect_events`), in time order
    verdict : the :class:`railforce.verdict.Verdict` (criteria, formula comparison), None at
        zero speed (no criterion is evaluated at rest)
    verdict_block : the run's verdict (status, reasons, first event, evaluated stretch)
    creep_check : the governing criteria that rest on creep forces above mu Q
    warnings : what the run warns about, one line per cause, in the order written
    formula_histories : (19)-(22) per wheelset at every output sample
        (:class:`railforce.verdict.WheelsetFormulas`), written to ``histories.csv``
    criteria_mask : (n_out,) the samples the criteria were evaluated on
    nadal_limit : Nadal's limit of the flange angle and flange friction [-]
    curves : per circular curve of the alignment, its quasi-static and extreme values
        (:func:`railforce.curving.curve_block`); None on straight track
    accuracy_check : the comparison with a run at tighter solver settings
        (``solver.accuracy_check``), None where none was asked for
    article_mode : the article mode's block (:func:`railforce.article.article_block`), None
        for the physical model
    """

    window: Window
    maxima: tuple[WheelsetMaxima, ...]
    contact: Mapping
    events: tuple[Mapping, ...]
    verdict: object
    verdict_block: Mapping
    creep_check: tuple[CreepCheck, ...]
    warnings: tuple[str, ...]
    formula_histories: tuple
    criteria_mask: np.ndarray
    nadal_limit: float
    curves: tuple | None = None
    accuracy_check: Mapping | None = None
    article_mode: Mapping | None = None

    @property
    def model_valid(self) -> bool:
        """No validity event: the model stayed in its range over the whole run."""
        return not self.events

    @property
    def model_valid_until_x(self) -> float | None:
        """Track position of the first event [m], None if there is none."""
        return float(self.events[0]["x_m"]) if self.events else None

    @property
    def static_wheel_load(self) -> np.ndarray:
        """(nws, 2) static wheel loads [N]."""
        return np.array([w.static_wheel_load for w in self.maxima], float)


@dataclass(frozen=True, eq=False)
class _Subject:
    """What the criteria are evaluated on: the histories, their events and the static wheel
    loads in N (:func:`railforce.verdict.evaluate` reads ``events`` and
    ``static_wheel_load``; every other attribute is that of the histories)."""

    run: object
    events: tuple
    static_wheel_load: np.ndarray

    def __getattr__(self, name):
        return getattr(self.run, name)


def _frozen(d: dict) -> Mapping:
    """``d`` as the evaluation holds it: a plain dict, read-only by convention (a
    ``MappingProxyType`` cannot be pickled, and a batch sends results between processes)."""
    return d


def evaluate(run, vehicle) -> Evaluation:
    """Evaluate the SI histories ``run`` (:class:`railforce.results.Histories`) of a case on
    the assembled ``vehicle`` (:func:`railforce.vehicle.assemble`): maxima, events, criteria,
    verdict, formulas (19)-(22), creep summary and warnings, once."""
    from railforce.article import VERDICT_REASON, article_block, article_warning, is_article
    from railforce.contact.creep import creep_law_summary
    from railforce.contact.tables import flange_angle
    from railforce.criteria import nadal_limit
    from railforce.curving import curve_block
    from railforce.events import detect_events, validity_note
    from railforce.verdict import directing_force_by_formulas, valid_mask, validity_end
    from railforce.verdict import evaluate as evaluate_criteria

    case = run.case
    maxima, warnings = _maxima(run, vehicle)
    window = _window(run)
    nadal = float(nadal_limit(flange_angle(case), case.contact.friction_flange))
    events = tuple(_frozen(e) for e in detect_events(run, nadal))
    static = np.array([w.static_wheel_load for w in maxima], float)
    subject = _Subject(run, tuple(dict(e) for e in events), static)
    if events:
        warnings.insert(0, validity_note([dict(e) for e in events]))
    creep_check: tuple[CreepCheck, ...] = ()
    if case.speed > 0:
        verdict = evaluate_criteria(subject)
        creep_check = _creep_check(verdict, maxima, case.contact)
        if creep_check:
            names = ", ".join(f.criterion for f in creep_check)
            worst = max(f.creep_to_friction_max for f in creep_check)
            warnings.insert(1 if events else 0, (
                f"the verdicts of {names} rest on creep forces above the friction limit (up "
                f"to {worst:.2f} x mu Q on the wheels concerned) under a linear creep law "
                "without saturation: check them with contact.saturation: polach (a Y/Q "
                "verdict can change, docs/validation.md §1a)"))
        block = verdict.block()
    else:
        verdict = None
        block = {"status": "undetermined",
                 "reasons": ["criteria are not evaluated at zero speed (their EN 14363 "
                             "processing runs over track distance)"],
                 "violated": [], "undetermined": [], "first_event": None,
                 "evaluated_stretch": {"from_x_m": 0.0, "to_x_m": 0.0, "samples": 0,
                                       "per_wheelset": []}}
    article = None
    if is_article(case):  # the article's method: no physical verdict (railforce.article)
        article = _frozen(article_block(run))
        warnings.insert(0, article_warning(article))
        block = {**block, "status": "undetermined",
                 "reasons": [VERDICT_REASON] + list(block["reasons"]),
                 "article_mode": True}
    end, _ = validity_end(subject)
    everywhere = np.ones(run.t.size, bool)
    mask = valid_mask(subject, end)
    curves = curve_block(run, vehicle, mask)
    if curves:  # the cant ramps against the track-design limits, informative (track/ramps.py)
        from railforce.track.ramps import ramp_warnings

        ramps = {r["section"]: r for c in curves for r in c["ramps"]}
        warnings += ramp_warnings([ramps[k] for k in sorted(ramps)])
    return Evaluation(
        window=window, maxima=tuple(maxima),
        contact=_frozen(creep_law_summary(case.contact,
                                          float(case.vehicle.wheel.radius.value),
                                          float(np.mean(vehicle.static_wheel_load)))),
        events=events, verdict=verdict, verdict_block=_frozen(block),
        creep_check=creep_check, warnings=tuple(warnings),
        formula_histories=tuple(directing_force_by_formulas(subject, everywhere)),
        criteria_mask=mask, nadal_limit=nadal,
        curves=None if curves is None else tuple(_frozen(c) for c in curves),
        article_mode=article)


def _window(run) -> Window:
    win = run.window
    t_win = run.t[win]
    return Window(from_x=float(run.evaluation_start_x),
                  from_t=float(t_win[0]) if t_win.size else None,
                  to_t=float(t_win[-1]) if t_win.size else None, samples=int(win.sum()))


def _maxima(run, vehicle) -> tuple[list[WheelsetMaxima], list[str]]:
    """The maxima per wheel and wheelset over the window, and the warnings they give
    (measured-file notes, creep above mu Q, wheel lift): one line per cause, naming the
    wheels it concerns (six near-identical lines read as six failures)."""
    case = run.case
    h = run.histories
    win = run.window
    mu = case.contact.friction_tread
    law_text = ("the paper's law (6), (7)" if case.contact.creep_law == "paper"
                else "Kalker's linear law")
    saturated = case.contact.saturation != "none"
    # what railforce did to measured files or warns about (docs/track.md)
    warnings = [note for irr in case.track.irregularities if irr.type == "measured"
                and irr.samples is not None for note in irr.samples.notes]

    def amax(a):
        a = np.abs(a[win])
        return float(a.max()) if a.size else 0.0

    out = []
    over_friction: list[tuple[str, float]] = []  # (wheel, creep / mu Q): one warning
    lifted: list[str] = []
    # profile contact: the tables cover -W_RANGE .. +W_RANGE of outward displacement; past
    # the outer end the flange holds the wheel (the penetration), past the inner end (a
    # gauge widened, a rail pushed aside) the tread's geometry is only continued linearly
    from railforce.contact.tables import contact_model

    profile = contact_model(case) == "profile"  # the tables' range (not the climb contact)
    # the climb contact: each contact region's creep force against mu N of that region
    climb = _climb_creep_ratio(run, vehicle, win) if contact_model(case) == "climb" else None
    limit = 1.0 if climb is None else climb_creep_limit(case)
    beyond: list[str] = []
    from railforce.contact.tables import W_RANGE as table_range
    for i, name in enumerate(run.wheelsets):
        geo = vehicle.frame_force_geometry[i]
        wheels = {}
        for j, side in enumerate(SIDES):
            q = h["wheel_load"][win, i, j]
            yq = h["y_q"][win, i, j]
            finite = np.isfinite(yq)
            fx, fy = h["creep_longitudinal"][win, i, j], h["creep_lateral"][win, i, j]
            qt = h["tread_load"][win, i, j]
            # an unloaded wheel has no creep force (K ~ Q^p = 0): its ratio is 0, not inf
            with np.errstate(divide="ignore", invalid="ignore"):
                util = np.where(qt > 0, np.hypot(fx, fy) / (mu * np.where(qt > 0, qt, 1.0)),
                                0.0)
            if climb is not None:
                util = climb[:, i, j]
            wheels[side] = WheelMaxima(
                creep_lateral_max=amax(h["creep_lateral"][:, i, j]),
                creep_longitudinal_max=amax(h["creep_longitudinal"][:, i, j]),
                directing_force_max=amax(h["directing_force"][:, i, j]),
                wheel_load_min=float(q.min()) if q.size else None,
                wheel_load_max=float(q.max()) if q.size else None,
                y_q_max=float(np.abs(yq[finite]).max()) if finite.any() else 0.0,
                y_q_flange_max=float(yq[finite].max()) if finite.any() else 0.0,
                flange_contact_fraction=float(h["flange_contact"][win, i, j].mean())
                if win.any() else 0.0,
                creep_to_friction_max=float(util.max()) if util.size else 0.0)
            if wheels[side].creep_to_friction_max > limit + CREEP_FRICTION_TOLERANCE:
                over_friction.append((f"{name} {side}", float(util.max())))
            if q.size and q.min() <= 0:
                lifted.append(f"{name} {side}")
            if profile and win.any():
                w_min = float(h["outward"][win, i, j].min())
                if w_min < -table_range - 1e-6:
                    beyond.append(f"{name} {side} ({w_min * 1e3:.1f} mm)")
        out.append(WheelsetMaxima(
            name=name, bogie_frame=geo["frame"],
            position_in_bogie="leading" if geo["a1"] > 0 else "trailing",
            frame_force_max=amax(h["frame_force"][:, i]),
            frame_force_total_max=amax(h["frame_force_total"][:, i]),
            static_wheel_load=tuple(float(v) for v in vehicle.static_wheel_load[i]),
            wheels=_frozen(wheels)))
    if over_friction:
        worst = max(r for _, r in over_friction)
        named = ", ".join(f"{w} ({r:.2f})" for w, r in over_friction)
        if climb is not None:
            warnings.append(f"a contact region's creep force reaches up to {worst:.4f} x mu N "
                            "(its normal force, with its friction) although the climb "
                            f"contact's creep law bounds it at {limit:.4f} x mu N, on the "
                            f"wheels {named}")
        elif saturated:
            warnings.append(f"the creep force reaches up to {worst:.4f} x mu Q (mu = {mu}) "
                            f"although the law is saturated ({case.contact.saturation}), "
                            f"on the wheels {named}")
        else:
            warnings.append(
                f"the linear creep law gives creep forces above the friction limit mu Q "
                f"(mu = {mu}) on {len(over_friction)} wheel(s), up to {worst:.2f} x mu Q: "
                f"{named}; {law_text} has no saturation (contact.saturation: none), so "
                "these forces are not physical")
    if lifted:
        warnings.append(f"wheel lift (Q <= 0) on the wheels {', '.join(lifted)}; the model "
                        "is not valid beyond the first lift")
    if beyond:
        warnings.append(
            f"the wheels {', '.join(beyond)} moved inward against their rails past the "
            f"contact tables' {-table_range * 1e3:.0f} mm (a gauge widened, a rail pushed "
            "aside): there the tread contact's rolling radius, contact angle and creep "
            "coefficients are continued linearly from the tables' last rows, not computed "
            "from the profiles (docs/model.md 4.2); the results there rest on that "
            "extrapolation")
    warnings.extend(contact_input_warnings(case))
    # a lateral irregularity tighter than the model's 100 m radius (docs/track.md)
    from railforce.track.curvature import curvature_warnings

    warnings.extend(curvature_warnings(case))
    return out, warnings


def climb_creep_limit(case) -> float:
    """The largest creep force over ``mu N`` the climb contact's creep law gives a region
    (``case``: a case on ``contact.model: climb``, or its ``contact``): FASTSIM on its ``n`` x
    ``n`` grid (railforce.contact.fastsim.creep_fastsim) bounds each element's traction by
    ``mu`` times the Hertzian pressure at the element's midpoint, so a fully sliding region
    carries ``mu`` times the midpoint sum of the pressure, which is not ``N`` exactly (1.0024
    N on the contact's 16 x 16 grid, 1.0006 N on 32 x 32); Polach's method saturates at
    ``mu N``."""
    from types import SimpleNamespace

    from railforce.climb.vehicle import _setup_of

    contact = getattr(case, "contact", case)   # the setup's creep method and grid only
    st = _setup_of(SimpleNamespace(contact=contact, speed=getattr(case, "speed", 0.0)))
    if st.creep != "fastsim":
        return 1.0
    n = int(st.fastsim_grid)
    y = -1.0 + (2.0 * np.arange(n) + 1.0) / n             # strip midpoints, y / b
    half = np.sqrt(1.0 - y * y)                             # the strip's half-length / a
    x = half[:, None] * (1.0 - (2.0 * np.arange(n) + 1.0) / n)[None, :]
    pressure = (2.0 / math.pi) * (1.0 - x * x - (y * y)[:, None])   # over N / (a b)
    return float(np.sum(pressure * (2.0 * half / n)[:, None] * (2.0 / n)))


def _climb_creep_ratio(run, vehicle, win) -> np.ndarray:
    """On ``contact.model: climb`` (docs/climb.md 7): per output row of the window and wheel
    the largest ``sqrt(F_x^2 + F_t^2) / (mu N)`` of its contact regions, each region with its
    own normal force ``N`` and friction (the flange's above the contact's flange angle, else
    the tread's), ``(n_win, nws, 2)``; 0 for a wheel no region carries.

    The per-wheel histories hold the tread regions' creep forces and their *vertical* force
    only: against ``mu`` times that vertical force a saturated creep force of a region on an
    inclined tread (8 deg on the GOST wheel's 1:7 outer tread, with the lateral creep force's
    vertical part pointing down) reads up to a few per cent above friction, although the
    contact's FASTSIM (or Polach's method) bounds each region's force by ``mu N``. So the
    regions are found again here, by the contact of the dynamics
    (:func:`railforce.climb.model.wheel_forces`) at each row's state: the wheelset's
    coordinates and rates from the run, its static state as the simulation found it
    (:func:`railforce.climb.vehicle.climb_arrays`), the rails' displacements from the
    histories and their apparent velocities from those by differences in time."""
    from railforce.climb.model import MAX_POINTS, N_REC, REC, wheel_forces
    from railforce.climb.vehicle import (
        _M_DATUM,
        _M_HU,
        _M_HW,
        _M_R,
        _M_U0,
        _M_W0,
        climb_arrays,
    )

    case = run.case
    h = run.histories
    rows = np.flatnonzero(win)
    nws = len(run.wheelsets)
    out = np.zeros((rows.size, nws, 2))
    if rows.size == 0:
        return out
    arr = climb_arrays([case], [vehicle])
    prm = arr.params[0]
    v = float(case.speed)
    names = list(run.coordinate_names)
    eta = np.concatenate([h["rail_lateral"], h["rail_vertical"]], axis=2)  # (n, nws, 4)
    vel = (np.gradient(eta, run.t, axis=0) if run.t.size > 1 else np.zeros_like(eta))
    kappa = h.get("curvature")
    col = {k: n for n, k in enumerate(REC)}
    rec = np.zeros((MAX_POINTS, N_REC))
    gbuf = np.empty(int(arr.sizes[:, :, 1].max()))
    for i, ws in enumerate(run.wheelsets):
        k = int(arr.pair[0, i])
        meta, sizes = arr.meta[k], arr.sizes[k]
        ix = {c: names.index(f"{ws}.{c}") for c in ("y", "z", "phi", "psi")}
        heads = [names.index(f"{ws}_rail_{sd}.y") for sd in SIDES]
        om = v / float(arr.r_static[0, i])
        for n, r in enumerate(rows):
            q, qd = run.coordinates[r], run.velocities[r]
            if not (np.all(np.isfinite(q)) and np.all(np.isfinite(qd))):
                continue
            psid = qd[ix["psi"]] + (v * kappa[r, i] if kappa is not None else 0.0)
            for j in range(2):
                sgn = 1.0 if j == 0 else -1.0
                e, ev = eta[r, i], vel[r, i]
                wheel_forces(
                    arr.wheel[k], meta[_M_W0], meta[_M_HW, 0], sizes[0], arr.rail[k],
                    meta[_M_U0], meta[_M_HU, 0], sizes[1], meta[_M_DATUM], meta[_M_R],
                    arr.hertz[k], prm, j, q[ix["psi"]], q[ix["psi"]] - ev[j] / v,
                    q[ix["y"]] - e[j] - sgn * q[heads[j]], arr.z0[0, i] + q[ix["z"]] - e[2 + j],
                    arr.phi0[0, i] + q[ix["phi"]], om, qd[ix["y"]], qd[ix["z"]], qd[ix["phi"]],
                    psid, ev[j] + sgn * qd[heads[j]], ev[2 + j], gbuf, rec)
                for p in rec:
                    normal = p[col["normal"]]
                    if p[col["active"]] == 0.0 or not normal > 0.0:
                        continue
                    mu = prm[6] if p[col["angle"]] > prm[7] else prm[5]
                    ratio = math.hypot(p[col["fx"]], p[col["ft"]]) / (mu * normal)
                    out[n, i, j] = max(out[n, i, j], ratio)
    return out


#: A profile gauge further than this from the track's gauge is named (the tolerance of the
#: default profiles' gauges, docs/case-format.md 4.4.1) [m].
GAUGE_MISMATCH = 0.030


def contact_input_warnings(case) -> list[str]:
    """Contact inputs a case gives that its run does not use as the file suggests: profiles on
    the conicity model (they change no result), and profiles placed at a gauge far from the
    track's (``contact.profiles.gauge`` against ``track.gauge``)."""
    out = []
    profiles = getattr(case.contact, "profiles", None)
    if profiles is None:
        return out
    from railforce.contact.tables import reads_profiles

    if not reads_profiles(case):
        out.append("contact.profiles is given but the contact model is the article's conicity "
                   "model (contact.model: conicity): the profiles change no result here")
    elif profiles.gauge is not None and abs(profiles.gauge - case.track.gauge) > GAUGE_MISMATCH:
        out.append(f"contact.profiles.gauge {profiles.gauge * 1e3:.6g} mm is "
                   f"{abs(profiles.gauge - case.track.gauge) * 1e3:.6g} mm from track.gauge "
                   f"{case.track.gauge * 1e3:.6g} mm: the contact geometry uses the profiles' "
                   "gauge, the cant base and the default profiles the track's")
    return out


def _creep_check(verdict, maxima, contact) -> tuple[CreepCheck, ...]:
    """The governing criteria whose wheel (or axle) carried a linear creep force above mu Q:
    their verdict rests on forces friction cannot transmit (docs/validation.md §1a shows a
    Y/Q verdict that changes with saturation). Every criterion kind depends on the creep
    forces: Y/Q, the 1520 mm coefficient, Prud'homme and (19)-(22) through Y, wheel unloading
    through the roll moment of Y on the wheel loads."""
    from railforce.contact.tables import contact_model

    # the climb contact's creep forces are FASTSIM's or Polach's on each region, never the
    # linear law (it does not read contact.saturation)
    if contact.saturation != "none" or contact_model(contact) == "climb":
        return ()
    by_name = {ws.name: ws for ws in maxima}
    flagged = []
    for c in verdict.worst():
        if np.isnan(c.value):  # not evaluated
            continue
        parts = c.name.split(".")
        if len(parts) < 2 or parts[1] not in by_name:
            continue
        wheels = by_name[parts[1]].wheels
        sides = [parts[2]] if len(parts) > 2 and parts[2] in wheels else list(wheels)
        ratio = max(wheels[sd].creep_to_friction_max for sd in sides)
        if ratio > 1.0 + CREEP_FRICTION_TOLERANCE:
            flagged.append(CreepCheck(c.name, ratio))
    return tuple(flagged)
