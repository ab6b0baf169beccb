"""The ``railforce`` command line: a thin typer + rich layer over the library.

Each command parses its options and hands over to one library call. A user's mistake (any
:class:`~railforce.errors.RailforceError`) is printed as ``file:line: field.path: message``
lines with exit code 1, never as a traceback; wrap a new command in :func:`user_errors` to get
that behaviour.
"""

from __future__ import annotations

import functools
import json
from collections.abc import Callable
from enum import StrEnum
from pathlib import Path
from typing import Annotated, Any, TypeVar

import typer
from rich.console import Console
from rich.text import Text

from railforce import __version__
from railforce.errors import CaseError, RailforceError

app = typer.Typer(
    name="railforce",
    help="Open, auditable rail-vehicle dynamics for forensic derailment analysis.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_show_locals=False,
)

F = TypeVar("F", bound=Callable[..., Any])


def _out() -> Console:
    import sys

    # tables stay readable when the output goes to a file or a pipe (rich assumes 80 columns)
    return Console(soft_wrap=True, highlight=False,
                   width=None if sys.stdout.isatty() else 140)


def _err() -> Console:
    return Console(stderr=True, soft_wrap=True, highlight=False)


def print_error(error: RailforceError) -> None:
    """Print a user error to stderr: every problem of a CaseError on its own line."""
    console = _err()
    if isinstance(error, CaseError):
        for problem in error.problems:
            where = problem.file if problem.line is None else f"{problem.file}:{problem.line}"
            console.print(Text.assemble(
                (f"{where}:", "bold"),
                f" {problem.path}:" if problem.path else "",
                " ", (problem.message, "red")))
    else:
        console.print(Text.assemble(("error: ", "bold red"), str(error)))


#: Exit codes (docs/outputs.md, "Exit codes"): 0 done, 1 a user error (bad input, an output
#: that cannot be written), 2 a usage error (click's: an unknown option, a missing argument;
#: an existing output without --force), 3 an answer that is not given (an undetermined
#: verdict or search, failed runs), 4 a violated verdict with --fail-on-violation. 2 is
#: click's own code for usage errors, so a violation must not use it.
EXIT_USER_ERROR = 1
EXIT_UNDETERMINED = 3
EXIT_VIOLATED = 4


def user_errors(func: F) -> F:
    """Decorator for commands: a RailforceError becomes its message and exit code 1."""

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return func(*args, **kwargs)
        except RailforceError as error:
            print_error(error)
            raise typer.Exit(code=1) from None

    return wrapper  # type: ignore[return-value]


def _version(value: bool) -> None:
    if value:
        typer.echo(f"railforce {__version__}")
        raise typer.Exit()


@app.callback()
def _main(
    version: Annotated[bool, typer.Option(
        "--version", callback=_version, is_eager=True,
        help="Print the railforce version and exit.")] = False,
) -> None:
    """Open, auditable rail-vehicle dynamics for forensic derailment analysis."""


@app.command()
def validate(
    files: Annotated[list[Path], typer.Argument(
        help="Case or sweep files (YAML) to check, with their vehicle files.",
        show_default=False)],
    vehicle: Annotated[bool, typer.Option(
        "--vehicle", help="The files are vehicle files, not case files.")] = False,
    max_cases: Annotated[int, typer.Option(
        "--max-cases", min=1, help="A sweep of more cases is refused with its count, as "
                                   "'railforce batch' does.")] = 5000,
) -> None:
    """Check case or sweep files without simulating: print OK and the hash, or every problem.

    A file with a top-level 'base' or 'cases' is a sweep file: its cases are counted, then
    expanded and every case it generates is checked, as 'railforce batch' would. A case on
    profile contact also gets its contact tables' geometry computed (cached for the run), so
    profiles that do not fit the track (a wheelset too wide for its gauge) fail here.
    """
    from railforce.case import load_case, load_vehicle_file
    from railforce.case.sweep import is_sweep_data, sweep_from_data
    from railforce.case.yamlio import read_yaml_file

    def check_profile_fit(cases):  # the simulation's modules only for profile cases
        from railforce.contact.tables import reads_profiles

        if any(reads_profiles(c) for c in cases):
            from railforce.simulation import check_profile_fit as check

            check(cases)

    bad = 0
    for path in files:
        notes: list[str] = []
        try:
            if vehicle:
                checked = load_vehicle_file(path)
                summary = f"vehicle {checked.name}, {len(checked.bodies)} bodies"
            else:
                doc = read_yaml_file(path)
                if is_sweep_data(doc.data):
                    plan = sweep_from_data(doc.data, base_dir=Path(path).parent,
                                           source=doc.source, lines=doc.lines,
                                           max_cases=max_cases)
                    check_profile_fit([c.case for c in plan.cases])
                    summary = (f"sweep {plan.title}, {len(plan.cases)} case"
                               f"{'s' * (len(plan.cases) != 1)}, sha256 {plan.sha256[:12]}")
                    from railforce.track.curvature import curvature_warnings

                    sharp = [(c, w) for c in plan.cases for w in curvature_warnings(c.case)]
                    if sharp:
                        c, w = sharp[0]
                        notes = [f"{len({id(c) for c, _ in sharp})} of {len(plan.cases)} "
                                 f"cases (the first: case {c.index}, {c.label or c.case.title})"
                                 f": {w}"]
                else:
                    resolved = load_case(path)
                    check_profile_fit([resolved])  # do its profiles fit its track?
                    summary = f"{resolved.title}, sha256 {resolved.sha256[:12]}"
                    from railforce.track.curvature import curvature_warnings

                    notes = curvature_warnings(resolved, str(path), doc.lines)
        except RailforceError as error:
            bad += 1
            count = len(error.problems) if isinstance(error, CaseError) else 1
            _err().print(Text.assemble(("FAIL", "bold red"),
                                       f" {path} ({count} problem{'s' * (count != 1)})"))
            # every problem line names its file, also for an error that is not a CaseError
            print_error(error if isinstance(error, CaseError)
                        else CaseError.single(str(path), str(error)))
        else:
            _out().print(Text.assemble(("OK", "bold green"), f" {path} ({summary})"))
            for note in notes:  # outside the model's range: it runs, and says so
                _err().print(Text.assemble(("warning: ", "bold yellow"), note))
    if bad:
        raise typer.Exit(code=1)


@app.command()
@user_errors
def schema(
    vehicle: Annotated[bool, typer.Option(
        "--vehicle", help="The schema of a vehicle file instead of a case file.")] = False,
) -> None:
    """Print the JSON Schema of a case file (or of a vehicle file) on stdout."""
    from railforce.case import case_json_schema, vehicle_json_schema

    document = vehicle_json_schema() if vehicle else case_json_schema()
    typer.echo(json.dumps(document, indent=2, ensure_ascii=False))


@app.command()
@user_errors
def criteria() -> None:
    """List the criteria railforce evaluates, in the order of summary.json and results.csv
    (the table of railforce.criteria.registry, docs/criteria.md)."""
    from rich.table import Table

    from railforce.criteria import registry

    table = Table(title="Criteria (railforce.criteria.registry)", title_justify="left")
    for col in ("criterion", "where", "test", "unit", "limit", "decides", "module"):
        table.add_column(col, no_wrap=col == "criterion")
    for c in registry.criteria():
        table.add_row(c.name, c.scope, f"value {c.comparison} limit", c.unit, c.limit,
                      "yes" if c.decides_verdict else "no (informative)",
                      c.module.rpartition(".")[2])
    _out().print(table)


def _maxima_table(summary: dict):
    from rich.table import Table

    title = f"{summary['case']['name']}  (maxima after the run-in"
    first = (summary.get("verdict") or {}).get("first_event")
    if first and first.get("kind") == "derailed":  # contact.model: climb: a violation
        title += f"; the wheel derailed at x = {first['x_m']:.2f} m: the simulation stopped there"
    elif first:
        title += (f"; the model left its range at x = {first['x_m']:.2f} m: values after it "
                  "describe nothing")
    table = Table(title=title + ")", title_justify="left")
    for col in ("wheelset", "frame force\n\\[kN]", "creep lateral\n\\[kN]",
                "creep longit.\n\\[kN]", "directing\n(simulated) \\[kN]", "Y/Q max\n(raw) [-]",
                "Q min\n(raw) \\[kN]"):
        table.add_column(col, justify="right")
    def num(v, digits):  # no sample counted (a run that ended before the run-in did): "-"
        return "-" if v is None else f"{v:.{digits}f}"

    for ws in summary["wheelsets"]:
        loads = [w["wheel_load_min_kN"] for w in ws["wheels"].values()
                 if w["wheel_load_min_kN"] is not None]
        table.add_row(f"{ws['name']} ({ws['position_in_bogie']})",
                      num(ws["frame_force_max_kN"], 2), num(ws["creep_force_lateral_max_kN"], 2),
                      num(ws["creep_force_longitudinal_max_kN"], 2),
                      num(ws["directing_force_max_kN"], 2), num(ws["y_q_max"], 3),
                      num(min(loads) if loads else None, 1))
    table.caption = ("raw: unfiltered samples; the criteria below are processed as EN 14363 "
                     "prescribes (20 Hz low-pass, 2 m window), so their values differ")
    return table


_STATE_TEXT = {"satisfied": "[green]pass[/green]", "violated": "[bold red]FAIL[/bold red]",
               "undetermined": "[bold yellow]UNDETERMINED[/bold yellow]"}


def _verdict_table(summary: dict):
    from rich.table import Table

    from railforce.criteria.result import state_of

    table = Table(title="Verdict: the governing wheel or axle of each criterion (sources and "
                        "inputs in summary.json)", title_justify="left")
    for col in ("criterion", "value", "limit", "margin", "result", "sources"):
        table.add_column(col, justify="left" if col == "criterion" else "right",
                         no_wrap=col == "criterion")
    for c in summary.get("criteria", []):
        scale, unit = (1e-3, " kN") if c["unit"] == "N" else (1.0, "")
        sources = ("confirmed" if all(s["confirmed"] for s in c["source"])
                   else "[yellow]UNCONFIRMED[/yellow]")
        value = (c.get("value_text") or "—" if c["value"] is None
                 else f"{c['value'] * scale:.3f}{unit}")
        margin = "—" if c["margin"] is None else f"{c['margin']:+.1%}"
        name = c["name"] if c.get("decides_verdict", True) else f"{c['name']} (informative)"
        table.add_row(name, value, f"{c['limit'] * scale:.3f}{unit}", margin,
                      _STATE_TEXT[state_of(c)], sources)
    return table


