"""Exit codes (docs/outputs.md, "Exit codes"): a violated verdict under --fail-on-violation is
4, never 2, the code click gives a usage error (a mistyped option), so a script can tell "the
car derails" from "the command was mistyped"; 3 stays "not answered" (undetermined)."""

from __future__ import annotations

import yaml
from test_evaluated_stretch import DIP, _case
from typer.testing import CliRunner

from railforce.cli import EXIT_UNDETERMINED, EXIT_VIOLATED, app

runner = CliRunner()


def test_the_codes_are_distinct():
    assert len({0, 1, 2, EXIT_UNDETERMINED, EXIT_VIOLATED}) == 5


def test_a_usage_error_is_2(tmp_path):
    case = tmp_path / "dip.yaml"
    case.write_text(yaml.safe_dump(_case([DIP], speed="40 m/s")))
    res = runner.invoke(app, ["simulate", str(case), "--fail-on-violaton"])  # mistyped
    assert res.exit_code == 2


def test_a_violated_verdict_is_4_not_the_usage_error_code(tmp_path):
    """The 20 mm dip at 40 m/s lifts a wheel: violated (test_evaluated_stretch)."""
    case = tmp_path / "dip.yaml"
    case.write_text(yaml.safe_dump(_case([DIP], speed="40 m/s")))
    res = runner.invoke(app, ["simulate", str(case), "-q", "--fail-on-violation"])
    assert "FAIL" in res.output
    assert res.exit_code == EXIT_VIOLATED == 4, res.output
