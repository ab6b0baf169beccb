"""The fixed point of the wheel loads by Newton's method (docs/performance.md, section 5.2).

The wheel loads carry the roll moment of the lateral forces, which depend on the loads (the
normal components -Q tan(delta), K ~ Q^p, the saturation at mu Q): railforce solves
sum(Y) = G(sum(Y)) per wheelset by Newton's method with the exact slope of G, from the creep
forces' derivative in the tread load (:func:`railforce.contact.wheel.creep_forces_slope`).
These tests check that derivative against finite differences, and that the iteration converges
to its tolerance in three evaluations of the forces for most wheelsets, and in five for all,
on the benchmark's case in and out of flange contact (the secant method it replaced needed
four or five).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from railforce.case import load_vehicle
from railforce.contact.creep import (
    SAT_NONE,
    SAT_POLACH,
    SAT_SHEN_HEDRICK_ELKINS,
    CreepParameters,
)
from railforce.contact.wheel import (
    creep_forces,
    creep_forces_slope,
    creep_forces_unit,
    creep_unit,
    third_derivative_bound,
)
from railforce.solver import BatchedModel, BatchParameters
from railforce.solver.kernel import FastBatchedModel, subset_parameters
from railforce.solver.model import LOAD_TOLERANCE
from railforce.solver.rhs import _SUMY, case_eval, pack, scratch, scratch_parts
from railforce.track import SinusoidSet
from railforce.vehicle import assemble

CLEARANCE = 7e-3  # [m], the DPKr-2 cases' nominal flange clearance


@pytest.mark.parametrize("sat", [SAT_NONE, SAT_SHEN_HEDRICK_ELKINS, SAT_POLACH])
@pytest.mark.parametrize("exponent", [0.5, 2.0 / 3.0])
@pytest.mark.parametrize("creepage", [1e-7, 2e-4, 3e-3, 2e-2])
def test_load_derivative_of_the_creep_forces(sat, exponent, creepage):
    """dF/dQ of creep_forces_slope against a central difference of creep_forces, from nearly
    linear creep (Polach's small-eps branch) through the saturation (u < 3 and u > 3 for
    Shen-Hedrick-Elkins); its forces are creep_forces' own, bit for bit."""
    c_x, c_y, mu = 9.0e4, 8.0e4, 0.25  # c Q^p of the order of the paper's K at Q = 70 kN
    for q in (2e4, 7e4):
        args = (creepage, -0.7 * creepage, c_x, c_y, exponent, sat, mu)
        fy, fx, k, dfy, dfx = creep_forces_slope(q, *args)
        assert (fy, fx, k) == creep_forces(q, *args)
        h = 1e-3 * q
        fy_p, fx_p, _ = creep_forces(q + h, *args)
        fy_m, fx_m, _ = creep_forces(q - h, *args)
        scale = abs(fy) + abs(fx)
        assert dfy == pytest.approx((fy_p - fy_m) / (2 * h), rel=1e-5, abs=1e-9 * scale / q)
        assert dfx == pytest.approx((fx_p - fx_m) / (2 * h), rel=1e-5, abs=1e-9 * scale / q)
    # a wheel without load has no creep force and no slope
    assert creep_forces_slope(-10.0, *args)[3:] == (0.0, 0.0)


def _model(law, saturation):
    """The DPKr-2 at 10-50 m/s on a 6 mm lateral sinusoid, the given law, friction 0.15 (the
    saturation matters at the creepages of flange contact)."""
    veh = assemble(load_vehicle("dpkr2", None))
    speed = np.array([10.0, 30.0, 50.0])
    n = speed.size
    ex = SinusoidSet(case=np.repeat(np.arange(n), 2), channel=np.tile([0, 1], n),
                     amplitude=np.full(2 * n, 6e-3), wavelength=np.full(2 * n, 15.0),
                     phase=np.zeros(2 * n), start=np.zeros(2 * n), fade_in=np.full(2 * n, 15.0),
                     end=np.full(2 * n, np.inf), n_cases=n)
    creep = CreepParameters.paper(np.full(n, 1000.0), friction=0.15)
    creep = dataclasses.replace(creep, law=np.full(n, law), saturation=np.full(n, saturation))
    return BatchedModel(veh, BatchParameters(
        speed=speed, creep=creep, clearance=np.full((n, 2), CLEARANCE),
        rail_stiffness=np.full(n, 30e6), rail_damping=np.full(n, 30e3), excitation=ex))