def _verdict_lines(summary: dict) -> list[Text]:
    """The run's verdict in words, with what it rests on (summary["verdict"])."""
    v = summary.get("verdict") or {}
    status = v.get("status")
    if status is None:
        return []
    style = {"satisfied": "bold green", "violated": "bold red",
             "undetermined": "bold yellow"}[status]
    lines = [Text.assemble(("verdict: ", "bold"), (status.upper(), style))]
    for reason in v.get("reasons", []):
        lines.append(Text("  - " + reason))
    st = v.get("evaluated_stretch") or {}
    if st:
        lines.append(Text(f"  evaluated: leading wheelset from x = {st['from_x_m']:.2f} m to "
                          f"{st['to_x_m']:.2f} m"))
    a = v.get("assumptions") or {}
    if a:
        lines.append(Text(f"  rests on: creep law {a['creep_law']}, saturation "
                          f"{a['saturation']}; {a['parameters_assumed']} of the vehicle's "
                          f"{a['parameters_total']} values assumed (not measured or published)"))
        prof = a.get("profiles")
        if prof:
            worn = ", ".join(f"{k} {v}" for k, v in {**prof["wheels"], **prof["rails"]}.items())
            incl = prof["inclination"]
            lines.append(Text(
                f"  contact from profiles: {prof['wheel']} on {prof['rail']}"
                + (f" (also {worn})" if worn else "")
                + (f", inclination 1:{1 / incl:.0f}" if incl > 0 else ", no inclination")
                + ("; railforce's default for the gauge, not the case's wheels and rails"
                   if prof["default_for_gauge"] else "")
                + ("; flange creep by FASTSIM with its spin"
                   if prof.get("flange_creep", "fastsim") == "fastsim"
                   else "; flange creep by Kalker and Polach without spin")))
        elif a.get("contact_model") == "conicity":
            lines.append(Text("  contact: the article's conicity model (tread and flange-side "
                              "conicity of the vehicle file)"))
        if "eq20" in a:
            lines.append(Text(f"  friction: tread {a['friction_tread']:g}, flange "
                              f"{a['friction_flange']:g}; Eq. (20): xi {a['eq20']['xi']:g}, "
                              f"b3 {a['eq20']['frame_force_arm_m'] * 1e3:g} mm"))
    return lines


class ReportLanguage(StrEnum):
    """Languages of the PDF report."""

    en = "en"
    uk = "uk"


@app.command()
@user_errors
def simulate(
    case: Annotated[Path, typer.Argument(help="Case file (YAML).", show_default=False)],
    out: Annotated[Path | None, typer.Option(
        "--out", "-o", help="Folder for summary.json, histories.csv and the resolved case.")]
    = None,
    force: Annotated[bool, typer.Option(
        "--force", help="Replace the output folder if it exists.")] = False,
    histories: Annotated[bool, typer.Option(
        "--histories/--no-histories",
        help="Write the time histories (default: as the case's output.histories says).")]
    = None,  # type: ignore[assignment]
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="No progress bar.")] = False,
    fail_on_violation: Annotated[bool, typer.Option(
        "--fail-on-violation",
        help="Exit with code 4 when a criterion is violated and 3 when the verdict is "
             "undetermined (for scripts; 2 is a usage error, docs/outputs.md 'Exit codes'); "
             "without it a completed analysis exits 0 whatever the verdict.")] = False,
    report: Annotated[Path | None, typer.Option(
        "--report", help="Also write the PDF report of the result (see 'railforce report').")]
    = None,
    lang: Annotated[ReportLanguage, typer.Option(
        "--lang", help="Language of the --report PDF: en or uk.")] = ReportLanguage.en,
) -> None:
    """Simulate a case: frame, creep and directing forces, Y/Q and the criteria.

    Every output path is checked before the run (docs/outputs.md); --force replaces only a
    result folder railforce wrote (its manifest.json lists every file in it).
    """
    from railforce.case import load_case

    resolved = load_case(case)
    with _claim_outputs(out, report, force):
        _simulate_claimed(resolved, case, out=out, force=force, histories=histories,
                          quiet=quiet, fail_on_violation=fail_on_violation, report=report,
                          lang=lang)


def _exists(error: Exception, option: str) -> typer.BadParameter:
    """An output that exists without --force: a usage error (exit 2), as before 0.3."""
    text = str(error)
    return typer.BadParameter(text.split(": ", 1)[1] if text.startswith(option) else text,
                              param_hint=option)


def _claim_outputs(out: Path | None, report: Path | None, force: bool):
    """Check every output path of ``simulate`` before the run and claim ``--out`` (an
    :class:`~railforce.outputs.OutputError`, exit 1, if one cannot be written or replaced)."""
    import contextlib

    from railforce.errors import CaseError
    from railforce.outputs import OutputExists, check_output_file, prepare_folder

    if out is not None and report is not None and report.absolute() == out.absolute():
        raise CaseError.single("--report", f"{report} is also the --out folder; give the PDF "
                               f"another name, e.g. {out / 'report.pdf'}")
    try:
        claim = (prepare_folder(out, force=force, option="--out") if out is not None
                 else contextlib.nullcontext())
    except OutputExists as error:
        raise _exists(error, "--out") from None
    try:
        if report is not None:
            check_output_file(report, force=force, option="--report")
    except BaseException as error:
        if out is not None:
            claim.release()
        if isinstance(error, OutputExists):
            raise _exists(error, "--report") from None
        raise
    for note in getattr(claim, "notes", []):
        _err().print(Text.assemble(("note: ", "bold"), note))
    return claim


def _save_elsewhere(result, out: Path | None, histories: bool) -> Path | None:
    """Write ``result`` where it can be written when its folder cannot: beside ``out``, then
    in the temporary folder. Returns the folder, or None if nothing could be written."""
    import os
    import tempfile
    import time

    stamp = f"{time.strftime('%Y%m%dT%H%M%S')}-{os.getpid()}"
    name = out.name if out is not None else "result"
    places = ([out.parent / f"{name}.unsaved-{stamp}"] if out is not None else [])
    places.append(Path(tempfile.gettempdir()) / f"railforce-unsaved-{name}-{stamp}")
    for place in places:
        try:
            return result.write(place, histories=histories)
        except Exception:  # noqa: BLE001 - try the next place; the caller reports the failure
            continue
    return None


def _write_result(result, out: Path, *, force: bool, histories: bool) -> None:
    """``result.write`` into ``out``; if that fails after the simulation (a full disk, the
    folder gone), the result is saved elsewhere or printed, never lost, and the exit is 1."""
    try:
        result.write(out, force=force, histories=histories)
    except Exception as error:
        reason = (f"{type(error).__name__}: {error}"
                  if not isinstance(error, OSError | RailforceError) else str(error))
        saved = _save_elsewhere(result, out, histories)
        console = _err()
        console.print(Text.assemble(("error: ", "bold red"),
                                    f"the simulation succeeded but {out} could not be written: "
                                    f"{reason}"))
        if saved is not None:
            console.print(Text.assemble(("saved: ", "bold yellow"),
                                        f"the complete result is in {saved} (with its "
                                        "manifest); move it where you want it"))
        else:
            console.print(Text.assemble(("not saved: ", "bold red"), "the result could not be "
                                        "written anywhere; its summary.json follows on stdout"))
            typer.echo(json.dumps(result.summary, indent=2, default=str))
        raise typer.Exit(code=1) from None


def _simulate_claimed(resolved, case: Path, *, out: Path | None, force: bool,
                      histories: bool | None, quiet: bool, fail_on_violation: bool,
                      report: Path | None, lang: ReportLanguage) -> None:
    from rich.progress import BarColumn, Progress, TimeRemainingColumn

    from railforce.simulation import simulate as run

    console = _out()
    if quiet:
        result = run(resolved)
    else:
        with Progress("[progress.description]{task.description}", BarColumn(),
                      "[progress.percentage]{task.percentage:>3.0f}%", TimeRemainingColumn(),
                      console=_err(), transient=True) as bar:
            task = bar.add_task("simulating", total=1.0)
            result = run(resolved, progress=lambda k, n: bar.update(task, completed=k / n))
    console.print(_maxima_table(result.summary))
    console.print(_verdict_table(result.summary))
    for line in _verdict_lines(result.summary):
        console.print(line)
    for warning in result.summary["warnings"]:
        _err().print(Text.assemble(("warning: ", "bold yellow"), warning))
    keep = False
    if out is not None:
        keep = resolved.output.histories if histories is None else histories
        _write_result(result, out, force=force, histories=keep)
        console.print(f"wrote {out}/summary.json" + (" and histories.csv" if keep else "")
                      + " and manifest.json")
    if report is not None:
        import shlex
        import tempfile

        command = shlex.join(["railforce", "simulate", str(case)]
                             + (["--out", str(out)] if out is not None else [])
                             + ["--report", str(report), "--lang", _lang_code(lang)])
        if keep:
            _write_report(out, report, _lang_code(lang), command, case_file=str(case))
        else:  # the report reads a result folder: one with the histories, for the report only
            with tempfile.TemporaryDirectory(prefix="railforce-report-") as tmp:
                folder = result.write(Path(tmp) / "result", histories=True, animation=False)
                try:
                    _write_report(folder, report, _lang_code(lang), command,
                                  case_file=str(case))
                except BaseException:
                    if out is None:  # the temporary folder was the only copy of the result
                        saved = _save_elsewhere(result, None, True)
                        _err().print(Text.assemble(
                            ("saved: ", "bold yellow"),
                            f"the report failed; the result is kept in {saved}" if saved else
                            "the report failed and the result could not be saved"))
                    raise
        if out is not None and report.absolute().parent == out.absolute():
            from railforce.outputs import add_to_manifest

            add_to_manifest(out, [report.name])  # railforce wrote it there: --force may replace it
    if fail_on_violation:
        status = (result.summary.get("verdict") or {}).get("status")
        if status == "violated":
            raise typer.Exit(code=EXIT_VIOLATED)
        if status == "undetermined":
            raise typer.Exit(code=EXIT_UNDETERMINED)


# -- report (railforce.report) -------------------------------------------------------------

def _lang_code(lang: ReportLanguage | str) -> str:
    return lang.value if isinstance(lang, ReportLanguage) else str(lang)


def _write_report(folder: Path, pdf: Path, lang: str, command: str,
                  case_file: str | None = None, allow_modified: bool = False) -> None:
    from railforce.report import render_report

    info = render_report(folder, pdf, lang=lang, command=command, case_file=case_file,
                         allow_modified=allow_modified)
    _out().print(f"wrote {pdf} ({info.pages} pages, {lang}, {info.seconds:.1f} s)")
    for url in info.refused:
        _err().print(Text.assemble(("warning: ", "bold yellow"),
                                   f"the report refused to load {url}"))
    for warning in info.warnings:
        _err().print(Text.assemble(("warning: ", "bold yellow"), warning))


