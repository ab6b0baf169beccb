"""The units in the command line's help and tables are shown: rich read "[mm]", "[kN]",
"[mrad]" in a help text or a table header as a style tag and dropped it, so on 1ce1c6b
``railforce conicity --help`` said "Track gauge , at --gauge-depth ..." and "Smallest
amplitude .", the simulate and batch tables "frame force" without "[kN]", the conicity table
"amplitude" without "[mm]" and the critical table the searched value without its unit."""

from __future__ import annotations

import re

from typer.testing import CliRunner

from railforce.cli import app

runner = CliRunner()


def _flat(text: str) -> str:
    return re.sub(r"[\s│]+", " ", text)


def test_help_texts_keep_their_units():
    text = _flat(runner.invoke(app, ["conicity", "--help"], env={"COLUMNS": "200"}).output)
    assert "Track gauge [mm], at --gauge-depth" in text
    assert "Smallest amplitude [mm]" in text
    text = _flat(runner.invoke(app, ["climb", "--help"], env={"COLUMNS": "200"}).output)
    assert "Angles of attack [mrad]" in text and "lateral force [kN/s]" in text
    assert "Forward speed [m/s]" in text and "Back-to-back distance [mm]" in text


def test_the_conicity_table_keeps_its_units():
    res = runner.invoke(app, ["conicity", "S1002", "60E1", "--inclination", "1:40",
                              "--from", "1", "--to", "2", "--step", "1"],
                        env={"COLUMNS": "200"})
    assert res.exit_code == 0, res.output
    assert "amplitude [mm]" in res.output and "wavelength [m]" in res.output
