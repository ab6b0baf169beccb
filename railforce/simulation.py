"""``simulate(case) -> Result``: from a resolved case to force histories (the orchestrator).

The only layer that knows both the case models (pydantic) and the array core: it converts a
case into :class:`~railforce.solver.BatchParameters` and a :class:`~railforce.vehicle.VehicleModel`,
integrates, and packs the histories into :class:`~railforce.results.Result` objects.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from railforce.article import equations_vehicle, rail_in_equations
from railforce.contact.creep import CreepParameters
from railforce.contact.tables import contact_model, reads_profiles, tables_for_cases
from railforce.errors import CaseError, Problem, SolverError
from railforce.results import Result
from railforce.solver import BatchedModel, BatchParameters
from railforce.track import SinusoidSet
from railforce.track import types as track_types
from railforce.vehicle import VehicleModel, assemble, with_rail_heads


def _as_case(case):
    """Accept a ResolvedCase, a path to a case file, or a plain dict."""
    from railforce.case import ResolvedCase, load_case, resolve_case

    if isinstance(case, ResolvedCase):
        return case
    if isinstance(case, str | Path):
        return load_case(case)
    if isinstance(case, dict):
        return resolve_case(case, base_dir=None)
    raise TypeError(f"cannot simulate a {type(case).__name__}")


def _vehicle_key(case) -> str:
    return json.dumps([equations_vehicle(case).model_dump(mode="json"),
                       _rail_heads(case) if _climb(case) else False], sort_keys=True)


def _climb(case) -> bool:
    """The case's wheelsets are free vertically and in roll (contact.model: climb)."""
    return contact_model(case) == "climb"


def _rail_heads(case) -> tuple[float, float, float]:
    """Mass, stiffness and damping of each rail head of a climb case (docs/climb.md)."""
    from railforce.climb.vehicle import rail_head

    return rail_head(case.track)


def _assemble(case) -> VehicleModel:
    if not _climb(case):
        return assemble(equations_vehicle(case))
    return with_rail_heads(assemble(equations_vehicle(case), free_wheelsets=True),
                           *_rail_heads(case))


def _excitation(cases):
    """The track of a batch: sinusoids analytic, defects, random and measured track sampled
    on one grid per case (:class:`railforce.track.CombinedExcitation`), each irregularity as
    its type's entry of :data:`railforce.track.types.TYPES` builds it."""
    from railforce.track.sampled import (
        SAMPLE_SPACING,
        CombinedExcitation,
        Contribution,
        sampled_from_contributions,
    )

    ds = SAMPLE_SPACING
    cols = {k: [] for k in ("case", "channel", "amplitude", "wavelength", "phase", "start",
                            "fade_in", "end")}
    contributions = []
    for i, case in enumerate(cases):
        for irr in case.track.irregularities:
            kind = track_types.of(irr)
            if kind.sampled is not None:
                k0, values = kind.sampled(irr, case, ds)
                contributions.append(Contribution(case=i, k0=k0, values=values))
            for row in kind.sinusoids(irr) if kind.sinusoids is not None else ():
                cols["case"].append(i)
                for k, v in row.items():
                    cols[k].append(v)
    arr = {k: np.array(v, int if k in ("case", "channel") else float) for k, v in cols.items()}
    return CombinedExcitation(SinusoidSet(n_cases=len(cases), **arr),
                              sampled_from_contributions(contributions, len(cases), ds))


def _duration(case) -> float:
    if case.duration is not None:
        return float(case.duration)
    if case.speed <= 0:
        return 0.0
    return float(case.distance) / float(case.speed)