@app.command()
@user_errors
def report(
    folder: Annotated[Path, typer.Argument(
        help="Result folder of 'railforce simulate --out', 'railforce batch --out' or "
             "'railforce critical --out'.", show_default=False)],
    out: Annotated[Path, typer.Option(
        "--out", "-o", help="The PDF to write.", show_default=False)],
    lang: Annotated[ReportLanguage, typer.Option(
        "--lang", help="Language of every fixed text and of the numbers: en or uk.")]
    = ReportLanguage.en,
    force: Annotated[bool, typer.Option(
        "--force", help="Replace the PDF if it exists.")] = False,
    allow_modified: Annotated[bool, typer.Option(
        "--allow-modified", help="Report on a folder whose files changed since railforce wrote "
                                 "them, or that has no manifest.json: the PDF's first page then "
                                 "names what changed. Without it such a folder is refused.")]
    = False,
) -> None:
    """Write the expert's PDF report of a result folder (verdict first, then the evidence).

    The folder's manifest.json is verified first: a file changed, cut or missing since
    railforce wrote it is a refusal (exit 1) unless --allow-modified (docs/report.md).
    """
    import shlex

    from railforce.outputs import OutputExists, check_output_file

    try:
        check_output_file(out, force=force, option="--out")
    except OutputExists as error:
        raise _exists(error, "--out") from None
    code = _lang_code(lang)
    command = shlex.join(["railforce", "report", str(folder), "--out", str(out),
                          "--lang", code] + (["--allow-modified"] if allow_modified else []))
    _write_report(folder, out, code, command, allow_modified=allow_modified)


# -- batch and critical (railforce.batch) --------------------------------------------------

def _batch_progress(quiet: bool, what: str):
    """A rich progress bar (cases done, rate, ETA) and the callback that drives it."""
    import contextlib

    from rich.progress import (
        BarColumn,
        Progress,
        ProgressColumn,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    class _Rate(ProgressColumn):
        def render(self, task):
            return Text(f"{task.speed * 60:.1f} cases/min" if task.speed else "- cases/min")

    if quiet:
        return contextlib.nullcontext(), None
    bar = Progress(TextColumn("[progress.description]{task.description}"), BarColumn(),
                   TextColumn("{task.completed:.0f}/{task.total:.0f} cases"), _Rate(),
                   TimeElapsedColumn(), TextColumn("ETA"), TimeRemainingColumn(),
                   console=_err(), transient=False)
    task = bar.add_task(what, total=1)

    def update(done: float, total: int, note: str) -> None:
        bar.update(task, completed=done, total=max(total, 1))

    return bar, update


def _executor_for(workers: int | None, scheduler: str | None):
    from railforce.batch import make_executor

    return make_executor(workers, scheduler)


_STATE_STYLE = {"satisfied": "[green]satisfied[/green]",
                "violated": "[bold red]violated[/bold red]",
                "undetermined": "[bold yellow]undetermined[/bold yellow]",
                "not_evaluated": "not evaluated"}


def _flags(row: dict) -> str:
    """The validity flags of a table row or evaluation, short."""
    out = []
    if row.get("creep_above_friction") is True:
        ratio = row.get("creep_to_friction_max")
        out.append("creep > mu Q" + (f" ({ratio:.3g}x)" if isinstance(ratio, float) else ""))
    kind = row.get("first_event.kind", row.get("first_event_kind"))
    if kind:
        x = row.get("first_event.x_m", row.get("first_event_x_m"))
        out.append(f"{kind}" + (f" at x = {x:.1f} m" if isinstance(x, int | float) else ""))
    start, end = row.get("evaluated_from_x_m"), row.get("evaluated_to_x_m")
    if isinstance(start, int | float) and isinstance(end, int | float):
        out.append(f"evaluated x = {start:.1f}-{end:.1f} m")
    return "; ".join(out)


def _batch_table(run) -> Any:
    from rich.table import Table

    table = Table(title=f"{run.manifest['title']}  ({run.manifest['counts']['done']} of "
                        f"{run.manifest['counts']['total']} cases done; maxima over the "
                        "wheelsets)", title_justify="left")
    for col in ("#", "case", "status", "frame force\n\\[kN]", "creep lateral\n\\[kN]",
                "directing\n\\[kN]", "Y/Q\n[-]", "verdict", "validity"):
        table.add_column(col, justify="left" if col in ("case", "verdict", "validity")
                         else "right")
    for row in run.rows:
        ws = sorted({k.split(".")[0] for k in row if k.endswith(".frame_force_max_kN")})

        def most(field: str, row=row, ws=ws) -> str:
            values = [row.get(f"{w}.{field}") for w in ws]
            values = [v for v in values if v is not None]
            return f"{max(values):.2f}" if values else ""

        state = row.get("verdict")
        not_ok = [f"{k[:-len('.state')]} {v}" for k, v in row.items()
                  if k.endswith(".state") and v in ("violated", "undetermined")]
        verdict = "" if state is None else _STATE_STYLE.get(state, str(state))
        if not_ok:
            verdict += " " + ", ".join(not_ok)
        if state == "undetermined" and row.get("verdict_reasons") and not not_ok:
            verdict += f" ({str(row['verdict_reasons'])[:120]})"
        status = row["status"] if row["status"] != "failed" else "[bold red]failed[/bold red]"
        table.add_row(str(row["index"]), row["label"] or row["case_id"], status,
                      most("frame_force_max_kN"), most("creep_force_lateral_max_kN"),
                      most("directing_force_max_kN"), most("y_q_max"), verdict, _flags(row))
    return table


@app.command()
@user_errors
def batch(
    files: Annotated[list[Path], typer.Argument(
        help="A sweep file (YAML, see docs/batch.md), or case files.", show_default=False)],
    out: Annotated[Path | None, typer.Option(
        "--out", "-o", help="Batch folder: batch.json, results.csv, cases/, plots/ (required "
                            "unless --dry-run). An existing batch folder of the same sweep "
                            "is resumed.",
        show_default=False)] = None,
    histories: Annotated[bool, typer.Option(
        "--histories", help="Also write every case's histories.csv (large).")] = False,
    workers: Annotated[int | None, typer.Option(
        "--workers", "-j", min=1, help="Worker processes (1: run in this process; default: 2 "
                                       "on a machine with 2 or more cores).")] = None,
    scheduler: Annotated[str | None, typer.Option(
        "--scheduler", help="Send the chunks to a running Dask cluster, e.g. "
                            "tcp://10.0.0.5:8786 (pip install 'railforce[dask]').")] = None,
    memory: Annotated[str, typer.Option(
        "--memory", help="Memory bound of the chunks in flight, e.g. 2GiB, 500MB.")] = "2GiB",
    max_chunk: Annotated[int, typer.Option(
        "--max-chunk", min=1, help="Most cases integrated together in one chunk.")] = 16,
    max_cases: Annotated[int, typer.Option(
        "--max-cases", min=1, help="Refuse a sweep of more cases than this (counted before "
                                   "anything is expanded; every case is resolved and held in "
                                   "memory before the first runs).")] = 5000,
    new_sweep: Annotated[bool, typer.Option(
        "--new-sweep", help="Run a sweep that differs from the one the --out folder holds "
                            "(an extended or edited sweep): shared cases are reused, "
                            "batch.json records the sweep of every run.")] = False,
    retry_failed: Annotated[bool, typer.Option(
        "--retry-failed", help="Run the cases that failed in an earlier run again.")] = False,
    plots: Annotated[bool, typer.Option(
        "--plots/--no-plots", help="Draw the sweep plots (PNG and SVG).")] = True,
    dry_run: Annotated[bool, typer.Option(
        "--dry-run", help="Check the sweep and list its cases and chunks; run nothing.")]
    = False,
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="No progress bar.")] = False,
    fail_on_violation: Annotated[bool, typer.Option(
        "--fail-on-violation", help="Exit with code 4 when any case is violated, else 3 "
                                    "when any is undetermined or failed.")] = False,
) -> None:
    """Run many cases (a sweep, or case files) through the batched core; resumable.

    Exit code 0 when every case completed, 3 when some failed (each is recorded with its
    error in the table and in cases/<id>/error.json); with --fail-on-violation 4 when any
    case is violated, else 3 when any is undetermined or failed (docs/outputs.md).
    """
    from railforce.batch import parse_bytes, plan_chunks, run_batch
    from railforce.case.sweep import load_plan

    limit = parse_bytes(memory)
    plan = load_plan(files, max_cases=max_cases)
    console = _out()
    if dry_run:
        chunks = plan_chunks([c.case for c in plan.cases], workers=workers or 2,
                             memory_limit=limit, max_chunk=max_chunk)
        console.print(f"{plan.title}: {len(plan.cases)} cases in {len(chunks)} chunks "
                      f"(sweep sha256 {plan.sha256[:16]})")
        for c in plan.cases:
            console.print(f"  {c.index:4d}  {c.case_id}  {c.label or c.case.title}")
        for k, members in enumerate(chunks):
            shown = ", ".join(str(plan.cases[i].index) for i in members)
            console.print(f"  chunk {k}: cases {shown}")
        return
    if out is None:
        raise typer.BadParameter("give the batch folder", param_hint="--out")
    from railforce.outputs import check_location

    check_location(out, "--out", inside=True)  # an unwritable --out fails before the run
    executor = _executor_for(workers, scheduler)
    bar, update = _batch_progress(quiet, "batch")
    try:
        with bar:
            run = run_batch(plan, out, executor=executor, histories=histories,
                            retry_failed=retry_failed, memory_limit=limit,
                            max_chunk=max_chunk, plots=plots, progress=update,
                            new_sweep=new_sweep)
    finally:
        executor.close()
    console.print(_batch_table(run))
    console.print(f"computed {len(run.computed)}, reused {len(run.reused)} (done in an earlier "
                  f"run), failed {len(run.failed)}; {run.wall_time_s:.1f} s; "
                  f"{len(run.chunks)} chunk(s) on {executor.describe()['kind']} "
                  f"({executor.describe()['workers']} worker(s))")
    verdicts = run.manifest.get("verdicts", {})
    console.print("verdicts: " + ", ".join(f"{n} {k.replace('_', ' ')}"
                                           for k, n in verdicts.items() if n))
    for note in run.notes:
        _err().print(Text.assemble(("note: ", "bold yellow"), note))
    console.print(f"wrote {out}/results.csv, {out}/batch.json" +
                  (f", {out}/plots/ ({len(run.plots)} figures, PNG and SVG)" if run.plots
                   else ""))
    plot_error = run.manifest["runs"][-1].get("plot_error")
    if plot_error:
        _err().print(Text.assemble(("warning: ", "bold yellow"), f"no plots: {plot_error}"))
    if run.failed:
        _err().print(Text.assemble(("warning: ", "bold yellow"),
                                   f"{len(run.failed)} case(s) failed; their errors are in "
                                   "results.csv and cases/<id>/error.json (--retry-failed "
                                   "runs them again); they count as undetermined"))
    if fail_on_violation and any(r.get("verdict") == "violated" for r in run.rows):
        raise typer.Exit(code=EXIT_VIOLATED)  # the definite finding first
    if run.failed or (fail_on_violation and any(r.get("verdict") == "undetermined"
                                                for r in run.rows)):
        raise typer.Exit(code=EXIT_UNDETERMINED)


