"""DATCOM printed output text to :class:`~datcomkit.output.model.DatcomOutput`.

``grammars/out.lark`` splits the file into cases, pages, flight-condition
blocks and tables; this module decodes each part: the echoed cards (with the
card reader), the flight condition, and the rows of every table kind, whose
cells :mod:`datcomkit.output.cells` reads; the PART card's auxiliary pages are
:mod:`datcomkit.output.auxiliary`'s, and the page's lines are those of
:mod:`datcomkit.output.lines`.  Text DATCOM prints about its own
problems (ILLEGAL CONTROL CARD, CASE NOT RUN, error legends, warnings) becomes
diagnostics of the case, never an exception.  Input that is not a whole DATCOM
output (empty, truncated, cut inside a table, garbage) raises
:class:`~datcomkit.errors.OutputError` with ``file:line:col``.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Iterator
from functools import cached_property

from lark import Token, Tree
from lark.exceptions import UnexpectedInput

from ..errors import Diagnostic, OutputError, Severity
from ..resources import lalr_parser
from ..units import PRINTED_UNITS, LengthUnit
from .auxiliary import auxiliary_page
from .lexer import LandmarkLexer
from .cells import (FixedLayout, Missing, assign, boundaries, fixed_cells, header_centres,
                    row_cells, split_cells, value_of, NUMBER)
from .lines import NAMED_VALUE, WORDS, Line, lines_with, no_row_after, numbered_lines, row_after
from .memo import PageMemo
from .model import (AUXILIARY_TITLE, Column, DatcomOutput, FlightCondition, Matrix, MatrixKind, OutputCase, Page,
                    Table, TableKind)
from .schedule import DEVICE_GROUP, FLTCON_GROUP, Schedule, device_deltas, fltcon_schedule, schedule_group


STATIC_NAMES = ["ALPHA", "CD", "CL", "CM", "CN", "CA", "XCP", "CLA", "CMA", "CYB", "CNB", "CLB"]
STATIC_DERIVATIVES = {"CLA", "CMA", "CYB", "CNB", "CLB"}
DOWNWASH_NAMES = ["ALPHA", "Q/QINF", "EPSLON", "D(EPSLON)/D(ALPHA)"]
DYNAMIC_NAMES = ["ALPHA", "CLQ", "CMQ", "CLAD", "CMAD", "CLP", "CYP", "CNP", "CNR", "CLR"]
SYMMETRIC_NAMES = ["DELTA", "D(CL)", "D(CM)", "D(CL MAX)", "D(CD MIN)", "(CLA)D", "(CH)A", "(CH)D"]
SYMMETRIC_DERIVATIVES = {"(CLA)D", "(CH)A", "(CH)D"}
ROLL_NAMES = ["DELTAL", "DELTAR", "(CL)ROLL"]
# The right edges (1-based columns) of the fixed fields of DATCOM's FORMAT statements for
# these tables, the same in every build of the corpus; other layouts are placed by header.
FIELD_EDGES = {
    "static": [7, 16, 25, 35, 43, 52, 61, 74, 87, 100, 113, 126],
    "dynamic": [9, 22, 35, 49, 62, 75, 88, 101, 114, 127],
    "symmetric": [11, 21, 32, 42, 55, 80, 92, 104],
    "downwash": [41, 52, 63, 76],
    "roll": [50, 66, 88],
    "section": [16, 35, 53, 71, 92, 110, 124],
}
# The tables DATCOM prints over alpha x DELTA, by the words of their title line.
DELTA_MATRICES: list[tuple[str, MatrixKind, str]] = [
    ("INDUCED DRAG COEFFICIENT INCREMENT", "induced_drag", "D(CDI)"),
    ("INCREMENT IN NORMAL FORCE", "normal_force", "DCN"),  # hypersonic flap, per spanwise foot
    ("INCREMENT IN AXIAL FORCE", "axial_force", "DCA"),
    ("PITCHING MOMENT DUE TO NORMAL FORCE", "pitching_normal", "DCM(N)"),
    ("PITCHING MOMENT DUE TO AXIAL FORCE", "pitching_axial", "DCM(A)"),
    ("CENTER-OF-PRESSURE LOCATION OF NORMAL FORCE", "pressure_centre_normal", "XCP(N)"),
    ("CENTER-OF-PRESSURE LOCATION OF AXIAL FORCE", "pressure_centre_axial", "XCP(A)"),
]
FIXED_LAYOUTS = {kind: FixedLayout(edges) for kind, edges in FIELD_EDGES.items()}
SECTION_NAMES = ["UPPER ABSCISSA", "UPPER ORDINATE", "LOWER ABSCISSA", "LOWER ORDINATE",
                 "X-FRACTION CHORD", "MEAN LINE", "THICKNESS"]
CONDITION_FIELDS = ["mach", "altitude", "velocity", "pressure", "temperature", "reynolds",
                    "sref", "cbar", "blref", "xmrc", "zmrc"]

_PER = re.compile(r"\(PER (RADIAN|DEGREE)\)")
_DIMENSIONS = re.compile(rf"INPUT DIMENSIONS ARE IN (FT|IN|M|CM)\s*, SCALE FACTOR IS\s*({NUMBER})\s*$")
_ECHO_NOTES = ("ERROR IN CARD BELOW", "ERROR(S),THIS CASE NOT RUN")
_TERMINATED = re.compile(rf"ANALYSIS TERMINATED AT ALPHA= *({NUMBER})")
# Blank lines, then the block of lines made of nothing but cells (a table's rows).
_ROW_BLOCK = re.compile(r"(?:[ 0]?[ ]*\n)*((?:[ 0][ ]*[0-9.+\-EeDNAMaIfinty*][ 0-9.+\-EeDNAMaIfinty*]*\n)+)")
# A page's notes: lines with NOTE in them, and footnotes (*** after the carriage control).
_NOTE_MARKS = ("NOTE", "***")
_FOOTNOTE = re.compile(r".[ ]*\*\*\*")
_ALERT_WORDS = ("ERROR", "WARNING", "ILLEGAL", "NOT RUN", "ABORTED", "TERMINATED")  # DATCOM's own messages, any case
_ECHO_DERIV = re.compile(r"^DERIV (RAD|DEG)", re.M)
_ECHO_CASEID = re.compile(r"^CASEID(.*)$", re.M)
_LEGEND = re.compile(r"^(?:0 (?:[A-F] - |ERROR CODES - )|1 +CONERR - INPUT ERROR CHECKING)")
_ERROR_WORDS = ("NOT RUN", "ABORTED", "TERMINATING", "ILLEGAL", "NAMELIST INPUT ERROR")


def normalized(text: str) -> str:
    """The text as the reader parses it: LF line ends, and a newline ending the last line."""
    text = text.replace("\r\n", "\n")
    return text if text.endswith("\n") else text + "\n"


def parse_output_text(text: str, memo: PageMemo | None = None):
    """The lark tree of an output text; :class:`OutputError` when the file's structure is broken.

    With ``memo``, a text whose landmarks lex to the token types of a text parsed before gets that tree's
    shape with its own tokens, unparsed: an LALR parse is decided by the types of its tokens alone.
    """
    parser = lalr_parser("out.lark", lexer=LandmarkLexer)
    shapes = memo.cache("tree_shapes") if memo is not None else None
    if shapes is not None:
        tokens = list(_landmark_lexer(parser).lex(text))
        types = tuple(token.type for token in tokens)
        shape = shapes.get(types)
        if shape is not None:
            return _grown(shape, iter(tokens))
    try:
        tree = parser.parse(text)
    except UnexpectedInput as error:
        found = text[error.pos_in_stream:].split("\n", 1)[0].strip() if error.pos_in_stream is not None else ""
        raise OutputError(f"expected {_expected(error)}, found {found[:40]!r}" if found else
                          f"expected {_expected(error)}, found the end of the file",
                          line=error.line, column=error.column) from None
    if shapes is not None:
        shapes[types] = _shape(tree)
    return tree


@functools.cache
def _landmark_lexer(parser) -> LandmarkLexer:
    """A lexer of the parser's own terminals, for lexing a text without parsing it."""
    return LandmarkLexer(parser.lexer_conf)


