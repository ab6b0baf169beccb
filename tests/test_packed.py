"""The compiled model's layout (railforce.solver.rhs): the arrays of ``Packed`` in three flat
buffers, read back as views by the compiled ``arrays`` and by ``unflatten``; the scratch as one
buffer, whose parts ``scratch_views`` (no reference counts) and ``scratch_parts`` (with them)
name alike. docs/performance.md, section 5.6."""

from __future__ import annotations

import numpy as np
import pytest

from railforce._jit import jit
from railforce.case import load_vehicle
from railforce.contact.creep import CreepParameters
from railforce.solver import BatchedModel, BatchParameters
from railforce.solver.model import LOAD_PASSES, LOAD_TOLERANCE
from railforce.solver.rhs import (
    _L0,
    _R0,
    _V,
    ARRAY_FIELDS,
    Arrays,
    arrays,
    pack,
    scratch,
    scratch_parts,
    scratch_views,
    unflatten,
)
from railforce.track import SinusoidSet
from railforce.vehicle import assemble


@pytest.fixture(scope="module")
def model():
    veh = assemble(load_vehicle("dpkr2", None))
    speed = np.array([10.0, 30.0])
    n = speed.size
    ex = SinusoidSet(case=np.arange(n), channel=np.zeros(n, int), amplitude=np.full(n, 6e-3),
                     wavelength=np.full(n, 15.0), phase=np.zeros(n), start=np.zeros(n),
                     fade_in=np.full(n, 15.0), end=np.full(n, np.inf), n_cases=n)
    creep = CreepParameters.paper(np.full(n, 1000.0), friction=0.3)
    return BatchedModel(veh, BatchParameters(
        speed=speed, creep=creep, clearance=np.full((n, 2), 7e-3),
        rail_stiffness=np.full(n, 30e6), rail_damping=np.full(n, 30e3), excitation=ex))


@jit
def _compiled_arrays(P):
    a = arrays(P)
    return (a.af_ptr.copy(), a.af_col.copy(), a.af_val.copy(), a.ap_ptr.copy(),
            a.ap_col.copy(), a.ap_val.copy(), a.minv.copy(), a.wsp.copy(), a.cp.copy(),
            a.ws_y.copy(), a.ws_psi.copy(), a.sin_ptr.copy(), a.sin_ch.copy(), a.sin.copy(),
            a.smp_s0.copy(), a.smp_val.copy(), a.smp_curv.copy(), a.ffk.copy(), a.ffc.copy(),
            a.bodies.copy(), a.bidx.copy(), a.dsg_val.copy(), a.dsg_curv.copy(), a.tab.copy(),
            a.ftab.copy(), a.clf.copy(), a.cli.copy())


def test_the_compiled_views_are_the_packed_arrays(model):
    """Every array of Arrays, read back by the compiled ``arrays`` (the views case_eval
    uses), is the array ``pack`` laid out: the same shape, type and values as ``unflatten``
    gives, and those are the model's (the speed, the wheel radius and lever arm, the mass
    matrix's inverse)."""
    P = pack(model, LOAD_TOLERANCE, LOAD_PASSES)
    A = unflatten(P)
    assert isinstance(A, Arrays)
    compiled = _compiled_arrays(P)
    assert len(compiled) == len(ARRAY_FIELDS)
    for (name, _, ndim), got in zip(ARRAY_FIELDS, compiled, strict=True):
        want = getattr(A, name)
        assert got.ndim == ndim and want.ndim == ndim, name
        assert got.dtype == want.dtype and got.shape == want.shape, name
        np.testing.assert_array_equal(got, want, err_msg=name)
    np.testing.assert_array_equal(A.cp[:, _V], model.params.speed)
    np.testing.assert_array_equal(A.wsp[..., _R0], np.broadcast_to(model.r0, A.wsp.shape[:2]))
    np.testing.assert_array_equal(A.wsp[..., _L0], np.broadcast_to(model.l0, A.wsp.shape[:2]))
    np.testing.assert_array_equal(A.minv[0], np.asarray(model.minv, float).reshape(-1))
    assert A.af_ptr.dtype == np.uint64 and A.bidx.dtype == np.int64
    assert (P.nf, P.nws, P.n, P.load_passes) == (model.nf, model.nws, model.n, LOAD_PASSES)


@jit
def _fill_by_part(P, sb):
    parts = scratch_views(P, sb)
    parts[0][:, :] = 0
    parts[1][:, :] = 1
    parts[2][:, :] = 2
    parts[3][:] = 3
    parts[4][:] = 4
    parts[5][:] = 5
    parts[6][:, :, :] = 6
    parts[7][:, :] = 7
    parts[8][:] = 8
    parts[9][:] = 9
    parts[10][:, :, :] = 10
    parts[11][:, :] = 11
    parts[12][:] = 12
    parts[13][:, :, :] = 13
    parts[14][:] = 14
    parts[15][:, :, :] = 15


def test_the_scratch_parts_tile_the_buffer_and_have_one_name_each(model):
    """The sixteen parts of scratch_views cover the scratch buffer without a gap or an
    overlap (each filled with its number, nothing is left over and every number is where
    its part's size says), and scratch_parts names the same memory (a view that named another
    part would read another number); a fresh scratch has no first guesses (nan)."""
    P = pack(model, LOAD_TOLERANCE, LOAD_PASSES)
    sb = scratch(P)
    fresh = scratch_parts(P, sb)
    assert np.isnan(fresh.warm).all() and fresh.warm.shape == (P.n, P.nws, 4)
    sb[:] = -1.0
    _fill_by_part(P, sb)
    assert not (sb == -1.0).any()
    assert np.all(np.diff(sb) >= 0.0)  # the parts in their order, each one contiguous
    nws, nf = P.nws, P.nf
    counts = np.bincount(sb.astype(int))
    assert counts[5] == nf and counts[3] == 2 * nf + 4 * nws and counts[13] == P.n * nws * 4
    parts = scratch_parts(P, sb)
    for name, k, shape in (("eta", 0, (nws, 4)), ("big", 3, (2 * nf + 4 * nws,)),
                           ("qdd", 5, (nf,)), ("wheel", 6, None), ("wheelset", 7, None),
                           ("warm", 13, (P.n, nws, 4)), ("margin", 15, (P.n, nws, 2))):
        part = getattr(parts, name)
        assert np.all(part == k), name
        if shape is not None:
            assert part.shape == shape, name
