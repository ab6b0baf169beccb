"""The rail irregularity at one track point, written once, compiled.

The only implementation of the track's geometry in railforce: the integrator's right-hand
side (:mod:`railforce.solver.rhs`), the output evaluation, and the numpy-facing
``evaluate(s)`` of :class:`~railforce.track.SinusoidSet`,
:class:`~railforce.track.SampledExcitation`, :class:`~railforce.track.CombinedExcitation` and
:func:`~railforce.track.raised_cosine_window` all call these functions.

Array layout of a batch's track (what :func:`track_arrays` returns):

- sinusoids, sorted by case (the components of a case keep their order): ``sin_ptr``
  (n_cases + 1,) offsets, ``sin_ch`` (m,) channel of each component, ``sin`` (m, 6) with the
  columns amplitude H [m], wavelength L [m], phase [rad], start [m], fade-in [m], end [m]
  (Eq. (4), (5) of the reference article with a raised-cosine window);
- sampled track (natural cubic spline on a uniform grid, docs/track.md): ``smp_s0``
  (n_cases,), ``smp_ds``, ``smp_val`` and ``smp_curv`` (n_cases, n_samples, 4); a track
  without sampled geometry has ``n_samples = 0``.

Channels (last axis): 0 lateral left, 1 lateral right, 2 vertical left, 3 vertical right.
Values are d/ds derivatives; a caller multiplies by ``v`` and ``v^2`` for time derivatives.
"""

from __future__ import annotations

import math

import numpy as np

from railforce._jit import flat_arrays, jit

#: columns of the sinusoid array
SIN_AMPLITUDE, SIN_WAVELENGTH, SIN_PHASE, SIN_START, SIN_FADE, SIN_END = range(6)


@jit
def window(s, start, fade_in, end, fade_out):
    """Raised-cosine on/off window at ``s`` and its first two derivatives d/ds.

    0 before ``start``, ``(1 - cos(pi xi)) / 2`` over ``fade_in`` metres, 1 until ``end``,
    back to 0 over ``fade_out`` metres: C1, so an irregularity starts without a jump in position
    or lateral speed.
    """
    w = 0.0
    dw = 0.0
    ddw = 0.0
    if s >= start + fade_in and s <= end:
        w = 1.0
    if s > start and s < start + fade_in:
        xi = (s - start) / fade_in
        w = 0.5 * (1.0 - math.cos(math.pi * xi))
        dw = 0.5 * math.pi / fade_in * math.sin(math.pi * xi)
        ddw = 0.5 * (math.pi / fade_in) ** 2 * math.cos(math.pi * xi)
    if s > end and s < end + fade_out:
        xi = (s - end) / fade_out
        w = 0.5 * (1.0 + math.cos(math.pi * xi))
        dw = -0.5 * math.pi / fade_out * math.sin(math.pi * xi)
        ddw = -0.5 * (math.pi / fade_out) ** 2 * math.cos(math.pi * xi)
    return w, dw, ddw


@jit
def sinusoid(s, amplitude, wavenumber, phase, start, fade, end):
    """One sinusoid component at ``s``, Eq. (4), (5): ``H sin(k (s - start) + phase)`` times
    its raised-cosine window (fade-out = fade-in), with ``k = 2 pi / L``; returns the value and
    its first two derivatives d/ds. Scalars in and out, so that the solver's loop calls it at
    no cost."""
    arg = wavenumber * (s - start) + phase
    return sinusoid_of(math.sin(arg), math.cos(arg), s, amplitude, wavenumber, start, fade, end)


@jit
def sinusoid_of(sn, cs, s, amplitude, wavenumber, start, fade, end):
    """:func:`sinusoid` from the sine and cosine of its argument ``k (s - start) + phase``
    (:func:`railforce.solver.rhs.case_eval` has them for every wheelset from one pair, by the
    angle-difference formulas: the wheelsets of a car see one sinusoid at fixed lags)."""
    f = amplitude * sn
    df = amplitude * wavenumber * cs
    ddf = -amplitude * wavenumber**2 * sn
    w, dw, ddw = window(s, start, fade, end, fade)
    return f * w, df * w + f * dw, ddf * w + 2.0 * df * dw + f * ddw


@jit
def add_sinusoids(c, s, sin_ptr, sin_ch, sin, eta, d1, d2):
    """Add the sinusoids of case ``c`` at the positions ``s`` (rows,) to ``eta, d1, d2``
    (each (rows, 4)) by :func:`sinusoid`, components outer, positions inner (the order in which
    :func:`railforce.solver.rhs.case_eval` sums them)."""
    for m in range(sin_ptr[c], sin_ptr[c + 1]):
        ch = sin_ch[m]
        k = 2.0 * math.pi / sin[m, SIN_WAVELENGTH]
        for r in range(s.size):
            e, g1, g2 = sinusoid(s[r], sin[m, SIN_AMPLITUDE], k, sin[m, SIN_PHASE],
                                 sin[m, SIN_START], sin[m, SIN_FADE], sin[m, SIN_END])
            eta[r, ch] += e
            d1[r, ch] += g1
            d2[r, ch] += g2


