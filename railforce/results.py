"""Result objects of a simulation: histories as arrays, the summary as a dict, files on disk.

Every quantity is stored in SI units (N, m, s, rad); the summary gives forces in kN, as
engineers read them. Field-by-field documentation: ``docs/outputs.md``.
"""

from __future__ import annotations

import copy
import csv
import dataclasses
import json
from dataclasses import dataclass, field, fields
from functools import cached_property
from pathlib import Path

import numpy as np

from railforce import __version__, outputs
from railforce.contact.tables import contact_model
from railforce.evaluation import CREEP_FRICTION_TOLERANCE  # noqa: F401 (re-exported)

WHEELS = ("L", "R")


def _pid_alive(pid: int) -> bool:
    """Whether process ``pid`` runs (:func:`railforce.outputs.pid_alive`)."""
    return outputs.pid_alive(pid)


def _remove_abandoned(out_dir: Path) -> None:
    """Remove what killed writers of ``out_dir`` left beside it: temporary siblings
    ``.NAME.<pid>.*`` of pids that no longer run, and a folder whose replacement was interrupted
    (:func:`railforce.outputs.remove_abandoned`). A live writer's work is never removed."""
    outputs.remove_abandoned(out_dir)

# history name -> (array key in the model output, unit, description); per wheel when the
# array has a last axis of 2
HISTORY_FIELDS = {
    "frame_force": ("frame_force", "N",
                    "frame force Eq. (3): primary lateral spring force on the wheelset, +y"),
    "frame_force_total": ("frame_force_total", "N",
                          "frame force including the primary lateral dampers"),
    "creep_lateral": ("creep_lateral", "N",
                      "lateral creep force of the rail on the wheel, Eq. (7), +y"),
    "creep_longitudinal": ("creep_longitudinal", "N",
                           "longitudinal creep force of the rail on the wheel, Eq. (6), +x"),
    "directing_force": ("directing_force", "N",
                        "simulated directing force: flange normal force H / sin(gamma_1)"),
    "flange_contact": ("flange_contact", "-", "1 while the flange gap of that wheel is closed"),
    "wheel_load": ("wheel_load", "N", "Q: vertical force of the rail on the wheel"),
    "lateral_force": ("lateral_force", "N",
                      "Y: lateral force of the rail on the wheel (creep + normal + flange), +y"),
    "y_q": ("y_q", "-", "Y/Q, positive when the rail pushes the wheel towards the track "
            "centre (the flange-climbing sense)"),
    "outward": ("outward", "m",
                "outward displacement of the wheel relative to its rail (contact at the gap)"),
}


#: histories of a case on curved track (track.alignment), per wheelset: name -> (unit,
#: description); the design geometry under the wheelset (docs/track.md, "Curves")
CURVE_FIELDS = {
    "curvature": ("1/m", "curvature of the track, + for a curve to the left"),
    "cant_angle": ("rad", "roll of the track plane by the cant, + left rail up"),
    "unbalanced_acceleration": ("m/s2", "v^2 / R - g cant / base in the track plane, + toward "
                                "the outside of the curve (cant deficiency), - cant excess"),
}


#: histories of a case on the climb contact (contact.model: climb, docs/climb.md), per wheel:
#: name -> (unit, description)
CLIMB_FIELDS = {
    "lift": ("m", "rise of the wheel's tread-datum point above its rail since the static "
             "state"),
    "contact_angle": ("rad", "the wheel's largest contact angle among its loaded contact "
                      "points (track plane, roll included)"),
    "rail_shift": ("m", "lateral displacement of the rail head under the wheel toward its "
                   "field side, from its static place (the rail head's mass on the track's "
                   "rail_lateral_stiffness and damping)"),
}