def evaluation_start(case, vehicle: VehicleModel) -> float:
    """Track position of the *leading* wheelset from which results count [m].

    The results count once the last wheelset has passed the end of every run-in (the fade-in
    of a sinusoid, a random track or a measured file), so that the start-up transient of the
    run-in is never taken for a result. An isolated defect, or a sinusoid of finite length
    without fade-in, has no run-in: on a track of those only, the results count from the
    start. Every irregularity must be seen by the evaluation, or the verdict would pass a
    track it never assessed (docs/track.md, "The evaluated stretch"):

    - an isolated one must lie wholly inside the evaluated stretch of every wheelset (from
      this position to the end of the run, less the vehicle's length for the last wheelset);
    - one with a run-in must reach into the evaluated stretch.

    A :class:`~railforce.errors.CaseError` names each irregularity that is not.
    """
    irrs = case.track.irregularities
    source = str(getattr(case, "source", None) or "the case")
    run_in = [track_types.run_in_end(irr) for irr in irrs if not track_types.is_isolated(irr)]
    x0 = float(max(run_in) + vehicle.ws_lag[-1]) if run_in else 0.0
    speed = float(case.speed)
    x_end = speed * _duration(case) if speed > 0 else None
    last = x_end - float(vehicle.ws_lag[-1]) if x_end is not None else None
    problems = []
    for i, irr in enumerate(irrs):
        kind = track_types.of(irr)
        a, b = track_types.extent(irr)
        field = f"track.irregularities.{i}.{kind.field}"
        what = kind.what
        if kind.isolated(irr):
            if a < x0 - 1e-9:
                problems.append(Problem(source, None, field, (
                    f"{what} begins at {a:.6g} m, but results count only from {x0:.6g} m (the "
                    "end of the run-in plus the length of the vehicle): move it there or "
                    "beyond, or shorten the run-in")))
            elif last is not None and b > last + 1e-9:
                problems.append(Problem(source, None, field, (
                    f"{what} ends at {b:.6g} m, but the last wheelset runs only to "
                    f"{last:.6g} m: no criterion would see all of it; make the distance at "
                    f"least {b + float(vehicle.ws_lag[-1]):.6g} m or move it")))
        elif x_end is not None and (b <= x0 + 1e-9 or a >= x_end - 1e-9):
            problems.append(Problem(source, None, field, (
                f"{what} lies at {a:.6g}-{b:.6g} m, outside the evaluated stretch "
                f"{x0:.6g}-{x_end:.6g} m of the leading wheelset: no criterion would see it")))
    if problems:
        raise CaseError(problems)
    return x0


def simulate(case, *, progress=None) -> Result:
    """Simulate one case and return its :class:`~railforce.results.Result`.

    ``case`` is a :class:`railforce.case.ResolvedCase`, a path to a case file, or a dict in the
    case-file format (paths inside it relative to the working directory).
    """
    return simulate_batch([case], progress=progress)[0]


def simulate_batch(cases: Sequence, *, progress=None) -> list[Result]:
    """Simulate several cases through the batched core.

    Cases that share a vehicle topology, solver method, tolerances and output step are
    integrated together; the step of a batch is set by its most demanding case. Cases at zero
    speed are the static state and are not integrated.
    """
    cases = [_as_case(c) for c in cases]
    results: list[Result | None] = [None] * len(cases)
    vehicles: dict[str, VehicleModel] = {}
    groups: dict[tuple, list[int]] = {}
    keys = [_vehicle_key(c) for c in cases]
    for i, (c, key) in enumerate(zip(cases, keys, strict=True)):
        if key not in vehicles:
            vehicles[key] = _assemble(c)
        s = c.solver
        g = (tuple(vehicles[key].free_labels), s.method, s.rtol, s.atol, s.max_step,
             s.fixed_step, s.output_step, c.speed > 0)
        groups.setdefault(g, []).append(i)

    for g, idx in groups.items():
        vm = [vehicles[keys[i]] for i in idx]
        if g[-1]:
            out = _integrate_group([cases[i] for i in idx], vm, progress)
        else:
            out = [_static_result(cases[i], v) for i, v in zip(idx, vm, strict=True)]
        for i, r in zip(idx, out, strict=True):
            results[i] = r
    checks = [i for i, c in enumerate(cases) if c.solver.accuracy_check and c.speed > 0]
    if checks:
        refs = simulate_batch([_tightened(cases[i]) for i in checks], progress=progress)
        for i, ref in zip(checks, refs, strict=True):
            results[i] = _with_accuracy_check(results[i], ref)
    return results  # type: ignore[return-value]


