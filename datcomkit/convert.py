"""Batch conversion: DATCOM outputs found on disk, compiled and emitted, one result per input.

The command line's ``convert`` is a thin layer over this module: :func:`find_outputs`
expands files, folders and glob patterns into the printed outputs they hold,
:func:`convert_one` compiles one of them and emits the chosen targets as text (it
runs in worker processes, so it takes and returns plain picklable values), and
:func:`destination` says where each file goes.  Only the command line writes.

The summary of each output lists, besides the model's parts and terms, the output's
warnings that touch what the model is made of (:func:`output_warnings`).  The files
written name the output and the airframe file by their file names alone
(:func:`datcomkit.targets.sources.named_by_file`, applied by ``emit``): a generated
model does not carry the folders of the machine that made it.
"""

from __future__ import annotations

import glob
import os
import re
from dataclasses import dataclass, field
from pathlib import Path

from .targets import TARGETS as TARGET_NAMES

TARGET_ALIASES = {"ss": "statespace", "py": "python"}


def parse_targets(values: tuple[str, ...]) -> list[str]:
    """``("python,c", "ss")`` -> ``["python", "c", "statespace"]``; ``all`` is every target."""
    chosen: list[str] = []
    for value in values:
        for item in value.split(","):
            item = TARGET_ALIASES.get(item.strip().lower(), item.strip().lower())
            if item == "all":
                chosen += list(TARGET_NAMES)
            elif item in TARGET_NAMES:
                chosen.append(item)
            elif item:
                raise ValueError(f"unknown target {item!r}: choose from {', '.join(TARGET_NAMES)}, ss, all")
    return list(dict.fromkeys(chosen))


def find_outputs(arguments: tuple[str, ...]) -> tuple[list[tuple[Path, Path]], list[str]]:
    """``[(output file, the folder it was found under)]`` and the arguments that matched nothing.

    A file is taken as given (a printed output, or a DATCOM+ ``.csv``/``.lfi``); a folder is
    searched recursively for ``*.out`` and ``for006.dat`` files, each taken (one that is empty,
    binary or cut fails, listed, and the batch goes on; not the ``.csv``/``.lfi`` DATCOM+ writes
    beside an ``.out``: the same run again); an argument with ``* ? [`` that the shell did not
    expand is expanded here.
    """
    found: dict[Path, Path] = {}
    unmatched = []
    for argument in arguments:
        paths = [Path(p) for p in sorted(glob.glob(argument, recursive=True))] if glob.has_magic(argument) \
            else [Path(argument)]
        hits = 0
        for path in paths:
            if path.is_dir():  # every *.out and for006.dat: one that is not a whole output is a listed failure
                for candidate in sorted(path.rglob("*")):
                    if candidate.is_file() and (candidate.suffix.lower() == ".out"
                                                or candidate.name.lower() == "for006.dat"):
                        found.setdefault(candidate, path)
                        hits += 1
            elif path.exists():  # a file as given (a device too: it is read, and refused if endless)
                found.setdefault(path, path.parent)
                hits += 1
        if not hits:
            unmatched.append(argument)
    return list(found.items()), unmatched


FOLDER_LENGTH = 96  # characters of a folder name made from an input's name


def folder_name(text: str) -> str:
    """A folder name made from an input's name: ASCII letters, digits, ``.``, ``_`` and ``-`` only (no newline,
    ``$(...)`` or backtick reaches a shell that lists the folder), not starting with ``.`` or ``-``, at most
    :data:`FOLDER_LENGTH` characters."""
    name = re.sub(r"[^A-Za-z0-9._-]+", "_", text).lstrip(".-") or "output"
    return name[:FOLDER_LENGTH]


def destination(output: Path, root: Path, several: bool) -> Path:
    """The folder the targets of ``output`` go to, below ``-o``: its stem, or its path below ``root``, each
    part a :func:`folder_name`."""
    if not several:
        return Path(folder_name(output.stem))
    relative = output.relative_to(root) if output.is_relative_to(root) else Path(output.name)
    relative = relative.with_suffix("") if relative.suffix else relative.parent / f"{relative.name}_out"
    return Path(*(folder_name(part) for part in relative.parts))