def _shape(tree: Tree) -> tuple:
    """A parse tree without its tokens: (rule, children), a token's place None."""
    return tree.data, tuple(_shape(child) if isinstance(child, Tree) else None for child in tree.children)


def _grown(shape: tuple, tokens: Iterator[Token]) -> Tree:
    """The tree of ``shape`` with ``tokens`` in its tokens' places, in order."""
    data, children = shape
    return Tree(data, [next(tokens) if child is None else _grown(child, tokens) for child in children])


def _expected(error: UnexpectedInput) -> str:
    names = sorted(getattr(error, "expected", None) or getattr(error, "allowed", None) or [])
    words = {"END_OF_JOB": "'1 END OF JOB.'", "CASE_START": "a case ('THE FOLLOWING IS A LIST OF ALL "
             "INPUT CARDS')", "BANNER": "a result page", "$END": "the end of the file"}
    return " or ".join(words.get(name, name.lower().replace("_", " ")) for name in names) or "more text"


class OutputBuilder:
    """Builds a :class:`DatcomOutput` from one parse of one file.

    A file prints much of itself again (each case of a SAVE chain, each Mach number):
    the attributes named in ``CACHES`` keep what was decoded from a text, by that
    text, for the rest of the file (and, with a ``memo``, for the files read after it).
    They never change what is read (``tests/test_output_reader.py`` reads with them
    forgetting everything).
    """

    CACHES = ("condition_layouts", "decoded_blocks", "decoded_matrices", "conditions", "fltcon_schedules",
              "named_values", "header_bounds", "auxiliary_pages", "device_deltas")

    def __init__(self, text: str, source: str | None, memo: PageMemo | None = None) -> None:
        self.text = text
        self.source = source
        self.memo = memo  # pages read before, from other files (module docstring of .memo)
        self.diagnostics: list[Diagnostic] = []
        self.deriv = "DEG"
        self.dim = LengthUnit.FT
        self.schedule: tuple[float | None, ...] = ()  # the ALSCHD DATCOM runs, as last echoed
        self.devices: dict[str, tuple[float, ...] | None] = {"SYMFLP": None, "ASYFLP": None}  # their DELTA(L)s
        self.short: list[tuple[str, int, int, int, float]] = []  # a page's tables shorter than the schedule
        self.condition_layouts: dict[tuple[str, str, str], tuple[list[float], list[str]]] = {}
        self.decoded_blocks: dict[tuple[str, tuple[str, ...], str],
                                  tuple[Column, dict[str, Column], dict[int, Table]]] = {}
        self.decoded_matrices: dict[tuple, tuple[Matrix | None, int, int]] = {}
        self.conditions: dict[tuple[tuple[str, str, str], str], FlightCondition] = {}
        self.fltcon_schedules: dict[str, Schedule] = {}
        self.device_deltas: dict[str, tuple[float, ...]] = {}
        self.named_values: dict[str, list[tuple[str, float]]] = {}  # a line's NAME = value items
        self.header_bounds: dict[tuple[str, tuple[str, ...]], list[float]] = {}
        self.auxiliary_pages: dict[tuple[str, tuple[int, ...]], tuple[int, dict[str, float], list[Table]]] = {}
        if memo is not None:  # decoded from the same texts in the files read before: kept from one to the next
            for name in self.CACHES:
                setattr(self, name, memo.cache(name))

    @cached_property
    def last_content_line(self) -> int:
        """The number of the file's last line that is not blank (asked only of a table shorter than its schedule)."""
        text = self.text
        end = len(text)
        while end and text[end - 1].isspace():  # the blank tail, without copying the text
            end -= 1
        return text.count("\n", 0, end) + 1

    def error(self, message: str, line: Line | int) -> OutputError:
        number = line.number if isinstance(line, Line) else line
        return OutputError(message, file=self.source, line=number, column=1)

    def build(self, tree: Tree) -> DatcomOutput:
        front, *rest = tree.children
        front_text = front.children[0] if front.children else ""
        front_lines = numbered_lines(front_text, 1)
        build = _build_kind(front_text)
        cases: list[OutputCase] = []
        orphan_pages = [child for child in rest if child.data == "page"]
        case_trees = [child for child in rest if child.data == "case"]
        ends = [child for child in rest if child.data == "job_end"]
        if not case_trees and not orphan_pages:
            raise self.error("no case and no result page: not a DATCOM printed output", 1)
        for line in _alerting(front_lines):
            if not _LEGEND.match(line.text):
                self._diagnose(line, None, self.diagnostics)
        if not ends:
            last = self.text.count("\n") or 1
            terminated = "EXECUTION TERMINATING" in self.text[-2000:]
            self.diagnostics.append(Diagnostic(
                severity=Severity.ERROR if terminated else Severity.WARNING, line=last, column=1,
                message="DATCOM stopped before '1 END OF JOB.'" if terminated else
                        "the file ends without DATCOM's '1 END OF JOB.' line: an excerpt, or a run "
                        "that did not finish; the pages up to here are read"))
        if orphan_pages:  # a file that starts at a result page (cut from a longer run)
            cases.append(self._case_from_pages(orphan_pages, 1, None, [], None))
        for tree_ in case_trees:
            case = self._case(tree_, len(cases) + 1)
            if case.echo.strip() or case.pages:  # DATCOM ends with an empty card list
                cases.append(case)
        if not cases:
            raise self.error("no case with echoed cards or result pages: the file is cut or not a "
                             "DATCOM printed output", self.text.count("\n") or 1)
        diagnostics = [d.trusted_copy(file=self.source) for d in self.diagnostics]
        return DatcomOutput(source=self.source, cases=tuple(cases), diagnostics=tuple(diagnostics),
                            build=build, finished=bool(ends))

    # ---- cases -----------------------------------------------------------------

    def _case(self, tree: Tree, number: int) -> OutputCase:
        start, *children = tree.children
        echo_lines = _lines_of(_after(start))
        dimension_line: Line | None = None
        after_dimensions: list[Line] = []
        pages: list[Tree] = []
        for child in children:
            if child.data == "dimensions":
                dimension_line = _line(child.children[0])
                after_dimensions = _lines_of(_after(child.children[0]))
            else:
                pages.append(child)
        return self._case_from_pages(pages, number, start, echo_lines, dimension_line, after_dimensions)

    def _case_from_pages(self, page_trees: list[Tree], number: int, start: Token | None,
                         echo_lines: list[Line], dimension_line: Line | None,
                         after_dimensions: list[Line] = ()) -> OutputCase:
        case_diagnostics: list[Diagnostic] = []
        echo, notes = _clean_echo(echo_lines)
        for line in _alerting(notes + list(after_dimensions)):
            self._diagnose(line, number, case_diagnostics)
        self._note_schedule(echo)
        self._note_devices(echo)
        deriv_card = _ECHO_DERIV.findall(echo)
        if deriv_card:
            self.deriv = deriv_card[-1]
        scale = 1.0
        if dimension_line is not None:
            match = _DIMENSIONS.search(dimension_line.text)
            value, why = value_of(match.group(2)) if match else (0.0, None)
            if match is None or why is not None or not value > 0.0:
                raise self.error("expected 'INPUT DIMENSIONS ARE IN <FT|IN|M|CM> , SCALE FACTOR IS <a positive "
                                 f"number>', found {dimension_line.text[1:].strip()[:60]!r}", dimension_line)
            self.dim, scale = LengthUnit(match.group(1)), value
        pages = [self._page(tree, number, case_diagnostics) for tree in page_trees]
        self._check_repeats(pages)
        derivs = [page.deriv for page in pages if page.deriv]
        deriv = derivs[0] if derivs else self.deriv
        self.deriv = deriv
        titles = _ECHO_CASEID.findall(echo)
        caseid = titles[-1].strip() if titles else None
        self.diagnostics += case_diagnostics
        return OutputCase(number=number, caseid=caseid, echo=echo, dim=self.dim, scale=scale,
                          deriv=deriv, pages=tuple(pages), diagnostics=tuple(case_diagnostics),
                          line=start.line if start is not None else (page_trees[0].children[0].line
                                                                     if page_trees else 1))

    def _note_schedule(self, echo: str) -> None:
        """Follow the angle-of-attack schedule through the echoed $FLTCON groups (SAVE-merged)."""
        groups = [schedule_group(group) for group in FLTCON_GROUP.findall(echo)]
        groups = [group for group in groups if group]
        if not groups:
            return
        text = "\n".join(groups) + "\n"
        known = self.fltcon_schedules.get(text)  # cases of one file often repeat their $FLTCON
        if known is None:
            known = self.fltcon_schedules[text] = fltcon_schedule(text)
        schedule, nalpha = known
        if schedule is None and nalpha is None:
            return
        alphas = list(schedule or self.schedule)
        count = nalpha if nalpha is not None else len(alphas)
        self.schedule = tuple((alphas + [None] * count)[:count])

    def _check_alphas(self, what: str, alphas: tuple[float, ...], missing: tuple[Missing | None, ...],
                      first_line: int) -> None:
        """A table's ALPHA rows must be the case's schedule, in order, from its first angle.

        DATCOM may stop early (supersonic methods cover fewer angles), so a shorter
        table is fine unless the file ends there; a row out of the schedule is not.
        The rows are consecutive lines from ``first_line``; ``what`` names the table
        in messages ("static table", "D(CDI) matrix").
        """
        schedule = self.schedule
        if not schedule:
            return
        if alphas != schedule[:len(alphas)] or len(alphas) > len(schedule):  # else: printed as scheduled
            self._check_rows(what, alphas, missing, first_line)
        last = first_line + len(alphas) - 1
        if len(alphas) < len(schedule):
            if last >= self.last_content_line:
                raise self.error(f"the {what} has {len(alphas)} of the case's {len(schedule)} "
                                 "angles of attack and the file ends there: it is cut", last)
            self.short.append((what, len(alphas), len(schedule), last, alphas[-1]))  # the page must say why

    def _check_rows(self, what: str, alphas: tuple[float, ...], missing: tuple[Missing | None, ...],
                    first_line: int) -> None:
        """OutputError at the first ALPHA row that is not the schedule's angle there (to printing precision)."""
        schedule = self.schedule
        for i, (alpha, why) in enumerate(zip(alphas, missing)):
            expected = schedule[i] if i < len(schedule) else None
            if why is not None or alpha != alpha:  # DATCOM prints NDM for an angle NALPHA counts but ALSCHD lacks
                if expected is None and i < len(schedule):
                    continue
                scheduled = expected if expected is not None else "no angle"
                raise self.error(f"the {what}'s row {i + 1} has {why.value if why else 'NaN'} where its ALPHA "
                                 f"should be (the case's schedule has {scheduled} there)", first_line + i)
            if i >= len(schedule) or (expected is not None
                                      and abs(alpha - expected) > 0.0051 + 1e-9 * abs(expected)):
                raise self.error(f"the {what}'s row {i + 1} is ALPHA={alpha:g} but the case's "
                                 f"schedule has {expected if expected is not None else 'no angle'} "
                                 "there: a row is missing or the table is garbled", first_line + i)

    def _short_tables(self, page_text: str) -> None:
        """OutputError for a table of the page shorter than the schedule unless the page says why DATCOM
        stopped ("ANALYSIS TERMINATED AT ALPHA= 8.0 BECAUSE ..."), and the table ends at that angle:
        DATCOM prints every angle otherwise."""
        short, self.short = self.short, []
        if not short:
            return
        stopped = [value_of(angle)[0] for angle in _TERMINATED.findall(page_text)]
        for what, printed, scheduled, last, alpha in short:
            if not stopped and "TERMINATED" in page_text:  # TRIM RESULTS ... TERMINATED: no angle to check
                continue
            if not stopped:
                raise self.error(f"the {what} has {printed} of the case's {scheduled} angles of attack, and the "
                                 "page does not say why DATCOM stopped (no 'ANALYSIS TERMINATED' line): a row is "
                                 "missing", last)
            if not any(abs(alpha - angle) <= 0.051 for angle in stopped):
                raise self.error(f"the {what} ends at ALPHA={alpha:g}, but the page says DATCOM stopped at "
                                 f"ALPHA={stopped[0]:g}: a row is missing", last)

    def _no_rows(self, kind: str, header: Line) -> None:
        """OutputError for a table header with no rows under it where the card says there must be some (a
        matrix header with no deflections is DATCOM's frame of a device without NDELTA: not refused)."""
        line = header.number
        name = kind.removesuffix("_table").removesuffix("_matrix")
        if name in ("delta", "control") and not split_cells(header.text, header.text.index("=") + 1):
            return
        if name in ("static", "dynamic", "downwash") and any(a is not None for a in self.schedule):
            raise self.error(f"the {name} table's header has no rows under it, and the case's schedule has "
                             f"{len(self.schedule)} angles of attack: the rows are missing", line)
        device = {"symmetric": "SYMFLP", "roll": "ASYFLP", "control": "ASYFLP", "delta": "SYMFLP"}.get(name)
        if device is not None and self.devices.get(device):
            what = {"delta": "matrix over DELTA", "control": "matrix over DELTAL-DELTAR"}.get(name, f"{name} table")
            raise self.error(f"the {what}'s header has no rows under it, and the ${device} has "
                             f"{len(self.devices[device])} deflections: the rows are missing", line)

    def _check_repeats(self, pages: list[Page]) -> None:
        """OutputError when a case prints one free-air page (title, heading, configuration, flight condition)
        twice with other numbers: which one DATCOM meant cannot be told.  It repeats pages as they were
        (a dynamic page once per flap deflection of a ground-effect run): those are one page.  Pages at a
        ground height are not checked: DATCOM prints them per deflection under one heading (the Citation
        II model's aileron case), and no grid or model reads them."""
        first: dict[tuple, Page] = {}
        for page in pages:
            if page.condition is None or not (page.tables or page.matrices) or page.in_ground_effect:
                continue
            condition = repr(tuple(getattr(page.condition, name) for name in CONDITION_FIELDS))  # NaN == NaN
            key = (page.title, page.heading, page.configuration, condition, tuple(t.kind for t in page.tables),
                   tuple(m.kind for m in page.matrices))
            seen = first.setdefault(key, page)
            if seen is not page and _content(seen) != _content(page):
                raise self.error(f"the page at line {page.line} repeats the page at line {seen.line} (the same "
                                 "title, configuration and flight condition) with other numbers: which one DATCOM "
                                 "printed cannot be told", page.line)

    def _note_devices(self, echo: str) -> None:
        """The deflections of the $SYMFLP / $ASYFLP a case echoes (one device a case: the other is dropped);
        a case that echoes neither keeps what SAVE carried."""
        for match in DEVICE_GROUP.finditer(echo):
            name = match.group(1)
            deltas = self.device_deltas.get(match.group(0))
            if deltas is None:
                deltas = self.device_deltas[match.group(0)] = device_deltas(name, match.group(0))
            self.devices = {"SYMFLP": None, "ASYFLP": None, name: deltas or None}

    def _check_deltas(self, what: str, printed: tuple[float, ...], device: str, line: int) -> None:
        """OutputError when a table over a device's deflections does not print the card's NDELTA of them."""
        deltas = self.devices.get(device)
        if deltas is None:
            return
        if len(printed) != len(deltas):
            raise self.error(f"the {what} has {len(printed)} of the ${device}'s {len(deltas)} deflections "
                             "(NDELTA): a row or column is missing", line)
        for i, (got, want) in enumerate(zip(printed, deltas)):
            if not abs(got - want) <= 0.051 + 1e-6 * abs(want):
                raise self.error(f"the {what}'s deflection {i + 1} is {got:g} but the ${device} has {want:g} "
                                 "there: a row is missing or the table is garbled", line)

    def _device_table(self, result: Table | Matrix | None, line: int) -> None:
        """Check a table over a device's deflections against the card (:meth:`_check_deltas`)."""
        if isinstance(result, Table) and result.kind in ("symmetric", "roll"):
            device = "SYMFLP" if result.kind == "symmetric" else "ASYFLP"
            self._check_deltas(f"{result.kind} table", result.index.values, device, line)
        elif isinstance(result, Matrix) and result.kind == "induced_drag":
            self._check_deltas(f"{result.name} matrix", result.columns.values, "SYMFLP", line)
        elif isinstance(result, Matrix) and result.kind in ("yawing", "rolling"):  # over DELTAL - DELTAR: count
            deltas = self.devices.get("ASYFLP")
            if deltas is not None and len(result.columns.values) != len(deltas):
                raise self.error(f"the {result.name} matrix has {len(result.columns.values)} of the $ASYFLP's "
                                 f"{len(deltas)} deflections (NDELTA): a column is missing", line)

    def _diagnose(self, line: Line, case: int | None, out: list[Diagnostic]) -> None:
        text = line.text[1:].strip()
        upper = text.upper()
        if not text or not any(word in upper for word in _ALERT_WORDS):
            return
        severity = Severity.ERROR if any(word in upper for word in _ERROR_WORDS) else Severity.WARNING
        out.append(Diagnostic(severity=severity, message=f"DATCOM: {' '.join(text.split())}",
                              file=self.source, line=line.number, column=1, case=case))

    # ---- pages ------------------------------------------------------------------

    def _page(self, tree: Tree, case: int, diagnostics: list[Diagnostic]) -> Page:
        """The page of ``tree`` (its diagnostics added to ``diagnostics``): from the memo when it has read it."""
        if self.memo is None:
            return self._read_page(tree, case, diagnostics)
        banner = tree.children[0]
        key = (self.text[banner.start_pos:_end(tree)], banner.line, case, self.schedule,
               tuple(self.devices.items()), self.last_content_line)
        known = self.memo.get(key)
        if known is not None:
            page, said = known
            diagnostics += [d if d.file == self.source else d.trusted_copy(file=self.source) for d in said]
            return page
        first = len(diagnostics)
        page = self._read_page(tree, case, diagnostics)
        self.memo.put(key, page, tuple(diagnostics[first:]))
        return page

    def _read_page(self, tree: Tree, case: int, diagnostics: list[Diagnostic]) -> Page:
        banner, *children = tree.children
        lines = _lines_of(_after(banner))  # the page's title and heading lines
        heading = [text for line in lines if (text := line.text[1:].strip())
                    and text != "APRIL 1976 VERSION OF DATCOM"]  # Build B's two-line banner
        condition: FlightCondition | None = None
        text_lines = lines  # every non-table line of the page, in order
        tables: list[Table] = []
        matrices: list[Matrix] = []
        deriv: str | None = None
        for child in children:
            if child.data == "conditions":
                condition, extra = self._conditions(child)
                text_lines += extra
            else:
                header = child.children[0]
                unit = _last_unit(text_lines)
                result, rest = self._table(child.data, _line(header), _after(header), text_lines, unit)
                if result is None:
                    self._no_rows(child.data, _line(header))
                self._device_table(result, header.line)
                if isinstance(result, Matrix):
                    matrices.append(result)
                elif result is not None:
                    tables.append(result)
                text_lines += rest
                if child.data in ("static_table", "dynamic_table") and unit:
                    deriv = deriv or unit
        page_text = "\n".join(line.text for line in text_lines)
        self._short_tables(page_text)
        for line in _alerting(text_lines, page_text):
            self._diagnose(line, case, diagnostics)
        notes = [" ".join(line.text[1:].split()) for line in lines_with(_NOTE_MARKS, text_lines, page_text)
                 if "NOTE" in line.text or _FOOTNOTE.match(line.text)]
        title = heading[0] if heading else ""
        auxiliary_values: dict[str, float] = {}
        if title == AUXILIARY_TITLE:
            auxiliary_values, aux_tables = self._auxiliary(text_lines, page_text)
            tables += aux_tables
        if title == "SPECIAL CONTROL METHODS":
            table, labels, words = _labelled_rows("transverse_jet", text_lines)
            if table is not None:
                tables.append(table)
            text_lines = [line for line in text_lines if line not in labels]
            page_text = "\n".join(line.text for line in text_lines)
            notes += words
        configuration = heading[1] if len(heading) > 1 and condition is not None else None
        values: dict[str, float] = {}
        valued = lines_with(("=",), text_lines, page_text)  # the lines with NAME = value items
        # A section page's crest-critical block repeats names of the lines above it (LIFT-CURVE-SLOPE).
        crest = next((line.number for line in valued if "CREST CRITICAL MACH =" in line.text), None)
        for line in valued:
            items = self.named_values.get(line.text)  # section pages repeat their lines in each case
            if items is None:
                items = self.named_values[line.text] = [
                    (" ".join(name.split()), value_of(number)[0])
                    for name, number in NAMED_VALUE.findall(" " + line.text[1:])]  # not the carriage control
            for name, value in items:
                if crest is not None and line.number > crest and not name.startswith("CREST CRITICAL"):
                    name = f"CREST CRITICAL {name}"
                values.setdefault(name, value)
        values.update(auxiliary_values)
        slopes = _section_slopes(valued) if "LIFT-CURVE-SLOPE" in page_text else None
        if slopes is not None:
            tables.append(slopes)
        return Page.trusted(title=title, configuration=configuration, heading=tuple(heading[1:]),
                            condition=condition, deriv=deriv, tables=tuple(tables), matrices=tuple(matrices),
                            values=values, notes=tuple(notes), line=banner.line)

    def _auxiliary(self, lines: list[Line], text: str) -> tuple[dict[str, float], list[Table]]:
        """:func:`.auxiliary_page` of a page's text lines (``text``: them joined), once per different page of a file.

        Each case of a SAVE chain prints its auxiliary pages again; a page of the same
        lines, spaced alike, gives the same values and tables, moved to its lines.
        """
        first_line = lines[0].number
        key = (text, tuple(line.number - first_line for line in lines))  # the lines and their spacing
        seen = self.auxiliary_pages.get(key)
        if seen is None:
            values, tables = auxiliary_page(lines)
            self.auxiliary_pages[key] = (first_line, values, tables)
            return values, tables
        first, values, tables = seen
        shift = first_line - first
        return values, [table.trusted_copy(line=table.line + shift) for table in tables]

    def _conditions(self, tree: Tree) -> tuple[FlightCondition, list[Line]]:
        rule, names = tree.children
        names_line = _line(names)
        if _after(rule)[1]:  # the names line must follow the rule line
            line = _line(rule)
            raise self.error("flight-condition header cut: expected the MACH ALTITUDE VELOCITY ... line "
                             "right below the FLIGHT CONDITIONS line", line.number + 1)
        lines = _lines_of(_after(names))
        if len(lines) < 3:
            raise self.error("flight-condition block cut short: expected the NUMBER and units lines "
                             "and the values row", names_line)
        number_line, units_line, values_line = lines[0], lines[1], lines[2]
        key = (names_line.text, number_line.text, units_line.text)
        layout = self.condition_layouts.get(key)  # every page of a file repeats the same header
        if layout is None:
            try:
                top = header_centres(names_line.text, ["MACH", "ALTITUDE", "VELOCITY", "PRESSURE",
                                                       "TEMPERATURE"])
                bottom = header_centres(number_line.text, ["NUMBER", "NUMBER", "AREA", "LONG.", "LAT.",
                                                           "HORIZ", "VERT"])
            except ValueError as error:
                raise self.error(f"unreadable flight-condition header: {error}", number_line) from None
            bounds = boundaries(top + bottom[1:])
            units = _units(units_line.text, bounds)
            unknown = [unit for unit in units if " ".join(unit.split()) not in PRINTED_UNITS]
            if unknown:
                raise self.error(f"the flight-condition units line holds {unknown[0]!r}, not a unit DATCOM "
                                 "prints: the header is garbled", units_line)
            layout = self.condition_layouts[key] = (bounds, units)
        condition = self.conditions.get((key, values_line.text))  # pages repeat their condition
        if condition is None:
            bounds, units = layout
            cells = assign(split_cells(values_line.text, 1), bounds)
            if cells is None:
                raise self.error("the flight-condition values do not fit under their headers", values_line)
            values = {field: value for field, (value, _) in zip(CONDITION_FIELDS, cells)}
            condition = FlightCondition(**values, units=dict(zip(CONDITION_FIELDS, units)), line=values_line.number)
            self.conditions[(key, values_line.text)] = condition
        elif condition.line != values_line.number:
            condition = condition.trusted_copy(line=values_line.number)
        return condition, lines[3:]

    # ---- tables -------------------------------------------------------------------

    def _table(self, kind: str, header: Line, body: tuple[int, str], before: list[Line], unit: str | None):
        """Decode one table from the lines after its header (``body``: the number of the first, their
        text); ``before`` are the page's lines above its header, ``unit`` the derivative unit they name
        (RAD, DEG or None)."""
        per = {"RAD": "1/rad", "DEG": "1/deg", None: "1/deg"}[unit]
        if kind == "static_table":
            units = {name: per if name in STATIC_DERIVATIVES else "-" for name in STATIC_NAMES}
            return self._rows("static", header, body, STATIC_NAMES, units | {"ALPHA": "deg"})
        if kind == "downwash_table":
            units = {"ALPHA": "deg", "Q/QINF": "-", "EPSLON": "deg", "D(EPSLON)/D(ALPHA)": "-"}
            return self._rows("downwash", header, body, DOWNWASH_NAMES, units)
        if kind == "dynamic_table":
            units = {name: per for name in DYNAMIC_NAMES} | {"ALPHA": "deg"}
            return self._rows("dynamic", header, body, DYNAMIC_NAMES, units)
        if kind == "symmetric_table":
            units = {name: "1/deg" if name in SYMMETRIC_DERIVATIVES else "-" for name in SYMMETRIC_NAMES}
            return self._rows("symmetric", header, body, SYMMETRIC_NAMES, units | {"DELTA": "deg"})
        if kind == "roll_table":
            units = {"DELTAL": "deg", "DELTAR": "deg", "(CL)ROLL": "-"}
            return self._rows("roll", header, body, ROLL_NAMES, units)
        if kind == "spoiler_table":
            names = [name for name in ("XS/C", "HS/C", "DD/C", "DS/C", "(CL)ROLL", "CN")
                     if name in header.text]
            return self._rows("spoiler", header, body, names, {name: "-" for name in names})
        if kind == "trim_table":
            names = WORDS.findall(header.text[1:])  # names are one blank apart inside: D(CL MAX)
            labels = _trim_labels(names)
            return self._rows("trim", header, body, names, {label: "-" for label in labels}
                              | {"ALPHA": "deg", "DELTAT": "deg", "ALIHT": "deg"}, labels)
        if kind == "section_table":
            return self._rows("section", header, body, SECTION_NAMES, {name: "-" for name in SECTION_NAMES})
        lines = _lines_of(body)  # none when a header is right below another
        if kind == "delta_matrix":
            title = next((line.text for line in reversed(before) if "--" in line.text), "")
            for words, matrix_kind, name in DELTA_MATRICES:
                if words in title:
                    return self._matrix(matrix_kind, name, header, lines, "DELTA")
            raise self.error(f"a table over DELTA under an unknown title {title.strip()!r}", header)
        if kind == "control_matrix":
            # STYPE 4 prints CN over this axis, STYPE 5 (CL)ROLL: the title line above says which.
            title = next((line.text for line in reversed(before) if "COEFFICIENT" in line.text), "")
            if "ROLLING" in title:
                return self._matrix("rolling", "(CL)ROLL", header, lines, "DELTAL-DELTAR")
            return self._matrix("yawing", "CN", header, lines, "DELTAL-DELTAR")
        raise AssertionError(kind)  # pragma: no cover - the grammar has no other table

    def _rows(self, kind: TableKind, header: Line, body: tuple[int, str], names: list[str],
              units: dict[str, str], labels: list[str] | None = None) -> tuple[Table | None, list[Line]]:
        """The table under ``header`` whose columns are ``names`` (as printed; ``labels`` name them
        in the table when a header repeats a name); ``body``: the lines below the header (the
        number of the first, their text)."""
        labels = labels or names
        bounds = self.header_bounds.get((header.text, tuple(names)))  # a file prints each header many times
        if bounds is None:
            try:
                bounds = boundaries(header_centres(header.text, names))
            except ValueError as error:
                raise self.error(f"unreadable {kind} table header: {error}", header) from None
            self.header_bounds[(header.text, tuple(names))] = bounds
        layout = FIXED_LAYOUTS.get(kind)
        if layout is not None and body[1]:
            fast = self._fixed_rows(kind, header, body, names, units, layout)
            if fast is not None:
                return fast
        lines = _lines_of(body)
        rows: list[list[tuple[float, Missing | None]]] = []
        row_lines: list[Line] = []
        used = 0
        for line in lines:
            content = line.text[1:].strip()
            if not content:
                if rows and kind != "symmetric":
                    break
                used += 1
                continue
            row = fixed_cells(line.text, layout.slices) if layout else None
            if row is None:
                cells, is_row = row_cells(line.text)
                if not cells or not is_row:
                    break
                row = assign(cells, bounds)
            if row is None:
                raise self.error(f"a row of the {kind} table does not fit its columns", line)
            rows.append(row)
            row_lines.append(line)
            used += 1
        rest = lines[used:]
        if not rows:
            return None, rest
        no_row_after(f"{kind} table", rest)
        if kind in ("static", "dynamic", "downwash"):
            alphas, missing = zip(*(row[0] for row in rows))
            self._check_alphas(f"{kind} table", alphas, missing, row_lines[0].number)
        columns = {}
        for name, cells in zip(labels, zip(*rows)):
            values, missing = zip(*cells)
            columns[name] = Column.printed(name, units.get(name, "-"), values, missing, _first_row_only(missing))
        index = columns.pop(labels[0])
        return Table.trusted(kind=kind, index=index, columns=columns, line=header.number), rest

    def _fixed_rows(self, kind: TableKind, header: Line, body: tuple[int, str], names: list[str], units: dict[str, str],
                    layout: FixedLayout) -> tuple[Table | None, list[Line]] | None:
        """The rows of a fixed-field table decoded column by column from the raw text.

        None when the block of rows under the header does not decode in DATCOM's
        fields (the caller then decodes row by row).
        """
        first_line, text = body
        match = _ROW_BLOCK.match(text)
        if match is None:
            return None
        block = match.group(1)
        key = (kind, tuple(units.values()), block)
        decoded = self.decoded_blocks.get(key)  # a file often prints one table again (each case, each build)
        if decoded is None:
            columns = layout.columns(block)
            if columns is None:
                return None
            made = {name: Column.printed(name, units.get(name, "-"), values, missing, _first_row_only(missing))
                    for name, (values, missing) in zip(names, columns)}
            # Columns are immutable: shared; so is the table of a header line (a sweep's points print it there)
            decoded = self.decoded_blocks[key] = (made.pop(names[0]), made, {})
        index, made, tables = decoded
        first = first_line + text.count("\n", 0, match.start(1))
        if kind in ("static", "dynamic", "downwash"):
            self._check_alphas(f"{kind} table", index.values, index.missing, first)
        rest_lines = numbered_lines(text[match.end():], first + len(index))
        if row_after(rest_lines) is not None:  # rows beyond a gap, or a garbled row: decode row by row
            return None
        table = tables.get(header.number)
        if table is None:
            table = tables[header.number] = Table.trusted(kind=kind, index=index, columns=made, line=header.number)
        return table, rest_lines

    def _matrix(self, kind: MatrixKind, name: str, header: Line, body: list[Line],
                axis: str) -> tuple[Matrix | None, list[Line]]:
        key = (kind, name, axis, header.text, tuple(line.text for line in body))
        decoded = self.decoded_matrices.get(key)  # a file prints a matrix again (each case of a SAVE chain)
        if decoded is None:
            decoded = self.decoded_matrices[key] = self._decode_matrix(kind, name, header, body, axis)
        matrix, used, first = decoded
        if matrix is None:
            return None, body[used:]
        no_row_after(f"{name} matrix", body[used:])
        self._check_alphas(f"{name} matrix", matrix.rows.values, matrix.rows.missing, body[first].number)
        return (matrix if matrix.line == header.number else matrix.trusted_copy(line=header.number)), body[used:]

    def _decode_matrix(self, kind: MatrixKind, name: str, header: Line, body: list[Line],
                       axis: str) -> tuple[Matrix | None, int, int]:
        """The matrix under ``header`` (None: no deflections or no rows), the lines of ``body`` it takes and
        the index in ``body`` of its first row."""
        after = header.text.split("=", 1)[1]
        deltas = [value for value, missing, _ in split_cells(after)]
        if not deltas:  # DATCOM prints the frame of the table without deflections (no NDELTA)
            return None, 0, 0
        rows: list[float] = []
        values: list[tuple[float, ...]] = []
        missing: list[tuple[Missing | None, ...]] = []
        labels_missing: list[Missing | None] = []
        centres = [centre for _, _, centre in split_cells(header.text, header.text.index("=") + 1)]
        bounds: list[float] | None = None
        used = 0
        for line in body:
            content = line.text[1:].strip()
            if not content or content.upper().startswith("ALPHA"):
                if rows:
                    break
                used += 1
                continue
            cells, is_row = row_cells(line.text)
            if not cells or not is_row:
                break
            if bounds is None:  # the row label's field: where the first row prints it
                bounds = boundaries([cells[0][2], *centres])
            # Each value right-aligned under its deflection: a blank field is a missing cell where it is.
            row = assign(cells, bounds)
            if row is None or len(cells) > len(deltas) + 1:
                raise self.error(f"a row of the {kind} matrix has {len(cells) - 1} values for "
                                 f"{len(deltas)} deflections, or two under one", line)
            label, why = row[0]
            if not rows:
                first_row = used
            rows.append(label)
            labels_missing.append(why)
            values.append(tuple(value for value, _ in row[1:]))
            missing.append(tuple(reason for _, reason in row[1:]))
            used += 1
        if not rows:
            return None, used, 0
        return Matrix.trusted(kind=kind, name=name, unit="-",
                              rows=Column.printed("ALPHA", "deg", tuple(rows), tuple(labels_missing)),
                              columns=Column.printed(axis, "deg", tuple(deltas), (None,) * len(deltas)),
                              values=tuple(values), missing=tuple(missing), line=header.number), used, first_row


