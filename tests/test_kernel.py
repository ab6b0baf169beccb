"""The compiled core (railforce.solver) against an independent numpy formulation.

Two independent implementations of one right-hand side: tests/reference_model.py (numpy,
arrays over the batch; railforce 0.3.0's numpy path, kept in the tests as the check) and
railforce's only one, compiled (railforce.solver.rhs: loops over cases and wheelsets, sparse
matrix rows), which the integrators and the output evaluation both call. They must agree to
round-off on random states, in and out of flange contact, and a compiled Dormand-Prince run
must reproduce ``railforce.solver.integrate``. The same on
sampled track (defects, random and measured geometry: the spline of a ``SampledExcitation``
inside a ``CombinedExcitation``), down to ``simulate()`` of a case file.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

pytest.importorskip("numba")

from reference_model import NumpyReference  # noqa: E402

from railforce.case import load_vehicle  # noqa: E402
from railforce.contact.creep import CreepParameters  # noqa: E402
from railforce.errors import SolverError  # noqa: E402
from railforce.solver import (  # noqa: E402
    BatchedModel,
    BatchParameters,
    integrate,
    kernel,
)
from railforce.solver.kernel import (  # noqa: E402
    FastBatchedModel,
    group_by_speed,
    subset_parameters,
)
from railforce.track import (  # noqa: E402
    CombinedExcitation,
    SampledExcitation,
    SinusoidSet,
)
from railforce.vehicle import assemble  # noqa: E402

CLEARANCE = 7e-3  # [m], the DPKr-2 cases' nominal flange clearance


def reference(vehicles, params):
    """The independent numpy formulation (tests/reference_model.py) of the same batch."""
    return NumpyReference(BatchedModel(vehicles, params))


@pytest.fixture(scope="module")
def dpkr2():
    return assemble(load_vehicle("dpkr2", None))


def lateral_params(speed, amplitude, start=5.0, fade_in=15.0, wavelength=15.0, extra=True):
    """Lateral sinusoid on both rails per case; with ``extra``, case 0 also gets a vertical
    sinusoid on the left rail and a lateral one of finite length (fade-out branch)."""
    speed = np.asarray(speed, float)
    n = speed.size
    amplitude = np.broadcast_to(np.asarray(amplitude, float), (n,))
    cols = dict(case=[], channel=[], amplitude=[], wavelength=[], phase=[], start=[],
                fade_in=[], end=[])

    def add(case, channel, amp, wl, phase, st, fi, end):
        for k, val in zip(cols, (case, channel, amp, wl, phase, st, fi, end), strict=True):
            cols[k].append(val)

    for i in range(n):
        for ch in (0, 1):
            add(i, ch, amplitude[i], wavelength, 0.0, start, fade_in, np.inf)
    if extra:
        add(0, 2, 4e-3, 20.0, 0.3, 2.0, 10.0, np.inf)
        add(0, 1, 2e-3, 9.0, 1.0, 3.0, 4.0, 12.0)
    ex = SinusoidSet(n_cases=n, **{k: np.array(v, int if k in ("case", "channel") else float)
                                   for k, v in cols.items()})
    return BatchParameters(speed=speed, creep=CreepParameters.paper(np.linspace(900.0, 1200.0, n)),
                           clearance=np.full((n, 2), CLEARANCE),
                           rail_stiffness=np.full(n, 30e6), rail_damping=np.full(n, 30e3),
                           excitation=ex)


def random_states(model, rng, flange_cases):
    """Random small states; the wheelsets of ``flange_cases`` pushed beyond the clearance."""
    n, nf = model.n, model.nf
    X = rng.normal(scale=1e-3, size=(n, 2 * nf))
    X[:, nf:] *= 30.0  # velocities of a few cm/s
    ws_y = model.reference.ws_y
    for c in flange_cases:
        side = rng.choice([-1.0, 1.0], size=ws_y.size)
        X[c, ws_y] = side * rng.uniform(CLEARANCE + 0.2e-3, CLEARANCE + 3e-3, ws_y.size)
    return X


def assert_close(actual, desired, rtol, atol=0.0):
    """Elementwise to ``rtol``, with an absolute floor of ``rtol`` times the case's scale (and
    ``atol``)."""
    scale = np.abs(desired).max(axis=tuple(range(1, desired.ndim)), keepdims=True)
    dev = np.abs(actual - desired)
    bad = dev > rtol * (np.abs(desired) + scale) + atol
    assert not bad.any(), (f"{bad.sum()} of {bad.size} differ; worst relative deviation "
                           f"{(dev / (np.abs(desired) + scale)).max():.3g}")


def test_rhs_matches_numpy_in_and_out_of_flange_contact(dpkr2):
    """Random states and times (fade-in, fade-out, steady), six speeds, 1e-12 relative."""
    params = lateral_params([1.0, 7.0, 20.0, 30.0, 45.0, 50.0],
                            [2e-3, 6e-3, 2e-3, 6e-3, 6e-3, 2e-3])
    fast = FastBatchedModel(dpkr2, params)
    assert fast.compiled
    ref = reference(dpkr2, params)
    rng = np.random.default_rng(20240611)
    closed = []
    for t in np.concatenate([[0.0], rng.uniform(0.0, 3.0, 24)]):
        X = random_states(fast, rng, flange_cases=(0, 2, 3, 5))
        assert_close(fast.rhs(t, X), ref.rhs(t, X), 1e-12)
        assert_close(fast.evaluate(t, X), ref.evaluate(t, X), 1e-12)
        closed.append(ref.evaluate(t, X, full=True)["flange_contact"])
    closed = np.array(closed)
    # the comparison covered both regimes on every wheel side
    assert closed.any() and not closed.all()
    assert closed[:, [0, 2, 3, 5]].any(axis=(0, 3)).all()  # every pushed wheelset touched


def mixed_creep_laws(params):
    """The same cases under every creep law and saturation: (paper, kalker) x (none, SHE,
    Polach), a low friction so that the saturated branches are reached."""
    n = params.n_cases
    law = np.arange(n) % 2
    sat = (np.arange(n) // 2) % 3
    base = CreepParameters.paper(np.full(n, 1000.0), friction=0.15)
    creep = dataclasses.replace(base, law=law.astype(np.int64), saturation=sat.astype(np.int64),
                                reduction=np.where(law == 1, 0.7, 1.0))
    return dataclasses.replace(params, creep=creep)


def test_rhs_matches_numpy_for_every_creep_law(dpkr2):
    """Kalker (Q^(2/3), f11 != f22) and both saturations: compiled == numpy to 1e-12."""
    params = mixed_creep_laws(lateral_params([5.0, 20.0, 30.0, 30.0, 45.0, 50.0], 6e-3))
    fast = FastBatchedModel(dpkr2, params)
    ref = reference(dpkr2, params)
    rng = np.random.default_rng(77)
    util = []
    for t in rng.uniform(0.0, 3.0, 12):
        X = random_states(fast, rng, flange_cases=(1, 4))
        assert_close(fast.rhs(t, X), ref.rhs(t, X), 1e-12)
        d = ref.evaluate(t, X, full=True)
        f = np.hypot(d["creep_lateral"], d["creep_longitudinal"])
        util.append(f / (0.15 * np.maximum(d["tread_load"], 1.0)))
    util = np.array(util)  # (times, cases, wheelsets, wheels)
    assert util[:, [2, 3, 4, 5]].max() <= 1.0 + 1e-12  # saturated cases never exceed mu Q
    assert util[:, [2, 3, 4, 5]].max() > 0.5  # ... and the states reached the non-linear part


def test_load_fixed_point_matches_numpy_where_it_takes_many_passes(dpkr2):
    """A steep wheel (r0 n / l0 up to 0.72: the chord steps contract slowly in flange contact
    and with a saturated law): compiled == numpy to 1e-12 under every creep law, and the
    kernel's wheel loads (from the roll equilibrium with the forces it applied) equal the loads
    the numpy path computed its forces from (docs/model.md, "Wheel loads")."""
    steep = dataclasses.replace(dpkr2, tread_conicity=0.4, flange_conicity=1.2)
    params = mixed_creep_laws(lateral_params([5.0, 20.0, 30.0, 30.0, 45.0, 50.0], 6e-3))
    fast = FastBatchedModel(steep, params)
    ref = reference(steep, params)
    rng = np.random.default_rng(1212)
    for t in rng.uniform(0.0, 3.0, 8):
        X = random_states(fast, rng, flange_cases=(0, 1, 4, 5))
        assert_close(fast.rhs(t, X), ref.rhs(t, X), 1e-12)
        d = ref.evaluate(t, X, full=True)
        used = d["tread_load"] + d["flange_horizontal"] / ref.tan_g1[..., None]
        assert_close(fast.outputs(t, X)[:, 4], used, 1e-12)


def test_outputs_match_full_evaluation(dpkr2):
    """Frame force (3), directing force N = H / sin(gamma_1), Y and Q against evaluate(full)."""
    params = lateral_params([10.0, 30.0, 50.0], 6e-3)
    fast = FastBatchedModel(dpkr2, params)
    rng = np.random.default_rng(3)
    for t in rng.uniform(0.5, 2.0, 5):
        X = random_states(fast, rng, flange_cases=(0, 2))
        d = fast.reference.evaluate(t, X, full=True)
        o = fast.outputs(t, X)
        assert_close(o[:, 0, :, 0], d["frame_force"], 1e-12)
        assert_close(o[:, 1, :, 0], d["frame_force_total"], 1e-12)
        assert_close(o[:, 2], d["directing_force"], 1e-12)
        assert_close(o[:, 3], d["lateral_force"], 1e-12)
        assert_close(o[:, 4], d["wheel_load"], 1e-12)
        assert d["directing_force"].max() > 0.0


def test_per_case_vehicles(dpkr2):
    """A list of vehicles (a parameter sweep) uses each case's own matrices."""
    stiffer = dataclasses.replace(dpkr2, K_ff=dpkr2.K_ff * 1.2, C_fp=dpkr2.C_fp * 0.7,
                                  K_pf=dpkr2.K_pf * 1.1, M=dpkr2.M * 1.05)
    params = lateral_params([20.0, 40.0], 6e-3)
    fast = FastBatchedModel([dpkr2, stiffer], params)
    ref = reference([dpkr2, stiffer], params)
    rng = np.random.default_rng(7)
    X = random_states(fast, rng, flange_cases=(1,))
    assert_close(fast.rhs(1.3, X), ref.rhs(1.3, X), 1e-12)
    assert not np.allclose(ref.rhs(1.3, X)[0], ref.rhs(1.3, X[::-1])[1])


