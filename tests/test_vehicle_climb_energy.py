"""The vehicle on contact.model: climb in a free run: its mechanical energy (issue 15's
"energy or momentum checks of the large-motion contact: no spurious energy gain in a free
run"; docs/validation.md 1k, "The vehicle's energy in a free run").

The case is the paper's car on the climb contact (samples/dpkr2-profiles.yaml) on straight
ideal track, made conservative: no friction (no creep force at all), no Hunt-Crossley damping,
the suspension's dampers and the rail heads' damping 0; released from a perturbed state
(wheelsets shifted, lifted and rolled, the car body moving sideways). The energy is computed
here, independently of the right-hand side, from the states the integrator returns:

- kinetic: ``1/2 q'^T M q'`` with the assembled (diagonal) mass matrix, every free coordinate
  (the wheelsets' z and phi and the rail heads included; the spin is prescribed and constant);
- the suspension's and the rail heads' springs: ``1/2 q^T K_s q``, ``K_s`` the symmetric part
  of the assembled stiffness; the weight of the bodies on their springs is in it (the
  coordinates are counted from the static state, and the geometric stiffness of the preloads
  is the weight's second-order term);
- the static loads that the contact carries in the static state (railforce.climb.vehicle:
  they are taken off the contact forces): ``F_z0 z + M_x0 phi`` per wheelset and the rail
  heads' static lateral forces, the linear terms of the weight and the preloads;
- the contact's elastic energy, per wheel from :func:`railforce.climb.model.wheel_forces` (the
  function the right-hand side calls; its vertical force is checked against the
  simulation's ``wheel_load`` output, so that the wheel's place on its rail is the one the
  run used);
- minus the work of the antisymmetric part of the assembled stiffness, ``K_a = (K - K^T)/2``:
  the preload's moment at the midpoint of a laterally sheared element (docs/model.md,
  "Preloads", railforce.vehicle.assembly) is a circulatory force, not the gradient of a
  potential; its power ``-q'^T K_a q`` is integrated over the outputs (trapezoid).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import yaml

SAMPLES = Path(__file__).resolve().parents[1] / "samples"

#: the suspension's dampers of the DPKr-2 preset, set to 0 for the conservative case
DAMPERS = ("element_types.primary.damping.z", "element_types.secondary.damping.y",
           "element_types.secondary.damping.z")


def _case(*, damped: bool):
    from railforce.case import resolve_case

    raw = yaml.safe_load((SAMPLES / "dpkr2-profiles.yaml").read_text())
    raw["contact"]["model"] = "climb"
    raw["distance"] = "30 m"
    raw["track"]["irregularities"] = []
    if not damped:
        raw["track"]["rail_lateral_damping"] = "0 kN s/m"
        raw["vehicle"]["overrides"] = {k: "0 kN s/m" for k in DAMPERS}
    return resolve_case(raw, base_dir=SAMPLES)


def _model(*, damped: bool):
    """The batched model of the case: no friction (the case format's smallest friction is
    0.05, so the climb contact's setup is changed here), Hunt and Crossley's damping 0 unless
    ``damped`` (then the contact's default)."""
    import railforce.climb.vehicle as cv
    from railforce.simulation import build_model

    orig = cv._setup_of
    chi = orig(_case(damped=True)).damping if damped else 0.0

    def setup(case):
        return dataclasses.replace(orig(case), friction_tread=0.0, friction_flange=0.0,
                                   damping=chi)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(cv, "_setup_of", setup)
        return build_model([_case(damped=damped)])


def _start(model, moves: dict, rates: dict = None):
    """The state ``X0`` (1, 2 nf): the coordinates named in ``moves`` displaced and those in
    ``rates`` moving (``{"ws1.y": 0.002}``, SI units), the rest at the static state."""
    nf = model.nf
    labels = model.vehicle.free_labels
    X0 = np.zeros((1, 2 * nf))
    for key, value in moves.items():
        X0[0, labels.index(key)] = value
    for key, value in (rates or {}).items():
        X0[0, nf + labels.index(key)] = value
    return X0


def energy(model, t, X) -> dict:
    """The vehicle's mechanical energy at the states ``X`` (T, 2 nf) at times ``t`` (T,), in
    its parts (the module's docstring), each (T,) [J]; ``total`` is kinetic + springs + loads
    + contact - circulatory work. ``wheel_fz`` (T, nws, 2): each wheel's vertical contact force
    as recomputed here."""
    from railforce.climb import vehicle as cv
    from railforce.climb.model import MAX_POINTS, N_REC, wheel_forces

    veh = model.vehicle
    nf = model.nf
    q, qd = X[:, :nf], X[:, nf:]
    K = np.asarray(veh.K_ff, float)
    k_sym, k_anti = 0.5 * (K + K.T), 0.5 * (K - K.T)
    kinetic = 0.5 * np.sum(np.asarray(veh.M) * qd ** 2, axis=1)
    springs = 0.5 * np.einsum("ti,ij,tj->t", q, k_sym, q)
    power = -np.einsum("ti,ij,tj->t", qd, k_anti, q)
    circulatory = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1])
                                                   * np.diff(t))])
    arr = model.params.climb
    prm = arr.params[0]
    gbuf = np.empty(arr.rail.shape[-1])
    rec = np.zeros((MAX_POINTS, N_REC))
    loads = np.zeros(len(t))
    contact = np.zeros(len(t))
    wheel_fz = np.zeros((len(t), veh.n_wheelsets, 2))
    for a in range(veh.n_wheelsets):
        k = int(arr.pair[0, a])
        meta = arr.meta[k]
        iy, iz, iph, ipsi = veh.ws_y[a], veh.ws_z[a], veh.ws_phi[a], veh.ws_psi[a]
        rails = veh.ws_rail[a]
        loads += (arr.fz0[0, a] * q[:, iz] + arr.mx0[0, a] * q[:, iph]
                  - arr.fy0[0, a, 0] * q[:, rails[0]] + arr.fy0[0, a, 1] * q[:, rails[1]])
        spin = prm[3] / arr.r_static[0, a]
        for r in range(len(t)):
            for side in range(2):
                sgn = 1.0 if side == 0 else -1.0
                f = wheel_forces(
                    arr.wheel[k], meta[cv._M_W0], meta[cv._M_HW, 0], arr.sizes[k][0],
                    arr.rail[k], meta[cv._M_U0], meta[cv._M_HU, 0], arr.sizes[k][1],
                    meta[cv._M_DATUM], meta[cv._M_R], arr.hertz[k], prm, side,
                    q[r, ipsi], q[r, ipsi], q[r, iy] - sgn * q[r, rails[side]],
                    arr.z0[0, a] + q[r, iz], arr.phi0[0, a] + q[r, iph], spin,
                    qd[r, iy], qd[r, iz], qd[r, iph], qd[r, ipsi],
                    sgn * qd[r, rails[side]], 0.0, gbuf, rec)
                wheel_fz[r, a, side] = f[1]
                contact[r] += f[5]
    total = kinetic + springs + loads + contact - circulatory
    return dict(kinetic=kinetic, springs=springs, loads=loads, contact=contact,
                circulatory=circulatory, total=total, wheel_fz=wheel_fz)


