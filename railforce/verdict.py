"""From a simulated :class:`~railforce.results.Result` to the verdict a forensic expert signs.

- the directing force by the paper's formulas (19)-(22), per wheelset, at every instant the
  flange gap of one of its wheels is closed, compared with the directing force the model
  produced (the flange normal force);
- the criteria of the table :mod:`railforce.criteria.registry` (docs/criteria.md,
  "Criteria"), each a :class:`~railforce.criteria.CriterionResult` with value, limit, margin,
  pass/fail, its sources (confirmed or not) and the inputs that entered it, evaluated where
  its scope says: per wheel, per axle, or per wheelset while a flange touches.

Orientation: the formulas are written for the flanging wheel (docs/glossary.md). At each
instant a wheelset flanges on the side whose gap is closed; the frame force is taken positive
towards that rail and the creep forces as forces on the rails
(:func:`railforce.forces.flange_frame`).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from railforce.contact.tables import flange_angle
from railforce.criteria import nadal_limit, registry
from railforce.criteria.processing import min_lowpass_samples
from railforce.criteria.radius import limit_over
from railforce.criteria.registry import Place, RegistryError, Settings
from railforce.criteria.result import CriterionResult, Source, criterion_margin
from railforce.forces import (
    FORMULA_TERMS,
    DirectingForceComparison,
    compare_directing_force,
    directing_force_eq19,
    directing_force_eq20,
    directing_force_eq21,
    directing_force_eq22,
    flange_frame,
)
from railforce.vehicle import GRAVITY

SIDES = ("left", "right")


@dataclass
class WheelsetFormulas:
    """The directing force of one wheelset by (19)-(22), over the evaluation window [N]."""

    wheelset: str
    side: np.ndarray  # +1 left flange in contact, -1 right, 0 none
    contact: np.ndarray  # side != 0
    simulated: np.ndarray  # flange normal force of the flanging wheel
    flanging_load: np.ndarray  # Q of the flanging wheel
    formulas: dict[str, np.ndarray]
    comparison: dict[str, DirectingForceComparison]


@dataclass
class Verdict:
    """Every criterion result, and the formula comparison per wheelset."""

    criteria: list[CriterionResult]
    formulas: list[WheelsetFormulas]
    settings: dict
    first_event: dict | None = None
    evaluated_stretch: dict = field(default_factory=dict)

    @property
    def status(self) -> str:
        """The run's verdict: violated if any criterion that decides the verdict is, else
        undetermined if any such criterion is (or the model left its range), else satisfied.
        An informative criterion (``decides_verdict`` False in the registry) never changes it."""
        states = {c.state for c in self.criteria if registry.decides_verdict(c.name)}
        if "violated" in states:
            return "violated"
        if "undetermined" in states or self.first_event is not None:
            return "undetermined"
        return "satisfied"

    def worst(self) -> list[CriterionResult]:
        """Per kind of criterion, the governing result: a violated one with the smallest
        margin, else an undetermined one (evaluated ones first), else the smallest margin."""
        rank = {"violated": 0, "undetermined": 1, "satisfied": 2}

        def key(c: CriterionResult) -> tuple:
            m = c.margin
            return (rank[c.state], np.isnan(m), m if not np.isnan(m) else 0.0)

        best: dict[str, CriterionResult] = {}
        for c in self.criteria:
            kind = c.name.split(".")[0]
            if kind not in best or key(c) < key(best[kind]):
                best[kind] = c
        return list(best.values())

    def to_dict(self) -> dict:
        def df(w: WheelsetFormulas) -> dict:
            comp = {}
            for key, c in w.comparison.items():
                d = c.to_dict()
                for k in ("maximum", "at_simulated_peak", "simulated_peak", "max_abs_error"):
                    d[k + "_kN"] = None if d.get(k) is None else float(d.pop(k)) * 1e-3
                comp[key] = d
            return {"wheelset": w.wheelset, "contact_samples": int(w.contact.sum()),
                    "simulated_max_kN": float(w.simulated.max(initial=0.0)) * 1e-3,
                    "formulas": comp}

        return {
            "criteria": [_written(c) for c in self.worst()],
            "criteria_all": [_written(c) for c in self.criteria],
            "directing_force": [df(w) for w in self.formulas],
            "directing_force_terms": {k: {"expression": v.expression,
                                          "neglects": list(v.neglects)}
                                      for k, v in FORMULA_TERMS.items()},
            "settings": self.settings,
        }

    def block(self) -> dict:
        """The run's verdict for ``summary["verdict"]`` (the validity and assumption fields
        are added by :class:`railforce.results.Result`, which knows the case)."""
        governing = [c for c in self.worst() if registry.decides_verdict(c.name)]
        deciding = [c for c in self.criteria if registry.decides_verdict(c.name)]
        violated = [c for c in governing if c.state == "violated"]
        undetermined = [c for c in governing if c.state == "undetermined"]
        reasons = []
        if self.first_event is not None and self.first_event["kind"] == "derailed":
            # contact.model: climb followed the wheel off its rail: a violation, not a limit
            reasons.append("the wheel derailed in the simulation (a violation): "
                           + self.first_event["message"] + "; nothing after it is computed")
        elif self.first_event is not None:
            reasons.append("the model left its range: " + self.first_event["message"]
                           + "; nothing after it is evaluated")
        for c in violated:
            reasons.append(f"{c.name} violated: " + (c.state_reason or (
                f"{c.value:.4g} against the limit {c.limit:.4g} ({c.comparison})")))
        for c in undetermined:
            reasons.append(f"{c.name} undetermined: {c.state_reason}")
        return {"status": self.status, "reasons": reasons,
                "violated": [c.name for c in deciding if c.state == "violated"],
                "undetermined": [c.name for c in deciding if c.state == "undetermined"],
                "first_event": self.first_event,
                "evaluated_stretch": self.evaluated_stretch}


def _written(c: CriterionResult) -> dict:
    """A result as summary.json writes it; an informative criterion's says so."""
    d = c.to_dict()
    if not registry.decides_verdict(c.name):
        d["decides_verdict"] = False
    return d