def test_compiled_dopri5_reproduces_integrate(dpkr2):
    """2 s at 30 m/s with flange contact: the compiled loop and integrators._dopri5 agree."""
    params = lateral_params([30.0], 6e-3, start=0.0, extra=False)
    fast = FastBatchedModel(dpkr2, params)
    t_out = np.arange(0.0, 2.0 + 1e-9, 2e-3)
    X0 = np.zeros((1, 2 * fast.nf))
    ref = integrate(fast.reference.rhs, X0, t_out)
    res = fast.integrate(X0, t_out, groups=[np.arange(1)], summary_start=0.5)
    assert (res.steps, res.rejected, res.rhs_evaluations) == (ref.steps, ref.rejected,
                                                              ref.rhs_evaluations)
    np.testing.assert_allclose(res.X, ref.X, rtol=0, atol=1e-9 * np.abs(ref.X).max())
    np.testing.assert_array_equal(res.X_final, res.X[-1])
    # the running maxima are the maxima of the reference's histories after t = 0.5 s
    win = t_out >= 0.5
    hist = [fast.reference.evaluate(t, ref.X[k], full=True) for k, t in enumerate(t_out) if win[k]]
    dirf = np.max([h["directing_force"] for h in hist], axis=0)
    ff = np.max([np.abs(h["frame_force"]) for h in hist], axis=0)
    qmin = np.min([h["wheel_load"] for h in hist], axis=0)
    assert dirf.max() > 10e3  # the flange was in contact
    np.testing.assert_allclose(res.summary.directing_force_max, dirf, rtol=1e-7)
    np.testing.assert_allclose(res.summary.frame_force_max, ff, rtol=1e-7)
    np.testing.assert_allclose(res.summary.wheel_load_min, qmin, rtol=1e-9)