#: exit code of 'railforce critical' when its answer is undetermined (docs/batch.md)
CRITICAL_UNDETERMINED_EXIT = EXIT_UNDETERMINED


def _critical_answer(res, criterion: str, vary: str) -> Text:
    """The answer line of one criterion of ``railforce critical`` (``res``: the
    SearchResult, or one entry of its ``criteria`` as a namespace)."""
    u = res.unit if res.unit != "-" else ""
    if res.status == "bracketed":
        return Text.assemble(
            ("answer: ", "bold"), f"the first violation of {criterion} lies between "
            f"{vary} = {res.passing:.6g} {u} (satisfied) and {res.violating:.6g} {u} "
            f"(violated); bracket width {res.width:.3g} {u} <= tolerance "
            f"{res.tolerance:.3g} {u}, {res.iterations} iteration(s) after the scan")
    if res.status == "not_violated":
        return Text.assemble(("answer: ", "bold"), f"{criterion} is satisfied at every "
                             f"evaluated {vary} in {res.low:.6g}-{res.high:.6g} {u} "
                             f"({len(res.evaluations)} evaluations)")
    if res.status == "violated_at_low":
        return Text.assemble(("answer: ", "bold"), f"{criterion} is already violated "
                             f"at {vary} = {res.low:.6g} {u}")
    return Text.assemble(("answer: ", "bold red"), "undetermined: ", res.reason or "")


def _critical_validity(v: dict) -> Text | None:
    if v.get("creep_above_friction") or v.get("outside_model_range"):
        what = [w for w, on in (("creep forces above mu Q", v.get("creep_above_friction")),
                                ("runs outside the model's range",
                                 v.get("outside_model_range"))) if on]
        return Text.assemble(("warning: ", "bold yellow"), "the answer rests on "
                             + " and ".join(what) + " (see the notes)")
    return None


#: how the comparison with the derailment is shown (railforce.batch.search.compare_to_derailed)
_COMPARISON_STYLE = {"conservative": "[green]conservative[/green]",
                     "no_margin": "[bold red]NO MARGIN[/bold red]",
                     "not_conservative": "[bold red]NOT CONSERVATIVE[/bold red]",
                     "undetermined": "[bold yellow]undetermined[/bold yellow]"}


@app.command()
@user_errors
def critical(
    case: Annotated[Path, typer.Argument(help="The case file (track and vehicle).",
                                         show_default=False)],
    criterion: Annotated[list[str], typer.Option(
        "--criterion", "-c", metavar="CRITERION",
        help="The criterion, as in summary.json: one that 'railforce "
                                  "criteria' lists (derailment_yq_2m, wheel_unloading, ...), "
                                  "any, or derailed (contact.model: climb: the wheel "
                                  "actually derails in the simulation). Repeatable: every "
                                  "criterion is answered from one pool of runs; with "
                                  "derailed among them, how conservative each other one was.",
        show_default=False)],
    low: Annotated[str, typer.Option("--from", help="Lowest value, with its unit, e.g. "
                                                    "'10 m/s'.", show_default=False)],
    high: Annotated[str, typer.Option("--to", help="Highest value, e.g. '50 m/s'.",
                                      show_default=False)],
    vary: Annotated[str, typer.Option(
        "--vary", help="The parameter: speed, amplitude (every irregularity that has one), "
                       "wavelength, phase, or a dotted path as in sweep files.")] = "speed",
    tol: Annotated[str | None, typer.Option(
        "--tol", help="Width of the final bracket, in the unit of --from (default 1/100 of "
                      "the range).")] = None,
    scan: Annotated[int, typer.Option("--scan", min=2, help="Points of the first scan.")] = 7,
    per_iteration: Annotated[int, typer.Option(
        "--per-iteration", min=1, help="Points evaluated (as one batch) per iteration.")] = 3,
    set_: Annotated[list[str] | None, typer.Option(
        "--set", help="A further change KEY=VALUE for every point, e.g. "
                      "'contact.creep_gamma=1200'; repeatable.")] = None,
    out: Annotated[Path | None, typer.Option(
        "--out", "-o", help="Folder for search.json, evaluations.csv and the evaluated cases "
                            "(a killed search resumes from it; not a batch folder).")] = None,
    force: Annotated[bool, typer.Option(
        "--force", help="Discard an incomplete search of other options that --out holds "
                        "(its evaluated cases are kept and reused).")] = False,
    workers: Annotated[int | None, typer.Option("--workers", "-j", min=1,
                                                help="Worker processes.")] = None,
    scheduler: Annotated[str | None, typer.Option("--scheduler",
                                                  help="Dask scheduler address.")] = None,
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="No progress bar.")] = False,
) -> None:
    """The lowest value of a parameter (speed, defect amplitude, ...) at which a criterion is
    violated: a scan, then k-section of the first crossing. Several --criterion: each is
    answered from one pool of runs; with --criterion derailed among them, how conservative
    each other criterion was against the derailment (docs/batch.md section 6).

    Exit code 0 with an answer (bracketed, not violated, violated at --from; for several
    criteria: every one), 1 for a user error (also an --out folder holding an incomplete
    search of other options, without --force), 3 when an answer is undetermined (the first
    value that is not satisfied is a failed run or one whose verdict cannot be given: the
    model left its range). Until the search ends its search.json says "complete": false
    (docs/batch.md).
    """
    from types import SimpleNamespace

    from rich.table import Table

    from railforce.batch import find_critical

    fixed: dict[str, Any] = {}
    for item in set_ or []:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise typer.BadParameter(f"'{item}' is not KEY=VALUE", param_hint="--set")
        try:
            fixed[key.strip()] = float(value)
        except ValueError:
            fixed[key.strip()] = value.strip()
    names = list(criterion)
    executor = _executor_for(workers, scheduler)
    bar, update = _batch_progress(quiet, "search")
    try:
        with bar:
            res = find_critical(case, vary, low, high,
                                criterion=names[0] if len(names) == 1 else names,
                                tolerance=tol, scan=scan, per_iteration=per_iteration,
                                fixed=fixed, out_dir=out, executor=executor,
                                progress=update, force=force)
    finally:
        executor.close()
    console = _out()
    u = res.unit if res.unit != "-" else ""
    if len(names) == 1:
        table = Table(title=f"{vary} against {names[0]} ({len(res.evaluations)} evaluations)",
                      title_justify="left")
        for col in (f"{vary} \\[{res.unit}]", "state", "margin [%]", "governing", "validity",
                    "iteration"):
            table.add_column(col, justify="left" if col in ("governing", "state", "validity")
                             else "right")
        for e in res.evaluations:
            state = _STATE_STYLE.get(e["state"], e["state"])
            if e["status"] == "failed":
                state += " (failed)"
            margin = "" if e["margin"] is None else f"{e['margin'] * 100:+.1f}"
            flags = _flags(e)
            if e["state"] == "undetermined" and e.get("reason"):
                flags = "; ".join(x for x in (flags, str(e["reason"])[:160]) if x)
            table.add_row(f"{e['value']:.6g}", state, margin, e["governing"] or "", flags,
                          str(e["iteration"]))
        console.print(table)
        console.print(_critical_answer(res, names[0], vary))
        warning = _critical_validity(res.validity or {})
        if warning is not None:
            console.print(warning)
        for c in res.crossings:
            console.print(f"  change {c['change']} between {c['from']:.6g} and {c['to']:.6g} {u}")
    else:
        table = Table(title=f"{vary} against {', '.join(names)} ({len(res.evaluations)} "
                            "evaluations, one run each)", title_justify="left")
        table.add_column(f"{vary} \\[{res.unit}]", justify="right")
        for name in names:
            table.add_column(f"{name}\nstate, margin [%]", justify="left")
        table.add_column("validity", justify="left")
        table.add_column("iteration", justify="right")
        for e in res.evaluations:
            cells = []
            for name in names:
                st = (e.get("states") or {}).get(name) or {}
                cell = _STATE_STYLE.get(st.get("state"), str(st.get("state")))
                if st.get("margin") is not None:
                    cell += f" {st['margin'] * 100:+.1f}"
                if st.get("decided_by_derailment"):
                    cell += " (by the derailment)"
                cells.append(cell)
            flags = _flags(e) + (" (failed)" if e["status"] == "failed" else "")
            table.add_row(f"{e['value']:.6g}", *cells, flags, str(e["iteration"]))
        console.print(table)
        for entry in res.criteria:
            one = SimpleNamespace(**{**entry, "unit": res.unit, "low": res.low,
                                     "high": res.high, "tolerance": res.tolerance,
                                     "evaluations": res.evaluations})
            console.print(Text.assemble((f"{entry['criterion']}: ", "bold"),
                                        _critical_answer(one, entry["criterion"], vary)))
            warning = _critical_validity(entry.get("validity") or {})
            if warning is not None:
                console.print(Text.assemble("  ", warning))
            for c in entry.get("crossings") or []:
                console.print(f"  change {c['change']} between {c['from']:.6g} and "
                              f"{c['to']:.6g} {u}")
            for note in entry.get("notes") or []:
                console.print(Text.assemble(("  note: ", "bold yellow"), note))
        if res.comparison:
            comp = Table(title="How conservative each criterion was (against derailed: the "
                               "wheel derailed in the simulation)", title_justify="left")
            for col in ("criterion", f"first exceeded \\[{res.unit}]",
                        f"derailed \\[{res.unit}]", f"margin \\[{res.unit}]", "margin [%]",
                        "verdict"):
                comp.add_column(col, justify="left" if col in ("criterion", "verdict")
                                else "right")

            def span(p, q, status):
                if status == "violated_at_low":
                    return f"<= {q:.6g}"
                if status == "not_violated":
                    return f"> {res.high:.6g}"
                if p is None or q is None:
                    return "?"
                return f"{p:.6g}-{q:.6g}"

            for cmp in res.comparison:
                m = cmp["margin"] if cmp["margin"] is not None else cmp["margin_low"]
                at_least = cmp["margin"] is None and cmp["margin_low"] is not None
                comp.add_row(cmp["criterion"],
                             span(cmp["criterion_passing"], cmp["criterion_upper"],
                                  cmp["criterion_status"]),
                             span(cmp["derailed_passing"], cmp["derailed_upper"],
                                  cmp["derailed_status"]),
                             "" if m is None else (">= " if at_least else "") + f"{m:.3g}",
                             "" if cmp["margin_percent"] is None else
                             (">= " if at_least else "") + f"{cmp['margin_percent']:.3g}",
                             _COMPARISON_STYLE.get(cmp["status"], cmp["status"]))
            console.print(comp)
            for cmp in res.comparison:
                loud = cmp["status"] in ("not_conservative", "no_margin")
                console.print(Text.assemble(
                    ("warning: " if loud else "comparison: ",
                     "bold red" if loud else "bold"), cmp["text"]))
    for note in res.notes:
        console.print(Text.assemble(("note: ", "bold yellow"), note))
    if out is not None:
        console.print(f"wrote {out}/search.json and {out}/evaluations.csv")
    if any(entry["status"] == "undetermined" for entry in res.criteria) or \
            res.status == "undetermined":
        raise typer.Exit(code=CRITICAL_UNDETERMINED_EXIT)


