"""The ``datcomkit`` command line.

Exit codes: 0 success, 1 the input has errors (each printed as
``error: file:line:col: message`` on stderr), 2 usage errors (click's own: an
unknown option, a bad option value).  No traceback is shown unless ``--debug``
is given.  Heavy modules are imported inside the commands, so ``datcomkit --help``
starts fast.

One rule for input paths, in every command that reads one (``show``, ``check``,
``query``, ``convert``, ``linearize``, ``trim``, ``stability``, ``plot``, and
``-a/--airframe``): a missing path, a directory (``convert`` searches folders: there
a folder without outputs), an empty file (0 bytes or only blanks), a file that is
neither a DATCOM output nor a card, and a card given to a command that reads
outputs are input errors: one line ``error: FILE: <why>`` on stderr and exit 1,
the same words whichever command (:func:`datcomkit.output.kinds.input_kind`).
``check`` reports such a file and goes on with the others.

Messages speak the command line's language: an option, never a Python keyword
(``--mach 0.3``, not ``mach=``; ``--clamp``, not ``clamp=True``).
"""

from __future__ import annotations

import atexit
import gc
import math
import os
import sys

import click

# numpy's OpenBLAS starts a thread per CPU as numpy is imported, for matrices of 4x4 to 12x12
# that one thread solves as fast.  On a 2-CPU machine `python -c "import numpy"` takes 0.19 s of
# CPU against 0.10 s with one thread (median of 15), 70 ms more wall time too when the other CPU
# is busy, and a whole `convert` 0.65 s of CPU against 0.54 s.  The command line, when it runs a
# command (not the library, nor an import of this module: they leave process-wide settings to the
# program using them), asks for one thread before numpy is imported, unless the user chose a
# number; the workers of `convert --jobs` and `sweep --jobs` inherit it.
BLAS_THREADS = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}

EXIT_OK = 0
EXIT_INPUT_ERROR = 1
EXIT_USAGE = 2


class _Commands(click.Group):
    """The command group: an unexpected exception is one line on stderr (exit 1), unless --debug."""

    def invoke(self, ctx: click.Context):
        try:
            return super().invoke(ctx)
        except (click.exceptions.ClickException, click.exceptions.Exit, click.exceptions.Abort):
            raise
        except BrokenPipeError:  # the reader stopped early (| head): as the Python docs advise, no message
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
            sys.exit(EXIT_INPUT_ERROR)
        except Exception as error:  # a bug of datcomkit's, not the user's input
            if ctx.obj and ctx.obj.get("debug"):
                raise
            click.echo(f"internal error: {type(error).__name__}: {error} "
                       "(rerun with --debug for the traceback, and please report it)", err=True)
            sys.exit(EXIT_INPUT_ERROR)


@click.group(cls=_Commands, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="datcomkit")
@click.option("--debug", is_flag=True, help="Show Python tracebacks for errors.")
@click.pass_context
def main(ctx: click.Context, debug: bool) -> None:
    """Read USAF Digital DATCOM cards and outputs into typed, unit-aware models."""
    ctx.obj = {"debug": debug}
    for name, value in BLAS_THREADS.items():  # before any command imports numpy (see BLAS_THREADS)
        os.environ.setdefault(name, value)
    # The interpreter's teardown runs the cyclic collector over every object the command made (~500,000 for a
    # conversion: ~0.1-0.2 s of a 0.6 s command) to free memory the process returns at its exit anyway; frozen
    # at exit, those objects are freed by reference counting alone.  The command line's own choice, at its end.
    atexit.unregister(gc.freeze)
    atexit.register(gc.freeze)


def _parse_cases(ctx: click.Context, param: click.Parameter, values: tuple[str, ...]) -> dict[str, int]:
    from .aero.assembly import PARTS

    cases = {}
    for value in values:
        part, _, number = value.partition("=")
        if part not in PARTS or not number.strip().isdigit():
            raise click.BadParameter(f"{value!r}: give PART=NUMBER with PART one of {', '.join(PARTS)} "
                                     "(NUMBER 0: none)")
        cases[part] = int(number)
    return cases


def _case_options(cases: dict[str, int]) -> dict[str, int]:
    """``--case`` values as :func:`~datcomkit.aero.compiler.compile_model`'s keyword arguments."""
    return {f"{part}_case": number for part, number in cases.items()}


def _assembly_text(output, cases: dict[str, int]) -> str:
    """Which case the compiled model takes each part from, or why the output does not compile."""
    from .aero.assembly import assemble
    from .aero.inventory import inventory
    from .errors import DatcomError

    try:
        lines = assemble(inventory(output), cases).lines()
    except DatcomError as error:
        return f"Assembly: none ({error.message})\n"
    return "Assembly (the compiled model's parts):\n" + "".join(f"  {line}\n" for line in lines)


DERIV_OPTION = click.option(
    "--deriv", type=click.Choice(["deg", "rad"], case_sensitive=False), default="deg", show_default=True,
    help="DERIV of a DATCOM+ .csv/.lfi run, which those files do not record (a printed .out says its own).")


@main.command()
@click.argument("file", type=click.Path())
@click.option("--notes/--no-notes", default=True, show_default=True,
              help="Include warnings and dialect notes in the diagnostics.")
@click.option("--completed", "completed_alpha", type=float, metavar="ALPHA_DEG",
              help="For an output: also the completed coefficient set of the compiled model at this trim alpha "
                   "[deg], each value with its provenance (DATCOM line, broadcast, fitted with R^2, derived, "
                   "defaulted).")
@DERIV_OPTION
@click.option("--case", "cases", multiple=True, callback=_parse_cases, metavar="PART=N",
              help="DATCOM case of a part (basic, dynamic, elevator, flap, aileron; N=0: none) for the assembly "
                   "shown and --completed.")
@click.pass_context
def show(ctx: click.Context, file: str, notes: bool, completed_alpha: float | None, deriv: str,
         cases: dict[str, int]) -> None:
    """Print a DATCOM input card or output FILE (printed .out, DATCOM+ .csv or .lfi) as readable tables.

    A card shows each case as DATCOM runs it: namelists carried over by SAVE are
    merged with the case's own and marked; units follow the case's DIM card.
    An output shows first its cases (components, Mach numbers, device, DAMP, power)
    and which case the compiled model takes each part from, then every case's tables
    with their flight condition; missing cells show why (NDM, NA, '.' not printed,
    *** overflow).
    """
    kind = _input(ctx, file)
    if kind != "card":
        from .aero.inventory import inventory, inventory_table
        from .output.kinds import read_any
        from .output.text import format_output

        output = _run(ctx, read_any, file, deriv=deriv.upper(), kind=kind)
        click.echo(inventory_table(inventory(output)))
        click.echo(_assembly_text(output, cases))
        click.echo(format_output(output, notes=notes), nl=False)
        if completed_alpha is not None:
            from .aero.compiler import compile_model
            from .derive.coefficients import complete

            model = _run(ctx, compile_model, output, **_case_options(cases))
            coefficients = _run(ctx, complete, model, alpha=math.radians(completed_alpha),
                                mach=model.flight.mach if model.flight is not None else None)
            click.echo(f"\nCompleted coefficients of the compiled model at alpha {completed_alpha:g} deg "
                       "(per radian):")
            click.echo(coefficients.report())
        return
    if completed_alpha is not None:
        raise click.UsageError("--completed needs a DATCOM output, not an input card")
    from .card import read_card
    from .card.table import format_card_table

    card = _run(ctx, read_card, file)
    click.echo(format_card_table(card, notes=notes), nl=False)