# A section page prints one of these per Mach number (the named values keep the first only).
_SECTION_SLOPE = re.compile(rf"MACH= *({NUMBER}) +LIFT-CURVE-SLOPE = *({NUMBER}) /DEG\. +XAC = *({NUMBER})")


def _content(page: Page) -> str:
    """The numbers and markers of a page's tables and matrices, in order (not their line numbers)."""
    tables = [(t.kind, t.index.values, t.index.missing, [(n, c.values, c.missing) for n, c in t.columns.items()])
              for t in page.tables]
    matrices = [(m.kind, m.rows.values, m.columns.values, m.values, m.missing) for m in page.matrices]
    return repr((tables, matrices, sorted(page.values.items())))


def _section_slopes(lines: list[Line]) -> Table | None:
    """The section lift-curve slope [1/deg] and aerodynamic centre per Mach number of a section page."""
    rows = [(line, match) for line in lines if "LIFT-CURVE-SLOPE" in line.text
            for match in [_SECTION_SLOPE.search(line.text)] if match]
    if not rows:
        return None
    mach, slope, xac = (tuple(zip(*(value_of(match.group(k)) for _, match in rows))) for k in (1, 2, 3))
    return Table.trusted(kind="section_slope", index=Column.printed("MACH", "-", *mach),
                         columns={"LIFT-CURVE-SLOPE": Column.printed("LIFT-CURVE-SLOPE", "1/deg", *slope),
                                  "XAC": Column.printed("XAC", "-", *xac)},
                         line=rows[0][0].number)