def flanging_side(flange_contact: np.ndarray, directing_force: np.ndarray) -> np.ndarray:
    """+1 where the left flange touches, -1 the right, 0 neither (samples of one wheelset).

    With both gaps closed at once (possible with a narrowed gauge) the wheel with the larger
    directing force is taken as the flanging one.
    """
    left, right = flange_contact[..., 0], flange_contact[..., 1]
    side = left.astype(int) - right.astype(int)
    larger = np.where(directing_force[..., 0] >= directing_force[..., 1], 1, -1)
    return np.where(left & right, larger, side)


def _axle_box_half_spacing(vehicle, wheelset: str) -> float:
    ys = [abs(float(c.at.y.value)) for c in vehicle.connections if wheelset in c.bodies]
    return max(ys) if ys else float(vehicle.wheel.contact_half_distance.value)


def eq20_inputs(case) -> dict:
    """xi and b3 of Eq. (20) as the case sets them (``criteria.eq20``), with their basis: what
    the directing force by (20) rests on (recorded in ``summary["verdict"]["assumptions"]``).

    The defaults and their reasons (docs/criteria.md, "Directing force"): xi = S1 / S2 = 1,
    the flange force at the flanging wheel's tread contact, as railforce's contact model
    applies it; b3 = the wheel radius r0, the frame force acting at axle height."""
    given = case.criteria.eq20
    r0 = float(case.vehicle.wheel.radius.value)
    arm = r0 if given.frame_force_arm is None else float(given.frame_force_arm)
    return {"xi": float(given.xi),
            "xi_basis": "default: S1 = S2, the flange force at the flanging wheel's tread "
                        "contact as the model applies it" if given.xi == 1.0 else "case",
            "frame_force_arm_m": arm,
            "frame_force_arm_basis": "default: the wheel radius r0 (frame force at axle "
                                     "height)" if given.frame_force_arm is None else "case"}