def test_groups_step_independently(dpkr2):
    """groups=None: each case its own step control, as if integrated alone."""
    params = lateral_params([12.0, 35.0], [6e-3, 6e-3], start=0.0, extra=False)
    fast = FastBatchedModel(dpkr2, params)
    t_out = np.arange(0.0, 1.0 + 1e-9, 2e-3)
    X0 = np.zeros((2, 2 * fast.nf))
    res = fast.integrate(X0, t_out, workers=2, store_states=False, summary_start=0.0)
    assert res.X is None and len(res.groups) == 2
    for i in range(2):
        alone = FastBatchedModel(dpkr2, subset_parameters(params, [i]))
        r = alone.integrate(X0[i : i + 1], t_out, summary_start=0.0)
        np.testing.assert_array_equal(res.X_final[i], r.X[-1, 0])
        np.testing.assert_array_equal(res.summary.frame_force_max[i], r.summary.frame_force_max[0])
        assert res.group_stats[i, 0] == r.steps
    common = fast.integrate(X0, t_out, groups=[np.arange(2)])
    assert common.steps >= res.group_stats[:, 0].max()


def test_compiled_rk4_reproduces_integrate(dpkr2):
    params = lateral_params([25.0], 6e-3, start=0.0, fade_in=3.0, extra=False)
    fast = FastBatchedModel(dpkr2, params)
    t_out = np.arange(0.0, 0.1 + 1e-9, 0.01)
    X0 = np.zeros((1, 2 * fast.nf))
    ref = integrate(fast.reference.rhs, X0, t_out, method="rk4", fixed_step=5e-4)
    res = fast.integrate(X0, t_out, method="rk4", fixed_step=5e-4)
    assert res.steps == ref.steps
    np.testing.assert_allclose(res.X, ref.X, rtol=0, atol=1e-12 * np.abs(ref.X).max())


