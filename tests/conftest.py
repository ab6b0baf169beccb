"""Shared fixtures: case dictionaries built from the paper's sample, vehicles for validation."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
SAMPLES = ROOT / "samples"
DATA = Path(__file__).resolve().parent / "data"


def paper_case(**changes) -> dict:
    """The paper's case (samples/dpkr2-straight.yaml) as a dict, with top-level changes.

    ``track_irregularities=[...]`` replaces the irregularity list; other keyword arguments
    replace top-level keys (``speed="10 m/s"``, ``distance="100 m"``).
    """
    data = yaml.safe_load((SAMPLES / "dpkr2-straight.yaml").read_text())
    data = copy.deepcopy(data)
    if "track_irregularities" in changes:
        data["track"]["irregularities"] = changes.pop("track_irregularities")
    for key, value in changes.items():
        if isinstance(value, dict) and isinstance(data.get(key), dict):
            data[key] = {**data[key], **value}
        else:
            data[key] = value
    return data


def lateral_sinusoid(amplitude="6 mm", wavelength="15 m", start="10 m", fade_in="15 m",
                     rail="both", plane="lateral", phase="0 deg"):
    return {"type": "sinusoid", "plane": plane, "rail": rail, "amplitude": amplitude,
            "wavelength": wavelength, "phase": phase, "start": start, "fade_in": fade_in}


@pytest.fixture
def resolve():
    """Resolve a case dict against the samples folder (presets by name work from anywhere)."""
    from railforce.case import resolve_case

    def _resolve(data, base_dir=SAMPLES):
        return resolve_case(data, base_dir=base_dir)

    return _resolve


@pytest.fixture
def lowered_crown(monkeypatch):
    """The climb contact's rails with their crown lowered by 28.5 mm: the new GOST flange's
    tip is then 0.3 mm below it at rest, so the first flange contact of a lateral sinusoid
    lifts it over and a run derails within metres (docs/climb.md 7)."""
    import railforce.climb.vehicle as cv

    orig = cv._pair_arrays

    def lowered(prepared):
        w, r, meta, sizes, h = orig(prepared)
        meta = meta.copy()
        meta[cv._M_CROWN] -= 0.0285
        return w, r, meta, sizes, h

    monkeypatch.setattr(cv, "_pair_arrays", lowered)