@dataclass(frozen=True, eq=False)
class Histories:
    """The histories of one simulated case, in SI units (N, m, s, rad): what the integration
    produced, before anything is evaluated (:func:`railforce.evaluation.evaluate`).

    Attributes
    ----------
    case : the resolved case that produced it
    t : (n_out,) output times [s]
    x : (n_out,) track position of the leading wheelset [m]
    coordinates : (n_out, nf) the free coordinates [m, rad]
    coordinate_names : labels "body.coord" of ``coordinates``
    velocities : (n_out, nf) their rates [m/s, rad/s]
    histories : name -> array (n_out, nws) or (n_out, nws, 2) for the two wheels, SI units
    wheelsets : wheelset names in running order
    solver : method, tolerances or step, steps taken, wall time
    evaluation_start_x : results count from this leading-wheelset position [m]
    wheelset_lag : (nws,) distance of each wheelset behind the leading one [m]
    """

    case: object
    t: np.ndarray
    x: np.ndarray
    coordinates: np.ndarray
    coordinate_names: list[str]
    velocities: np.ndarray
    histories: dict[str, np.ndarray]
    wheelsets: list[str]
    solver: dict
    evaluation_start_x: float
    wheelset_lag: np.ndarray = field(default_factory=lambda: np.zeros(0))

    @classmethod
    def from_model(cls, case, vehicle, t, X, hist, solver, eval_start_x) -> Histories:
        """The histories of the model output ``hist`` (:meth:`BatchedModel.evaluate_many`)
        at the times ``t`` of the states ``X``; Y/Q in the flange-climbing sense."""
        nf = vehicle.n_free
        q_l = hist["wheel_load"]
        y = hist["lateral_force"]
        sign = np.array([-1.0, 1.0])  # left wheel: -Y pushes it inward; right: +Y
        with np.errstate(divide="ignore", invalid="ignore"):
            y_q = np.where(q_l > 0, sign * y / q_l, np.inf)
        histories = {name: np.asarray(hist[key] if key != "y_q" else y_q, float)
                     for name, (key, _, _) in HISTORY_FIELDS.items()}
        histories["tread_load"] = np.asarray(hist["tread_load"], float)
        histories["rail_lateral"] = np.asarray(hist["eta"][..., 0:2], float)
        histories["rail_vertical"] = np.asarray(hist["eta"][..., 2:4], float)
        # (n_out, nws) each wheelset's yaw relative to the track [rad]: the angle of attack
        # the flange-climb distance criterion reads (railforce.criteria.climb_distance)
        histories["yaw"] = np.asarray(X[:, [vehicle.free_labels.index(f"{w}.psi")
                                            for w in vehicle.wheelsets]], float)
        if case.track.alignment is not None:  # the design geometry under each wheelset
            for name in CURVE_FIELDS:
                histories[name] = np.asarray(hist[name], float)
        if contact_model(case) == "climb":
            for name in CLIMB_FIELDS:
                histories[name] = np.asarray(hist[name], float)
        x = np.asarray(hist["s"][:, 0], float)
        return cls(case=case, t=np.asarray(t, float), x=x, coordinates=X[:, :nf],
                   coordinate_names=list(vehicle.free_labels), velocities=X[:, nf:],
                   histories=histories, wheelsets=list(vehicle.wheelsets), solver=dict(solver),
                   evaluation_start_x=float(eval_start_x),
                   wheelset_lag=np.asarray(vehicle.ws_lag, float))

    @property
    def window(self) -> np.ndarray:
        """Boolean mask of the output samples that count (after the run-in)."""
        return self.x >= self.evaluation_start_x - 1e-9

    # ------------------------------------------------------------------ tables
    def history_columns(self) -> dict[str, np.ndarray]:
        """Flat columns ``name -> 1-D array`` for the CSV, names with their SI unit."""
        cols = {"t_s": self.t, "x_m": self.x}
        for k, name in enumerate(self.coordinate_names):
            unit = "rad" if name.split(".")[-1] in ("phi", "theta", "psi") else "m"
            cols[f"{name}_{unit}"] = self.coordinates[:, k]
        for hname, (_, unit, _) in HISTORY_FIELDS.items():
            a = self.histories[hname]
            for i, ws in enumerate(self.wheelsets):
                if a.ndim == 2:
                    cols[f"{ws}.{hname}_{unit}"] = a[:, i]
                else:
                    for j, side in enumerate(WHEELS):
                        cols[f"{ws}.{side}.{hname}_{unit}"] = a[:, i, j]
        for hname, (unit, _) in CURVE_FIELDS.items():  # curved track only
            if hname in self.histories:
                for i, ws in enumerate(self.wheelsets):
                    cols[f"{ws}.{hname}_{unit}"] = self.histories[hname][:, i]
        for hname, (unit, _) in CLIMB_FIELDS.items():  # contact.model: climb only
            if hname in self.histories:
                for i, ws in enumerate(self.wheelsets):
                    for j, side in enumerate(WHEELS):
                        cols[f"{ws}.{side}.{hname}_{unit}"] = self.histories[hname][:, i, j]
        for j, side in enumerate(WHEELS):
            cols[f"rail_{side}.lateral_at_leading_m"] = self.histories["rail_lateral"][:, 0, j]
            cols[f"rail_{side}.vertical_at_leading_m"] = self.histories["rail_vertical"][:, 0, j]
        # the track actually applied at each wheel: rail positions at every wheelset
        for i, ws in enumerate(self.wheelsets):
            for j, side in enumerate(WHEELS):
                cols[f"{ws}.rail_{side}.lateral_m"] = self.histories["rail_lateral"][:, i, j]
                cols[f"{ws}.rail_{side}.vertical_m"] = self.histories["rail_vertical"][:, i, j]
        return cols

    def to_dataframe(self):
        """The histories as a pandas DataFrame (needs ``pip install railforce[pandas]``)."""
        import pandas as pd

        return pd.DataFrame(self.history_columns())