def free_run(model, X0, t_end, *, output_step=5e-4, rtol=1e-6, atol=1e-9, max_step=2e-3):
    """Integrate ``model`` from ``X0`` with the simulation's integrator (dopri5, landing on
    the output times); returns ``t``, the states (T, 2 nf), the simulation's outputs at them
    (:meth:`BatchedModel.evaluate_many`) and the integrator's statistics."""
    from railforce.solver.kernel import FastBatchedModel

    fast = FastBatchedModel(model.vehicle, model.params)
    t = np.arange(0.0, t_end + 0.5 * output_step, output_step)
    res = fast.integrate(X0, t, method="dopri5", rtol=rtol, atol=atol, max_step=max_step)
    assert not res.derailed
    X = res.X[:, 0]
    outputs = model.evaluate_many(t, res.X)
    return t, X, {k: v[:, 0] for k, v in outputs.items()}, res.group_stats[0]


#: the start: ws1 shifted 2 mm toward the left rail, ws2 lifted 50 um (a third of its Hertz
#: approach), ws3 rolled 10 urad, ws1's left rail head pushed 0.1 mm toward its field side,
#: the car body moving sideways at 20 mm/s
MOVES = {"ws1.y": 0.002, "ws2.z": 5e-5, "ws3.phi": 1e-5, "ws1_rail_left.y": 1e-4}
RATES = {"body.y": 0.02}


