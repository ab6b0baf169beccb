"""The climb's start, a contact angle of 45 deg on the flange, is one value: the climb
contact's flange threshold (railforce.climb.model.ClimbSetup.flange_angle, where the contact
switches a region to the flange's friction and counts its normal force as the directing
force). railforce climb's t_flange and animation, the vehicle's cross-sections (key instants)
and animations read it from there (docs/climb.md sections 3 and 7.6)."""

from __future__ import annotations

import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest


def test_the_threshold_is_the_contacts():
    from railforce.climb import section, vehicle
    from railforce.climb.model import ClimbSetup

    assert ClimbSetup().flange_angle == pytest.approx(math.radians(45.0))
    assert section.FLANGE_DEG == math.degrees(ClimbSetup().flange_angle)
    assert section.flange_deg() == section.FLANGE_DEG
    assert vehicle.FLANGE_ANGLE == ClimbSetup().flange_angle


def _run(setup):
    """A railforce climb run by hand: the right wheel's largest contact angle rises 30 -> 70
    deg over 41 rows (1 deg per 10 ms), the run derailed at its end."""
    n = 41
    ang = np.column_stack([np.full(n, math.radians(3.0)), np.radians(np.linspace(30, 70, n))])
    return SimpleNamespace(
        setup=setup, t=np.linspace(0.0, 0.4, n), angle=ang, derailed=True,
        yq=np.linspace(0.5, 1.5, n), lift=np.zeros((n, 2)), force=np.linspace(0, 1e5, n),
        Q=np.full((n, 2), 1e5), Y=np.zeros((n, 2)))


def test_climb_start_follows_the_setups_flange_angle():
    """railforce climb's t_flange (the climb's start, and its duration to the derailment) is
    where the flange first carries load at the setup's flange angle: 45 deg at 0.15 s with the
    default, 50 deg at 0.2 s when the setup says 50."""
    from dataclasses import replace

    from railforce.climb.experiment import animation_rows, detect_climb
    from railforce.climb.model import ClimbSetup

    default = detect_climb(_run(ClimbSetup()))
    assert default["t_flange"] == pytest.approx(0.15)
    assert default["climb_duration"] == pytest.approx(0.25)
    steep = ClimbSetup(flange_angle=math.radians(50.0))
    c = detect_climb(_run(steep))
    assert c["t_flange"] == pytest.approx(0.2)
    assert c["climb_duration"] == pytest.approx(0.2)
    # the animation starts shortly (a tenth of the rest) before the climb's start:
    # 0.2 - 0.1 x 0.2 = 0.18 s at 50 deg, 0.15 - 0.1 x 0.25 = 0.125 s at 45 deg
    t = _run(steep).t
    assert t[animation_rows(_run(steep), frames=5)[0]] == pytest.approx(0.18, abs=0.006)
    first = animation_rows(_run(replace(steep, flange_angle=math.radians(45.0))), frames=5)[0]
    assert t[first] == pytest.approx(0.125, abs=0.006)


def test_vehicle_key_instants_follow_the_contacts_threshold(monkeypatch):
    """The report's 'flange' instant of a wheel (its contact angle first at the threshold)
    and the vehicle animation's start move with ClimbSetup.flange_angle, not with a copy."""
    from railforce.climb import section
    from railforce.climb.model import ClimbSetup

    t = np.linspace(0.0, 0.4, 41)
    angle = np.radians(np.linspace(30, 70, 41))
    lift = np.linspace(0.0, 1e-3, 41)
    assert section.key_instants(angle, lift, False)[0] == (("flange",), 15)
    monkeypatch.setattr(ClimbSetup, "flange_angle", math.radians(50.0))
    assert section.key_instants(angle, lift, False)[0] == (("flange",), 20)
    assert t[section.animation_rows(t, angle, 5)[0]] == pytest.approx(0.18, abs=0.006)


def test_the_section_module_does_not_import_the_compiled_contact():
    """Reading the threshold lazily keeps `import railforce.climb.section` light (the report
    imports it for every run; the compiled contact is imported for a climb run's drawings):
    no import at the module's top level names railforce.climb.model (or its vehicle)."""
    import ast

    import railforce.climb.section as section

    tree = ast.parse(Path(section.__file__).read_text())
    top = [n for n in tree.body if isinstance(n, ast.Import | ast.ImportFrom)]
    names = [n.module for n in top if isinstance(n, ast.ImportFrom)] + [
        a.name for n in top if isinstance(n, ast.Import) for a in n.names]
    assert not [m for m in names if m and m.startswith(("railforce.climb", "railforce.contact"))]