@jit
def add_spline(c, s, s0, ds, values, curvature, eta, d1, d2):
    """Add the cubic spline of case ``c`` (its grid starting at ``s0``) at the positions
    ``s`` (rows,) (value, d/ds,
    d2/ds2 of every channel) to ``eta, d1, d2`` (rows, channels); nothing outside the grid
    (or without sampled track). The spline is given by its values and second derivatives at
    the samples (natural for irregularities, not-a-knot for the design geometry of
    :mod:`railforce.track.design`)."""
    n = values.shape[1]
    h = ds
    for r in range(s.size):
        u = (s[r] - s0) / h
        if not (u >= 0.0 and u <= n - 1):  # also: no sampled track (n = 0)
            continue
        j = min(int(math.floor(u)), n - 2)
        b = u - j
        a = 1.0 - b
        for ch in range(values.shape[2]):
            y0 = values[c, j, ch]
            y1 = values[c, j + 1, ch]
            m0 = curvature[c, j, ch]
            m1 = curvature[c, j + 1, ch]
            eta[r, ch] += a * y0 + b * y1 + ((a**3 - a) * m0 + (b**3 - b) * m1) * (h * h / 6.0)
            d1[r, ch] += ((y1 - y0) / h
                          + ((3.0 * b * b - 1.0) * m1 - (3.0 * a * a - 1.0) * m0) * (h / 6.0))
            d2[r, ch] += a * m0 + b * m1


@jit
def rail_geometry(c, s, sin_ptr, sin_ch, sin, smp_s0, smp_ds, smp_val, smp_curv, eta, d1, d2):
    """The four rail positions of case ``c`` at the positions ``s`` (rows,) and their d/ds,
    d2/ds2 (into ``eta, d1, d2``, each (rows, 4)): the sinusoids plus the sampled track."""
    for r in range(s.size):
        for ch in range(4):
            eta[r, ch] = 0.0
            d1[r, ch] = 0.0
            d2[r, ch] = 0.0
    add_sinusoids(c, s, sin_ptr, sin_ch, sin, eta, d1, d2)
    if smp_val.shape[1] > 0:
        add_spline(c, s, smp_s0[c], smp_ds, smp_val, smp_curv, eta, d1, d2)


@jit
def _rail_geometry_many(s, sin_ptr, sin_ch, sin, smp_s0, smp_ds, smp_val, smp_curv, out):
    """``rail_geometry`` at ``s`` (n_cases, n_points) into ``out`` (3, n_cases, n_points, 4)."""
    for c in range(s.shape[0]):
        rail_geometry(c, s[c], sin_ptr, sin_ch, sin, smp_s0, smp_ds, smp_val, smp_curv,
                      out[0, c], out[1, c], out[2, c])


@jit
def _window_many(s, start, fade_in, end, fade_out, out):
    for k in range(s.size):
        out[0, k], out[1, k], out[2, k] = window(s[k], start[k], fade_in[k], end[k],
                                                 fade_out[k])


def window_array(s, start, fade_in, end, fade_out):
    """:func:`window` over arrays (broadcast together): ``(w, dw, ddw)``."""
    shape, flat = flat_arrays(s, start, fade_in, end, fade_out)
    out = np.empty((3, flat[0].size))
    _window_many(*flat, out)
    return out[0].reshape(shape), out[1].reshape(shape), out[2].reshape(shape)


def track_arrays(excitation):
    """The array layout above of a :class:`SinusoidSet`, :class:`SampledExcitation` or
    :class:`CombinedExcitation` (one copy, SI units, C order)."""
    from railforce.track.excitation import SinusoidSet
    from railforce.track.sampled import CombinedExcitation, SampledExcitation

    sinus, smp = excitation, None
    if isinstance(excitation, CombinedExcitation):
        sinus, smp = excitation.sinusoids, excitation.sampled
    elif isinstance(excitation, SampledExcitation):
        sinus, smp = SinusoidSet.empty(excitation.n_cases), excitation
    n = sinus.n_cases
    order = np.argsort(sinus.case, kind="stable")  # the components of a case keep their order
    sin_ptr = np.zeros(n + 1, np.int64)
    np.add.at(sin_ptr, np.asarray(sinus.case, np.int64) + 1, 1)
    sin_ptr = np.cumsum(sin_ptr)
    sin = np.empty((order.size, 6))
    for k, a in ((SIN_AMPLITUDE, sinus.amplitude), (SIN_WAVELENGTH, sinus.wavelength),
                 (SIN_PHASE, sinus.phase), (SIN_START, sinus.start),
                 (SIN_FADE, sinus.fade_in), (SIN_END, sinus.end)):
        sin[:, k] = np.asarray(a, float)[order]
    if smp is None:
        smp_s0, smp_ds = np.zeros(n), 1.0
        smp_val = smp_curv = np.zeros((n, 0, 4))
    else:
        smp_s0, smp_ds = np.ascontiguousarray(smp.s0, float), float(smp.ds)
        smp_val = np.ascontiguousarray(smp.values, float)
        smp_curv = np.ascontiguousarray(smp.curvature, float)
    return (sin_ptr, np.ascontiguousarray(np.asarray(sinus.channel, np.int64)[order]), sin,
            smp_s0, smp_ds, smp_val, smp_curv)


def evaluate_track(excitation, s):
    """The track of ``excitation`` at positions ``s`` (n_cases, n_points) [m]:
    ``(eta, deta_ds, d2eta_ds2)``, each (n_cases, n_points, 4)."""
    s = np.ascontiguousarray(s, float)
    out = np.zeros((3,) + s.shape + (4,))
    _rail_geometry_many(s, *track_arrays(excitation), out)
    return out[0], out[1], out[2]