def _perturbation(model, X0):
    """The energy the start adds to the static state [J] (the static state's own elastic
    energy of the contact is not exchanged)."""
    t = np.zeros(1)
    return float(energy(model, t, X0)["total"][0] - energy(model, t, 0.0 * X0)["total"][0])


@pytest.fixture(scope="module")
def conservative():
    return _model(damped=False)


def _check_outputs(e, out):
    """The wheel's place on its rail in :func:`energy` is the run's: its vertical contact
    force is the simulation's wheel_load output."""
    np.testing.assert_allclose(e["wheel_fz"], out["wheel_load"], rtol=1e-12, atol=1e-9)


def test_free_run_conserves_energy(conservative):
    """No friction, no damping: over 20 ms from the perturbed start (28.8 J above the static
    state; the wheelsets bounce on their Hertz contacts at about 210 Hz, the rail heads swing
    at about 130 Hz, so the contact's elastic energy swings by several joules) the energy stays
    within 2e-4 of the perturbation's (measured: 4.3e-5 over 50 ms at the simulation's rtol
    1e-6; docs/validation.md 1k), while the parts exchange far more than that."""
    model = conservative
    X0 = _start(model, MOVES, RATES)
    t, X, out, _ = free_run(model, X0, 0.02)
    e = energy(model, t, X)
    _check_outputs(e, out)
    pert = _perturbation(model, X0)
    assert pert == pytest.approx(28.8, rel=0.01)
    drift = e["total"] - e["total"][0]
    assert np.max(np.abs(drift)) < 2e-4 * pert
    # the check is not vacuous: the contact's elastic energy and the kinetic energy swing
    assert np.ptp(e["contact"]) > 0.2 * pert
    assert np.ptp(e["kinetic"]) > 0.2 * pert


def test_damped_free_run_never_gains_energy():
    """The same start with the suspension's dampers, the rail heads' damping and Hunt and
    Crossley's damping of the contact (still no friction): the energy falls at every output
    (0.5 ms) and has lost a third of the perturbation's within 20 ms (the contact's damping
    takes the wheelsets' bounce on their Hertz contacts)."""
    model = _model(damped=True)
    X0 = _start(model, MOVES, RATES)
    t, X, out, _ = free_run(model, X0, 0.02)
    e = energy(model, t, X)
    _check_outputs(e, out)
    pert = _perturbation(model, X0)
    assert np.all(np.diff(e["total"]) < 0.0)
    assert e["total"][-1] - e["total"][0] < -pert / 3


@pytest.mark.slow
def test_long_free_run_conserves_energy(conservative):
    """Over 0.5 s (four periods of the wheelsets' lateral motion on their treads and primary
    springs, about 8 Hz without creep, one of the bogies' at about 2 Hz) at the simulation's
    default tolerances (rtol 1e-6):
    the energy stays within 1e-3 of the perturbation's and does not grow (the mean of the
    last tenth within 1e-3 of the first tenth's). Measured: at most +7.6 mJ (2.6e-4 of
    28.8 J), +12.6 mJ/s; at rtol 1e-8 at most 1.9 mJ: the rest of the drift at 1e-6 is the
    integrator's (docs/validation.md 1k)."""
    model = conservative
    X0 = _start(model, MOVES, RATES)
    t, X, out, _ = free_run(model, X0, 0.5)
    e = energy(model, t, X)
    _check_outputs(e, out)
    pert = _perturbation(model, X0)
    drift = e["total"] - e["total"][0]
    assert np.max(np.abs(drift)) < 1e-3 * pert
    n = len(t) // 10
    assert np.mean(drift[-n:]) - np.mean(drift[:n]) < 1e-3 * pert
    assert np.ptp(X[:, model.vehicle.free_labels.index("ws1.y")]) > 1e-3  # it swung