def test_numpy_backend_gives_the_same_service(dpkr2):
    """backend='numpy' (what runs without numba): same states and summary."""
    params = lateral_params([20.0, 40.0], 6e-3, start=0.0, fade_in=3.0, extra=False)
    t_out = np.arange(0.0, 0.2 + 1e-9, 2e-3)
    X0 = np.zeros((2, 2 * 23))
    a = FastBatchedModel(dpkr2, params).integrate(X0, t_out, summary_start=0.05)
    b = FastBatchedModel(dpkr2, params, backend="numpy").integrate(X0, t_out, summary_start=0.05)
    assert b.settings["backend"] == "numpy"
    np.testing.assert_allclose(a.X, b.X, rtol=0, atol=1e-9 * np.abs(b.X).max())
    np.testing.assert_allclose(a.summary.frame_force_max, b.summary.frame_force_max, rtol=1e-8)


def test_divergence_raises_solver_error(dpkr2):
    """RK4 with a 10 ms step at 1 m/s: the creep damping K/v is far too stiff for it."""
    fast = FastBatchedModel(dpkr2, lateral_params([30.0, 1.0], 6e-3, start=0.0, extra=False))
    X0 = np.zeros((2, 46))
    X0[:, fast.reference.ws_y] = 1e-3
    with pytest.raises(SolverError, match="diverged in case 1"):
        fast.integrate(X0, np.array([0.0, 5.0]), method="rk4", fixed_step=1e-2,
                       groups=[np.arange(2)])


def test_group_by_speed_partitions_the_cases():
    speed = np.array([30.0, 1.0, 2.0, 50.0, 1.4, 45.0, 3.5])
    groups = group_by_speed(speed, ratio=1.5)
    assert sorted(np.concatenate(groups).tolist()) == list(range(speed.size))
    for g in groups:
        assert speed[g].max() <= 1.5 * speed[g].min()
    assert [speed[g].min() for g in groups] == sorted(speed[g].min() for g in groups)
    assert all(len(g) <= 2 for g in group_by_speed(speed, ratio=100.0, max_size=2))


def test_subset_parameters_keeps_each_case_excitation():
    params = lateral_params([1.0, 2.0, 3.0], [1e-3, 2e-3, 3e-3])
    sub = subset_parameters(params, [2, 0])
    np.testing.assert_array_equal(sub.speed, [3.0, 1.0])
    s = np.array([[10.0], [10.0]])
    full = params.excitation.evaluate(np.array([[10.0], [10.0], [10.0]]))[0]
    np.testing.assert_array_equal(sub.excitation.evaluate(s)[0], full[[2, 0]])