#: the formula histories of (19)-(22) written to histories.csv per wheelset (docs/outputs.md)
FORMULA_COLUMNS = {"eq19": "directing_force_eq19_N", "eq20": "directing_force_eq20_N",
                   "eq21": "directing_force_eq21_N", "eq22": "directing_force_eq22_N"}
#: histories.csv column: 1 on the samples the criteria were evaluated on, else 0
CRITERIA_STRETCH_COLUMN = "criteria_stretch_-"


@dataclass(frozen=True, eq=False)
class Result(Histories):
    """The outcome of one simulated case: its :class:`Histories` and their
    :class:`~railforce.evaluation.Evaluation` (maxima, events, criteria, verdict, formulas
    (19)-(22), creep summary; SI units), computed once by
    :func:`railforce.evaluation.evaluate`. Nothing is computed here.

    ``summary`` is the dict written to ``summary.json``, made from the evaluation in
    engineering units (kN) when first asked for (:func:`to_summary`).
    """

    evaluation: object = None

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_histories(cls, case, vehicle, t, X, hist, solver, eval_start_x) -> Result:
        """Histories from the model output, evaluated (:func:`railforce.evaluation.evaluate`)."""
        from railforce.evaluation import evaluate

        run = Histories.from_model(case, vehicle, t, X, hist, solver, eval_start_x)
        return cls(**{f.name: getattr(run, f.name) for f in fields(Histories)},
                   evaluation=evaluate(run, vehicle))

    # ------------------------------------------------------------------ views
    @property
    def verdict(self):
        """The :class:`railforce.verdict.Verdict` (None at zero speed)."""
        return self.evaluation.verdict

    @property
    def events(self) -> list[dict]:
        """The validity events (:func:`railforce.events.detect_events`), in time order."""
        return [dict(e) for e in self.evaluation.events]

    @property
    def static_wheel_load(self) -> np.ndarray:
        """(nws, 2) static wheel loads [N]."""
        return self.evaluation.static_wheel_load

    @cached_property
    def summary(self) -> dict:
        """The dict written to ``summary.json`` (:func:`to_summary`), made once."""
        return to_summary(self)

    def slim(self, *, histories: bool = True) -> Result:
        """This result without what a batch does not write (the verdict objects; the arrays
        unless ``histories``), so that it travels cheaply between processes. Its summary is
        made first and kept as it is."""
        summary = self.summary
        ev = dataclasses.replace(self.evaluation, verdict=None)
        if histories:
            out = dataclasses.replace(self, evaluation=ev)
        else:
            empty = np.zeros((0,))
            ev = dataclasses.replace(ev, formula_histories=(), criteria_mask=np.zeros(0, bool))
            out = dataclasses.replace(self, evaluation=ev, histories={}, coordinates=empty,
                                      velocities=empty, t=empty, x=empty)
        out.__dict__["summary"] = summary  # the cached_property's slot: the same summary
        return out

    # ------------------------------------------------------------------ tables
    def history_columns(self) -> dict[str, np.ndarray]:
        """The columns of :meth:`Histories.history_columns`, then what the evaluation adds per
        wheelset (its track position, the flanging wheel, the formulas (19)-(22)) and the
        samples the criteria saw: what the report draws without recomputing anything."""
        cols = super().history_columns()
        ev = self.evaluation
        for i, (ws, f) in enumerate(zip(self.wheelsets, ev.formula_histories, strict=True)):
            cols[f"{ws}.position_m"] = self.x - self.wheelset_lag[i]
            cols[f"{ws}.flanging_side_-"] = np.asarray(f.side, float)
            cols[f"{ws}.directing_force_flanging_N"] = f.simulated
            cols[f"{ws}.wheel_load_flanging_N"] = f.flanging_load
            for key, name in FORMULA_COLUMNS.items():
                cols[f"{ws}.{name}"] = f.formulas[key]
        cols[CRITERIA_STRETCH_COLUMN] = ev.criteria_mask.astype(float)
        return cols

    # ------------------------------------------------------------------ files
    def write(self, out_dir, *, force: bool = False, histories: bool = True,
              animation: bool = True) -> Path:
        """Write ``summary.json``, ``histories.csv``, ``case.resolved.json`` and
        ``manifest.json`` (sha256 and size of each) into ``out_dir``; on ``contact.model:
        climb`` with ``animation`` also ``climb-{wheelset}-{side}.gif``, the wheel that climbed
        highest on its rail (:func:`railforce.climb.section.write_result_animation`).

        The folder is written completely in a temporary sibling and then renamed into place, so
        that a kill leaves either no output folder or a complete one
        (:func:`railforce.outputs.write_folder_atomic`). An existing folder is replaced only
        with ``force``, and only if it is a result folder railforce wrote (its manifest lists
        every file in it); otherwise :class:`railforce.outputs.OutputError`, as for a folder
        another railforce process is writing. A failure while writing (a full disk) raises
        and leaves no folder: the caller still holds the result.
        """
        summary_text = json.dumps(self.summary, indent=2) + "\n"
        case_text = json.dumps(self.case.model_dump(mode="json"), indent=2, sort_keys=True) + "\n"

        def fill(tmp: Path) -> None:
            (tmp / "summary.json").write_text(summary_text)
            (tmp / "case.resolved.json").write_text(case_text)
            if histories:
                cols = self.history_columns()
                with open(tmp / "histories.csv", "w", newline="") as fh:
                    w = csv.writer(fh)
                    w.writerow(cols)
                    data = np.column_stack(list(cols.values()))
                    w.writerows(np.char.mod("%.9g", data).tolist())
            if animation and contact_model(self.case) == "climb":
                from railforce.climb.section import write_result_animation

                write_result_animation(self, tmp)

        return outputs.write_folder_atomic(Path(out_dir), fill, force=force, kind="simulate")