@app.command()
@user_errors
def stability(
    case: Annotated[Path, typer.Argument(help="The case file (its vehicle, contact and track "
                                              "clearance; speed and irregularities are not "
                                              "used).", show_default=False)],
    low: Annotated[str, typer.Option("--from", help="Lowest speed searched.")] = "1 m/s",
    high: Annotated[str, typer.Option("--to", help="Highest speed searched (at most "
                                                   "150 m/s).")] = "150 m/s",
    step: Annotated[str | None, typer.Option(
        "--step", help="Step of the scan (default: 1 m/s, or 1/50 of a shorter range).")]
    = None,
    at: Annotated[list[str] | None, typer.Option(
        "--at", help="A speed at which to list the least damped modes; repeatable (default: "
                     "the critical speed).")] = None,
    modes: Annotated[int, typer.Option("--modes", min=1,
                                       help="Modes listed per speed.")] = 5,
    exclude_body: Annotated[list[str] | None, typer.Option(
        "--exclude-body", help="Leave out the modes that are mostly motion of this body (a "
                               "heavy stand-in for the ground of a validation model); "
                               "repeatable.")] = None,
    out: Annotated[Path | None, typer.Option(
        "--out", "-o", help="Folder for stability.json and root_locus.png.")] = None,
    force: Annotated[bool, typer.Option(
        "--force", help="Replace the output folder if railforce wrote it.")] = False,
) -> None:
    """The linear critical speed and the least damped modes (frequency, damping, what moves).

    The equations of motion are linearised about the static equilibrium on ideal track; the
    critical speed is the lowest speed at which an eigenvalue has a positive real part
    (docs/validation.md, section 1d). Exit code 0 with an answer (found, none in the range,
    or unstable already at --from), 1 for a user error.
    """
    from railforce.case import load_case
    from railforce.outputs import prepare_folder
    from railforce.stability import analyse, speed_options, write_results

    resolved = load_case(case)
    v_min, v_max, d, speeds = speed_options(low, high, step, at)
    claim = (prepare_folder(out, force=force, kind="stability", option="--out")
             if out is not None else None)
    try:
        result = analyse(resolved, v_min, v_max, step=d, at=speeds, n_modes=modes,
                         exclude_bodies=exclude_body or ())
        console = _out()
        for line in result.lines():
            console.print(Text(line))
        if out is not None:
            write_results(result, out, force=force)
            console.print(f"wrote {out}/stability.json and {out}/root_locus.png")
    finally:
        if claim is not None:
            claim.release()


# -- uncertainty (railforce.uncertainty) ---------------------------------------------------

@app.command()
@user_errors
def uncertainty(
    case: Annotated[Path, typer.Argument(help="The case file; its vehicle preset's ranges and "
                                              "its 'uncertainty:' section say what is "
                                              "uncertain.", show_default=False)],
    samples: Annotated[int, typer.Option(
        "--samples", "-n", min=2, help="Base sample size N (a power of 2 for Sobol' "
                                       "indices).")] = 64,
    out: Annotated[Path | None, typer.Option(
        "--out", "-o", help="Folder for uncertainty.json, samples.csv, sensitivity.csv and "
                            "the runs (resumable).", show_default=False)] = None,
    method: Annotated[str, typer.Option(
        "--method", help="Sampling: sobol (scrambled Sobol' sequence) or lhs (Latin "
                         "hypercube).")] = "sobol",
    seed: Annotated[int | None, typer.Option(
        "--seed", min=0, help="Seed of the sampling (default: the folder's, else a new one; "
                              "recorded).")] = None,
    sensitivity: Annotated[str, typer.Option(
        "--sensitivity", help="sobol (N (d + 2) runs), morris (+ trajectories x (d + 1)), "
                              "both, or none.")] = "sobol",
    trajectories: Annotated[int, typer.Option(
        "--trajectories", min=2, help="Morris trajectories.")] = 10,
    workers: Annotated[int | None, typer.Option("--workers", "-j", min=1,
                                                help="Worker processes.")] = None,
    scheduler: Annotated[str | None, typer.Option("--scheduler",
                                                  help="Dask scheduler address.")] = None,
    max_runs: Annotated[int, typer.Option(
        "--max-runs", min=1, help="Refuse a design of more runs than this.")] = 5000,
    new_design: Annotated[bool, typer.Option(
        "--new-design", help="Run another design (other ranges, method, seed) into a folder "
                             "that holds one.")] = False,
    retry_failed: Annotated[bool, typer.Option(
        "--retry-failed", help="Run the failed runs again.")] = False,
    critical_: Annotated[str | None, typer.Option(
        "--critical", help="Instead: the critical value of --vary for this criterion as a "
                           "distribution, one 'railforce critical' search per sample "
                           "(critical.json, critical.csv).")] = None,
    vary: Annotated[str, typer.Option(
        "--vary", help="With --critical: the parameter searched.")] = "speed",
    low: Annotated[str | None, typer.Option("--from", help="With --critical: the lowest "
                                                           "value, e.g. '20 m/s'.")] = None,
    high: Annotated[str | None, typer.Option("--to", help="With --critical: the highest "
                                                          "value.")] = None,
    tol: Annotated[str | None, typer.Option("--tol", help="With --critical: the bracket "
                                                          "width.")] = None,
    dry_run: Annotated[bool, typer.Option(
        "--dry-run", help="Check the ranges and list the parameters and the number of runs; "
                          "run nothing.")] = False,
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="No progress bar.")] = False,
) -> None:
    """How sure is the verdict: the case under every plausible value of its uncertain
    parameters (docs/uncertainty.md).

    Prints, per criterion, the probability of violation with its Clopper-Pearson interval,
    the quantiles of the governing value, the most influential parameters and the robust
    verdict in words. Exit 0 when the runs completed, 1 for a user error, 3 when some runs
    failed (counted undetermined, never dropped).
    """
    from rich.table import Table

    from railforce.uncertainty import run_uncertainty

    if dry_run:
        from railforce.uncertainty import load_uncertainty, plan_design

        spec = load_uncertainty(case)
        console = _out()
        for p in spec.parameters:
            console.print(f"{p.key}: {p.distribution.describe()} ({p.origin}, {p.file}:"
                          f"{p.line}): {p.reason}")
        for note in spec.notes:
            console.print(Text.assemble(("note: ", "bold yellow"), note))
        if critical_ is None:
            design = plan_design(len(spec.parameters), samples, method, seed or 0,
                                 sensitivity, trajectories, 4)
            console.print(f"{len(spec.parameters)} uncertain parameter(s); {len(design.role)} "
                          f"runs (N = {samples}, sensitivity {sensitivity})")
        return
    if out is None:
        raise typer.BadParameter("give the output folder", param_hint="--out")
    if critical_ is not None:
        from railforce.uncertainty.critical import critical_distribution

        if low is None or high is None:
            raise typer.BadParameter("--critical needs --from and --to", param_hint="--from")
        executor = _executor_for(workers, scheduler)
        bar, update = _batch_progress(quiet, "critical per sample")
        try:
            with bar:
                found = critical_distribution(
                    case, out, samples=samples, criterion=critical_, parameter=vary,
                    low=low, high=high, tolerance=tol, method=method, seed=seed,
                    executor=executor, progress=update)
        finally:
            executor.close()
        console = _out()
        console.print(Text.assemble(("answer: ", "bold"), found["sentence"]))
        for note in found["notes"]:
            console.print(Text.assemble(("note: ", "bold yellow"), note))
        console.print(f"wrote {out}/critical.json, {out}/critical.csv and {out}/searches/")
        if found["counts"].get("undetermined"):
            raise typer.Exit(code=3)  # as railforce critical: an answer that is not given
        return
    executor = _executor_for(workers, scheduler)
    bar, update = _batch_progress(quiet, "uncertainty")
    try:
        with bar:
            res = run_uncertainty(case, out, samples=samples, method=method, seed=seed,
                                  sensitivity=sensitivity, trajectories=trajectories,
                                  executor=executor, max_runs=max_runs,
                                  new_design=new_design, retry_failed=retry_failed,
                                  progress=update)
    finally:
        executor.close()
    m = res.manifest
    console = _out()
    d = m["design"]
    console.print(f"{len(m['parameters'])} uncertain parameter(s), {d['runs']} runs "
                  f"({d['method']}, seed {d['seed']}, N = {d['samples']}, sensitivity "
                  f"{d['sensitivity']}); the probabilities over {d['probability_runs']} runs")
    table = Table(title="criteria under the plausible values", title_justify="left")
    for col in ("criterion", "sat.", "viol.", "undet.", "P(violation) [95 % CI]",
                "value q05 / q50 / q95", "most influential"):
        table.add_column(col, justify="left" if col in ("criterion", "most influential")
                         else "right")
    for kind, entry in m["criteria"].items():
        p = entry["probability"]
        q = entry.get("value") or {}
        vals = " / ".join("-" if q.get(k) is None else f"{q[k]:.3g}"
                          for k in ("q05", "q50", "q95")) if q else ""
        drivers = ", ".join(dr["parameter"].removeprefix("vehicle.overrides.")
                            for dr in entry["verdict"]["drivers"][:3])
        table.add_row(kind, str(p["satisfied"]), str(p["violated"]), str(p["undetermined"]),
                      f"{p['p_violated']:.1%} [{p['ci_low']:.1%}, {p['ci_high']:.1%}]",
                      vals, drivers)
    console.print(table)
    for entry in m["criteria"].values():
        console.print(Text.assemble(("verdict: ", "bold"), entry["verdict"]["text"]))
    for note in res.notes:
        console.print(Text.assemble(("note: ", "bold yellow"), note))
    console.print(f"computed {res.computed}, reused {res.reused} (done in an earlier run), "
                  f"failed {res.failed}; {res.wall_time_s:.1f} s")
    console.print(f"wrote {out}/uncertainty.json, {out}/samples.csv, {out}/sensitivity.csv")
    if res.failed:
        raise typer.Exit(code=3)