def destinations(found: list[tuple[Path, Path]], several: bool) -> list[Path]:
    """:func:`destination` of each ``(output, root)``; where two would collide (``a/datcom.out``
    and ``b/datcom.out`` given as files), each path below the inputs' common folder instead."""
    folders = [destination(path, root, several) for path, root in found]
    if len(set(folders)) == len(folders):
        return folders
    common = Path(os.path.commonpath([path.resolve().parent for path, _ in found]))
    return [destination(path.resolve(), common, True) for path, _ in found]


@dataclass
class Result:
    """What converting one output gave: files by target, or the error that stopped it."""

    source: str
    files: dict[str, dict[str, str]] = field(default_factory=dict)
    summary: list[str] = field(default_factory=list)
    error: str | None = None


def convert_one(source: str, targets: list[str], airframe: str | None, cases: dict[str, int],
                name: str | None = None, deriv: str = "DEG", partial: bool = False) -> Result:
    """Compile ``source`` and emit ``targets`` (statespace only when the linear models exist).

    ``deriv`` is the DERIV of a DATCOM+ ``.csv``/``.lfi`` (which do not record it).  An output
    DATCOM did not finish (no END OF JOB) fails unless ``partial``; then its model says so.
    """
    from .aero.compiler import UNFINISHED, compile_model
    from .derive.airframe import load_airframe
    from .derive.linearize import linearize
    from .derive.trim import trim
    from .errors import DatcomError
    from .output.kinds import input_kind, read_any
    from .targets import emit
    from .targets.sources import named_by_file

    result = Result(source=source)
    try:
        kind = input_kind(source, output=True)  # a device is taken for an output here: read_any looks for itself
        output = read_any(source, deriv=deriv)
        if not getattr(output, "finished", True) and not partial:
            raise DatcomError(f"not converted: {UNFINISHED} (--partial converts what it printed)",
                              file=source, line=output.diagnostics[-1].line if output.diagnostics else None)
        frame = load_airframe(airframe) if airframe else None
        model = compile_model(output, frame, name=name, **{f"{part}_case": n for part, n in cases.items()})
        lines = summary(model)
        head = next(i for i, line in enumerate(lines) if not line.startswith("WARNING: ")) + 1
        result.summary += lines[:head] + [f"  {line}" for line in output_warnings(output, model)] + lines[head:]
        if kind != "out":
            result.summary.append(f"  deriv: the {Path(source).suffix or 'DATCOM+'} file does not say; DERIV {deriv} "
                                  "taken (--deriv to change)")
        linear_error, linearization = None, None
        if "statespace" in targets:
            try:
                linearization = linearize(model)
                result.summary += [f"  {line}" for line in linearization.lines()]
            except DatcomError as error:
                linear_error = str(error)
        if "statespace" not in targets or linear_error is not None:
            try:
                result.summary += [f"  {line}" for line in trim(model).lines()]
            except DatcomError as error:
                result.summary.append(f"  trim point: none ({error.message})")
        paths = [model.source, model.airframe_source]  # the files name their inputs by file name: renamed once
        model = named_by_file(model, paths)
        linearization = named_by_file(linearization, paths) if linearization is not None else None
        for target in targets:
            if target == "statespace" and linear_error is not None and len(targets) > 1:
                result.summary.append(f"  statespace: not written ({linear_error})")
                continue
            result.files[target] = emit(model, target, linearization=linearization)
    except DatcomError as error:
        result.error, result.files = str(error), {}
        if error.file is None:
            result.error = f"{source}: {error}"
    except OSError as error:
        result.error, result.files = f"{error.filename or source}: {error.strerror}", {}
    except Exception as error:  # noqa: BLE001 - a bug of datcomkit's: this input fails, the batch goes on
        result.error, result.files = (f"{source}: internal error: {type(error).__name__}: {error} (a bug of "
                                      "datcomkit's, not of the input: please report it)"), {}
    return result