def directing_force_by_formulas(result, mask=None) -> list[WheelsetFormulas]:
    """Histories of (19)-(22) and their comparison with the simulated directing force, over
    the samples of ``mask`` (default: the stretch the criteria see, :func:`valid_mask`)."""
    h, vehicle = result.histories, result.case.vehicle
    win = valid_mask(result) if mask is None else mask
    wheel = vehicle.wheel
    g1 = float(wheel.flange_angle.value)
    g2 = float(np.arctan(wheel.tread_conicity.value))
    l0 = float(wheel.contact_half_distance.value)
    eq20 = eq20_inputs(result.case)
    out = []
    for i, name in enumerate(result.wheelsets):
        nd = h["directing_force"][win, i]
        side = flanging_side(h["flange_contact"][win, i] > 0.5, nd)
        contact = side != 0
        y_fr, y_f1, y_f2 = flange_frame(h["frame_force"][win, i], h["creep_lateral"][win, i, 0],
                                        h["creep_lateral"][win, i, 1], side)
        fl = np.where(side >= 0, 0, 1)[:, None]  # index of the flanging wheel
        simulated = np.where(contact, np.take_along_axis(nd, fl, 1)[:, 0], 0.0)
        q = h["wheel_load"][win, i]
        q_fl = np.take_along_axis(q, fl, 1)[:, 0]
        q_ot = np.take_along_axis(q, 1 - fl, 1)[:, 0]
        # (20): P1, P2 = vertical forces of the frame on the flanging / other wheel: the wheel
        # loads less half the wheelset weight; P at the axle boxes (b = box -+ S from N_2),
        # S2 = 2 S; xi and b3 from the case (eq20_inputs)
        half_w = 0.5 * float(vehicle.bodies[name].mass.value) * GRAVITY
        box = _axle_box_half_spacing(vehicle, name)
        formulas = {
            "eq19": directing_force_eq19(y_fr, y_f1, y_f2, g1, contact=contact),  # Eq. (19)
            "eq20": directing_force_eq20(y_fr, q_fl - half_w, q_ot - half_w, box + l0,
                                         box - l0, eq20["frame_force_arm_m"], 2 * l0,
                                         eq20["xi"], g1, g2, contact=contact),  # Eq. (20)
            "eq21": directing_force_eq21(y_fr, g1, contact=contact),  # Eq. (21)
            "eq22": directing_force_eq22(y_fr, y_f1, y_f2, contact=contact),  # Eq. (22)
        }
        out.append(WheelsetFormulas(name, side, contact, simulated, q_fl, formulas,
                                    compare_directing_force(simulated, formulas,
                                                            contact=contact)))
    return out


def validity_end(result) -> tuple[int, dict | None]:
    """Index of the first output sample beyond the model's range, and the event there.

    The first validity event (:func:`railforce.events.detect_events`: a wheel lift, a climb, a
    flange overrun) ends what the small-displacement model describes; a wheel whose Y/Q is not
    finite (Q <= 0) ends it too. ``(len(t), None)`` when the whole run is valid.
    """
    n = result.t.size
    events = list(result.events)
    end, first = n, None
    if events:
        first = min(events, key=lambda e: e["t_s"])
        end = int(np.searchsorted(result.t, first["t_s"] - 1e-12))
    bad = ~np.isfinite(result.histories["y_q"]).reshape(n, -1).all(axis=1)
    if bad.any() and int(np.argmax(bad)) < end:
        end = int(np.argmax(bad))
        first = None if first is None or first["t_s"] > result.t[end] + 1e-12 else first
    return end, first


def valid_mask(result, end: int | None = None) -> np.ndarray:
    """The samples the criteria are evaluated on: after the run-in, before the first event
    (``end``, the index :func:`validity_end` gives, when the caller has it)."""
    if end is None:
        end, _ = validity_end(result)
    mask = result.window.copy()
    mask[end:] = False
    return mask


def _evaluable(pos: np.ndarray, window: float) -> bool:
    """Whether a stretch is long enough for the EN 14363 processing (low-pass and window)."""
    return pos.size >= min_lowpass_samples() and pos.size > 1 and \
        float(pos[-1] - pos[0]) >= window


#: the state_reason of a criterion decided by a validity event on its own wheel
EVENT_DECIDES = {
    "wheel_lift": "the wheel lifted off its rail (Q <= 0)",
    "flange_overrun": "the wheel ran over its rail (past the flange height)",
    "wheel_climb": "the wheel climbed its flange (Y/Q above Nadal's limit over 2 m)",
    # contact.model: climb: the simulation followed the wheel off its rail (docs/climb.md)
    "derailed": "the wheel derailed in the simulation",
}


