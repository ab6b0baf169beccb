"""With profile contact a wheel that moves inward against its rail past the contact tables'
range (a gauge widened by more than about 16 mm: each wheel 25 mm from its rail's nominal
place under a 50 mm widening) has its tread geometry continued linearly from the tables' last
rows (railforce.contact.wheel.table_row); on 1ce1c6b the result said nothing about it (a
SATISFIED verdict resting on extrapolated contact geometry). Now a warning names the wheels
and how far they went."""

from __future__ import annotations

import json

import pytest
import yaml
from test_batch import short_case
from typer.testing import CliRunner

from railforce.cli import app

runner = CliRunner()


def _gauge_case(amplitude: str) -> dict:
    case = short_case(distance="45 m", speed="20 m/s",
                      solver={"max_step": "2 ms", "output_step": "5 ms"})
    case["track"]["irregularities"] = [{"type": "defect", "shape": "gauge", "rail": "both",
                                        "amplitude": amplitude, "length": "10 m",
                                        "position": "20 m", "base": "3 m"}]
    return case


@pytest.mark.slow
def test_a_wheel_beyond_the_contact_tables_is_said(tmp_path):
    for amplitude, expect in (("50 mm", True), ("10 mm", False)):
        path = tmp_path / f"gauge-{amplitude.split()[0]}.yaml"
        path.write_text(yaml.safe_dump(_gauge_case(amplitude)))
        out = tmp_path / f"out-{amplitude.split()[0]}"
        res = runner.invoke(app, ["simulate", str(path), "--out", str(out), "-q"])
        assert res.exit_code == 0, res.output
        warnings = json.loads((out / "summary.json").read_text())["warnings"]
        said = [w for w in warnings if "past the contact tables' -16 mm" in w]
        assert bool(said) == expect, warnings
        if expect:
            assert "ws1 left (-25.0 mm)" in said[0] and "ws4 right" in said[0]