ACCURACY_TOLERANCE = 5e-3  #: largest relative change of a peak force the check accepts


def _tightened(case):
    s = case.solver
    if s.method == "dopri5":
        solver = s.model_copy(update={"rtol": s.rtol / 100, "atol": s.atol / 100,
                                      "accuracy_check": False})
    else:
        solver = s.model_copy(update={"fixed_step": s.fixed_step / 2, "accuracy_check": False})
    return case.model_copy(update={"solver": solver})


def _peak_forces(result) -> np.ndarray:
    keys = ("frame_force_max_kN", "creep_force_lateral_max_kN", "directing_force_max_kN")
    return np.array([[w[k] for k in keys] for w in result.summary["wheelsets"]])


def _with_accuracy_check(result, reference):
    """The result with the comparison of its peak forces against a tighter run in its
    evaluation (``accuracy_check``, and a warning first if they differ); nothing is edited in
    place: the summary is made from the evaluation when it is written."""
    import dataclasses

    a, b = _peak_forces(result), _peak_forces(reference)
    scale = np.maximum(np.abs(b), 1e-3 * max(np.abs(b).max(), 1e-12))
    dev = float((np.abs(a - b) / scale).max()) if b.size else 0.0
    passed = dev <= ACCURACY_TOLERANCE
    check = {
        "reference_solver": {k: reference.solver[k] for k in reference.solver
                             if k in ("method", "rtol", "atol", "step_s")},
        "max_relative_change_of_peak_forces": dev,
        "tolerance": ACCURACY_TOLERANCE,
        "passed": passed,
    }
    warnings = tuple(result.evaluation.warnings)
    if not passed:
        warnings = (f"accuracy check FAILED: the peak forces change by {dev:.2%} with a "
                    f"tighter solver (tolerance {ACCURACY_TOLERANCE:.1%}); tighten rtol or "
                    "shorten the step",) + warnings
    evaluation = dataclasses.replace(result.evaluation, accuracy_check=check,
                                     warnings=warnings)
    return dataclasses.replace(result, evaluation=evaluation)


def _params(cases) -> BatchParameters:
    return BatchParameters(
        speed=np.array([c.speed for c in cases], float),
        creep=CreepParameters.of_cases([c.contact for c in cases]),
        clearance=np.array(
            [(c.track.flange_clearance.left, c.track.flange_clearance.right) for c in cases]
        ),
        # the article mode has no flange force in its equations (railforce.article)
        rail_stiffness=np.array([rail_in_equations(c)[0] for c in cases], float),
        rail_damping=np.array([rail_in_equations(c)[1] for c in cases], float),
        excitation=_excitation(cases),
        design=_design(cases),
        contact_tables=_contact_tables(cases),
    )


def _contact_tables(cases, flange: bool = True):
    """The profile contact tables of a batch's cases (``flange``: with the flange contacts'
    FASTSIM tables); a case whose profiles give no table (the wheelset does not fit between
    its rails: a flange touches with the wheelset centred; no tread contact) is a case error
    naming its contact.profiles, not a traceback."""
    try:
        return tables_for_cases(cases, flange=flange)
    except ValueError as err:
        bad = cases
        if len(cases) > 1:  # which case: the others' tables are cached, so this is cheap
            for c in cases:
                try:
                    tables_for_cases([c], flange=False)
                except ValueError:
                    bad = [c]
                    break
        c = bad[0]
        p = c.contact.profiles
        gauge = p.gauge if p.gauge is not None else c.track.gauge
        b2b = (f"{p.back_to_back * 1e3:.6g} mm" if p.back_to_back is not None
               else "its default")
        raise CaseError([Problem(
            file=getattr(c, "source", "<dict>"), line=None, path="contact.profiles",
            message=(f"the wheel and rail profiles give no contact table: {err}; with the "
                     f"gauge {gauge * 1e3:.6g} mm and the back-to-back distance {b2b} the "
                     "wheelset does not sit on its treads between its rails (check "
                     "contact.profiles.back_to_back, .gauge and the profiles; "
                     "docs/profiles.md)"))]) from None