def test_numba_backend_without_numba_says_how_to_install(dpkr2, monkeypatch):
    monkeypatch.setattr(kernel, "HAVE_NUMBA", False)
    with pytest.raises(ImportError, match=r"pip install numba"):
        FastBatchedModel(dpkr2, lateral_params([10.0], 1e-3), backend="numba")
    assert not FastBatchedModel(dpkr2, lateral_params([10.0], 1e-3)).compiled


# ----------------------------------------------------------------------------------------
# sampled track: SampledExcitation inside a CombinedExcitation
# ----------------------------------------------------------------------------------------
DS = 0.05  # [m], railforce.track.SAMPLE_SPACING


def smooth_samples(rng, n_samples, ds=DS, amplitude=(3e-3, 3e-3, 2e-3, 2e-3)):
    """Random smooth rail geometry (n_samples, 4): per channel three sinusoids of 1.5 .. 20 m
    under a Hann window, with the 4 zero samples at each end that real grids have."""
    m = n_samples - 8
    x = np.arange(m) * ds
    hann = np.sin(np.pi * np.arange(m) / (m - 1)) ** 2
    out = np.zeros((n_samples, 4))
    for ch in range(4):
        wl = rng.uniform(1.5, 20.0, 3)
        ph = rng.uniform(0.0, 2.0 * np.pi, 3)
        amp = amplitude[ch] * rng.uniform(0.3, 1.0, 3) / 3.0
        out[4:-4, ch] = hann * (amp * np.sin(2.0 * np.pi * x[:, None] / wl + ph)).sum(axis=1)
    return out


def combined_params(speed, amplitude, s0, n_samples, rng, **kw):
    """``lateral_params`` plus a sampled part on every case, then: the second last case has
    sinusoids only (all-zero grid, as sampled_from_contributions leaves it), the last one
    sampled track only (its sinusoids removed)."""
    params = lateral_params(speed, amplitude, **kw)
    n = params.n_cases
    sin = params.excitation
    keep = sin.case != n - 1
    sin = SinusoidSet(n_cases=n, **{f.name: getattr(sin, f.name)[keep]
                                    for f in dataclasses.fields(sin) if f.name != "n_cases"})
    values = np.array([smooth_samples(rng, n_samples) for _ in range(n)])
    values[n - 2] = 0.0
    # s0 writable, as the track code builds it (railforce.track.sampled): a read-only view
    # (np.broadcast_to) made numba compile a second specialization of the right-hand side
    # (~15 s on a cold cache) that no run of railforce uses
    s0 = np.broadcast_to(np.asarray(s0, float), (n,)).copy()
    smp = SampledExcitation.from_samples(s0, DS, values)
    return dataclasses.replace(params, excitation=CombinedExcitation(sin, smp))


def test_rhs_matches_numpy_on_sampled_track(dpkr2):
    """Sinusoids + spline, sinusoids only, spline only in one batch: 1e-12 relative, at times
    when the wheelsets are before, on and after each case's grid, in and out of contact."""
    rng = np.random.default_rng(20250301)
    speed = [7.0, 20.0, 30.0, 45.0, 12.0, 25.0]
    params = combined_params(speed, [2e-3, 6e-3, 2e-3, 6e-3, 6e-3, 0.0],
                             s0=rng.uniform(-2.0, 10.0, 6), n_samples=1201, rng=rng)
    fast = FastBatchedModel(dpkr2, params)
    assert fast.compiled
    ref = reference(dpkr2, params)
    sin_only = reference(dpkr2, dataclasses.replace(
        params, excitation=CombinedExcitation(params.excitation.sinusoids)))
    smp = params.excitation.sampled
    inside, changed = [], np.zeros(6, bool)
    for t in np.concatenate([[0.0], rng.uniform(0.0, 3.5, 40)]):
        X = random_states(fast, rng, flange_cases=(0, 2, 5))
        assert_close(fast.rhs(t, X), ref.rhs(t, X), 1e-12)
        assert_close(fast.evaluate(t, X), ref.evaluate(t, X), 1e-12)
        d = ref.evaluate(t, X, full=True)
        o = fast.outputs(t, X)
        assert_close(o[:, 2], d["directing_force"], 1e-12)
        assert_close(o[:, 4], d["wheel_load"], 1e-12)
        u = (d["s"] - smp.s0[:, None]) / smp.ds
        on_grid = (u >= 0.0) & (u <= smp.n_samples - 1)
        inside.append(on_grid)
        a, b = ref.evaluate(t, X), sin_only.evaluate(t, X)
        changed |= np.abs(a - b).max(axis=1) > 1e-6 * np.abs(b).max(axis=1)
    inside = np.array(inside)  # (n_t, n, nws)
    # every wheelset was on its grid, and off it (before or after) on the non-zero grids; the
    # sampled part mattered, except on the all-zero grid of case 4
    assert inside.any(axis=0).all()
    assert (~inside).any(axis=0)[[0, 1, 2, 3, 5]].all()
    np.testing.assert_array_equal(changed, [True, True, True, True, False, True])