# -- profile (railforce.contact.profiles) --------------------------------------------------

class ProfileKind(StrEnum):
    """What a profile file holds."""

    wheel = "wheel"
    rail = "rail"


@app.command()
@user_errors
def profile(
    source: Annotated[str | None, typer.Argument(
        help="A profile file (.csv/.txt/.dat, SIMPACK .prw/.prr, MiniProf .whl/.ban) or the "
             "name of a shipped profile.", show_default=False)] = None,
    kind: Annotated[ProfileKind | None, typer.Option(
        "--kind", help="wheel or rail (needed for a text file without a '# kind:' line).")]
    = None,
    list_: Annotated[bool, typer.Option("--list", help="List the shipped profiles.")] = False,
) -> None:
    """Read and check a wheel or rail profile; print its key dimensions, source and status.

    A wheel: flange height Sh, flange thickness Sd and qR (EN 15313's points); a rail: head
    width and the gauge point 14 mm below the top. A bad file exits 1 naming its line and
    what is wrong (docs/profiles.md).
    """
    from railforce.contact.profiles import load_profile, shipped_profile, shipped_profiles

    console = _out()
    if list_:
        for name, line in shipped_profiles().items():
            console.print(Text.assemble((name, "bold"), f"  {line}"))
        return
    if source is None:
        raise RailforceError("give a profile file or a shipped name (railforce profile --list)")
    wanted = kind.value if kind is not None else None
    path = Path(source)
    if path.suffix or path.exists() or "/" in source or "\\" in source:
        prof = load_profile(path, wanted)
    else:
        prof = shipped_profile(source)
        if wanted is not None and prof.kind != wanted:
            raise CaseError.single(source, f"the shipped profile {prof.name} is a {prof.kind}, "
                                           f"not a {wanted}")
    d = prof.dimensions()
    console.print(Text.assemble(("OK ", "bold green"), f"{prof.name}: {prof.kind}, "
                                f"{len(prof.y)} points, y {prof.y[0] * 1e3:.2f} .. "
                                f"{prof.y[-1] * 1e3:.2f} mm"))
    if prof.kind == "wheel":
        console.print(f"flange height Sh {d['flange_height']:.2f} mm, flange thickness Sd "
                      f"{d['flange_thickness']:.2f} mm (inner face at {d['inner_face_y']:.1f} "
                      f"mm), qR {d['qR']:.2f} mm")
    else:
        console.print(f"head width {d['head_width']:.2f} mm, gauge point "
                      f"{d['gauge_point_y']:.2f} mm at {d['gauge_depth']:.0f} mm below the top")
    console.print(f"status: {prof.status}")
    console.print(f"source: {prof.source}")
    for note in prof.notes:
        console.print(Text.assemble(("note: ", "bold yellow"), note))


# -- compare-article (railforce.article, railforce.report.article) -------------------------

@app.command("compare-article")
@user_errors
def compare_article(
    case: Annotated[Path, typer.Argument(help="Case file (YAML).", show_default=False)],
    out: Annotated[Path, typer.Option(
        "--out", "-o", help="Folder for the two result folders (physical/, article/) and the "
                            "comparison PDF(s).", show_default=False)],
    lang: Annotated[list[ReportLanguage] | None, typer.Option(
        "--lang", help="Language of the comparison PDF: en or uk; repeat for both "
                       "(default en).")] = None,
    force: Annotated[bool, typer.Option(
        "--force", help="Replace the output folder if railforce wrote it.")] = False,
) -> None:
    """One case by the reference article's method beside the physical model.

    Runs the case twice, with model: physical and with model: article (the article's creep
    law unsaturated: contact.creep_law paper, saturation none), writes both result folders
    and comparison-<lang>.pdf side by side (docs/report.md, "The article mode").
    """
    import shlex

    from railforce.case import load_case
    from railforce.outputs import OutputExists, check_output_file, prepare_folder
    from railforce.report.article import render_comparison
    from railforce.simulation import simulate_batch

    resolved = load_case(case)
    langs = [_lang_code(x) for x in (lang or [ReportLanguage.en])]
    physical = resolved.model_copy(update={"model": "physical"})
    contact = resolved.contact.model_copy(update={"creep_law": "paper", "saturation": "none"})
    article = resolved.model_copy(update={"model": "article", "contact": contact})
    claims = []
    try:
        for name in ("physical", "article"):
            claims.append(prepare_folder(out / name, force=force, option="--out"))
        for code in langs:
            check_output_file(out / f"comparison-{code}.pdf", force=force, option="--out")
    except OutputExists as error:
        for c in claims:
            c.release()
        raise _exists(error, "--out") from None
    except BaseException:
        for c in claims:
            c.release()
        raise
    try:
        res_p, res_a = simulate_batch([physical, article])
        console = _out()
        for name, res in (("physical", res_p), ("article", res_a)):
            _write_result(res, out / name, force=force, histories=True)
            console.print(f"wrote {out / name}/summary.json, histories.csv and manifest.json")
        for warning in res_a.summary["warnings"][:1]:
            _err().print(Text.assemble(("warning: ", "bold yellow"), warning))
        for code in langs:
            pdf = out / f"comparison-{code}.pdf"
            command = shlex.join(["railforce", "compare-article", str(case), "--out", str(out)]
                                 + [a for c in langs for a in ("--lang", c)])
            pages = render_comparison(out / "physical", out / "article", pdf, lang=code,
                                      command=command)
            console.print(f"wrote {pdf} ({pages} pages, {code})")
    finally:
        for c in claims:
            c.release()


# -- contact geometry from profiles (railforce.contact.profile_geometry) ------------------

def _contact_profile(text: str, kind: str, option: str):
    """A profile named on the command line: a file, else a shipped profile's name."""
    from railforce.contact.profiles import load_profile, shipped_profile, shipped_profiles

    path = Path(text)
    if path.is_file():
        return load_profile(path, kind)
    names = {n.lower(): n for n in shipped_profiles()}
    if text.strip().lower() in names or text.strip().upper() in ("UIC60", "P65"):
        profile = shipped_profile(text)
        if profile.kind != kind:
            raise CaseError.single(option, f"{text} is a shipped {profile.kind} profile; a "
                                           f"{kind} profile is expected here")
        return profile
    raise CaseError.single(option, f"{text}: no such file, and not a shipped profile "
                                   f"(shipped: {', '.join(shipped_profiles())})")


@app.command()
@user_errors
def contact(
    wheel: Annotated[str, typer.Argument(help="Wheel profile: a file (.csv/.txt/.dat in mm, "
                                              "SIMPACK .prw, MiniProf .whl) or a shipped "
                                              "name (S1002, GOST-10791-new).",
                                         show_default=False)],
    rail: Annotated[str, typer.Argument(help="Rail profile: a file (.prr, .ban, text) or a "
                                             "shipped name (60E1, R65).",
                                        show_default=False)],
    out: Annotated[Path, typer.Option(
        "--out", "-o", help="Folder for contact-geometry.csv and the figures.",
        show_default=False)],
    gauge: Annotated[float, typer.Option("--gauge", help="Track gauge \\[mm], at --gauge-depth "
                                                         "below the rails' top.")] = 1435.0,
    b2b: Annotated[float, typer.Option("--b2b", help="Back-to-back distance of the wheels' "
                                                     "inner faces \\[mm].")] = 1360.0,
    inclination: Annotated[str, typer.Option(
        "--inclination", help="Rail inclination: 1:40, 1:20 or 0 (a profile inclined "
                              "already).")] = "1:40",
    radius: Annotated[float, typer.Option("--radius", help="Nominal rolling radius of the "
                                                           "wheels \\[mm].")] = 460.0,
    radius_right: Annotated[float | None, typer.Option(
        "--radius-right", help="The right wheel's radius \\[mm] if it differs.")] = None,
    wheel_right: Annotated[str | None, typer.Option(
        "--wheel-right", help="The right wheel's profile if it differs (a file or name).")]
    = None,
    rail_right: Annotated[str | None, typer.Option(
        "--rail-right", help="The right rail's profile if it differs (a file or name).")]
    = None,
    gauge_depth: Annotated[float, typer.Option(
        "--gauge-depth", help="Depth below the rails' top where the gauge is measured \\[mm].")]
    = 14.0,
    y_max: Annotated[float, typer.Option("--y-max", help="Largest lateral displacement of "
                                                         "the wheelset \\[mm].")] = 15.0,
    step: Annotated[float, typer.Option("--step", help="Step of the lateral displacement "
                                                       "\\[mm].")] = 0.1,
    two_point_tol: Annotated[float, typer.Option(
        "--two-point-tol", help="Gap below which a second contact point is listed \\[mm].")]
    = 0.01,
    yaw: Annotated[float, typer.Option(
        "--yaw", help="Yaw angle of the wheelset \\[mrad], one for the whole table.")] = 0.0,
    force: Annotated[bool, typer.Option(
        "--force", help="Replace the output folder if railforce wrote it.")] = False,
) -> None:
    """Rigid contact geometry of a wheelset from wheel and rail profiles (docs/contact-
    geometry.md): DIR/contact-geometry.csv (rolling radii, contact angles and points per side
    and lateral displacement, two-point contact) and its figures."""
    import math

    import numpy as np

    from railforce.contact.profile_geometry import ContactSetup, contact_table, write_folder
    from railforce.contact.profiles import parse_inclination
    from railforce.errors import Problem
    from railforce.outputs import prepare_folder

    problems = []
    try:
        slope = parse_inclination(inclination)
    except ValueError as error:
        problems.append(Problem("--inclination", None, "", str(error)))
        slope = 0.0
    if not (math.isfinite(y_max) and 0.0 < y_max <= 40.0):
        problems.append(Problem("--y-max", None, "", f"got {y_max:g}; expected a displacement "
                                                     "above 0 and at most 40 mm"))
    if not (math.isfinite(step) and 0.001 <= step <= max(y_max, 0.001)):
        problems.append(Problem("--step", None, "", f"got {step:g}; expected 0.001 mm up to "
                                                    "--y-max"))
    if not (math.isfinite(yaw) and abs(yaw) <= 50.0):
        problems.append(Problem("--yaw", None, "", f"got {yaw:g}; expected -50 to 50 mrad"))
    if not (math.isfinite(two_point_tol) and 0.0 <= two_point_tol <= 1.0):
        problems.append(Problem("--two-point-tol", None, "", f"got {two_point_tol:g}; "
                                                             "expected 0 to 1 mm"))
    w_left = _contact_profile(wheel, "wheel", "WHEEL")
    r_left = _contact_profile(rail, "rail", "RAIL")
    w_right = w_left if wheel_right is None else _contact_profile(wheel_right, "wheel",
                                                                  "--wheel-right")
    r_right = r_left if rail_right is None else _contact_profile(rail_right, "rail",
                                                                 "--rail-right")
    setup = ContactSetup(w_left, w_right, r_left, r_right, gauge=gauge / 1e3,
                         back_to_back=b2b / 1e3, inclination=slope, radius_left=radius / 1e3,
                         radius_right=(radius if radius_right is None else radius_right) / 1e3,
                         gauge_depth=gauge_depth / 1e3)
    options = {"gauge": "--gauge", "back_to_back": "--b2b", "inclination": "--inclination",
               "radius_left": "--radius", "radius_right": "--radius-right",
               "gauge_depth": "--gauge-depth"}
    problems += [Problem(options[name], None, "",
                         message if name == "inclination" else _mm_message(message))
                 for name, message in setup.problems()]
    if problems:
        raise CaseError(problems)
    n = int(round(y_max / step))
    y = np.round(np.arange(-n, n + 1) * step, 9) * 1e-3
    claim = prepare_folder(out, force=force, kind="contact", option="--out")
    try:
        try:
            table = contact_table(setup, y, yaw=yaw / 1e3, two_point_tol=two_point_tol / 1e3)
        except CaseError as error:  # the range of y: the command line's option
            raise CaseError([Problem("--y-max", None, "", p.message.replace(
                "reduce the range of y", "give a smaller --y-max"))
                if "range of y" in p.message else p for p in error.problems]) from None
        except (ValueError, ArithmeticError, np.linalg.LinAlgError) as error:
            raise CaseError.single(f"{wheel} on {rail}", "the contact geometry could not be "
                                   f"computed ({type(error).__name__}: {error}); the "
                                   "profiles may be too short or too coarse") from None
        write_folder(table, setup, out, force=force)
    finally:
        claim.release()
    two = np.nonzero(table.n_points.max(axis=1) > 1)[0]
    console = _out()
    centre = int(np.argmin(np.abs(table.y)))
    console.print(Text(f"{len(y)} positions, y = {-y_max:g} .. {y_max:g} mm; at y = 0: "
                       f"r_left {table.rolling_radius[centre, 0, 0] * 1e3:.3f} mm, contact "
                       f"angle {math.degrees(table.contact_angle[centre, 0, 0]):.2f} deg"))
    if two.size:
        console.print(Text(f"two-point contact (second gap <= {two_point_tol:g} mm) at "
                           f"{two.size} positions, first at y = {table.y[two[0]] * 1e3:.2f} mm"))
    console.print(f"wrote {out}/contact-geometry.csv and its figures")