def to_summary(result: Result) -> dict:
    """The ``summary.json`` dict of a result: its evaluation in engineering units (forces in
    kN), with the case, solver and environment it came from (docs/outputs.md). Converts and
    arranges; computes nothing."""
    from railforce.case import case_sha256

    case, ev = result.case, result.evaluation
    kn = 1e-3

    def wheel(w) -> dict:
        return {
            "creep_force_lateral_max_kN": w.creep_lateral_max * kn,
            "creep_force_longitudinal_max_kN": w.creep_longitudinal_max * kn,
            "directing_force_max_kN": w.directing_force_max * kn,
            "wheel_load_min_kN": None if w.wheel_load_min is None else w.wheel_load_min * kn,
            "wheel_load_max_kN": None if w.wheel_load_max is None else w.wheel_load_max * kn,
            "y_q_max": w.y_q_max, "y_q_flange_max": w.y_q_flange_max,
            "flange_contact_fraction": w.flange_contact_fraction,
            "creep_to_friction_max": w.creep_to_friction_max,
        }

    wheelsets = []
    for ws in ev.maxima:
        wheels = {side: wheel(w) for side, w in ws.wheels.items()}
        wheelsets.append({
            "name": ws.name, "bogie_frame": ws.bogie_frame,
            "position_in_bogie": ws.position_in_bogie,
            "frame_force_max_kN": ws.frame_force_max * kn,
            "frame_force_total_max_kN": ws.frame_force_total_max * kn,
            **{k: max(w[k] for w in wheels.values())
               for k in ("creep_force_lateral_max_kN", "creep_force_longitudinal_max_kN",
                         "directing_force_max_kN", "y_q_max")},
            "static_wheel_load_kN": [v * kn for v in ws.static_wheel_load],
            "wheels": wheels,
        })
    win = ev.window
    events = [dict(e) for e in ev.events]
    summary = {
        "railforce_version": __version__,
        "environment": _environment(),
        "case": {
            "name": case.title,
            "sha256": case_sha256(case),
            "investigator": case.investigator,
            "vehicle_preset": getattr(case, "vehicle_preset", None),
            "vehicle": case.vehicle.name,
            "speed_m_s": float(case.speed),
        },
        "solver": result.solver,
        "contact": dict(ev.contact),
        "evaluation": {
            "from_x_m": win.from_x, "from_t_s": win.from_t, "to_t_s": win.to_t,
            "samples": win.samples,
            "note": "maxima are of absolute values over these samples, after the run-in",
        },
        "wheelsets": wheelsets,
        "warnings": list(ev.warnings),
        "events": events,
        "model_valid": ev.model_valid,
        "model_valid_until_x_m": ev.model_valid_until_x,
    }
    if ev.curves is not None:  # curved track only (docs/outputs.md, "curves")
        summary["curves"] = copy.deepcopy([dict(c) for c in ev.curves])
    if contact_model(case) == "climb":  # docs/outputs.md, "climb"
        from railforce.climb.vehicle import climb_summary

        summary["climb"] = climb_summary(result)
    if ev.verdict is not None:
        summary.update(ev.verdict.to_dict())
        # the flange-climb criteria side by side (docs/outputs.md, "criteria_comparison")
        from railforce.criteria.comparison import comparison_block

        summary["criteria_comparison"] = comparison_block(summary, case)
    else:
        summary.update(criteria=[], directing_force=[], criteria_note=(
            "criteria not evaluated at zero speed: their EN 14363 processing runs over "
            "track distance; at rest the forces are the static ones shown above"))
    summary["verdict_creep_check"] = [
        {"criterion": c.criterion, "creep_to_friction_max": c.creep_to_friction_max}
        for c in ev.creep_check]
    summary["verdict"] = _verdict_block(summary, case,
                                        copy.deepcopy(dict(ev.verdict_block)))
    if ev.accuracy_check is not None:
        summary["accuracy_check"] = copy.deepcopy(dict(ev.accuracy_check))
    if getattr(ev, "article_mode", None) is not None:  # model: article (railforce.article)
        summary["article_mode"] = copy.deepcopy(dict(ev.article_mode))
    return summary