def summary(model) -> list[str]:
    """What the model is made of, in the vocabulary's names: the lines ``convert`` prints."""
    lines = [f"WARNING: {warning}" for warning in model.warnings]
    lines += [f"{model.name}: " + (", ".join(f"{part} from case {n}" for part, n in model.cases.items())
                                  or "no DATCOM case (the airframe file's coefficients)")]
    for label, terms in (("missing", model.missing), ("filled", model.fitted), ("defaulted", model.defaulted),
                         ("given", model.given)):
        lines.append(f"  {label}: {', '.join(terms) or 'none'}")
    lines += [f"  replaced: {sentence}" for sentence in model.overridden]
    if model.assembly is not None:
        lines += [f"  {line}" for line in model.assembly.lines()]
    if model.cg is not None:
        lines.append(f"  cg: {model.cg_provenance}")
    if model.flight is not None and model.flight_note.startswith("defaulted"):
        lines.append(f"  trim: {model.flight_note}")
    elif model.flight is None:
        lines.append(f"  trim: none ({model.flight_note})")
    if model.gear is not None:
        how = "placed from the card's geometry" if model.gear.placed else "the airframe file's [gear]"
        kind = (f"none ({model.gear.launch} launch)" if model.gear.kind == "none" else f"{model.gear.kind}, {how}")
        lines.append(f"  gear (JSBSim): {kind}" + (f"; {'; '.join(model.gear.notes)}" if model.gear.notes else ""))
    if model.propulsion.engine != "thrust_law":  # a JSBSim engine: its trim is not datcomkit's
        from .targets.jsbsim_engines import summary_lines

        lines += [f"  {line}" for line in summary_lines(model)]
    return lines


# The tables each part of the model is read from, by (table kind, DATCOM column): the vocabulary's
# "static CL", "symmetric D(CD MIN) + induced_drag D(CDI)", "roll (CL)ROLL", "yawing CN".
PART_KINDS = {"basic": ("static",), "dynamic": ("dynamic",), "elevator": ("symmetric", "induced_drag"),
              "flap": ("symmetric", "induced_drag"), "aileron": ("roll", "rolling", "yawing")}


def _used_columns() -> set[tuple[str, str]]:
    from .vocabulary import VOCABULARY

    used = set()
    for entry in VOCABULARY:
        for part in entry.datcom.split(" + ") if entry.datcom else ():
            kind, _, column = part.partition(" ")
            used.add((kind, column))
            if kind == "roll":  # an STYPE 5 aileron: (CL)ROLL as a matrix over ALPHA
                used.add(("rolling", column))
    return used


def output_warnings(output, model) -> list[str]:
    """The warnings of ``output`` that touch the tables ``model`` is made of, one line each (``file:line:col:
    severity: message``): DATCOM's own warnings and errors in the cases the model uses (or outside any case), the
    same message printed several times said once with its lines, and the cells printed as ******, NaN, Inf or
    3.40E+38 in the columns the model reads, of the pages of the cases the model takes them from.  ``NDM`` and
    ``NA`` cells are not repeated here: the terms they leave out are the summary's "missing"."""
    from .errors import Severity
    from .output.query import missing_cells

    if output is None or model.assembly is None:
        return []
    used_cases = set(model.cases.values())
    kinds = {(number, kind) for part, number in model.cases.items() for kind in PART_KINDS.get(part, ())}
    columns = _used_columns()
    lines: list[tuple[int, str]] = []
    said: dict[tuple[str, str], list] = {}
    for diagnostic in output.diagnostics:
        if diagnostic.severity is Severity.NOTE or (diagnostic.case is not None and diagnostic.case not in used_cases):
            continue
        if "'1 END OF JOB.'" in diagnostic.message:  # the run did not finish: model.warnings says it
            continue
        said.setdefault((diagnostic.severity.value, diagnostic.message), []).append(diagnostic)
    for same in said.values():
        first = same[0]
        text = str(first)
        if len(same) > 1:
            text += f" ({len(same)} times: lines {', '.join(str(d.line) for d in same)})"
        lines.append((first.line or 0, text))
    pages: dict[tuple, list] = {}  # the same columns missing for the same reason on the pages of other conditions
    for group in missing_cells(output):
        if not group.warning or (group.case, group.table.kind) not in kinds:
            continue
        if any((group.table.kind, column) in columns for column in group.columns):
            pages.setdefault((group.case, group.table.kind, tuple(group.columns), group.reason), []).append(group)
    for first, *others in pages.values():
        text = str(first.diagnostic())
        if others:
            machs = [f"{g.page.condition.mach:g}" for g in others if g.page.condition is not None]
            shown = ", ".join(machs[:SHOWN]) + (", ..." if len(machs) > SHOWN else "")
            text += (f" (and at {len(others)} more flight condition{'s' if len(others) > 1 else ''}: Mach {shown}; "
                     f"lines {', '.join(str(g.line) for g in others[:SHOWN])}{', ...' if len(others) > SHOWN else ''})")
        lines.append((first.line, text))
    return [text for _, text in sorted(lines, key=lambda item: item[0])]


SHOWN = 6  # the other pages a grouped warning names