def _first_row_only(missing: tuple[Missing | None, ...]) -> bool:
    """True for a column DATCOM printed on its first row only: a number there, every other cell blank."""
    return len(missing) > 1 and missing[0] is None and missing.count(Missing.BLANK) == len(missing) - 1


def _trim_labels(names: list[str]) -> list[str]:
    """Column names of a trim table: a name printed again is the same coefficient at trim ("CD AT TRIM").

    The all-movable-stabilizer block (ex8) prints ALPHA CD CL CM HM untrimmed, then ALIHT and
    CD CL CM HM at the trim incidence, under one header line.
    """
    seen: set[str] = set()
    labels = []
    for name in names:
        labels.append(f"{name} AT TRIM" if name in seen else name)
        seen.add(name)
    return labels


def _alerting(lines: list[Line], text: str | None = None) -> list[Line]:
    """The lines holding one of DATCOM's alert words, in any case (``text``: the lines joined, if at hand)."""
    upper = ("\n".join(line.text for line in lines) if text is None else text).upper()
    return lines_with(_ALERT_WORDS, lines, upper)


def _end(tree: Tree) -> int:
    """Where the text of a parse tree ends: after its last token."""
    last = tree.children[-1]
    while isinstance(last, Tree):
        last = last.children[-1]
    return last.start_pos + len(last)