def _environment() -> dict:
    """The versions that produced a result: Python and the numerical libraries (numba: None
    where the numpy fallback ran)."""
    import platform

    import scipy

    try:
        import numba
        numba_version = numba.__version__
    except ImportError:  # the numpy reference path
        numba_version = None
    return {"python": platform.python_version(), "numpy": np.__version__,
            "scipy": scipy.__version__, "numba": numba_version,
            "platform": platform.platform(terse=True)}


def _verdict_block(summary: dict, case, block: dict) -> dict:
    """``summary["verdict"]``: the run's verdict with what it rests on (docs/outputs.md).

    Adds to the verdict's own block the validity (``model_valid``), whether a verdict rests
    on creep forces above mu Q, and the assumptions that decide the answer: the creep law,
    its saturation, and how many of the vehicle's values are assumed."""
    from railforce.case.provenance import status_counts
    from railforce.contact.profiles import chosen_profiles
    from railforce.verdict import eq20_inputs

    counts = status_counts(case.vehicle.model_dump(mode="json"))
    creep = summary.get("verdict_creep_check") or []
    reasons = list(block["reasons"])
    if creep:
        reasons.append("the verdicts of " + ", ".join(c["criterion"] for c in creep)
                       + " rest on creep forces above mu Q (a linear creep law without "
                       "saturation)")
    return {**block, "reasons": reasons,
            "model_valid": bool(summary.get("model_valid", True)),
            "creep_above_friction": bool(creep),
            "assumptions": {"creep_law": case.contact.creep_law,
                            "saturation": case.contact.saturation,
                            "contact_model": contact_model(case),
                            "profiles": chosen_profiles(case.contact),
                            "friction_tread": float(case.contact.friction_tread),
                            "friction_flange": float(case.contact.friction_flange),
                            "eq20": eq20_inputs(case),
                            "parameters_assumed": int(counts.get("assumed", 0)),
                            "parameters_total": int(sum(counts.values())),
                            "parameters_by_status": counts}}