def _decided(c: CriterionResult, value: float, reason: str, event: dict,
             limit: float | None = None) -> CriterionResult:
    """``c`` with the value a validity event implies; violated if that value fails. ``limit``:
    the limit where the event happened, when it differs along the run (a limit by radius)."""
    lim = c.limit if limit is None else float(limit)
    m = criterion_margin(value, lim, c.comparison)
    passed = bool(m >= 0.0)
    details = {**c.details, "decided_by_event": dict(event),
               "value_before_event": None if np.isnan(c.value) else c.value}
    return replace(c, value=float(value), limit=lim, margin=m, passed=passed, details=details,
                   state="violated" if not passed else "undetermined", state_reason=reason)


def evaluate(result) -> Verdict:
    """The criteria and the directing-force comparison of a simulated result.

    The criteria are evaluated on the stretch after the run-in and before the first validity
    event (docs/criteria.md, "Criteria at the edge of the model's range"): what the model
    computes beyond a wheel lift, a flange climb or an overrun describes nothing. At such an
    event the wheel concerned is decided by it: a lifted or overrun wheel has Y/Q = +inf,
    ΔQ/Q0 = 1 and K = 0, all violated; a climbing wheel's Y/Q is the mean over its climb. Every
    other criterion that passes on the stretch before the event is *undetermined*: it cannot
    be declared satisfied for a run the model could not follow to its end.
    """
    case = result.case
    crit = case.criteria
    g1 = flange_angle(case)  # the vehicle file's, or the profiles' (profile contact)
    mu = float(case.contact.friction_flange)
    fs = 1.0 / float(result.solver["output_step_s"])
    if crit.derailment_limit == "nadal":
        limit_kw = dict(flange_angle=g1, mu=mu)
    elif crit.derailment_limit == "en14363":  # the limit of the radius where the wheelset is
        limit_kw = dict(radius_rule="en14363")
    else:
        limit_kw = dict(limit=crit.derailment_limit_value, limit_source=Source(
            standard=crit.derailment_limit_source, confirmed=False,
            note="fixed limit chosen in the case file; its source is as the case states it"))
    h = result.histories
    end, first = validity_end(result)
    win = valid_mask(result, end)
    # only the events at the instant the model leaves its range decide a criterion: what it
    # predicts later (another wheel lifting) comes from states that describe nothing
    dt = float(result.solver["output_step_s"])
    events = [e for e in result.events
              if first is not None and e["t_s"] <= first["t_s"] + 0.5 * dt]
    ended = end < result.t.size
    # the formulas against the model's own directing force over the whole window (a
    # comparison of formulas, as the paper's Fig. 7); the criteria on them over the valid part
    formulas = directing_force_by_formulas(result, result.window)
    valid_formulas = formulas if not ended else directing_force_by_formulas(result, win)
    criteria: list[CriterionResult] = []
    shared = Settings(fs=fs, cutoff=crit.lowpass_cutoff, window=crit.window, step=crit.step,
                      flange_angle=g1, friction_flange=mu,
                      friction_tread=float(case.contact.friction_tread),
                      derailment_limit=limit_kw, case=crit)

    def assess(make, pos, series: tuple) -> CriterionResult:
        """One criterion on the valid stretch; on a stretch too short, on a static history
        (only for its limit and sources) and undetermined with value NaN."""
        if _evaluable(pos, crit.window):
            c = make(pos, *series)
            if ended and c.state == "satisfied":
                reason = (f"satisfied up to x = {pos[-1]:.2f} m, where the model left its "
                          f"range ({first['kind'] if first else 'Q <= 0'}); not beyond")
                c = replace(c, state="undetermined", state_reason=reason)
            return c
        n = max(min_lowpass_samples() + 1, int(np.ceil(crit.window * fs / max(
            float(case.speed), 1e-9))) + 2)
        dummy_pos = np.linspace(0.0, 2 * crit.window, max(n, 8))
        c = make(dummy_pos, *(np.full(dummy_pos.size, float(np.median(a))) if a.size else
                              np.zeros(dummy_pos.size) for a in series))
        stretch = 0.0 if pos.size < 2 else float(pos[-1] - pos[0])
        return replace(c, value=float("nan"), margin=float("nan"), passed=False,
                       details={"evaluated_stretch_m": stretch}, state="undetermined",
                       state_reason=(f"not evaluated: only {stretch:.2f} m of track before the "
                                     f"model left its range (the {crit.window:g} m window "
                                     "needs more)"))

    def one(c, place: Place) -> CriterionResult:
        """Criterion ``c`` of the table at ``place``, named ``<kind>.<place>``."""
        r = assess(lambda p, *s_: c.evaluate(place, shared, p, *s_), place.positions,
                   c.series(place))
        if r.comparison != c.comparison or r.unit != c.unit:
            raise RegistryError(f"{c.module}: {c.name} gave a result in {r.unit!r}, "
                                f"{r.comparison!r}; the table says {c.unit!r}, "
                                f"{c.comparison!r}")
        return replace(r, name=f"{c.name}.{place.label}")

    for i, name in enumerate(result.wheelsets):
        pos = result.x[win] - result.wheelset_lag[i]  # track position of this wheelset
        static = result.static_wheel_load[i]  # [N], left and right
        axle_load = float(sum(static))
        q0 = (float(static[0]), float(static[1]))
        for j, side in enumerate(SIDES):
            place = Place(name, i, side, j, win, pos, h, q0, axle_load)
            mine = [e for e in events if e["wheelset"] == name and e["wheel"] == side]
            gone = next((e for e in mine
                         if e["kind"] in ("wheel_lift", "flange_overrun", "derailed")), None)
            climb = next((e for e in mine if e["kind"] == "wheel_climb"), None)
            for c in registry.criteria("wheel"):
                r = one(c, place)
                if gone is not None and c.when_lost is not None:
                    why = f"{EVENT_DECIDES[gone['kind']]} at x = {gone['x_m']:.2f} m"
                    if gone["kind"] == "derailed":
                        why += f" ({gone.get('mode', 'flange climb')})"
                    r = _decided(r, c.when_lost, why, gone)
                elif gone is None and climb is not None and c.when_climbing:
                    why = (f"{EVENT_DECIDES['wheel_climb']} from x = {climb['x_m']:.2f} m "
                           f"to {climb['to_x_m']:.2f} m; value: the mean Y/Q over the climb")
                    # a limit by radius: the one of the track the wheel climbed on
                    where = limit_over(r.details.get("limit_zones") or [], climb["x_m"],
                                       climb["to_x_m"], crit.window)
                    r = _decided(r, climb["y_q_mean"], why, climb, where)
                criteria.append(r)
        axle = Place(name, i, None, None, win, pos, h, q0, axle_load)
        criteria += [one(c, axle) for c in registry.criteria("axle")]
        f = valid_formulas[i]
        # with flange contact only after the model left its range, the Y/Q criteria of the
        # formulas exist but cannot be satisfied: assessed on what is left, undetermined
        if f.contact.any() or formulas[i].contact.any():
            flanging = replace(axle, formulas=f)
            criteria += [one(c, flanging) for c in registry.criteria("flanging")]
    settings = {"derailment_limit": crit.derailment_limit,
                "nadal_limit": float(nadal_limit(g1, mu)), "flange_angle_deg": np.degrees(g1),
                "friction_flange": mu, "sampling_frequency_Hz": fs,
                **{k: getattr(crit, k) for k in ("derailment_limit_value", "vehicle_class",
                                                 "unloading_limit", "overturning_limit",
                                                 "stability_limit",
                                                 "lowpass_cutoff", "window", "step")}}
    stretch = _stretch(result, win)
    return Verdict(criteria, formulas, settings, first, stretch)


def _stretch(result, mask: np.ndarray) -> dict:
    """The track the criteria saw: leading-wheelset positions, and per wheelset."""
    x = result.x[mask]
    if not x.size:
        x0 = x1 = float(result.evaluation_start_x)
    else:
        x0, x1 = float(x[0]), float(x[-1])
    return {"from_x_m": x0, "to_x_m": x1, "samples": int(mask.sum()),
            "per_wheelset": [{"wheelset": w, "from_x_m": x0 - float(lag),
                              "to_x_m": x1 - float(lag)}
                             for w, lag in zip(result.wheelsets, result.wheelset_lag,
                                               strict=True)]}