def test_sampled_spline_edges_and_nodes(dpkr2):
    """At the nodes, the first and last sample and just outside: the compiled track equals
    SampledExcitation.evaluate (through the rail positions the outward displacement sees)."""
    rng = np.random.default_rng(5)
    params = combined_params([10.0, 10.0], 0.0, s0=[1.0, 3.3], n_samples=201, rng=rng,
                             extra=False)
    fast = FastBatchedModel(dpkr2, params)
    ref = reference(dpkr2, params)
    smp = params.excitation.sampled
    X = np.zeros((2, 2 * fast.nf))
    last = smp.s0[1] + (smp.n_samples - 1) * DS
    # at rest the accelerations are small (down to 1e-7 m/s^2), and the two solve the wheel
    # loads' fixed point to LOAD_TOLERANCE of the axle load by different iterations (the
    # compiled one may accept a Newton step whose residual it bounds, railforce.contact.wheel.
    # ACCEPT_SHARE): they agree to that force (on y, and on the yaw through l0), not to
    # round-off
    from railforce.solver.model import LOAD_TOLERANCE

    model = fast.reference  # the BatchedModel it was built from
    f_tol = 2.0 * LOAD_TOLERANCE * model.q0.sum(axis=-1).max()  # [N]
    a_tol = f_tol * np.max(model.minv) * (1.0 + 2.0 * np.max(model.l0))
    for s_lead in (smp.s0[1], smp.s0[1] + 37 * DS, last - 1e-12, last, last + 1e-9,
                   smp.s0[1] - 1e-9):
        t = s_lead / 10.0
        assert_close(fast.rhs(t, X), ref.rhs(t, X), 1e-12, a_tol)


def test_compiled_integration_on_sampled_track_matches_numpy_backend(dpkr2):
    """0.4 s over sampled track from s = 0.5 m (and sinusoids): the compiled loop and its
    numpy fallback agree, states to 1e-9 and the running maxima."""
    rng = np.random.default_rng(11)
    params = combined_params([30.0, 20.0, 25.0], 6e-3, s0=0.5, n_samples=401, rng=rng,
                             start=0.0, fade_in=3.0, extra=False)
    t_out = np.arange(0.0, 0.4 + 1e-9, 2e-3)
    X0 = np.zeros((3, 2 * 23))
    a = FastBatchedModel(dpkr2, params).integrate(X0, t_out, summary_start=0.05)
    b = FastBatchedModel(dpkr2, params, backend="numpy").integrate(X0, t_out,
                                                                   summary_start=0.05)
    assert (a.settings["backend"], b.settings["backend"]) == ("numba", "numpy")
    np.testing.assert_allclose(a.X, b.X, rtol=0, atol=1e-9 * np.abs(b.X).max())
    for name in ("frame_force_max", "directing_force_max", "wheel_load_min"):
        np.testing.assert_allclose(getattr(a.summary, name), getattr(b.summary, name),
                                   rtol=1e-8, atol=1e-6)
    np.testing.assert_array_equal(a.group_stats[:, :3], b.group_stats[:, :3])
    # the sampled part moved the vehicle: against the same run without it
    c = FastBatchedModel(dpkr2, dataclasses.replace(
        params, excitation=CombinedExcitation(params.excitation.sinusoids))).integrate(
        X0, t_out)
    assert np.abs(c.X[-1, 2] - a.X[-1, 2]).max() > 1e-3 * np.abs(a.X[-1, 2]).max()