def _residuals(law, saturation, passes):
    """|G(S) - S| / (LOAD_TOLERANCE x static axle load) of every wheelset at every output of
    3 s of the benchmark's case (the 6 mm sinusoid at 10, 30 and 50 m/s, in and out of flange
    contact), its forces evaluated with at most ``passes`` evaluations per wheelset.

    The residual is read from the outputs: the tread loads the forces were computed from and
    the wheel loads in equilibrium with the forces returned differ by r0 / (2 l0) times the
    residual (docs/model.md, "Wheel loads"; the rails are not shifted against each other here,
    so the loads' lever arm is l0)."""
    model = _model(law, saturation)
    t = np.linspace(0.0, 3.0, 601)
    X = FastBatchedModel(model.vehicle, model.params).integrate(
        np.zeros((model.n, 2 * model.nf)), t, rtol=1e-6, atol=1e-9, max_step=1e-3).X
    model._packed = pack(model, LOAD_TOLERANCE, passes)
    out = model.evaluate_many(t, X)
    assert out["flange_contact"].any()
    tan_g1 = float(np.atleast_1d(model.tan_g1).ravel()[0])
    axle = model.q0.sum(axis=-1)  # (n, nws)
    ratio = np.broadcast_to(np.asarray(model.r0 / (2.0 * model.l0)), axle.shape)
    used = out["tread_load"] + out["flange_horizontal"] / tan_g1
    residual = np.abs(used - out["wheel_load"]).max(axis=-1) / ratio  # (T, n, nws) [N]
    return residual / (LOAD_TOLERANCE * axle)


LAWS = [(0, SAT_NONE), (0, SAT_POLACH), (1, SAT_SHEN_HEDRICK_ELKINS), (1, SAT_POLACH)]


@pytest.mark.parametrize("law,saturation", LAWS)
def test_five_evaluations_converge_the_loads(law, saturation):
    """At most five evaluations of the forces per wheelset bring every residual within the
    tolerance (the secant method left one 100 times above it under the paper's law)."""
    worst = float(_residuals(law, saturation, 5).max())
    assert worst <= 1.0 + 1e-3, f"residual {worst:.3g} times the tolerance after five passes"


@pytest.mark.parametrize("law,saturation", LAWS)
def test_three_evaluations_converge_most_wheelsets(law, saturation):
    """Three evaluations (at S = 0, after one Newton step, after the second) converge at least
    70 % of the wheelset states: this is what the benchmark's time depends on. Newton's
    quadratic convergence takes the residual from about 1e-2 of the axle load to 1e-6 and
    then below 1e-12 (77-87 % of the states here); the secant method, of order 1.6, converged
    45-55 % in three and needed a fourth or fifth evaluation for the rest."""
    converged = float((_residuals(law, saturation, 3) <= 1.0 + 1e-3).mean())
    assert converged >= 0.7, f"{converged:.0%} of the wheelsets converged in three passes"


@pytest.mark.parametrize("sat", [SAT_NONE, SAT_SHEN_HEDRICK_ELKINS, SAT_POLACH])
@pytest.mark.parametrize("exponent", [0.5, 2.0 / 3.0])
@pytest.mark.parametrize("creepage", [1e-7, 2e-4, 3e-3, 2e-2])
def test_second_load_derivative_of_the_creep_forces(sat, exponent, creepage):
    """d2F/dQ2 of creep_forces_unit (the curvature of the second-order step) against a
    fourth-order central second difference of creep_forces, from nearly linear creep
    through the saturation (u < 3 and u > 3 for Shen-Hedrick-Elkins); its forces and first
    derivatives are creep_forces_slope's, bit for bit."""
    c_x, c_y, mu = 9.0e4, 8.0e4, 0.25
    for q in (2e4, 7e4):
        args = (creepage, -0.7 * creepage, c_x, c_y, exponent, sat, mu)
        unit = creep_unit(creepage, -0.7 * creepage, c_x, c_y)
        fy, fx, k, dfy, dfx, lin, d2fy, d2fx = creep_forces_unit(
            q, creepage, -0.7 * creepage, c_x, c_y, unit, exponent, sat, mu)
        assert (fy, fx, k, dfy, dfx) == creep_forces_slope(q, *args)
        assert lin == pytest.approx(q**exponent * unit, rel=1e-14)
        h = 2e-3 * q
        f = [np.array(creep_forces(q + j * h, *args)[:2]) for j in (-2, -1, 0, 1, 2)]
        d2 = (-f[0] + 16 * f[1] - 30 * f[2] + 16 * f[3] - f[4]) / (12 * h * h)
        # (abs: the size of F/Q^2 times 1e-4, the difference's own error where its stencil
        # straddles the Shen-Hedrick-Elkins joint at u = 3, at which the third derivative
        # jumps; there, fully saturated, F = mu Q and d2F/dQ2 is 0)
        scale = (abs(fy) + abs(fx)) / q**2
        assert d2fy == pytest.approx(d2[0], rel=1e-4, abs=1e-4 * scale)
        assert d2fx == pytest.approx(d2[1], rel=1e-4, abs=1e-4 * scale)


