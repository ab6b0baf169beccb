"""The compiled cache is keyed on the sources of every compiled module (railforce/_jit.py):
numba keys a function's cache on its own file only, so a changed callee in another file must
start a fresh cache, not run stale machine code."""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("numba")

ROOT = Path(__file__).resolve().parents[1] / "railforce"


def test_the_cache_folder_is_named_by_a_digest_of_every_compiled_source():
    from railforce import _jit

    if os.environ.get("NUMBA_CACHE_DIR"):
        pytest.skip("the user's NUMBA_CACHE_DIR is respected as it is")
    digest = hashlib.sha256()
    for name in ("_jit.py", "contact/wheel.py", "contact/creep.py", "track/compiled.py",
                 "solver/rhs.py", "solver/kernel.py", "solver/integrators.py",
                 "climb/model.py", "contact/fastsim.py", "climb/vehicle.py"):
        digest.update((ROOT / name).read_bytes())
    assert _jit.CACHE_DIR.endswith(f"numba-{digest.hexdigest()[:16]}")
    import numba

    assert numba.config.CACHE_DIR == _jit.CACHE_DIR
    # every module with compiled functions is part of the key
    compiled = {str(p.relative_to(ROOT)) for p in ROOT.rglob("*.py")
                if "from railforce._jit import" in p.read_text(encoding="utf-8")}
    assert compiled <= set(_jit.COMPILED_MODULES)


def test_railforce_cache_dir_chooses_the_base(tmp_path):
    env = dict(os.environ, RAILFORCE_CACHE_DIR=str(tmp_path))
    env.pop("NUMBA_CACHE_DIR", None)
    out = subprocess.run([sys.executable, "-c", "import railforce._jit as j; print(j.CACHE_DIR)"],
                         capture_output=True, text=True, env=env, check=True).stdout.strip()
    assert out.startswith(str(tmp_path)) and Path(out).is_dir()