def test_subset_parameters_of_combined_excitation():
    rng = np.random.default_rng(2)
    params = combined_params([1.0, 2.0, 3.0], [1e-3, 2e-3, 3e-3], s0=[0.0, 1.0, 2.0],
                             n_samples=101, rng=rng)
    sub = subset_parameters(params, [2, 0])
    assert isinstance(sub.excitation, CombinedExcitation)
    s = np.linspace(-1.0, 8.0, 50)
    full = params.excitation.evaluate(np.tile(s, (3, 1)))
    part = sub.excitation.evaluate(np.tile(s, (2, 1)))
    for f, p in zip(full, part, strict=True):
        np.testing.assert_array_equal(p, f[[2, 0]])
    assert np.abs(part[0][1]).max() > 0.0  # case 0 has sampled track only (last case)


def _numbers(tree, path=""):
    """The leaves of a summary dict as {path: value}."""
    if isinstance(tree, dict):
        out = {}
        for k, v in tree.items():
            out.update(_numbers(v, f"{path}/{k}"))
        return out
    if isinstance(tree, list | tuple):
        out = {}
        for k, v in enumerate(tree):
            out.update(_numbers(v, f"{path}/{k}"))
        return out
    return {path: tree}


def test_simulate_defect_and_random_track_compiled_equals_numpy(monkeypatch):
    """simulate() of a short case with a random track (psd) and a defect: the same summary
    with the compiled kernel as with its numpy fallback (forced here by monkeypatch).

    Not to round-off: the right-hand sides agree to ~1e-15, but the step-size control
    amplifies that (the error estimate is a small difference of stage values) to ~1e-7 in the
    step sizes, and the spline's third derivative jumps at every node, so where a node falls
    inside a step matters at ~1e-9 of the states (~4e-8 of the summary measured here; on
    sinusoids alone 1e-13). Both are well inside the integration tolerance (rtol 1e-6). Where
    the two step sequences part by one step (they can: a step's acceptance is a comparison of
    a small difference), the states differ by the integrator's global error, bounded here by
    its absolute tolerance (1e-9) times the number of steps (~1,600): 1.6e-6.
    """
    from conftest import SAMPLES, paper_case

    from railforce.case import resolve_case
    from railforce.simulation import simulate

    # 50 m: the last wheelset must pass the whole defect (test_evaluated_stretch.py)
    case = resolve_case(paper_case(distance="50 m", track_irregularities=[
        {"type": "psd", "spectrum": "fra", "fra_class": 4, "shortest_wavelength": "1 m",
         "longest_wavelength": "8 m", "seed": 7, "start": "0 m", "length": "30 m",
         "fade_in": "3 m"},
        {"type": "defect", "shape": "cosine", "plane": "lateral", "rail": "both",
         "amplitude": "8 mm", "length": "4 m", "position": "26 m"},
    ]), base_dir=SAMPLES)
    compiled = simulate(case)

    class NumpyOnly(FastBatchedModel):
        def __init__(self, vehicles, params, *, backend="auto"):
            super().__init__(vehicles, params, backend="numpy")

    monkeypatch.setattr(kernel, "FastBatchedModel", NumpyOnly)
    reference = simulate(case)
    assert compiled.solver["compiled"] and not reference.solver["compiled"]
    assert (compiled.solver["backend"], reference.solver["backend"]) == ("numba", "numpy")
    steps = max(compiled.solver["steps"], reference.solver["steps"])
    np.testing.assert_allclose(compiled.coordinates, reference.coordinates, rtol=0,
                               atol=compiled.solver["atol"] * steps)
    a, b = _numbers(compiled.summary), _numbers(reference.summary)
    assert a.keys() == b.keys()
    # what differs by nature: which backend, its wall time, and the step counts (the step
    # control may legitimately take one step more or less)
    differ = ("backend", "compiled", "wall_time_s", "steps", "rejected_steps",
              "rhs_evaluations", "min_step_s", "max_step_taken_s")
    directing = []
    for key, va in a.items():
        vb = b[key]
        if key.startswith("/solver/") and key.split("/")[-1] in differ:
            continue
        if isinstance(va, float) and isinstance(vb, float):
            # relative to the largest state (~8 mm) the states' bound above is 2e-4; a force
            # through the rail's stiffness (30 MN/m) moves with it by 30e6 x 1.6e-6 m / sin(60
            # deg) = 0.055 kN
            force = 0.06 if key.endswith("_kN") else 1e-12
            if "y_q" in key:  # a force over a wheel load (above 35 kN here): 0.06 / 35 kN
                force = 1.8e-3
            assert va == pytest.approx(vb, rel=2e-4, abs=force) or (
                math.isnan(va) and math.isnan(vb)), key
        else:
            assert va == vb, key
        if key.endswith("directing_force_max_kN"):
            directing.append(vb)
    assert max(directing) > 5.0  # the run was in flange contact [kN]