def check_profile_fit(cases) -> None:
    """Raise the case error of :func:`_contact_tables` if the profiles of a case on profile
    contact give no contact table (what ``railforce validate`` checks without simulating; the
    tables are cached, so a later run does not compute them again)."""
    profile = [c for c in cases if reads_profiles(c)]
    if profile:
        _contact_tables(profile, flange=False)


#: Grid of the sampled design geometry [m]: curvature and cant change over tens of metres, and
#: a spline on 0.25 m reproduces the sections' integrals (heading, lateral position) to
#: better than 1e-6 m over a car; it spreads the roll acceleration at the kinks of a linear cant
#: ramp over one grid step (docs/track.md, "Curves").
DESIGN_SPACING = 0.25
#: The grid starts this far behind the leading wheelset's start [m] (every body of a car).
DESIGN_BEHIND = 100.0


def design_geometry(case):
    """The :class:`~railforce.track.design.DesignGeometry` of a resolved case, or None."""
    from railforce.track.design import DesignGeometry, Section

    al = case.track.alignment
    if al is None:
        return None
    base = case.track.cant_base
    sections = []
    for sec in al.sections:
        if sec.type == "curve":
            sign = 1.0 if sec.hand == "left" else -1.0
            # the outer rail raised: a left curve rolls the track plane right side up
            sections.append(Section("curve", sec.length, sign / sec.radius,
                                    -sign * sec.cant / base, sec.widening))
        else:
            sections.append(Section(sec.type, sec.length, shape=sec.shape or "clothoid"))
    recorded = None
    if al.recorded is not None:  # a recording's curvature and cant, added (track/design.py)
        rec = al.recorded.samples
        recorded = (tuple(float(al.recorded.start) + d for d in rec.distance),
                    tuple(rec.curvature), tuple(c / base for c in rec.cant))
    return DesignGeometry(tuple(sections), float(al.start), recorded)


def _design(cases):
    from railforce.track.design import DesignTrack

    geometries = [design_geometry(c) for c in cases]
    if all(g is None for g in geometries):
        return None
    ends = [max(c.speed, 1.0) * max(_duration(c), 0.0) + 10.0 for c in cases]
    return DesignTrack.of_cases(geometries, [-DESIGN_BEHIND] * len(cases), ends,
                                DESIGN_SPACING)


def build_model(cases, vehicles=None) -> BatchedModel:
    """The batched right-hand side of resolved cases (one vehicle topology).

    ``vehicles``: their assembled :class:`VehicleModel` (assembled here when omitted; cases with
    the same vehicle then share one). All cases must run at a speed above zero.
    """
    cases = [_as_case(c) for c in cases]
    if vehicles is None:
        assembled: dict[str, VehicleModel] = {}
        for c in cases:
            key = _vehicle_key(c)
            if key not in assembled:
                assembled[key] = _assemble(c)
        vehicles = [assembled[_vehicle_key(c)] for c in cases]
    shared = all(v is vehicles[0] for v in vehicles)
    params = _params(cases)
    if any(_climb(c) for c in cases):
        import dataclasses

        from railforce.climb.vehicle import climb_arrays

        params = dataclasses.replace(params, climb=climb_arrays(cases, list(vehicles)))
    return BatchedModel(vehicles[0] if shared else list(vehicles), params)


def _check_window(case, vehicle, t_end):
    x0 = evaluation_start(case, vehicle)
    if case.speed > 0 and x0 >= case.speed * t_end:
        dist = case.speed * t_end
        raise CaseError([Problem(str(getattr(case, "source", "<case>")), None, "distance",
                                 f"the run covers {dist:.1f} m but results only count after "
                                 f"{x0:.1f} m (run-in of the irregularities plus the length of "
                                 "the vehicle); make the distance longer")])
    return x0