def _mm_message(message: str) -> str:
    """A setup problem in the command line's units (the setup states metres as mm)."""
    import re

    def to_mm(match):
        return f"got {float(match.group(1)) * 1e3:g} mm"

    return re.sub(r"got ([-+0-9.eE]+|nan|inf)", to_mm, message)


@app.command()
@user_errors
def conicity(
    wheel: Annotated[str | None, typer.Argument(
        help="Wheel profile: a file or a shipped name (S1002, GOST-10791-new); omit with "
             "--delta-r.", show_default=False)] = None,
    rail: Annotated[str | None, typer.Argument(
        help="Rail profile: a file or a shipped name (60E1, R65).", show_default=False)] = None,
    delta_r: Annotated[Path | None, typer.Option(
        "--delta-r", help="A delta r table instead of profiles: two columns, y and "
                          "delta r = r_left - r_right in mm (y left positive), header "
                          "optional.", show_default=False)] = None,
    gauge: Annotated[float, typer.Option("--gauge", help="Track gauge \\[mm], at --gauge-depth "
                                                         "below the rails' top.")] = 1435.0,
    b2b: Annotated[float, typer.Option("--b2b", help="Back-to-back distance of the wheels' "
                                                     "inner faces \\[mm].")] = 1360.0,
    inclination: Annotated[str, typer.Option(
        "--inclination", help="Rail inclination: 1:40, 1:20 or 0.")] = "1:40",
    radius: Annotated[float, typer.Option("--radius", help="Nominal rolling radius of the "
                                                           "wheels \\[mm].")] = 460.0,
    radius_right: Annotated[float | None, typer.Option(
        "--radius-right", help="The right wheel's radius \\[mm] if it differs.")] = None,
    gauge_depth: Annotated[float, typer.Option(
        "--gauge-depth", help="Depth below the rails' top where the gauge is measured \\[mm].")]
    = 14.0,
    low: Annotated[float, typer.Option("--from", help="Smallest amplitude \\[mm].")] = 1.0,
    high: Annotated[float, typer.Option("--to", help="Largest amplitude \\[mm].")] = 6.0,
    step: Annotated[float, typer.Option("--step", help="Step of the amplitudes \\[mm].")] = 0.1,
    r0: Annotated[float | None, typer.Option(
        "--r0", help="Rolling radius r0 for the wavelength \\[mm] (default: --radius, or 460 "
                     "with --delta-r); the conicity does not depend on it.")] = None,
    contact_distance: Annotated[float | None, typer.Option(
        "--contact-distance", help="Distance 2 l0 between the contact points for the "
                                   "wavelength \\[mm] (default: from the contact table at y = 0, "
                                   "or 1500 with --delta-r); the conicity does not depend on "
                                   "it.")] = None,
    out: Annotated[Path | None, typer.Option(
        "--out", "-o", help="Folder for conicity.csv and conicity.png.")] = None,
    force: Annotated[bool, typer.Option(
        "--force", help="Replace the output folder if railforce wrote it.")] = False,
) -> None:
    """Equivalent conicity per EN 15302 (docs/conicity.md): by the integration of the
    wheelset's kinematic equation (Annex B), by linear regression of delta r (Annex C) and by
    harmonic linearisation, against amplitude, with the value at 3 mm. From a wheel-rail pair
    (contact geometry from the profiles) or from a delta r table of another tool."""
    import math

    import numpy as np
    from rich.table import Table

    from railforce.contact import conicity as con
    from railforce.errors import Problem
    from railforce.outputs import prepare_folder, write_folder_atomic

    problems = []
    if delta_r is not None and (wheel is not None or rail is not None):
        raise CaseError.single("conicity", "give either WHEEL and RAIL or --delta-r FILE, "
                                           "not both")
    if delta_r is None and wheel is None and rail is None:
        raise CaseError.single("conicity", "give WHEEL and RAIL, or --delta-r FILE")
    if delta_r is None and (wheel is None or rail is None):
        raise CaseError.single("conicity", "give both WHEEL and RAIL (or --delta-r FILE)")
    if not (math.isfinite(low) and math.isfinite(high) and 0.0 < low <= high <= 30.0):
        problems.append(Problem("--from/--to", None, "", f"got {low:g} .. {high:g} mm; "
                                                         "expected 0 < --from <= --to <= 30"))
    if not (math.isfinite(step) and 0.001 <= step):
        problems.append(Problem("--step", None, "", f"got {step:g} mm; expected >= 0.001"))
    for name, value in (("--r0", r0), ("--contact-distance", contact_distance)):
        if value is not None and not (math.isfinite(value) and 100.0 <= value <= 3000.0):
            problems.append(Problem(name, None, "", f"got {value:g} mm; expected 100 .. 3000"))
    if not problems and (high - low) / step > 5000:
        problems.append(Problem("--step", None, "", f"{step:g} mm makes more than 5000 "
                                                    "amplitudes; expected a coarser step"))
    if problems:
        raise CaseError(problems)
    n = int(math.floor((high - low) / step + 1e-9))
    amps = np.round(low + step * np.arange(n + 1), 9)
    if abs(amps[-1] - high) > 1e-9:
        amps = np.append(amps, high)
    ref = con.REFERENCE_AMPLITUDE * 1e3
    if low - 1e-9 <= ref <= high + 1e-9 and not np.any(np.abs(amps - ref) < 1e-9):
        amps = np.sort(np.append(amps, ref))
    header: dict[str, str] = {}
    if delta_r is not None:
        table = con.read_delta_r(delta_r)
        y, d, source = table.y, table.delta_r, str(delta_r)
        r0_m = (r0 if r0 is not None else con.R0 * 1e3) / 1e3
        l0_m = (contact_distance if contact_distance is not None else 2e3 * con.L0) / 2e3
        header["delta_r_file"] = str(delta_r)
        con.equilibrium(y, d, where=str(delta_r))  # a table without equilibrium: its name
    else:
        from railforce.contact.profile_geometry import ContactSetup, contact_table
        from railforce.contact.profiles import (
            load_profile,
            parse_inclination,
            shipped_profile,
            shipped_profiles,
        )

        def profile(text: str, kind: str, option: str):
            if Path(text).is_file():
                return load_profile(Path(text), kind)
            names = {k.lower() for k in shipped_profiles()}
            if text.strip().lower() in names:
                p = shipped_profile(text)
                if p.kind != kind:
                    raise CaseError.single(option, f"{text} is a shipped {p.kind} profile; "
                                                   f"a {kind} profile is expected here")
                return p
            raise CaseError.single(option, f"{text}: no such file, and not a shipped profile "
                                           f"(shipped: {', '.join(shipped_profiles())})")

        try:
            slope = parse_inclination(inclination)
        except ValueError as error:
            raise CaseError.single("--inclination", str(error)) from None
        w = profile(wheel, "wheel", "WHEEL")
        r = profile(rail, "rail", "RAIL")
        setup = ContactSetup(w, w, r, r, gauge=gauge / 1e3, back_to_back=b2b / 1e3,
                             inclination=slope, radius_left=radius / 1e3,
                             radius_right=(radius if radius_right is None else radius_right)
                             / 1e3, gauge_depth=gauge_depth / 1e3)
        bad = setup.problems()
        if bad:
            raise CaseError([Problem(f"--{name.replace('_', '-')}", None, "", message)
                             for name, message in bad])
        # the table reaches 2 mm beyond the largest amplitude (an asymmetric pair oscillates
        # about its equilibrium, not about y = 0)
        y_max = float(amps[-1]) + 2.0
        k = int(math.ceil(y_max / 0.1))
        y = np.round(np.arange(-k, k + 1) * 0.1, 9) * 1e-3
        contact = contact_table(setup, y)
        d = contact.delta_r
        centre = int(np.argmin(np.abs(y)))
        r0_m = (r0 / 1e3 if r0 is not None else 0.5 * (setup.radius_left + setup.radius_right))
        l0_m = (contact_distance / 2e3 if contact_distance is not None
                else 0.5 * float(contact.u[centre, 0, 0] + contact.u[centre, 1, 0]))
        source = f"{w.name} on {r.name}"
        header.update({k2: str(v) for k2, v in contact.info.items()})
        header["contact_table_key"] = contact.key
        header["contact_table_y_mm"] = f"{y[0] * 1e3:g} .. {y[-1] * 1e3:g} step 0.1"
    claim = (prepare_folder(out, force=force, kind="conicity", option="--out")
             if out is not None else None)
    try:
        res = con.analyse(y, d, amps * 1e-3, r0=r0_m, l0=l0_m, source=source, header=header)
        console = _out()
        console.print(Text(f"equivalent conicity of {source}: equilibrium y0 = "
                           f"{res.y0 * 1e3:.3f} mm, r0 = {r0_m * 1e3:.1f} mm, 2 l0 = "
                           f"{2 * l0_m * 1e3:.1f} mm (the wavelength's; the conicity does not "
                           "depend on them)"))
        if low - 1e-9 <= ref <= high + 1e-9:
            at3 = res.at(con.REFERENCE_AMPLITUDE)
            console.print(Text.assemble(
                ("at 3 mm: ", "bold"),
                f"integration (EN 15302 Annex B) {at3['integration']:.4f}, linear regression "
                f"(Annex C) {at3['regression']:.4f}, harmonic linearisation "
                f"{at3['harmonic']:.4f}; kinematic wavelength {at3['wavelength']:.2f} m"))
        t = Table(title="equivalent conicity against amplitude", title_justify="left")
        for col in ("amplitude \\[mm]", "integration", "regression", "harmonic",
                    "wavelength \\[m]", "y1 .. y2 \\[mm]"):
            t.add_column(col, justify="right")

        def cell(v, fmt):
            return "-" if not np.isfinite(v) else format(v, fmt)

        shown = [i for i, a in enumerate(amps)
                 if abs(a * 2 - round(a * 2)) < 1e-9 or abs(a - ref) < 1e-9]
        for i in shown:
            t.add_row(f"{amps[i]:g}", cell(res.integration[i], ".4f"),
                      cell(res.regression[i], ".4f"), cell(res.harmonic[i], ".4f"),
                      cell(res.wavelength[i], ".2f"),
                      "-" if not np.isfinite(res.y_left[i]) else
                      f"{res.y_left[i] * 1e3:.2f} .. {res.y_right[i] * 1e3:.2f}")
        console.print(t)
        for note in res.notes:
            console.print(Text.assemble(("note: ", "bold yellow"), note))
        if out is not None:
            text = res.csv_text()

            def fill(tmp: Path) -> None:
                (tmp / "conicity.csv").write_text(text, encoding="utf-8")
                res.figure(tmp / "conicity.png")

            write_folder_atomic(out, fill, force=force, kind="conicity")
            console.print(f"wrote {out}/conicity.csv and {out}/conicity.png")
    finally:
        if claim is not None:
            claim.release()