def test_evaluate_many_equals_evaluate_at_each_time():
    """The compiled history evaluation (what every result reports) equals the independent
    numpy formulation, vectorised over time and per time, also with per-case vehicle matrices
    (a sweep over a stiffness) and sampled track."""
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    from conftest import SAMPLES, lateral_sinusoid, paper_case

    from railforce.case import load_case, resolve_case
    from railforce.simulation import build_model

    a = resolve_case(paper_case(distance="60 m", track_irregularities=[
        lateral_sinusoid(amplitude="8 mm", start="2 m", fade_in="5 m")]), base_dir=SAMPLES)
    b = paper_case(distance="60 m", speed="20 m/s", track_irregularities=[
        lateral_sinusoid(amplitude="8 mm", start="2 m", fade_in="5 m")])
    b["vehicle"] = {"preset": "dpkr2", "overrides": {"element_types.primary.stiffness.y":
                                                     "2000 kN/m"}}
    b = resolve_case(b, base_dir=SAMPLES)
    for cases, contact in (([a, b], True), ([load_case(SAMPLES / "track-psd.yaml")], False)):
        model = build_model(cases)
        t = np.linspace(0.0, 1.5, 301)
        vehicles = model.vehicle if model.shared else _vehicles(cases)
        X = FastBatchedModel(vehicles, model.params).integrate(
            np.zeros((len(cases), 2 * model.nf)), t).X
        many = model.evaluate_many(t, X)
        ref = NumpyReference(model)
        ref_many = ref.evaluate_many(t, X)
        # the reference knows straight track only: the design-geometry outputs are 0 here
        for key in set(many) - set(ref_many):
            if key in ("lift", "contact_angle", "rail_shift"):  # the climb contact's outputs only
                assert np.all(np.isnan(many[key])), key
                continue
            assert key in ("curvature", "cant_angle", "unbalanced_acceleration"), key
            assert not np.any(many[key]), key
        # both solve the fixed point of the wheel loads to LOAD_TOLERANCE of the axle load, by
        # different iterations (Newton's method compiled, the secant method in the reference):
        # the forces agree to that tolerance, not to round-off
        from railforce.solver.model import LOAD_TOLERANCE

        f_tol = 2.0 * LOAD_TOLERANCE * model.q0.sum(axis=-1).max()  # [N]
        forces = {"frame_force", "frame_force_total", "sum_y", "creep_lateral",
                  "creep_longitudinal", "flange_horizontal", "directing_force", "wheel_load",
                  "tread_load", "lateral_force"}

        def atol(key, f_tol=f_tol, forces=forces):
            return max(f_tol, 1e-9) if key in forces else 1e-9

        for key, arr in ref_many.items():
            np.testing.assert_allclose(many[key], arr, rtol=1e-11, atol=atol(key), err_msg=key)
        for k, tk in enumerate(t[::25]):
            one = ref.evaluate(tk, X[25 * k], full=True)
            for key, arr in one.items():
                np.testing.assert_allclose(many[key][25 * k], arr, rtol=1e-11, atol=atol(key),
                                           err_msg=key)
        if contact:  # the flange contact was part of the comparison
            assert np.abs(many["directing_force"]).max() > 0


def _vehicles(cases):
    from railforce.vehicle import assemble

    return [assemble(c.vehicle) for c in cases]
