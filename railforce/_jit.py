"""numba's ``njit`` with railforce's options, or a stand-in where numba cannot be imported.

Every physical term of the model is written once, as a compiled scalar function (per wheel,
per wheelset, per track point) in :mod:`railforce.contact.wheel`,
:mod:`railforce.track.compiled` and :mod:`railforce.solver.rhs`. The integrator, the output
evaluation and the numpy-facing functions of :mod:`railforce.contact` and
:mod:`railforce.track` all call those functions. numba is a dependency of railforce; without
it the same functions run as plain Python (same results, much slower).

**The compiled cache.** numba keys the cache of a function on its own source file only, not
on the functions it calls in other files; after an update that changes a callee (say
``contact/wheel.py``) but not its caller (``solver/kernel.py``), the caller's cached machine
code would call the old callee with the old arguments: wrong results or a crash. railforce
therefore keeps its cache in a folder named by a digest of the sources of every compiled
module (:data:`COMPILED_MODULES`): any change of any of them starts a fresh cache. The folder is
``$RAILFORCE_CACHE_DIR`` if set, else ``$XDG_CACHE_HOME/railforce`` (``~/.cache/railforce``),
with one subfolder per digest; ``$NUMBA_CACHE_DIR``, if the user sets it, is respected as it is
(docs/performance.md).

This module imports numba: import it only from modules that are loaded when a model is built
or evaluated, so that ``railforce --help`` and ``railforce validate`` stay quick.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

__all__ = ["CACHE_DIR", "COMPILED_MODULES", "HAVE_NUMBA", "flat_arrays", "jit", "jit_inline",
           "jit_leaf", "view"]

#: The modules with compiled functions, relative to the package: their sources make the key of
#: the compiled cache.
COMPILED_MODULES = ("_jit.py", "contact/wheel.py", "contact/creep.py", "track/compiled.py",
                    "solver/rhs.py", "solver/kernel.py", "solver/integrators.py",
                    "climb/model.py", "contact/fastsim.py", "climb/vehicle.py")


def _cache_dir() -> str | None:
    """The cache folder of this version of the compiled sources, created; None if it cannot
    be (numba's own default is used then)."""
    root = Path(__file__).resolve().parent
    digest = hashlib.sha256()
    for name in COMPILED_MODULES:
        try:
            digest.update((root / name).read_bytes())
        except OSError:  # pragma: no cover - an incomplete installation
            return None
    base = os.environ.get("RAILFORCE_CACHE_DIR") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache"),
        "railforce")
    path = os.path.join(base, f"numba-{digest.hexdigest()[:16]}")
    try:
        os.makedirs(path, exist_ok=True)
    except OSError:  # pragma: no cover - no writable home: numba's default
        return None
    return path


try:
    import numba
    from numba import njit as _numba_njit

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - exercised only where numba is absent
    numba = None
    _numba_njit = None
    HAVE_NUMBA = False

#: Where the compiled functions are cached (None: numba's default, or no numba).
CACHE_DIR = None
if HAVE_NUMBA and not os.environ.get("NUMBA_CACHE_DIR"):
    CACHE_DIR = _cache_dir()
    if CACHE_DIR is not None:
        numba.config.CACHE_DIR = CACHE_DIR


def flat_arrays(*arrays):
    """Broadcast ``arrays`` together as floats: ``(shape, [contiguous 1-D copies])``, the
    inputs of a compiled loop over a numpy-facing function's arguments."""
    import numpy as np

    b = np.broadcast_arrays(*(np.asarray(a, float) for a in arrays))
    return b[0].shape, [np.ascontiguousarray(a).ravel() for a in b]


def jit(func):
    """Compile ``func`` with numba (cached on disk, GIL released, numpy's error model: a
    division by zero gives inf or nan as in numpy, no exception); plain Python without numba."""
    if _numba_njit is None:  # pragma: no cover
        return func
    return _numba_njit(cache=True, nogil=True, error_model="numpy")(func)