def _parse_targets(ctx: click.Context, param: click.Parameter, values: tuple[str, ...]) -> list[str]:
    from .convert import parse_targets

    try:
        return parse_targets(values or ("all",))
    except ValueError as error:
        raise click.BadParameter(str(error)) from None


@main.command()
@click.argument("inputs", nargs=-1, required=True, metavar="FILE_OR_DIR...")
@click.option("--to", "targets", multiple=True, callback=_parse_targets, metavar="TARGETS",
              help="Comma-separated targets: python, c, jsbsim, ss (state space) or all [default: all].")
@click.option("-o", "--output-dir", type=click.Path(file_okay=False), default="models", show_default=True,
              help="Folder the models are written to: <folder>/<input name>/<target>/...")
@click.option("-a", "--airframe", type=click.Path(),
              help="Airframe TOML: mass, inertia, reference geometry and trim point (else defaulted).")
@click.option("--case", "cases", multiple=True, callback=_parse_cases, metavar="PART=N",
              help="DATCOM case of a part: basic, dynamic, elevator, flap or aileron (repeat; N=0: none; default: "
                   "the assembly rule, see README).")
@click.option("--name", help="Aircraft name (file and symbol names); default the airframe's, else the file's.")
@click.option("-j", "--jobs", type=click.IntRange(min=1), default=1, show_default=True,
              help="Outputs converted in parallel, in that many processes.")
@click.option("--partial", is_flag=True,
              help="Convert an output DATCOM did not finish (no END OF JOB) from the pages it printed, with a "
                   "warning in every banner; without it such an output is a failure.")
@DERIV_OPTION
@click.pass_context
def convert(ctx: click.Context, inputs: tuple[str, ...], targets: list[str], output_dir: str,
            airframe: str | None, cases: dict[str, int], name: str | None, jobs: int, partial: bool,
            deriv: str) -> None:
    """Compile DATCOM outputs into models: Python, C, JSBSim and state space.

    FILE_OR_DIR are printed outputs or DATCOM+ .csv/.lfi files, folders searched
    for printed outputs (*.out, for006.dat) or glob patterns.  For each, prints
    which DATCOM case gave which part, the warnings of the output that touch the
    tables the model is made of (DATCOM's own, cells printed as NaN or ******),
    and the terms that are missing, filled, defaulted or given, then writes the
    targets; the files name the input by its file name alone.  Without
    an airframe file the mass comes from FLTCON WT, the inertias from typical radii
    of gyration and the trim point from level flight at DATCOM's first flight
    condition.  When the linear models cannot be had (a derivative DATCOM did not
    give) the state space is left out and the reason printed.  Exit 1 when any
    input failed (each listed as file:line:col: message).
    """
    import glob
    from pathlib import Path

    from .cli_files import replace_folder
    from .convert import convert_one, destinations, find_outputs
    from .output.kinds import NO_SUCH_FILE

    _airframe(ctx, airframe)
    found, unmatched = find_outputs(inputs)
    for argument in unmatched:
        why = ("no DATCOM output there" if glob.has_magic(argument) else
               NO_SUCH_FILE if not os.path.exists(argument) else
               "no DATCOM output there (a folder is searched for *.out and for006.dat)")
        click.echo(f"error: {argument}: {why}", err=True)
    several = len(found) > 1 or any(Path(arg).is_dir() or glob.has_magic(arg) for arg in inputs)
    work = [(str(path), targets, airframe, cases, name, deriv.upper(), partial) for path, _ in found]
    results = _map(convert_one, work, jobs)
    root, failed, written = Path(output_dir), [], 0
    folders = destinations(found, several)
    for (path, base), folder, result in zip(found, folders, results):
        if result.error is not None:
            failed.append(result.error)
            click.echo(f"error: {result.error}", err=True)
            continue
        for line in result.summary:
            click.echo(line)
        folder = root / folder
        for target, texts in result.files.items():
            try:
                paths = replace_folder(folder / target, texts)
            except OSError as error:
                failed.append(f"{path}: {target} not written: {error}")
                click.echo(f"error: {failed[-1]}", err=True)
                continue
            written += len(paths)
            if not several:
                for file in paths:
                    click.echo(f"wrote {file}")
    if several or len(inputs) > 1:  # a batch: its summary (one file's failure is its error line alone)
        click.echo(f"converted {len(found) - len(failed)} of {len(found)} output(s) into {root} "
                   f"({written} files); {len(failed)} failed" + (f", {len(unmatched)} argument(s) matched nothing"
                                                                 if unmatched else ""), err=True)
    if failed or unmatched or not found:
        sys.exit(EXIT_INPUT_ERROR)


def _map(function, work: list[tuple], jobs: int) -> list:
    """``function(*item)`` for each item, in order, in ``jobs`` processes; a progress bar on a terminal.

    The worker processes ignore Ctrl-C; the parent, on Ctrl-C, terminates them and stops (a pool that
    waited for its workers to finish their queue could wait for ever on one blocked in a full pipe).
    """
    import contextlib

    with contextlib.ExitStack() as stack:
        pool = None
        try:  # from the pool's start: a Ctrl-C while it starts its workers terminates them too
            if jobs > 1 and len(work) > 1:
                import multiprocessing

                pool = multiprocessing.Pool(processes=jobs, initializer=_ignore_interrupts)
                results = pool.imap(_apply, [(function, item) for item in work])
            else:
                results = (function(*item) for item in work)
            if sys.stderr.isatty() and len(work) > 1:
                results = stack.enter_context(click.progressbar(results, length=len(work), label="converting",
                                                                file=sys.stderr))
            gathered = list(results)
        except BaseException:
            if pool is not None:
                pool.terminate()
                pool.join()
            raise
        if pool is not None:
            pool.close()
            pool.join()
        return gathered


