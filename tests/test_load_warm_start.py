"""The first guess of the wheel loads' fixed point (docs/performance.md, section 5.3).

``railforce.solver.rhs.case_eval`` starts each wheelset's Newton iteration of
``sum(Y) = G(sum(Y))`` (:func:`railforce.contact.wheel.wheelset_contact`) from the line through
that case's and wheelset's converged ``sum(Y)`` of its two previous evaluations, instead of
from 0. The iteration still stops only at its tolerance, so the answer may depend on that
history by at most the tolerance. These tests check both: a state evaluated again right after
itself (as the integrator's output does after the step's last stage) costs one evaluation of
the creep forces instead of three, and whatever the guess (none, a wild one, one not finite),
the forces agree within the tolerance.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from railforce.case import load_vehicle
from railforce.contact.creep import SAT_NONE, SAT_POLACH, CreepParameters
from railforce.contact.wheel import W_FLANGE_HORIZONTAL, W_TREAD_LOAD, W_WHEEL_LOAD
from railforce.solver import BatchedModel, BatchParameters
from railforce.solver.kernel import FastBatchedModel
from railforce.solver.model import LOAD_PASSES, LOAD_TOLERANCE
from railforce.solver.rhs import _SUMY, case_eval, pack, scratch, scratch_parts
from railforce.track import SinusoidSet
from railforce.vehicle import assemble


def _history(law, saturation):
    """The benchmark's case (DPKr-2, 30 m/s, 6 mm lateral sinusoid, clearance 7 mm) for 2 s,
    into flange contact: the model and every 20th of its states (output every 5 ms)."""
    veh = assemble(load_vehicle("dpkr2", None))
    ex = SinusoidSet(case=np.zeros(2, int), channel=np.array([0, 1]),
                     amplitude=np.full(2, 6e-3), wavelength=np.full(2, 15.0), phase=np.zeros(2),
                     start=np.zeros(2), fade_in=np.full(2, 15.0), end=np.full(2, np.inf),
                     n_cases=1)
    creep = dataclasses.replace(CreepParameters.paper(np.array([1000.0])), law=np.array([law]),
                                saturation=np.array([saturation]))
    model = BatchedModel(veh, BatchParameters(
        speed=np.array([30.0]), creep=creep, clearance=np.full((1, 2), 7e-3),
        rail_stiffness=np.array([30e6]), rail_damping=np.array([30e3]), excitation=ex))
    t = np.linspace(0.0, 2.0, 401)
    X = FastBatchedModel(model.vehicle, model.params).integrate(
        np.zeros((1, 2 * model.nf)), t, rtol=1e-6, atol=1e-9, max_step=1e-3).X
    return model, t[100::20], X[100::20, 0]


def _outputs(t, x, P, sc):
    """case_eval's full outputs of case 0: (wheel quantities (nws, fields, 2), sum(Y) (nws,))."""
    case_eval(0, t, x, P, sc, True)
    parts = scratch_parts(P, sc)
    return parts.wheel.copy(), parts.wheelset[:, _SUMY].copy()


def _residual(model, wheel):
    """|G(S) - S| of each wheelset [N] from the outputs: the tread loads the forces were
    computed from against the loads in equilibrium with the forces returned (as in
    tests/test_load_newton.py)."""
    tan_g1 = float(np.atleast_1d(model.tan_g1).ravel()[0])
    used = wheel[:, W_TREAD_LOAD] + wheel[:, W_FLANGE_HORIZONTAL] / tan_g1
    ratio = float(np.atleast_1d(model.r0).ravel()[0] / (2 * np.atleast_1d(model.l0).ravel()[0]))
    return np.abs(used - wheel[:, W_WHEEL_LOAD]).max(axis=-1) / ratio


LAWS = [(0, SAT_NONE), (1, SAT_POLACH)]


@pytest.mark.parametrize("law,saturation", LAWS)
def test_the_same_state_again_costs_one_evaluation(law, saturation):
    """After a state's converged evaluation, the same state again converges with a single
    evaluation of the creep forces (its guess is the converged sum(Y)); from 0 one evaluation
    leaves a residual of about 1e-2 of the axle load (docs/performance.md, section 5.2)."""
    model, times, states = _history(law, saturation)
    full = pack(model, LOAD_TOLERANCE, LOAD_PASSES)
    one = pack(model, LOAD_TOLERANCE, 1)  # at most one evaluation per wheelset
    tol = LOAD_TOLERANCE * model.q0.sum(axis=-1).ravel()  # (nws,) [N]
    for t, x in zip(times, states, strict=True):
        sc = scratch(full)
        converged, sum_y = _outputs(t, x, full, sc)
        again, sum_y_again = _outputs(t, x, one, sc)
        assert np.all(_residual(model, again) <= tol * (1 + 1e-9)), (
            f"t = {t:.3f} s: one evaluation left {_residual(model, again) / tol} x tolerance")
        assert np.all(np.abs(sum_y_again - sum_y) <= 2 * tol)


@pytest.mark.parametrize("law,saturation", LAWS)
def test_the_forces_do_not_depend_on_the_guess(law, saturation):
    """The same state evaluated without a history (a fresh scratch), after the history of the
    run, and after a wild guess (the line through +-500 kN, 1.5 MN off) or one that is not a
    number: the same forces within the tolerance of the fixed point (a converged sum(Y)
    within the tolerance of the exact one, for a slope of G below 1/2)."""
    model, times, states = _history(law, saturation)
    P = pack(model, LOAD_TOLERANCE, LOAD_PASSES)
    tol = LOAD_TOLERANCE * model.q0.sum(axis=-1).ravel()
    run = scratch(P)  # carries the history from one state to the next
    for t, x in zip(times, states, strict=True):
        wheel_ref, sum_ref = _outputs(t, x, P, scratch(P))
        guesses = {"history": run}
        for name, wm in (("wild", [t - 1e-3, -5e5, t - 5e-4, 5e5]),
                         ("nan", [np.nan] * 4), ("inf", [t - 1e-3, 0.0, t - 5e-4, np.inf])):
            sc = scratch(P)
            scratch_parts(P, sc).warm[0] = wm
            guesses[name] = sc
        for name, sc in guesses.items():
            wheel, sum_y = _outputs(t, x, P, sc)
            assert np.all(np.abs(sum_y - sum_ref) <= 2 * tol), (name, t, sum_y - sum_ref)
            loads = np.abs(wheel[:, W_WHEEL_LOAD] - wheel_ref[:, W_WHEEL_LOAD]).max(axis=-1)
            assert np.all(loads <= 2 * tol), (name, t, loads)