def _line(token: Token) -> Line:
    """The landmark line a token starts with (every terminal but LINES starts with one)."""
    return Line(token.line, token[:token.find("\n")])  # a slice of a Token is a plain str


def _after(token: Token) -> tuple[int, str]:
    """The lines of a landmark token after its landmark line: (the number of the first, their text)."""
    return token.line + 1, token[token.find("\n") + 1:]


def _lines_of(block: tuple[int, str]) -> list[Line]:
    """The lines of a block: (the number of its first line, its text, each line ending in a newline)."""
    return numbered_lines(block[1], block[0])


_LABELLED_ROW = re.compile(r"^0 ([A-Z][A-Z0-9 .,()/\-]*?[A-Z.)])\s{2,}(\S.*)$")
_LABEL_UNIT = re.compile(r"\s*\(([A-Z0-9/]+)\)$")


def _labelled_rows(kind: TableKind, lines: list[Line]) -> tuple[Table | None, list[Line], list[str]]:
    """A table printed one quantity per line (``0 LABEL (UNIT)  v1  v2 ...``), by its first row.

    The transverse-jet page prints TIME (SEC) first, then one row per quantity; a
    row of words (BOUNDARY LAYER: TURB / LAM) stays a note of the page.
    """
    rows: list[tuple[str, str, list[tuple[float, Missing | None]]]] = []
    used: list[Line] = []
    words: list[str] = []
    for line in lines:
        match = _LABELLED_ROW.match(line.text)
        if not match:
            continue
        cells, is_row = row_cells(" " + match.group(2), 1)
        if not is_row or not cells:
            if match.group(2).replace(" ", "").isalpha():  # a row of words, e.g. TURB ... LAM
                words.append(f"{match.group(1).strip()}: {' '.join(match.group(2).split())}")
                used.append(line)
            continue
        label = match.group(1)
        unit_match = _LABEL_UNIT.search(label)
        unit = unit_match.group(1) if unit_match else "-"
        name = label[: unit_match.start()] if unit_match else label
        rows.append((name.strip(), unit, [(value, missing) for value, missing, _ in cells]))
        used.append(line)
    if not rows or any(len(cells) != len(rows[0][2]) for _, _, cells in rows):
        return None, [], []
    columns = {name: Column(name=name, unit=unit, values=tuple(v for v, _ in cells),
                            missing=tuple(m for _, m in cells)) for name, unit, cells in rows}
    index = columns.pop(rows[0][0])
    return Table(kind=kind, index=index, columns=columns, line=used[0].number), used, words