def _number_list(text: str, option: str, lo: float, hi: float, unit: str) -> list[float]:
    """Comma-separated numbers of an option, each in [lo, hi] (a Problem names the option)."""
    import math

    values = []
    for part in text.split(","):
        try:
            v = float(part)
        except ValueError:
            raise CaseError.single(option, f"'{part.strip()}' is not a number: expected "
                                           f"comma-separated numbers from {lo:g} to {hi:g}"
                                           f"{unit}") from None
        if not (math.isfinite(v) and lo <= v <= hi):
            raise CaseError.single(option, f"got {v:g}; expected {lo:g} to {hi:g}{unit}")
        values.append(v)
    if len(set(values)) != len(values):
        raise CaseError.single(option, "a value is given twice")
    return values


@app.command()
@user_errors
def climb(
    wheel: Annotated[str, typer.Argument(help="Wheel profile: a file or a shipped name "
                                              "(S1002, GOST-10791-new).",
                                         show_default=False)],
    rail: Annotated[str, typer.Argument(help="Rail profile: a file or a shipped name (60E1, "
                                             "R65).", show_default=False)],
    out: Annotated[Path, typer.Option(
        "--out", "-o", help="Folder for climb.csv, climb-yq.png (and histories/).",
        show_default=False)],
    aoa: Annotated[str, typer.Option(
        "--aoa", help="Angles of attack \\[mrad], comma-separated; positive: the flanging "
                      "wheel steers toward its rail.")] = "0,1,2,5,10,15,20",
    friction: Annotated[str, typer.Option(
        "--friction", help="Friction coefficients (tread and flange), comma-separated.")]
    = "0.3",
    gauge: Annotated[float, typer.Option("--gauge", help="Track gauge \\[mm].")] = 1435.0,
    b2b: Annotated[float, typer.Option("--b2b", help="Back-to-back distance \\[mm].")] = 1360.0,
    inclination: Annotated[str, typer.Option(
        "--inclination", help="Rail inclination: 1:40, 1:20 or 0.")] = "1:40",
    radius: Annotated[float, typer.Option("--radius", help="Nominal rolling radius \\[mm].")]
    = 460.0,
    load: Annotated[float, typer.Option("--load", help="Vertical load per wheel at rest, "
                                                       "the wheelset's weight included "
                                                       "\\[kN].")] = 100.0,
    speed: Annotated[float, typer.Option("--speed", help="Forward speed \\[m/s].")] = 10.0,
    rate: Annotated[float, typer.Option("--rate", help="Rise of the lateral force \\[kN/s], "
                                                       "10 .. 1000.")] = 100.0,
    creep: Annotated[str, typer.Option(
        "--creep", help="Creep forces: fastsim (Kalker's FASTSIM) or polach.")] = "fastsim",
    no_spin: Annotated[bool, typer.Option(
        "--no-spin", help="Leave the spin creepage out of the creep forces.")] = False,
    histories: Annotated[bool, typer.Option(
        "--histories", help="Also write one history per run under histories/.")] = False,
    animate: Annotated[bool, typer.Option(
        "--animate", help="Also write an animated GIF of the flanging wheel on its rail "
                          "through each run's climb under animations/.")] = False,
    force: Annotated[bool, typer.Option(
        "--force", help="Replace the output folder if railforce wrote it.")] = False,
) -> None:
    """Flange climb of one wheelset pushed sideways by a slowly rising force at fixed angles
    of attack (docs/climb.md): the Y/Q at which the flanging wheel climbs against Nadal's
    limit for the largest flange angle reached, in DIR/climb.csv and DIR/climb-yq.png."""
    import math

    from railforce import __version__
    from railforce.contact.profile_geometry import ContactSetup
    from railforce.contact.profiles import parse_inclination
    from railforce.errors import Problem
    from railforce.outputs import prepare_folder

    problems = []

    def collect(func, *args):
        try:
            return func(*args)
        except CaseError as error:
            problems.extend(error.problems)
            return []

    aoas = collect(_number_list, aoa, "--aoa", -40.0, 40.0, " mrad")
    mus = collect(_number_list, friction, "--friction", 0.0, 1.0, "")
    try:
        slope = parse_inclination(inclination)
    except ValueError as error:
        problems.append(Problem("--inclination", None, "", str(error)))
        slope = 0.0
    checks = (("--load", load, 10.0, 400.0, " kN"), ("--speed", speed, 1.0, 100.0, " m/s"),
              ("--rate", rate, 10.0, 1000.0, " kN/s"))
    for name, value, lo, hi, unit in checks:
        if not (math.isfinite(value) and lo <= value <= hi):
            problems.append(Problem(name, None, "", f"got {value:g}; expected {lo:g} to "
                                                    f"{hi:g}{unit}"))
    if creep not in ("fastsim", "polach"):
        problems.append(Problem("--creep", None, "", f"got '{creep}'; expected fastsim or "
                                                     "polach"))
    w = _contact_profile(wheel, "wheel", "WHEEL")
    r = _contact_profile(rail, "rail", "RAIL")
    contact = ContactSetup(w, w, r, r, gauge=gauge / 1e3, back_to_back=b2b / 1e3,
                           inclination=slope, radius_left=radius / 1e3,
                           radius_right=radius / 1e3, gauge_depth=0.014)
    options = {"gauge": "--gauge", "back_to_back": "--b2b", "inclination": "--inclination",
               "radius_left": "--radius", "radius_right": "--radius"}
    seen = set()
    for name, message in contact.problems():
        if options.get(name) in seen:
            continue
        seen.add(options.get(name))
        problems.append(Problem(options.get(name, name), None, "",
                                message if name == "inclination" else _mm_message(message)))
    if problems:
        raise CaseError(problems)
    from railforce.climb.experiment import RunOptions, climb_experiment, write_climb_folder
    from railforce.climb.model import ClimbSetup

    setup = ClimbSetup(wheel_load=load * 1e3, speed=speed, spin=not no_spin, creep=creep)
    opts = RunOptions(rate=rate * 1e3)
    claim = prepare_folder(out, force=force, kind="climb", option="--out")
    console = _out()
    try:
        def progress(row):
            console.print(Text(f"aoa {row['aoa_mrad']:g} mrad, mu {row['mu']:g}: Y/Q at "
                               f"climb {row['yq_climb']:.3f}, Nadal {row['nadal']:.3f} "
                               f"({row['max_flange_angle_deg']:.2f} deg), ratio "
                               f"{row['ratio']:.3f}"
                               + ("" if row["derailed"] else " (did not derail)")))
        try:
            rows, runs = climb_experiment(w, r, [a / 1e3 for a in aoas], mus, setup=setup,
                                          options=opts, progress=progress, contact=contact)
        except CaseError as error:
            raise CaseError([Problem(f"{wheel} on {rail}", None, "", p.message)
                             for p in error.problems]) from None
        header = [f"railforce {__version__} climb", f"wheel: {w.name} ({w.status})",
                  f"rail: {r.name} ({r.status})",
                  f"gauge_mm: {gauge:g}", f"back_to_back_mm: {b2b:g}",
                  f"inclination: {inclination}", f"radius_mm: {radius:g}",
                  f"wheel_load_kN: {load:g}", f"speed_m_s: {speed:g}",
                  f"force_rate_kN_s: {rate:g}", f"creep: {creep}",
                  f"spin: {'no' if no_spin else 'yes'}",
                  "flanging wheel: right; Y, Q: on the rail, Y toward its field side"]
        title = (f"{w.name} on {r.name} {inclination}, {gauge:g} mm, Q {load:g} kN, "
                 f"{creep}{', no spin' if no_spin else ''}")
        write_climb_folder(out, rows, runs, header, histories=histories, force=force,
                           title=title, animations=animate)
    finally:
        claim.release()
    console.print(f"wrote {out}/climb.csv and {out}/climb-yq.png"
                  + (f" and {len(rows)} histories" if histories else ""))


def main() -> None:
    """Entry point of the ``railforce`` console script."""
    app(prog_name="railforce")


if __name__ == "__main__":  # pragma: no cover
    main()
