"""A lateral irregularity that bends its rail tighter than the model's 100 m radius is named
(docs/track.md, "Curvature of an irregularity"; railforce/track/curvature.py).

On b6a362c a design curve below 100 m radius was refused (docs/track.md §7), but a 10 mm
cosine defect over 4 m, which bends its rails to an 81 m radius, ran without a word. Now
'railforce validate' and the run's warnings (summary.json, the command line) name the file,
the line where known, the field, the curvature and the radius; the case still runs.
"""

from __future__ import annotations

import json
import math

import pytest
import yaml
from typer.testing import CliRunner

from railforce.case import resolve_case
from railforce.cli import app
from railforce.track.curvature import MIN_RADIUS, curvature_warnings, irregularity_curvature

runner = CliRunner()


def _case(irregularities, **extra):
    return {"title": "sharp defect", "vehicle": {"preset": "dpkr2"},
            "track": {"gauge": "1520 mm", "flange_clearance": {"left": "7 mm", "right": "7 mm"},
                      "rail_lateral_stiffness": "30 MN/m", "rail_lateral_damping": "30 kN s/m",
                      "irregularities": irregularities},
            "speed": "20 m/s", "distance": extra.pop("distance", "60 m"),
            "contact": {"model": "conicity", "creep_law": "paper", "saturation": "polach"},
            "solver": {"max_step": "5 ms", "output_step": "5 ms"}, **extra}


def _cosine(amplitude="10 mm", length="4 m", plane="lateral", shape="cosine"):
    return {"type": "defect", "shape": shape, "plane": plane, "rail": "both",
            "amplitude": amplitude, "length": length, "position": "20 m"}


def test_a_cosine_bump_has_the_curvature_of_its_formula():
    # a / 2 (pi / base)^2, base = length / 2 = 2 m: 0.005 x 2.467 = 0.01234 1/m (81 m)
    irr = resolve_case(_case([_cosine()])).track.irregularities[0]
    kappa, where = irregularity_curvature(irr)
    assert kappa == pytest.approx(0.010 / 2 * (math.pi / 2.0) ** 2, rel=2e-3)
    assert where == pytest.approx(18.0, abs=0.05) or where == pytest.approx(22.0, abs=0.05) \
        or where == pytest.approx(20.0, abs=0.05)


def test_a_sinusoid_is_at_least_its_steady_curvature_and_vertical_ones_are_not_checked():
    sine = {"type": "sinusoid", "plane": "lateral", "rail": "both", "amplitude": "6 mm",
            "wavelength": "15 m", "start": "20 m", "fade_in": "30 m"}
    case = resolve_case(_case([sine, {**sine, "rail": "left", "plane": "vertical"}],
                              distance="150 m"))
    lateral, vertical = case.track.irregularities
    (dip,) = resolve_case(_case([_cosine(plane="vertical")])).track.irregularities
    steady = 0.006 * (2 * math.pi / 15.0) ** 2
    kappa, _ = irregularity_curvature(lateral)
    assert steady * (1 - 1e-3) <= kappa <= steady * 1.3
    assert irregularity_curvature(vertical) is None and irregularity_curvature(dip) is None
    assert curvature_warnings(case) == []  # 950 m: inside the range


def test_only_a_defect_tighter_than_100_m_is_named():
    inside = resolve_case(_case([_cosine("8 mm")]))    # 8 mm over 4 m: 101 m
    assert curvature_warnings(inside) == []
    sharp = resolve_case(_case([_cosine("8 mm"), _cosine()]))
    (line,) = curvature_warnings(sharp, "case.yaml")
    assert line.startswith("case.yaml: track.irregularities.1.amplitude: ")
    assert "radius of 81.1 m" in line and f"{MIN_RADIUS:.0f} m radius" in line


def test_validate_names_file_line_and_field_and_the_run_warns(tmp_path):
    path = tmp_path / "sharp.yaml"
    path.write_text(yaml.safe_dump(_case([_cosine()]), sort_keys=False))
    line = next(n for n, text in enumerate(path.read_text().splitlines(), 1)
                if text.strip().startswith("amplitude:"))
    res = runner.invoke(app, ["validate", str(path)])
    assert res.exit_code == 0, res.output   # it runs: a warning, not a refusal
    assert "OK" in res.output
    assert f"{path}:{line}: track.irregularities.0.amplitude:" in res.output.replace("\n", "")
    out = tmp_path / "o"
    res = runner.invoke(app, ["simulate", str(path), "-q", "--out", str(out),
                              "--no-histories"])
    assert res.exit_code == 0, res.output
    warnings = json.loads((out / "summary.json").read_text())["warnings"]
    assert any("track.irregularities.0.amplitude" in w and "radius of 81.1 m" in w
               and str(path) in w for w in warnings)
