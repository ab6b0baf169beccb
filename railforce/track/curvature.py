"""The plan curvature of the analytic lateral irregularities, against the model's 100 m range.

railforce refuses a design curve of less than 100 m radius (docs/track.md §7: the track frames
use small angles between a car's bodies, and the contact is a conicity law or tables of a
wheelset on straight rails). A lateral irregularity bends its rail too: a cosine defect of
amplitude ``a`` over a half-wavelength ``l`` (the bump ``a (1 - cos(pi x / l)) / 2`` of its
ramp) has the peak curvature ``a / 2 (pi / l)^2``, a sinusoid ``H (2 pi / L)^2``; a sharp one
is tighter than 100 m (8 mm over a 2 m bump: 20 m). The irregularity is a displacement in the
track frame, so such a case still runs (a static test, an investigation of a kink), but its
results near the defect rest on the model outside the range it is made for:
:func:`curvature_warnings` names each such irregularity, its file and field, the curvature,
the radius and where, for ``railforce validate`` and the run's warnings (docs/track.md,
"Curvature of an irregularity").

Checked: sinusoids (plane lateral; their run-in and run-out windows included) and defects
that move a rail sideways (kink, cusp, cosine of plane lateral; gauge). Not checked: random
track (``psd``) and measured files, whose curvature is that of their shortest wavelengths
and of the recording's noise (docs/track.md), and vertical irregularities (a curvature in
elevation is not a curve). A sinusoid that starts at full amplitude (``fade_in`` 0) begins
with an angle, not a curvature; that angle is not counted.
"""

from __future__ import annotations

import math

import numpy as np

from railforce.errors import Problem

__all__ = ["MIN_RADIUS", "curvature_warnings", "irregularity_curvature"]

#: the smallest radius the model is made for [m] (docs/track.md §7, the design curves' limit)
MIN_RADIUS = 100.0

#: grid points per shortest length of a shape (a ramp, a rounding, a wavelength)
_POINTS = 200


def _window(s, start, fade, end):
    """The sinusoid's raised-cosine window (railforce.track.compiled.window, fade-out =
    fade-in) and its two derivatives, over arrays, without numba."""
    w, dw, ddw = np.zeros_like(s), np.zeros_like(s), np.zeros_like(s)
    w[(s >= start + fade) & (s <= end)] = 1.0
    if fade > 0:
        for a, sign in ((start, 1.0), (end, -1.0)):
            m = (s > a) & (s < a + fade)
            xi = (s[m] - a) / fade
            w[m] = 0.5 * (1.0 - sign * np.cos(np.pi * xi))
            dw[m] = sign * 0.5 * np.pi / fade * np.sin(np.pi * xi)
            ddw[m] = sign * 0.5 * (np.pi / fade) ** 2 * np.cos(np.pi * xi)
    return w, dw, ddw


def _sinusoid(irr) -> tuple[float, float] | None:
    if irr.plane != "lateral" or irr.amplitude == 0:
        return None
    L, f = float(irr.wavelength), float(irr.fade_in)
    end = math.inf if irr.length is None else float(irr.start + irr.length)
    step = min(L, f if f > 0 else L) / _POINTS
    spans = [(irr.start, irr.start + f + L)]  # the run-in and one full wavelength after it
    if math.isfinite(end):
        spans = [(irr.start, min(irr.start + f + L, end + f)), (max(end - L, irr.start),
                                                                end + f)]
    best = (0.0, float(irr.start))
    k = 2 * math.pi / L
    for a, b in spans:
        s = np.arange(a, b + step, step)
        arg = k * (s - irr.start) + irr.phase
        fv, df, ddf = (irr.amplitude * np.sin(arg), irr.amplitude * k * np.cos(arg),
                       -irr.amplitude * k * k * np.sin(arg))
        w, dw, ddw = _window(s, irr.start, f, end)
        curv = np.abs(ddf * w + 2 * df * dw + fv * ddw)
        i = int(np.argmax(curv))
        if curv[i] > best[0]:
            best = (float(curv[i]), float(s[i]))
    return best


def _defect(irr) -> tuple[float, float] | None:
    from railforce.track.defects import defect_rails

    lateral = irr.shape == "gauge" or (irr.shape in ("kink", "cusp", "cosine")
                                       and irr.plane == "lateral")
    if not lateral or irr.amplitude == 0:
        return None
    shortest = min(x for x in (irr.length, irr.rounding, irr.base) if x)
    h = shortest / _POINTS
    s = np.arange(irr.position - 0.5 * irr.length - 2 * h,
                  irr.position + 0.5 * irr.length + 3 * h, h)
    rails = defect_rails(s, shape=irr.shape, amplitude=irr.amplitude, length=irr.length,
                         position=irr.position, rail=irr.rail, plane="lateral",
                         rounding=irr.rounding, base=irr.base)[:, :2]
    curv = np.abs(np.diff(rails, 2, axis=0)).max(axis=1) / (h * h)
    i = int(np.argmax(curv))
    return float(curv[i]), float(s[i + 1])


def irregularity_curvature(irr) -> tuple[float, float] | None:
    """The largest plan curvature an irregularity gives one of its rails [1/m], and the track
    position where [m]; None for a type or plane that is not checked (module docstring)."""
    if irr.type == "sinusoid":
        return _sinusoid(irr)
    if irr.type == "defect":
        return _defect(irr)
    return None


#: the fields that make an irregularity sharper, per type (for the message)
_SHARPNESS = {"sinusoid": "a longer wavelength (and fade_in)",
              "defect": "a longer length (base for cosine and gauge, rounding for kink and "
                        "cusp)"}


def curvature_warnings(case, source: str | None = None, lines=None,
                       prefix: tuple = ("track", "irregularities")) -> list[str]:
    """One line per irregularity of ``case`` that bends a rail tighter than
    :data:`MIN_RADIUS`, as ``file[:line]: track.irregularities.N.amplitude: ...``. ``lines``:
    the case file's line map (:func:`railforce.case.yamlio.line_of`), when the caller has it."""
    from railforce.case.yamlio import line_of

    out = []
    file = source if source is not None else getattr(case, "source", "<dict>")
    for n, irr in enumerate(case.track.irregularities):
        found = irregularity_curvature(irr)
        if found is None or found[0] * MIN_RADIUS <= 1.0:
            continue
        kappa, where = found
        what = (f"the {irr.shape} defect" if irr.type == "defect"
                else "the lateral sinusoid")
        path = (*prefix, n, "amplitude")
        out.append(str(Problem(
            file, line_of(lines, path), ".".join(str(p) for p in path),
            f"{what} ({irr.amplitude * 1e3:.6g} mm) bends its rail to a curvature of "
            f"{kappa:.3g} 1/m (a radius of {1 / kappa:.3g} m) at s = {where:.2f} m, tighter "
            f"than the {MIN_RADIUS:.0f} m radius the model is made for (docs/track.md §7 "
            "refuses a curve below it): the results near it rest on the model outside its "
            f"range; a smaller amplitude or {_SHARPNESS[irr.type]} stays inside (a cosine "
            "bump's curvature is amplitude / 2 x (pi / ramp)^2)")))
    return out