def _last_unit(lines: list[Line]) -> str | None:
    for line in reversed(lines[-6:]):
        match = _PER.search(line.text)
        if match:
            return "RAD" if match.group(1) == "RADIAN" else "DEG"
    return None


def _units(line: str, bounds: list[float]) -> list[str]:
    units = [""] * (len(bounds) + 1)
    from bisect import bisect_left

    for match in re.finditer(r"\S+(?: \S+)?", line[1:]):
        text = match.group()
        centre = (match.start() + match.end() + 1) / 2 + 1
        column = bisect_left(bounds, centre)
        units[column] = (units[column] + " " + text).strip()
    return units


def _clean_echo(lines: list[Line]) -> tuple[str, list[Line]]:
    """The echoed card text (columns 2-81) and the DATCOM messages printed with it.

    DATCOM lists the cards with a blank carriage control; its messages start
    with ``0`` (``0ERROR ** FLAP INBOARD SPAN ...``) and run to the end of the
    listing.  ``ERROR IN CARD BELOW`` lines among the cards, and notes past
    column 81, are messages too.
    """
    card: list[str] = []
    notes: list[Line] = []
    in_messages = False
    for line in lines:
        control, body = line.text[:1], line.text[1:]
        if not card and not body.strip():
            continue
        if in_messages or (control not in (" ", "") and body.strip()):
            in_messages = True
            if body.strip():
                notes.append(line)
            continue
        if body.strip() in _ECHO_NOTES:
            notes.append(line)
            continue
        card.append(body[:80].rstrip())
        if len(body) > 80 and body[80:].strip():
            notes.append(Line(line.number, " " + body[80:].strip()))
    while card and not card[-1]:
        card.pop()
    return "\n".join(card) + ("\n" if card else ""), notes


def _build_kind(front: str) -> str:
    """A or B: which of the two DATCOM builds of the corpus printed the file's front (its lines, each ending
    in a newline), by what only that build prints there ("unknown" when neither)."""
    if "Preparing to start the big loop" in front:
        return "B"
    if ("\n" + front).find("\n" + " " * 40 + "*") >= 0:  # a line of the banner box, 40 blanks in
        return "A"
    return "unknown"