@pytest.mark.parametrize("sat", [SAT_NONE, SAT_SHEN_HEDRICK_ELKINS, SAT_POLACH])
@pytest.mark.parametrize("exponent", [0.5, 2.0 / 3.0])
def test_third_derivative_bound_of_the_creep_forces(sat, exponent):
    """|d3F/dQ3| <= K3 |F_lin| / Q^3 (third_derivative_bound) against fourth-order central
    third differences of creep_forces, from linear creep through the saturation (u from 1e-4
    to about 40); and K3 is not loose by more than 4x (it adds the sups of four terms, which
    no single u reaches: 0.375 against 1.27 under Shen-Hedrick-Elkins at p = 1/2, where the
    fully saturated force mu Q has no third derivative at all)."""
    c_x, c_y, mu = 9.0e4, 8.0e4, 0.25
    k3 = third_derivative_bound(exponent, sat)
    worst = 0.0
    for creepage in np.geomspace(1e-7, 5e-2, 60):
        for q in (2e4, 7e4):
            args = (creepage, -0.7 * creepage, c_x, c_y, exponent, sat, mu)
            # each component's own linear force (F = c xi f(Q): the bound holds for each,
            # and wheelset_contact uses the larger |F_lin| of both)
            lin = q**exponent * np.array([c_y * creepage, c_x * 0.7 * creepage])
            h = 4e-3 * q
            f = [np.array(creep_forces(q + j * h, *args)[:2]) for j in (-3, -2, -1, 1, 2, 3)]
            # (-f(3h) + 8 f(2h) - 13 f(h) + 13 f(-h) - 8 f(-2h) + f(-3h)) / (8 h^3)
            d3 = (-f[5] + 8 * f[4] - 13 * f[3] + 13 * f[2] - 8 * f[1] + f[0]) / (8 * h**3)
            ratio = (np.abs(d3) / (lin / q**3)).max()
            assert ratio <= k3 * (1 + 1e-3) + 1e-9, (creepage, q, ratio, k3)
            worst = max(worst, ratio)
    assert worst >= 0.25 * k3


def _sum_y_after_one_evaluation(model, t, x, guess):
    """case_eval of case 0 at (t, x) without its outputs, one evaluation of the creep forces
    per wheelset at most, each wheelset's first guess ``guess`` (nws,): the sum(Y) returned."""
    P = pack(model, LOAD_TOLERANCE, 1)
    sc = scratch(P)
    for i, g in enumerate(guess):
        scratch_parts(P, sc).warm[0, i] = [t - 1e-3, g, t - 5e-4, g]
    case_eval(0, t, x, P, sc, False)
    # (rhs._remember keeps what wheelset_contact returned)
    return scratch_parts(P, sc).warm[0, :, 3].copy()


@pytest.mark.parametrize("law,saturation", [(0, SAT_NONE), (1, SAT_POLACH)])
def test_an_unevaluated_newton_step_is_accepted_only_within_the_tolerance(law, saturation):
    """From a guess 0.05 N or 5 N off the root, one evaluation and the second-order step
    accepted on its bound give sum(Y) within the tolerance (a single evaluation alone is off
    by about the guess's error; the first-order step with a bound of the curvature, before
    0.10, refused the 5 N guess); from a guess 1 kN off the bound refuses the step, and the
    one evaluation is what comes back (off by far more than the tolerance) wherever the
    creep forces are not nearly linear in the loads."""
    model = _model(law, saturation)
    t_out = np.linspace(0.0, 1.0, 201)
    X = FastBatchedModel(model.vehicle, model.params).integrate(
        np.zeros((model.n, 2 * model.nf)), t_out, rtol=1e-6, atol=1e-9, max_step=1e-3).X
    one = BatchedModel(model.vehicle, subset_parameters(model.params, [0]))
    full = pack(one, LOAD_TOLERANCE, 40)
    tol = LOAD_TOLERANCE * one.q0.sum(axis=-1).ravel()
    refused = 0
    for k in (60, 120, 200):  # after the run-in, in and out of flange contact
        t, x = t_out[k], X[k, 0]
        sc = scratch(full)
        case_eval(0, t, x, full, sc, True)  # the converged answer (outputs: no shortcut)
        root = scratch_parts(full, sc).wheelset[:, _SUMY].copy()
        for off in (0.05, 5.0):
            near = _sum_y_after_one_evaluation(one, t, x, root + off)
            assert np.all(np.abs(near - root) <= 2 * tol), (off, t, (near - root) / tol)
        # 1 kN off: refused (the one evaluation comes back, far off) where the creep forces
        # are large, accepted within the tolerance only where they are so small that even
        # this step's third-order remainder is (the rear wheelsets at rest); never between
        far = np.abs(_sum_y_after_one_evaluation(one, t, x, root + 1e3) - root)
        assert np.all((far <= 2 * tol) | (far > 1e3 * tol)), (t, far / tol)
        refused += int(np.sum(far > 1e3 * tol))
    assert refused >= 3