_ROWS_PER_EVALUATION = 20_000  #: (time x case) rows evaluated at once: bounds the temporaries


def _integrate_group(cases, vehicles, progress) -> list[Result]:
    """Integrate cases of one topology and solver settings, then evaluate their histories.

    Every case gets its own step control (the compiled integrator of
    :mod:`railforce.solver.kernel`, or its numpy fallback), so a case gives the same numbers
    alone or inside any batch. The forces at the output times come from the numpy reference
    model (:meth:`BatchedModel.evaluate_many`).
    """
    from railforce.solver.kernel import FastBatchedModel

    s = cases[0].solver
    t_end = max(_duration(c) for c in cases)
    starts = [_check_window(c, v, _duration(c)) for c, v in zip(cases, vehicles, strict=True)]
    n_out = int(round(t_end / s.output_step)) + 1
    t_out = np.linspace(0.0, (n_out - 1) * s.output_step, n_out)
    model = build_model(cases, vehicles)
    fast = FastBatchedModel(model.vehicle if model.shared else list(vehicles), model.params)
    X0 = np.zeros((len(cases), 2 * model.nf))
    try:
        res = fast.integrate(
            X0, t_out, method=s.method, rtol=s.rtol, atol=s.atol, max_step=s.max_step,
            fixed_step=s.fixed_step, position=lambda t, i: float(model.params.speed[i] * t),
            groups=None, store_states=True,
        )
    except SolverError as exc:  # name the case's file, not its index in the batch
        if exc.case is None or not 0 <= exc.case < len(cases):
            raise
        name = str(getattr(cases[exc.case], "source", None) or cases[exc.case].title)
        raise exc.for_case(name) from None
    # the forces at the output times, vectorised over time in chunks of bounded size
    chunk = max(1, _ROWS_PER_EVALUATION // len(cases))
    parts = []
    for k0 in range(0, n_out, chunk):
        k1 = min(n_out, k0 + chunk)
        parts.append(model.evaluate_many(t_out[k0:k1], res.X[k0:k1]))
        if progress:
            progress(k1, n_out)
    stacked = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
    settings = {k: v for k, v in res.settings.items()
                if k not in ("steps", "rejected_steps", "rhs_evaluations", "min_step_s",
                             "max_step_taken_s")}
    out = []
    for i, (c, v, x0) in enumerate(zip(cases, vehicles, starts, strict=True)):
        n_i = int(round(_duration(c) / s.output_step)) + 1
        hist = {k: a[:n_i, i] for k, a in stacked.items()}
        steps, rejected, evals, h_min, h_max = res.group_stats[i, :5]
        solver = dict(settings, steps=int(steps), rejected_steps=int(rejected),
                      rhs_evaluations=int(evals), step_control="per case",
                      compiled=bool(fast.compiled), batch_size=len(cases),
                      wall_time_s=res.wall_time, output_step_s=s.output_step)
        if s.method == "dopri5":
            solver.update(min_step_s=float(h_min), max_step_taken_s=float(h_max))
        if i in res.derailed:  # contact.model: climb: the run ends where a wheel derailed
            d = res.derailed[i]
            n_i = min(n_i, d["outputs"])
            hist = {k: a[:n_i] for k, a in hist.items()}
            ws = v.wheelsets[d["wheelset"]]
            # how: the wheel rose (its flange tip over the crown) or fell (off its rail)
            lift = hist["lift"][n_i - 1, d["wheelset"], d["side"]] if n_i else 0.0
            solver["derailed"] = {
                "t_s": d["t_s"], "x_m": float(c.speed * d["t_s"] - v.ws_lag[d["wheelset"]]),
                "wheelset": ws, "wheel": ("left", "right")[d["side"]],
                "mode": "wheel drop" if lift < 0.0 else "flange climb"}
        out.append(Result.from_histories(c, v, t_out[:n_i], res.X[:n_i, i], hist, solver,
                                         x0))
    return out


def static_state(case, vehicle: VehicleModel, excitation) -> dict:
    """The car at rest on the track under its wheels (speed 0; docs/case-format.md, "A car at
    rest"): the static equilibrium about the state the vehicle was assembled in.

    The leading wheelset stands at ``case.start_position``, each other one ``ws_lag`` behind.
    Every wheelset follows the rails under it: vertically and in roll as in a run (the mean
    level and the cross-level of its rails, the prescribed coordinates), laterally centred
    between its rails and square to the track (the treads hold it: at rest nothing rolls, so
    there is no creep and static friction keeps the wheelset where it stands). The other
    coordinates (car body, bogie frames) solve the linear suspension ``K_ff q = -K_fp q_p``
    restricted to them, with ``numpy.linalg.solve``: the suspension is linear, and the
    contact forces act on the wheelsets only, so nothing needs iterating.

    Each wheelset is then in equilibrium with the rails: the lateral forces of the rails on it
    add up to minus the suspension's lateral force ``f_y`` on it (the frame force, and the
    rest of the suspension), and its loads follow from its vertical and roll balance, the
    roll moment of those lateral forces acting at rail level, ``r0`` below its axle:
    ``dQ_L + dQ_R = -f_z``, ``S (dQ_L - dQ_R) = -f_phi + r0 f_y`` (docs/model.md, "Wheel
    loads", at rest). A wheelset whose flange would touch a rail (a gauge narrowed beyond the
    clearance under it) is refused: at rest the flange forces are statically indeterminate.

    Returns ``q`` (free coordinates), ``qp`` (prescribed), ``eta`` (nws, 4), ``s`` (nws,),
    ``wheel_load`` (nws, 2) and ``lateral_sum`` (nws,) [SI].
    """
    nws = vehicle.n_wheelsets
    s = float(getattr(case, "start_position", 0.0)) - np.asarray(vehicle.ws_lag, float)
    eta = np.asarray(excitation.evaluate(s[None, :])[0], float)[0]  # (nws, 4)
    l0, r0 = float(vehicle.contact_half_distance), float(vehicle.radius)
    qp = np.empty(2 * nws)
    qp[0::2] = 0.5 * (eta[:, 2] + eta[:, 3])
    qp[1::2] = (eta[:, 2] - eta[:, 3]) / (2.0 * l0)
    clearance = (case.track.flange_clearance.left, case.track.flange_clearance.right)
    outward = 0.5 * (eta[:, 1] - eta[:, 0])  # w_L = y - eta_L = w_R with y centred
    source = str(getattr(case, "source", None) or "the case")
    touching = [(name, side, float(w - c)) for name, w in zip(vehicle.wheelsets, outward,
                                                              strict=True)
                for side, c in zip(("left", "right"), clearance, strict=True) if w > c]
    if touching:
        name, side, excess = touching[0]
        raise CaseError([Problem(source, None, "start_position", (
            f"at rest at s = {case.start_position:.6g} m the {side} flange of {name} would "
            f"press on its rail ({excess * 1e3:.3g} mm beyond the clearance: the gauge under "
            "it is narrowed): railforce computes a car at rest only with open flange gaps; "
            "place it elsewhere"))])
    q = np.zeros(vehicle.n_free)
    held = np.concatenate([vehicle.ws_y, vehicle.ws_psi]).astype(int)
    q[vehicle.ws_y] = 0.5 * (eta[:, 0] + eta[:, 1])
    rest = np.setdiff1d(np.arange(vehicle.n_free), held)
    K, Kp = np.asarray(vehicle.K_ff, float), np.asarray(vehicle.K_fp, float)
    rhs = -(K[np.ix_(rest, held)] @ q[held] + Kp[rest] @ qp)
    try:
        q[rest] = np.linalg.solve(K[np.ix_(rest, rest)], rhs)
    except np.linalg.LinAlgError:
        raise CaseError([Problem(source, None, "vehicle.preset", (
            "the car at rest has no unique equilibrium: its suspension does not hold every "
            "body once the wheelsets are held on the rails"))]) from None
    f_free = -(K @ q + Kp @ qp)
    f_pres = -(np.asarray(vehicle.K_pf, float) @ q + np.asarray(vehicle.K_pp, float) @ qp)
    f_y = f_free[vehicle.ws_y]
    d_sum = -f_pres[0::2]
    d_diff = (-f_pres[1::2] + r0 * f_y) / l0
    load = np.asarray(vehicle.static_wheel_load, float) + np.column_stack(
        [0.5 * (d_sum + d_diff), 0.5 * (d_sum - d_diff)])
    return {"q": q, "qp": qp, "eta": eta, "s": s, "wheel_load": load, "lateral_sum": -f_y}


def _static_result(case, vehicle) -> Result:
    """v = 0: the car stands still where ``start_position`` puts it (:func:`static_state`).

    The forces are the model's at that state with no creep (the creep coefficients set to 0:
    nothing rolls), except what the rails hold at rest: the wheel loads and lateral forces of
    :func:`static_state`. The lateral force of each wheel is the lateral part of its tread
    normal force (``-Q tan(delta)`` left, ``+Q tan(delta)`` right, as the model gives it) plus
    its share, in proportion to its load, of the static friction that balances the wheelset.
    """
    from railforce.contact.creep import CreepParameters

    if _climb(case):
        raise CaseError([Problem(str(getattr(case, "source", None) or "the case"), None,
                                 "contact.model", (
            "contact.model: climb simulates a running vehicle: at speed 0 use model: profile "
            "(the car at rest), or give a speed above 0"))])
    t_end = _duration(case)
    params = _params([case])
    state = static_state(case, vehicle, params.excitation)
    # the model needs v > 0 to be evaluated: a creep speed of 1 nm/s, at the time it reaches
    # the car's position, so that the track's slope and curvature bring no speed (1e-9 of the
    # slope) and no acceleration into it; with no creep (gamma 0) the speed enters no force
    creep_speed = 1e-9
    params = BatchParameters(np.array([creep_speed]), CreepParameters.paper(
        np.zeros(1), friction=float(case.contact.friction_tread)), params.clearance,
        params.rail_stiffness, params.rail_damping, params.excitation,
        contact_tables=params.contact_tables)
    model = BatchedModel(vehicle, params)
    X0 = np.zeros((1, 2 * model.nf))
    X0[0, :model.nf] = state["q"]
    h0 = model.evaluate(float(case.start_position) / creep_speed, X0, full=True)
    q_model, y_model = h0["tread_load"][0], h0["lateral_force"][0]
    with np.errstate(divide="ignore", invalid="ignore"):
        slope = np.where(q_model > 0, np.abs(y_model) / q_model, 0.0)  # tan(delta) per wheel
    load = state["wheel_load"]
    normal = slope * load * np.array([-1.0, 1.0])
    hold = state["lateral_sum"] - normal.sum(axis=1)
    share = load / load.sum(axis=1, keepdims=True)
    h0 = dict(h0)
    h0["wheel_load"] = load[None]
    h0["tread_load"] = load[None]
    h0["lateral_force"] = (normal + hold[:, None] * share)[None]
    h0["sum_y"] = state["lateral_sum"][None]
    # the same output grid as a moving case, so that the criteria process it the same way
    n_out = int(round(t_end / case.solver.output_step)) + 1
    t = np.linspace(0.0, (n_out - 1) * case.solver.output_step, n_out)
    hist = {k: np.repeat(np.asarray(a)[:1], t.size, axis=0) for k, a in h0.items()}
    solver = {"method": "static", "note": "speed 0: static equilibrium, no integration",
              "steps": 0, "rejected_steps": 0, "rhs_evaluations": 1, "batch_size": 1,
              "wall_time_s": 0.0, "output_step_s": case.solver.output_step}
    X = np.repeat(X0, t.size, axis=0)
    return Result.from_histories(case, vehicle, t, X, hist,
                                 solver, 0.0)


__all__ = ["build_model", "evaluation_start", "simulate", "simulate_batch", "static_state"]