def _ignore_interrupts() -> None:
    """A worker's start: Ctrl-C is the parent's to handle (it terminates the workers)."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _apply(call: tuple) -> object:
    function, item = call
    return function(*item)


MAX_POINTS = 100_000  # of a START:STOP:STEP range


def _values(text: str | None, what: str) -> list[float] | None:
    """``"5"`` -> [5.0]; ``"0:10:2"`` -> [0, 2, ..., 10] (the stop included when it falls on a step)."""
    if text is None:
        return None
    try:
        parts = [float(x) for x in text.split(":")]
    except ValueError:
        raise click.BadParameter(f"{text!r}: give a number or START:STOP:STEP", param_hint=what) from None
    if not all(math.isfinite(x) for x in parts):
        raise click.BadParameter(f"{text!r}: the numbers must be finite", param_hint=what)
    if len(parts) == 1:
        return parts
    if len(parts) != 3 or parts[2] <= 0 or parts[1] < parts[0]:
        raise click.BadParameter(f"{text!r}: give START:STOP:STEP with STOP >= START and STEP > 0",
                                 param_hint=what)
    start, stop, step = parts
    count = (stop - start) / step + 1e-9
    if count >= MAX_POINTS:
        raise click.BadParameter(f"{text!r}: {count:.3g} points; a range gives at most {MAX_POINTS}",
                                 param_hint=what)
    return [start + k * step for k in range(int(count) + 1)]


TABLE_KINDS = ("static", "dynamic", "downwash", "symmetric", "induced_drag", "yawing", "rolling")  # query --table
AXIS_OPTIONS = {"alpha": "--alpha", "delta": "--delta", "mach": "--mach", "alt": "--alt"}


@main.command()
@click.argument("file", type=click.Path())
@click.argument("coefficient")
@click.option("--alpha", help="Angle of attack [deg]: a value or START:STOP:STEP.")
@click.option("--delta", help="Control deflection [deg] (tables over DELTA): a value or START:STOP:STEP.")
@click.option("--mach", type=float, help="Mach number (needed when the case has several; when each Mach number "
                                         "has its own altitude (LOOP=1), it names the condition alone).")
@click.option("--alt", type=float, help="Altitude in the output's units (needed when the case has several and "
                                        "--mach does not name the condition).")
@click.option("--case", "case_number", type=int, help="DATCOM case (default: the first that prints COEFFICIENT).")
@click.option("--config", "configuration", metavar="TITLE",
              help="Configuration (a page title as `show` prints it, or a part of one: 'wing-body'), when the case "
                   "prints COEFFICIENT for several (BUILD, a device's pages).")
@click.option("--table", "kind", type=click.Choice(TABLE_KINDS),
              help="Table or matrix kind, when COEFFICIENT is in several (CN: static or yawing).")
@click.option("--clamp", is_flag=True, help="Hold the end values outside the printed rows instead of failing.")
@click.option("--json", "as_json", is_flag=True,
              help='Print JSON for scripts: each point {"alpha": x, "value": v} or {"alpha": x, "value": null, '
                   '"missing": why}.')
@click.pass_context
def query(ctx: click.Context, file: str, coefficient: str, alpha: str | None, delta: str | None,
          mach: float | None, alt: float | None, case_number: int | None, configuration: str | None,
          kind: str | None, clamp: bool, as_json: bool) -> None:
    """COEFFICIENT of the DATCOM output FILE at a point, as DATCOM printed it (its units).

    Interpolates linearly between printed rows and never across a missing cell:
    then the value is missing, with its reason: NDM (no DATCOM method), NA (not
    applicable), ****** (overflow), NaN, Inf, 3.40E+38 (DATCOM's fill value),
    blank (nothing printed in the field) or "not computed" (no cell there at all:
    a flight condition the case did not run, a row its page does not have); the
    reasons of two cells are both given ("NDM, NA").  A case that does not print
    COEFFICIENT at all is an error.  With a range (--alpha 0:10:2) prints one row
    per point.
    """
    import json

    from .output.query import CaseQuery, NotPrinted, QueryError, meaning

    alphas, deltas = _values(alpha, "--alpha"), _values(delta, "--delta")
    if alphas is None and deltas is None:
        raise click.UsageError("give --alpha (tables over ALPHA) or --delta (tables over DELTA), or both (a matrix "
                               "over ALPHA x DELTA)")
    if alphas is not None and deltas is not None and len(alphas) > 1 and len(deltas) > 1:
        raise click.UsageError("a range (START:STOP:STEP) on one of --alpha and --delta only")
    for name, value in (("--mach", mach), ("--alt", alt)):
        if value is not None and not math.isfinite(value):
            raise click.BadParameter(f"{value!r}: the number must be finite", param_hint=name)
    ranged = alphas is None or (deltas is not None and len(deltas) > 1)  # the points are over DELTA
    axis, points = ("delta", deltas) if ranged else ("alpha", alphas)
    other = alphas if ranged else deltas
    output = _run(ctx, _printed_output(ctx, file, "query"), file)
    fixed = {k: v for k, v in (("delta" if axis == "alpha" else "alpha", other[0] if other else None),
                               ("mach", mach), ("alt", alt)) if v is not None}
    cases = [c for c in output.cases if case_number is None or c.number == case_number]
    if not cases:
        _fail(ctx, QueryError(f"{file}: there is no case {case_number} (its cases: "
                              f"{', '.join(str(c.number) for c in output.cases)})"))
    for case in cases:
        try:
            asked = CaseQuery(case, coefficient, configuration=configuration, kind=kind)
            condition = {k: v for k, v in asked.point(**{axis: points[0]}, **fixed).items() if k != axis}
            values = [asked.value(clamp=clamp, **{axis: x}, **fixed) for x in points]
            break
        except NotPrinted as problem:
            if case_number is None:
                continue
            _fail(ctx, problem, f"{file}: {_cli_words(problem)}")
        except QueryError as problem:
            message = _cli_words(problem)
            prefix = "" if message.startswith("case ") else f"case {case.number}: "
            _fail(ctx, problem, f"{file}: {prefix}{message}")
    else:
        where = "".join(f" {option} {value}" for option, value in (("--config", configuration), ("--table", kind))
                        if value)
        _fail(ctx, QueryError(f"{file}: no case prints {coefficient}" + (f" with{where}" if where else "")))
    if as_json:
        rows = [{axis: x, "value": v.value} if v.missing is None else {axis: x, "value": None, "missing": v.missing}
                for x, v in zip(points, values)]
        click.echo(json.dumps({"file": file, "case": case.number, "coefficient": coefficient, **condition,
                               "points": rows}, allow_nan=False))
    elif len(points) == 1:
        value = values[0]
        click.echo(f"{value.value:.10g}" if value.missing is None else
                   f"missing: {value.missing} ({meaning(value.missing)})")
    else:
        click.echo(f"{axis.upper():>10} {coefficient:>14}")
        for x, v in zip(points, values):
            click.echo(f"{x:>10.4g} {f'{v.value:.8g}' if v.missing is None else f'missing: {v.missing}':>14}")


def _cli_words(problem) -> str:
    """A query's error in the command line's words: its options, never Python keywords."""
    import re
    import shlex

    from .output.query import AxisError, ChoiceNeeded

    if isinstance(problem, AxisError):
        return _axis_hint(problem)
    if isinstance(problem, ChoiceNeeded):
        option = "--config" if problem.what == "configuration" else "--table"
        listed = "; ".join(problem.choices) if problem.what == "configuration" else ", ".join(problem.choices)
        head = problem.message.split(":", 1)[0]
        return f"{head}: {listed}; choose one with {option}, e.g. {option} {shlex.quote(problem.choices[0])}"
    message = problem.message.replace("pass clamp=True", "pass --clamp")
    return re.sub(r"\b(alpha|delta|mach|alt)=(?=[-+.\dni])", lambda m: f"{AXIS_OPTIONS[m.group(1)]} ", message)


def _axis_hint(problem) -> str:
    """An :class:`~datcomkit.output.query.AxisError` as the options to give."""
    name, axes, unit = problem.coefficient, problem.axes, problem.altitude_unit
    over = [a for a in axes if a in ("alpha", "delta")]
    if problem.unknown:
        wrong = ", ".join(AXIS_OPTIONS[a] for a in problem.unknown)
        return (f"{name} is printed over {' x '.join(a.upper() for a in over)}: give "
                f"{' and '.join(AXIS_OPTIONS[a] for a in over)}, not {wrong}")
    needed = problem.needed
    if set(needed) <= {"mach", "alt"} and problem.paired:
        pairs = ", ".join(f"Mach {m:g} at {a:g} {unit}".rstrip() for m, a in problem.conditions)
        given = {a: v for a, v in problem.given.items() if a in ("mach", "alt")}
        named = [c for c in problem.conditions
                 if all(math.isclose(c[0 if a == "mach" else 1], v, rel_tol=1e-9) for a, v in given.items())]
        said = " ".join(f"{AXIS_OPTIONS[a]} {v:g}" for a, v in given.items())
        mach, altitude = problem.conditions[0]
        return (f"{name} is printed at {len(problem.conditions)} flight conditions, each Mach number at its own "
                f"altitude ({pairs}): "
                + (f"{said} is none of them; " if given and not named else
                   f"{said} names {len(named)} of them; " if given else "")
                + f"give the --mach of one of them (e.g. --mach {mach:g}: its altitude follows), or --mach and "
                  f"--alt (e.g. --mach {mach:g} --alt {altitude:g})")
    words = {"alpha": "ALPHA", "delta": "DELTA", "mach": "Mach number", "alt": "altitude"}
    parts = [f"{words[a]} ({', '.join(f'{v:g}' for v in axes[a])}{' ' + unit if a == 'alt' and unit else ''})"
             for a in needed]
    example = " ".join(f"{AXIS_OPTIONS[a]} {axes[a][0]:g}" for a in needed)
    return (f"{name} varies with {' and '.join(parts)}: give {' and '.join(AXIS_OPTIONS[a] for a in needed)}, "
            f"e.g. {example}")


@main.command()
@click.argument("files", nargs=-1, required=True, type=click.Path())
@click.option("--notes/--no-notes", default=True, show_default=True,
              help="Include notes: dialect and style, an output's NDM and NA cells.")
@click.pass_context
def check(ctx: click.Context, files: tuple[str, ...], notes: bool) -> None:
    """Diagnostics of DATCOM cards and outputs: one `file:line:col: severity: message` per line.

    For an output, besides what DATCOM printed (its warnings and errors): a warning per
    table column with cells printed as ****** (overflow), NaN, Inf or 3.40E+38, and a note
    per column with NDM (no DATCOM method) or NA (not applicable) cells, each at its first
    such cell.  A file that cannot be read is one `error: FILE: ...` line (as every
    command says it); the other files are checked.  Exit 1 when a file cannot be read or
    has an error-level diagnostic.
    """
    from .errors import DatcomError, Severity
    from .output.kinds import input_kind

    bad = False
    for file in files:
        try:
            kind = input_kind(file)
            if kind != "card":
                from .output.kinds import read_any
                from .output.query import missing_cells

                output = read_any(file, kind=kind)
                diagnostics = sorted([*output.diagnostics, *(group.diagnostic() for group in missing_cells(output))],
                                     key=lambda d: d.line or 0)
            else:
                from .card import read_card

                diagnostics = read_card(file).diagnostics
        except (DatcomError, OSError) as error:
            if ctx.obj and ctx.obj.get("debug"):
                raise
            message = error if isinstance(error, DatcomError) else f"{error.filename or file}: {error.strerror}"
            click.echo(f"error: {message}", err=True)
            bad = True
            continue
        for diagnostic in diagnostics:
            if notes or diagnostic.severity is not Severity.NOTE:
                click.echo(str(diagnostic))
        bad = bad or any(d.severity is Severity.ERROR for d in diagnostics)
        errors = sum(d.severity is Severity.ERROR for d in diagnostics)
        warnings = sum(d.severity is Severity.WARNING for d in diagnostics)
        click.echo(f"{file}: {errors} error(s), {warnings} warning(s)", err=True)
    if bad:
        sys.exit(EXIT_INPUT_ERROR)


def _compiled(ctx: click.Context, file: str | None, airframe: str | None, cases: dict[str, int], deriv: str):
    """The model FILE and the airframe file compile into (the one ``convert`` writes)."""
    from .aero.compiler import compile_model
    from .derive.airframe import load_airframe
    from .output.kinds import read_any

    if file:
        _input(ctx, file, output=True)
    _airframe(ctx, airframe)
    output = _run(ctx, read_any, file, deriv=deriv.upper()) if file else None
    frame = _run(ctx, load_airframe, airframe) if airframe else None
    return _run(ctx, compile_model, output, frame, **_case_options(cases))


def _report(result, as_json: bool) -> None:
    """Print a result (a trim point, a stability verdict) as its lines, or as JSON."""
    import json

    if as_json:
        click.echo(json.dumps(result.model_dump(), default=float))
    else:
        for line in result.lines():
            click.echo(line)


@main.command(name="linearize")
@click.argument("file", required=False, type=click.Path())
@click.option("-a", "--airframe", required=True, type=click.Path(),
              help="Airframe TOML: mass, inertia, flight condition (and coefficients without FILE).")
@click.option("--case", "cases", multiple=True, callback=_parse_cases, metavar="PART=N",
              help="DATCOM case of a part: basic, dynamic, elevator, flap or aileron (repeat; N=0: none).")
@click.option("--method", type=click.Choice(["jacobian", "paper"]), default="jacobian", show_default=True,
              help="jacobian: the exact linearisation of the compiled model; paper: seed 000's Table 3/4 formulas.")
@click.option("--at", "at", type=click.Choice(["trim", "given"]), default="trim", show_default=True,
              help="trim: trimmed first; given: the airframe file's alpha0, theta0, delta_e0 as they are.")
@click.option("--lon-form", type=click.Choice(["w", "alpha"]), default="w", show_default=True,
              help="Longitudinal states (u, w, q, theta) or (u, alpha, q, theta).")
@click.option("--lat-form", type=click.Choice(["v", "beta"]), default="v", show_default=True,
              help="Lateral states (v, p, r, phi) or (beta, p, r, phi).")
@click.option("--json", "as_json", is_flag=True, help="Print the trim point, matrices and modes as JSON.")
@DERIV_OPTION
@click.pass_context
def linearize_command(ctx: click.Context, file: str | None, airframe: str, cases: dict[str, int], method: str,
                      at: str, lon_form: str, lat_form: str, as_json: bool, deriv: str) -> None:
    """The state-space matrices A, B of FILE at the airframe's trim, the trim point, and the modes.

    FILE (a printed .out, DATCOM+ .csv or .lfi) is compiled with the airframe file into the
    same model ``convert`` writes; the matrices are that model's: by default the Jacobian of
    its rigid-body equations at the trim (the trim point and its residuals are printed first).
    Without FILE the model is the airframe file's [coefficients] alone.
    """
    import json

    from . import linearize

    model = _compiled(ctx, file, airframe, cases, deriv)
    lin = _run(ctx, linearize, model, method=method, at=at, lon_form=lon_form, lat_form=lat_form)
    if as_json:
        document = {motion: {"states": list(m.states), "inputs": list(m.inputs),
                             "A": [list(row) for row in m.A], "B": [list(row) for row in m.B],
                             "modes": [mode.model_dump() for mode in m.modes()]}
                    for motion, m in (("longitudinal", lin.longitudinal), ("lateral", lin.lateral))}
        document.update(trim=lin.point.model_dump(), method=lin.method, notes=list(lin.notes))
        click.echo(json.dumps(document, default=float))
        return
    for line in lin.lines():
        click.echo(line)
    for motion, linear in (("Longitudinal", lin.longitudinal), ("Lateral", lin.lateral)):
        click.echo(f"{motion}: x = ({', '.join(linear.states)}), u = ({', '.join(linear.inputs)})")
        for name, matrix in (("A", linear.A), ("B", linear.B)):
            click.echo(f"  {name} =")
            for row in matrix:
                click.echo("    " + " ".join(f"{x:>12.5g}" for x in row))
        click.echo(f"  {'mode':<17} {'wn rad/s':>10} {'zeta':>8} {'tau s':>9} {'t1/2 s':>9} {'t2 s':>9}")
        for mode in linear.modes():
            cells = [mode.natural_frequency, mode.damping_ratio, mode.time_constant, mode.time_to_half,
                     mode.time_to_double]
            click.echo(f"  {mode.name:<17} " + " ".join(f"{'-' if c is None else f'{c:.4g}':>{w}}"
                                                       for c, w in zip(cells, (10, 8, 9, 9, 9))))


@main.command(name="trim")
@click.argument("file", required=False, type=click.Path())
@click.option("-a", "--airframe", required=True, type=click.Path(),
              help="Airframe TOML: mass, inertia, [flight] airspeed, altitude, gamma, flap (and coefficients "
                   "without FILE).")
@click.option("--case", "cases", multiple=True, callback=_parse_cases, metavar="PART=N",
              help="DATCOM case of a part: basic, dynamic, elevator, flap or aileron (repeat; N=0: none).")
@click.option("--json", "as_json", is_flag=True, help="Print the trim point as JSON.")
@DERIV_OPTION
@click.pass_context
def trim_command(ctx: click.Context, file: str | None, airframe: str, cases: dict[str, int], as_json: bool,
                 deriv: str) -> None:
    """Steady wings-level flight of FILE's compiled model at the airframe file's [flight]: alpha, elevator, throttle.

    All six force and moment equations are balanced and their residuals printed; where no
    trim exists the error names the limit (the tables' alpha range, the elevator travel, the
    thrust).
    """
    from . import trim

    _report(_run(ctx, trim, _compiled(ctx, file, airframe, cases, deriv)), as_json)


@main.command(name="stability")
@click.argument("file", type=click.Path())
@click.option("-a", "--airframe", type=click.Path(),
              help="Airframe TOML: mass, CG and flight condition (else DATCOM's first condition, defaulted).")
@click.option("--case", "cases", multiple=True, callback=_parse_cases, metavar="PART=N",
              help="DATCOM case of a part: basic, dynamic, elevator, flap or aileron (repeat; N=0: none).")
@click.option("--json", "as_json", is_flag=True, help="Print the result as JSON.")
@DERIV_OPTION
@click.pass_context
def stability_command(ctx: click.Context, file: str, airframe: str | None, cases: dict[str, int], as_json: bool,
                      deriv: str) -> None:
    """Static stability of FILE's compiled model at its trim: CLa, Cma, dCm/dCL, neutral point, static margin
    (% of the reference chord and of the wing's MAC), Cnb and Clb, each judged stable or not."""
    from . import stability

    _report(_run(ctx, stability, _compiled(ctx, file, airframe, cases, deriv)), as_json)


@main.command()
@click.argument("file", type=click.Path())
@click.option("-o", "--output-dir", type=click.Path(file_okay=False), default="plots", show_default=True,
              help="Folder the PNG files are written to.")
@click.option("--dpi", type=click.IntRange(min=20, max=600), default=100, show_default=True,
              help="Resolution (a figure is 6.4 x 4.8 in).")
@click.option("--against", metavar="SWEPT", help="A sweep's sweep.nc: the swept variable on the x axis, e.g. "
                                                 "SYNTHS_XCG [default: the first swept].")
@click.option("--coefficient", metavar="NAME", help="A sweep's sweep.nc: what is plotted, e.g. Cma, x_np, "
                                                    "static_margin, CM [default: Cma].")
@click.option("--alpha", "alpha_deg", type=float, metavar="DEG",
              help="A sweep's sweep.nc: the angle of attack of a coefficient over alpha (CM, CL, ...).")
@click.option("--geometry", is_flag=True, help="Instead: a three-view of the aircraft as the card FILE (or an output's "
                                               "echoed card) describes it, <stem>_geometry.png, with the CG and, of "
                                               "an output, the neutral point.")
@click.pass_context
def plot(ctx: click.Context, file: str, output_dir: str, dpi: int, against: str | None, coefficient: str | None,
         alpha_deg: float | None, geometry: bool) -> None:
    """PNG plots of the DATCOM output FILE: CL, CD, Cm against alpha, one line per flight condition
    (every Mach number and altitude printed), the drag polar, the control increments against delta.
    Of a sweep's dataset FILE (sweep.nc): a coefficient against a swept variable, one plot per
    configuration, a line per value of the other swept variables.

    Missing cells are gaps, never zeros.  Needs matplotlib: pip install 'datcomkit[plot]'.
    """
    from pathlib import Path

    try:
        from .plot import plot_output

        import matplotlib  # noqa: F401 - fail here, with the hint, before reading the file
    except ImportError:
        _fail(ctx, click.UsageError("plotting needs matplotlib: pip install 'datcomkit[plot]'"))
    if geometry:
        from .geometry_plot import geometry_image

        if against or coefficient or alpha_deg is not None:
            raise click.UsageError("--against, --coefficient and --alpha are for a sweep's dataset, not --geometry")
        kind = _input(ctx, file)
        if kind not in ("card", "out"):
            _fail(ctx, click.UsageError(f"{file}: --geometry takes a card or a printed output (.out), whose echo "
                                        "holds the card"))
        data, lines = _run(ctx, geometry_image, file, kind, dpi=dpi)
        root = Path(output_dir)
        root.mkdir(parents=True, exist_ok=True)
        target = root / f"{Path(file).stem}_geometry.png"
        target.write_bytes(data)
        for line in lines:
            click.echo(line)
        click.echo(f"wrote {target}")
        return
    if not file.endswith(".nc") and (against or coefficient or alpha_deg is not None):
        raise click.UsageError("--against, --coefficient and --alpha are for a sweep's dataset (sweep.nc)")
    if file.endswith(".nc"):
        images = _sweep_images(ctx, file, against, coefficient, alpha_deg, dpi)
    else:
        output = _run(ctx, _printed_output(ctx, file, "plot"), file)
        images = plot_output(output, dpi=dpi)
    if not images:
        _fail(ctx, ValueError(f"{file}: no table to plot"))
    root = Path(output_dir)
    root.mkdir(parents=True, exist_ok=True)
    for name, data in images.items():
        (root / name).write_bytes(data)
        click.echo(f"wrote {root / name}")


@main.command()
@click.argument("files", nargs=-1, required=True, type=click.Path())
@click.option("--to", "to", required=True, type=click.Choice(["mat", "json", "csv", "netcdf"]),
              help="mat: MATLAB datcomimport's structure; json: every table; csv: tidy rows; netcdf: the dataset.")
@click.option("-o", "--output-dir", type=click.Path(file_okay=False), default=".", show_default=True,
              help="Folder the files are written to, each named after its input (freya.out -> freya.mat).")
@click.option("--fill", is_flag=True, help="mat only: 99999 for missing cells, as datcomimport with usenan=false "
                                          "(default NaN).")
@click.pass_context
def export(ctx: click.Context, files: tuple[str, ...], to: str, output_dir: str, fill: bool) -> None:
    """The data of DATCOM printed outputs FILE... in the formats people use.

    mat: the cell array `alldata` of MATLAB's datcomimport (one struct per case, its field
    names and shapes); json: every table of every page, missing cells null with their reason;
    csv: one row per case, configuration, Mach, altitude, alpha and delta, a column per
    coefficient and the reasons of the missing cells; netcdf: the labelled dataset of
    output.to_xarray() (CF flag variables for the reasons; needs xarray). Values are as DATCOM
    printed them (its units).
    """
    from pathlib import Path

    from .cli_files import replace_file
    from .export import FORMATS
    from .export import export as write

    if fill and to != "mat":
        raise click.UsageError("--fill applies to --to mat only (JSON says null, CSV leaves the cell empty)")
    if to == "netcdf":
        try:
            import xarray  # noqa: F401 - fail here, with the hint, before reading anything
        except ImportError:
            _fail(ctx, click.UsageError("netCDF export needs xarray: pip install 'datcomkit[xarray]'"))
    targets = [Path(output_dir) / (Path(file).stem + FORMATS[to]) for file in files]
    repeated = sorted({str(t) for t in targets if targets.count(t) > 1})
    if repeated:
        raise click.UsageError(f"two inputs would write {', '.join(repeated)}: export them to separate folders")
    for file, target in zip(files, targets):
        output = _run(ctx, _printed_output(ctx, file, "export"), file)
        data = _run(ctx, write, output, to, fill=fill)
        try:
            replace_file(target, data)
        except OSError as error:
            _fail(ctx, error, f"{target}: not written: {error.strerror}")
        click.echo(f"wrote {target}")


def _run_targets(ctx: click.Context, param: click.Parameter, values: tuple[str, ...]) -> list[str]:
    """``run --to``: no conversion unless given (DATCOM's output alone), else the targets as ``convert`` reads them."""
    return _parse_targets(ctx, param, values) if values else []


@main.command(name="run")
@click.argument("cards", nargs=-1, required=True, type=click.Path(), metavar="CARD...")
@click.option("--datcom", type=click.Path(), metavar="EXE",
              help="The DATCOM executable [default: $DATCOMKIT_DATCOM, else `datcom` on the PATH]; datcomkit ships "
                   "none: bring your own.")
@click.option("--style", type=click.Choice(["argument", "stdin", "datcomplus"]),
              help="How it is called: argument (`datcom CARD`, writes output.dat), stdin (PDAS: the card's name on "
                   "standard input, for006.dat or datcom.out), datcomplus (DATCOM+: CARD.out) [default: detected "
                   "from the file each run leaves].")
@click.option("--timeout", type=click.FloatRange(min=0, min_open=True), metavar="SECONDS",
              help="Seconds a run may take before it is killed [default: 60, 500 times the slowest card of the "
                   "corpus].")
@click.option("-o", "--output-dir", type=click.Path(file_okay=False), default=".", show_default=True,
              help="Folder the outputs are written to, each as <card name>.out (with --to, the models in "
                   "<card name>/<target>/), as DATCOM writes beside itself.")
@click.option("--to", "targets", multiple=True, callback=_run_targets, metavar="TARGETS",
              help="Also convert each output as convert does: python, c, jsbsim, ss (state space) or all, "
                   "comma-separated [default: none, the output alone].")
@click.option("-a", "--airframe", type=click.Path(),
              help="Airframe TOML for --to: mass, inertia, reference geometry and trim point (else defaulted).")
@click.pass_context
def run_command(ctx: click.Context, cards: tuple[str, ...], datcom: str | None, style: str | None,
                timeout: float | None, output_dir: str, targets: list[str], airframe: str | None) -> None:
    """Run the user's DATCOM on each input CARD and write its printed output.

    Each card file runs unchanged, alone in a fresh temporary folder (removed after), so the
    output is what DATCOM prints for it byte for byte; it is written as DIR/<card name>.out
    and DATCOM's warnings and errors are printed (file:line:col of that file).  A card DATCOM
    rejected (ILLEGAL CONTROL CARD, CASE NOT RUN, ...) is written and its errors printed; a
    crash, a timeout or an output DATCOM did not finish is one error line naming the card,
    and nothing is written for it.  With --to each output is converted as `convert` does.
    Exit 1 when any card failed or was rejected.
    """
    from pathlib import Path

    from .cli_files import replace_file, replace_folder
    from .convert import convert_one, destination, folder_name
    from .errors import DatcomError, Severity
    from .output.kinds import InputFileError, input_kind
    from .runner import DEFAULT_TIMEOUT, execute, find_executable

    if airframe is not None and not targets:
        raise click.UsageError("-a/--airframe is for --to: without --to only DATCOM's output is written")
    _airframe(ctx, airframe)
    root = Path(output_dir)
    written = [root / f"{folder_name(Path(card).stem)}.out" for card in cards]
    repeated = sorted({str(path) for path in written if written.count(path) > 1})
    if repeated:
        raise click.UsageError(f"two cards would write {', '.join(repeated)}: run them into separate folders")
    executable = _run(ctx, find_executable, datcom, style)
    failed = 0
    for card, target in zip(cards, written):
        try:
            kind = input_kind(card)
            if kind != "card":
                raise InputFileError(f"a DATCOM {'printed output' if kind == 'out' else 'DATCOM+ .' + kind}, not an "
                                     "input card: run takes the cards DATCOM reads", file=card)
            ran = execute(card, executable, timeout=DEFAULT_TIMEOUT if timeout is None else timeout,
                          source=str(target))
            output = ran.checked()
            replace_file(target, ran.result.output_text.encode("latin-1"))
        except (DatcomError, OSError) as error:
            if ctx.obj and ctx.obj.get("debug"):
                raise
            message = error if isinstance(error, DatcomError) else f"{error.filename or card}: {error.strerror}"
            click.echo(f"error: {message}", err=True)
            failed += 1
            continue
        click.echo(f"wrote {target} (DATCOM ran {ran.result.seconds:.3f} s, {ran.result.style} style)")
        if ran.result.status == "rejected" or not targets:
            for diagnostic in output.diagnostics:
                if diagnostic.severity is not Severity.NOTE:
                    click.echo(str(diagnostic))
        if ran.result.status == "rejected":
            click.echo(f"error: {card}: DATCOM rejected the card: {ran.result.message}", err=True)
            failed += 1
            continue
        if targets:
            result = convert_one(str(target), targets, airframe, {})
            if result.error is not None:
                click.echo(f"error: {result.error}", err=True)
                failed += 1
                continue
            for line in result.summary:
                click.echo(line)
            unwritten = False
            for name, texts in result.files.items():
                folder = root / destination(target, root, False) / name
                try:
                    replace_folder(folder, texts)
                except OSError as error:
                    click.echo(f"error: {target}: {name} not written: {error}", err=True)
                    unwritten = True
                    continue
                click.echo(f"wrote {folder}/ ({len(texts)} files)")
            failed += unwritten
    if len(cards) > 1:
        click.echo(f"ran {len(cards) - failed} of {len(cards)} card(s) into {root}; {failed} failed", err=True)
    if failed:
        sys.exit(EXIT_INPUT_ERROR)


@main.command(name="sweep")
@click.argument("card", type=click.Path())
@click.option("--vary", "specs", multiple=True, required=True,
              metavar="[CASE:]NAMELIST.VAR[(I)]=START:STOP:N|V1,V2,...",
              help="A variable and its values: N values from START to STOP inclusive, or the list given (repeat: the "
                   "points are the cartesian product). Without CASE: every case whose own cards give the namelist "
                   "(SAVE carries it on); VAR(I) an array element, 1-based. See README, Sweeps.")
@click.option("-o", "--output-dir", required=True, type=click.Path(file_okay=False),
              help="Folder of sweep.nc (the dataset), sweep.csv (tidy rows) and cache/ (one file per finished point: "
                   "the same command again runs only the points not there).")
@click.option("-j", "--jobs", type=click.IntRange(min=1),
              help="DATCOM runs at a time, each in a process of its own [default: the CPUs this process may use, "
                   "as each point is one single-threaded DATCOM run and its reading; 1 runs in this process].")
@click.option("--datcom", type=click.Path(), metavar="EXE",
              help="The DATCOM executable [default: $DATCOMKIT_DATCOM, else `datcom` on the PATH; on a Dask cluster "
                   "the same rule on each worker].")
@click.option("--style", type=click.Choice(["argument", "stdin", "datcomplus"]),
              help="How DATCOM is called (see `datcomkit run --help`) [default: detected on each run].")
@click.option("--timeout", type=click.FloatRange(min=0, min_open=True), metavar="SECONDS",
              help="Seconds a run may take before it is killed: the point is then 'timed_out' [default: 60].")
@click.option("--alpha", "alpha_ref", type=float, default=0.0, show_default=True, metavar="DEG",
              help="Angle of attack of the derived figures (Cma, CLa, static margin, neutral point): DATCOM's CMA and "
                   "CLA there, linear between its printed angles [default 0: the linear range, where the neutral "
                   "point is a property of the aircraft].")
@click.option("--executor", type=click.Choice(["process", "dask"]), default="process", show_default=True,
              help="process: a pool of --jobs processes here; dask: the workers of the Dask cluster at --scheduler "
                   "(datcomkit and DATCOM installed on each).")
@click.option("--scheduler", metavar="ADDRESS", help="The Dask scheduler for --executor dask (tcp://host:8786).")
@click.pass_context
def sweep_command(ctx: click.Context, card: str, specs: tuple[str, ...], output_dir: str, jobs: int | None,
                  datcom: str | None, style: str | None, timeout: float | None, alpha_ref: float, executor: str,
                  scheduler: str | None) -> None:
    """Run CARD at every point of a grid of input values and gather the results into one dataset.

    Each point's card is CARD with the --vary values set (written as `datcomkit` writes cards),
    run by DATCOM and read; the outputs become one labelled dataset, the schema of
    `export --to netcdf` with the swept variables as leading dimensions, each point's status
    (ok, rejected, crashed, timed_out, unfinished) and message, and per configuration and
    flight condition Cma, CLa, the static margin and the neutral point x_np at --alpha.
    Written to DIR/sweep.nc and DIR/sweep.csv; progress on stderr, a summary at the end.
    Ctrl-C keeps the finished points: the same command resumes.  Exit 1 when no point is ok.
    """
    import time
    from pathlib import Path

    from .cli_files import replace_file
    from .errors import DatcomError
    from .runner import DEFAULT_TIMEOUT
    from .sweep_data import to_csv, to_netcdf
    from .sweep_run import run_sweep
    from .sweep_spec import note, parse

    if _input(ctx, card) != "card":
        _fail(ctx, DatcomError(f"{card}: a DATCOM output, not an input card: sweep varies the card DATCOM reads"))
    try:
        import xarray  # noqa: F401 - fail here, with the hint, before running anything
    except ImportError:
        _fail(ctx, click.UsageError("sweep needs xarray: pip install 'datcomkit[sweep]'"))
    if (executor == "dask") != (scheduler is not None):
        raise click.UsageError("--executor dask needs --scheduler ADDRESS, and --scheduler is for --executor dask")
    if executor == "dask" and jobs is not None:
        raise click.UsageError("--jobs is for --executor process: a Dask cluster runs as many points as its workers' "
                               "threads")
    try:
        varies = [parse(spec) for spec in specs]
    except DatcomError as error:
        raise click.UsageError(str(error)) from None
    for vary in varies:
        if note(vary):
            click.echo(f"note: {note(vary)}", err=True)
    pool = client = None
    if executor == "dask":
        try:
            import distributed
        except ImportError:
            _fail(ctx, click.UsageError("--executor dask needs dask: pip install 'datcomkit[dask]'"))
        try:
            client = distributed.Client(scheduler, timeout=30)
        except (OSError, TimeoutError) as error:
            _fail(ctx, error, f"the Dask scheduler {scheduler} cannot be reached: {error}")
        pool = client.get_executor()
    elif jobs is None:
        jobs = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1
    started, shown = time.perf_counter(), [0]
    where = (f"on the Dask cluster at {scheduler}" if executor == "dask" else
             "in this process" if jobs == 1 else f"in {jobs} processes")

    def progress(done: int, total: int, cached: int) -> None:
        if done == 0:
            click.echo(f"sweep: {total} points of {card}, {cached} from the cache; running {total - cached} {where}",
                       err=True)
        tenth = 10 * done // total
        if done and tenth > shown[0]:  # a line every tenth of the points
            shown[0] = tenth
            click.echo(f"sweep: {done}/{total} points ({100 * done // total} %), {time.perf_counter() - started:.1f} s",
                       err=True)

    root = Path(output_dir)
    # The command's own choice for its process (the library never touches the collector): what the imports
    # made (xarray's ~100,000 objects) frozen out of the cyclic collector, which otherwise walks it at each full
    # collection while the points' pages and cells pile up (~0.6 ms a point of Freya's); the pool's workers,
    # forked after it, no longer write to those objects' pages for the collector either.
    gc.freeze()
    try:
        result = _run(ctx, run_sweep, card, varies, datcom=datcom, style=style, executor=pool, jobs=jobs or 1,
                      cache=root / "cache", timeout=DEFAULT_TIMEOUT if timeout is None else timeout,
                      alpha_ref=alpha_ref, progress=progress)
    except KeyboardInterrupt:
        click.echo(f"interrupted: the finished points are kept in {root / 'cache'}; the same command resumes",
                   err=True)
        sys.exit(130)
    finally:
        if client is not None:
            client.close()
    for name, data in (("sweep.nc", to_netcdf(result.dataset)), ("sweep.csv", to_csv(result.dataset).encode())):
        try:
            replace_file(root / name, data)
        except OSError as error:
            _fail(ctx, error, f"{root / name}: not written: {error.strerror}")
        click.echo(f"wrote {root / name}")
    for line in result.lines():
        click.echo(line)
    if not result.statuses["ok"]:
        sys.exit(EXIT_INPUT_ERROR)


def _sweep_images(ctx: click.Context, file: str, against: str | None, coefficient: str | None,
                  alpha: float | None, dpi: int) -> dict[str, bytes]:
    """``plot`` of a sweep's dataset: the PNGs of :func:`datcomkit.plot.plot_sweep`, or exit 1 with why not."""
    from .output.kinds import input_path
    from .plot import plot_sweep

    _run(ctx, input_path, file)
    try:
        import xarray
    except ImportError:
        _fail(ctx, click.UsageError("a sweep's dataset needs xarray: pip install 'datcomkit[sweep]'"))
    try:
        dataset = xarray.open_dataset(file, engine="scipy").load()
    except (OSError, ValueError, TypeError) as error:
        _fail(ctx, error, f"{file}: not a netCDF-3 file: plot takes a DATCOM output or the sweep.nc of "
                          "`datcomkit sweep`")
    if "status" not in dataset or not dataset["status"].dims:
        _fail(ctx, ValueError(f"{file}: a netCDF file, not a sweep's dataset (no status per point): plot takes a "
                              "DATCOM output or the sweep.nc of `datcomkit sweep`"))
    return _run(ctx, plot_sweep, dataset, against or dataset["status"].dims[0], coefficient or "Cma",
                alpha=alpha, dpi=dpi)


def _input(ctx: click.Context, path: str, *, output: bool = False) -> str:
    """The kind of the input file at ``path`` (``output``: a card is refused too), else its one-line error and
    exit 1: the rule of the module docstring."""
    from .output.kinds import input_kind

    return _run(ctx, input_kind, path, output=output)


def _printed_output(ctx: click.Context, path: str, command: str):
    """The reader of the printed output at ``path`` (after :func:`_input`; a device it lets through is read as
    one), or exit 1: a DATCOM+ .csv/.lfi has no flight condition for ``command`` to place its tables at."""
    import shlex

    kind = _input(ctx, path, output=True)
    if kind != "out":
        _fail(ctx, click.UsageError(f"{path}: a DATCOM+ .{kind} records no flight condition (Mach, altitude) for "
                                    f"{command} to place its tables at: give the run's printed output (.out); "
                                    f"`datcomkit show {shlex.quote(path)}` prints this file's tables"))
    from . import output

    return output.read_out


def _airframe(ctx: click.Context, path: str | None) -> None:
    """Exit 1 with the same words as :func:`_input` when ``-a`` names nothing or a directory."""
    if path is not None:
        from .output.kinds import input_path

        _run(ctx, input_path, path)


# The library's Python keywords that reach the command line, in its options' words.
OPTION_WORDS = {"pass clamp=True": "pass --clamp", "leave at='given' out": "leave --at given out"}


def _fail(ctx: click.Context, error: Exception, message: str | None = None):
    """Report ``error`` (as ``message`` if given) on stderr and exit 1; re-raise it with --debug."""
    if ctx.obj and ctx.obj.get("debug"):
        raise error
    text = str(message or error)
    for python, option in OPTION_WORDS.items():
        text = text.replace(python, option)
    click.echo(f"error: {text}", err=True)
    sys.exit(EXIT_INPUT_ERROR)


def _run(ctx: click.Context, function, *args, **kwargs):
    """Call ``function``; report a DatcomError as ``file:line:col: message`` and exit 1."""
    from .errors import DatcomError

    try:
        return function(*args, **kwargs)
    except DatcomError as error:
        _fail(ctx, error)
    except OSError as error:
        _fail(ctx, error, f"{error.filename or ''}: {error.strerror}")


if __name__ == "__main__":  # pragma: no cover
    main()