def jit_leaf(func):
    """:func:`jit` without numba's reference counting (its ``_nrt=False``), for the functions
    of the right-hand side that take arrays and allocate none.

    numba counts references to every array a compiled function receives: an atomic increment
    of each argument's counter on entry and a decrement on exit, which its pruning pass does
    not remove from functions with loops and several exits. ``case_eval`` receives about 50
    arrays (the :class:`~railforce.solver.rhs.Packed` namedtuple and its scratch), so one
    evaluation of the right-hand side made some 200 atomic operations: without them it takes
    1.2-1.4x less time (docs/performance.md, section 5). The arrays of these functions belong
    to their callers, which keep them alive; such a function must not create an array
    (``np.empty``) nor return one, which numba refuses to compile without its runtime.
    """
    if _numba_njit is None:  # pragma: no cover
        return func
    return _numba_njit(cache=True, nogil=True, error_model="numpy", _nrt=False)(func)


def jit_inline(func):
    """:func:`jit_leaf`, inlined into each of its callers by numba (``inline="always"``): for
    the functions of the right-hand side whose call costs more than their work or stands in
    LLVM's way: the views of the packed model (railforce.solver.rhs.arrays: a call that
    returns a tuple of views writes each view's 7-11 words to memory and reads them back), a
    wheel's creep forces, and a wheelset's contact, whose arguments case_eval copied for
    every call (docs/performance.md, section 5.6). In a caller with numba's reference counts
    the inlined code has them too. A call of an inlined function must have at most 30
    arguments (CPython passes more as one tuple, which numba does not inline)."""
    if _numba_njit is None:  # pragma: no cover
        return func
    return _numba_njit(cache=True, nogil=True, error_model="numpy", _nrt=False,
                       inline="always")(func)


if HAVE_NUMBA:
    from numba.core import cgutils, types
    from numba.core.imputils import impl_ret_borrowed
    from numba.extending import intrinsic
    from numba.np.arrayobj import make_array, populate_array

    @intrinsic
    def view(typingctx, buf, offset, shape):
        """``buf[offset:offset + prod(shape)].reshape(shape)`` for a contiguous 1-D ``buf``:
        a C-ordered view, made without numba's ``reshape``, which calls two helpers (a
        normalisation of the shape and a C function that checks it) on every call. The
        caller gives a shape that fits in ``buf``; nothing is checked."""
        if not (isinstance(buf, types.Array) and buf.ndim == 1 and buf.layout in "CA"
                and isinstance(offset, types.Integer)
                and isinstance(shape, types.UniTuple)
                and isinstance(shape.dtype, types.Integer)):
            return None
        nd = shape.count
        out = types.Array(buf.dtype, nd, "C")

        def codegen(context, builder, sig, args):
            src = make_array(buf)(context, builder, args[0])
            dst = make_array(out)(context, builder)
            dims = [context.cast(builder, d, shape.dtype, types.intp)
                    for d in cgutils.unpack_tuple(builder, args[2], nd)]
            item = context.get_constant(types.intp, context.get_abi_sizeof(
                context.get_data_type(buf.dtype)))
            strides = [item] * nd
            for k in range(nd - 2, -1, -1):
                strides[k] = builder.mul(strides[k + 1], dims[k + 1])
            start = context.cast(builder, args[1], offset, types.intp)
            populate_array(dst, data=cgutils.gep_inbounds(builder, src.data, start),
                           shape=dims, strides=strides, itemsize=item,
                           meminfo=src.meminfo, parent=src.parent)
            return impl_ret_borrowed(context, builder, out, dst._getvalue())

        return out(buf, offset, shape), codegen
else:  # pragma: no cover - without numba
    def view(buf, offset, shape):
        """``buf[offset:offset + prod(shape)].reshape(shape)`` (see the compiled version)."""
        size = 1
        for d in shape:
            size *= int(d)
        return buf[int(offset):int(offset) + size].reshape(tuple(int(d) for d in shape))
