"""Card parse tree to the typed :class:`~datcomkit.card.model.Card`.

Each namelist group becomes an instance of its model class (see
:mod:`datcomkit.card.namelists`), with every assignment checked against
DATCOM's reader table: the name must exist in that namelist ("did you mean"
otherwise), a scalar takes one value, a subscript and the values it starts
must fit the array, a logical goes only where a logical is expected.  Errors
raise :class:`~datcomkit.errors.CardError` at the offending token; anything
DATCOM would read differently from what the card seems to say is recorded as
a :class:`~datcomkit.errors.Diagnostic`.
"""

from __future__ import annotations

import difflib
import math
import re
from dataclasses import dataclass, field
from typing import Any

from lark import Token, Tree

from ..errors import CardError, Diagnostic, Severity
from ..fortran import REAL_MAX, has_decimal_point, nearest_whole, read_real
from ..units import AngleUnit, LengthUnit
from .checks import check_cases
from .fields import Kind, VarSpec
from .model import Card, Case, NacaCard
from .namelist import Namelist
from .namelists import NAMELIST_NAMES, namelist_class
from .parser import END_ADDED_BEFORE_NAMELIST, END_MISSING, ParsedCard

CARD_COLUMNS = 80  # DATCOM reads 80 columns of every line (FORMAT(80A1)); the rest is never seen
CASEID_COLUMNS = 74  # columns 7-80

# The arrays a DUMP card may name (DATCOM's DUMP table), besides ALL and CASE.
DUMP_NAMES = frozenset("""
    B A BD AVF FACT WBT BHT AVT AHT C D WB CHT DHT DYNH DVT GR LB PW STB SBD SLG SWB STP DWA STG
    SLA TRA XPD DVF FLP FHG FCM TCD FLA TRM SPR TRN TRM2 HYP DYN JET HB SHB TRAH STBH SEC SLAH
    INPT FLC OPTN SYNA BDIN WGIN VTIN TVT VFIN HTIN PWIN LBIN F
    IOM BODY WING HT VT VF BW BH BV BWH BWV BWHV POWR DWSH
""".split())

_NACA_DESIGNATIONS = {
    "4": re.compile(r"[0-9]{4}(-[0-9]{2})?"),
    "5": re.compile(r"[0-9]{5}(-[0-9]{2})?"),
    "1": re.compile(r"[0-9]{2}-[0-9]{3}"),
    "6": re.compile(r"6[0-9]{1,2}A?-?[0-9]{3}( +A=[0-9]*\.?[0-9]+)?"),
    "S": re.compile(r"[123](-[0-9]+(\.[0-9]*)?){2,3}"),
}
_NACA_EXAMPLES = {"4": "0012 or 0012-25", "5": "23012 or 23012-33", "1": "16-212",
                  "6": "64A204, 631-012 or 64A204 A=0.8", "S": "1-50.0-2.5 or 3-30.0-2.5-20.0"}

Position = tuple[int, int]


@dataclass
class _OpenCase:
    """The case being read: its control cards, groups and where each assignment was."""

    fields: dict[str, Any] = field(default_factory=dict)
    namelists: list[Namelist] = field(default_factory=list)
    airfoils: list[NacaCard] = field(default_factory=list)
    dump: list[str] = field(default_factory=list)
    positions: dict[tuple[str, str | None], Position] = field(default_factory=dict)
    start: Position | None = None

    def is_empty(self) -> bool:
        return not (self.fields or self.namelists or self.airfoils or self.dump)

    def case(self) -> Case:
        return Case(**self.fields, dump=tuple(self.dump), namelists=tuple(self.namelists),
                    airfoils=tuple(self.airfoils))


class CardBuilder:
    """Builds a :class:`Card` from one parse; collects diagnostics on the way."""

    def __init__(self, text: str, source: str | None) -> None:
        self.text = text
        self.source = source
        self.diagnostics: list[Diagnostic] = []
        self.cases: list[Case] = []
        self.case_positions: list[dict[tuple[str, str | None], Position]] = []
        self.case_starts: list[Position | None] = []
        self.current = _OpenCase()
        self.last_end_line: int | None = None

    # ---- entry point ----------------------------------------------------------

    def build(self, parsed: ParsedCard) -> Card:
        self._note_comments(parsed)
        self._note_card_images()
        for item in parsed.tree.children:
            getattr(self, f"_{item.data}")(item)
        ends_with_next_case = self.current.is_empty()  # nothing after the last NEXT CASE card (if any)
        self._close_case()
        if not self.cases:
            self.diagnostics.append(Diagnostic(
                severity=Severity.WARNING, line=1, column=1, case=None,
                message="the card holds no case (no namelist and no control card): DATCOM would compute nothing"))
        self.diagnostics += check_cases(self.cases, self._locate)
        diagnostics = tuple(d.model_copy(update={"file": self.source}) for d in self.diagnostics)
        return Card(cases=tuple(self.cases), source=self.source, diagnostics=diagnostics,
                    ends_with_next_case=ends_with_next_case if self.cases else None)

    # ---- diagnostics ----------------------------------------------------------

    def _report(self, severity: Severity, message: str, line: int | None = None,
                column: int | None = None, case: int | None = None) -> None:
        if case is None:
            case = len(self.cases) + 1
        self.diagnostics.append(Diagnostic(severity=severity, message=message, line=line,
                                           column=column, case=case))

    def _error(self, message: str, token: Token) -> CardError:
        return CardError(message, file=self.source, line=token.line, column=token.column)

    def _note_comments(self, parsed: ParsedCard) -> None:
        lines = [c for c in parsed.comments if c.column == 1 and c.text[:1] in "*#"]
        tails = [c for c in parsed.comments if c.text.startswith("!")]
        if lines:
            self.diagnostics.append(Diagnostic(
                severity=Severity.NOTE, line=lines[0].line, column=1,
                message=f"{len(lines)} comment line(s) ('*' or '#' in column 1): DATCOM+ strips them, "
                        "the 1996 program rejects them as illegal control cards"))
        if tails:
            self.diagnostics.append(Diagnostic(
                severity=Severity.NOTE, line=tails[0].line, column=tails[0].column,
                message=f"{len(tails)} '!' comment(s): DATCOM+ strips them, the 1996 program reads "
                        "them as part of the card"))

    def _note_card_images(self) -> None:
        tabs = 0
        for number, line in enumerate(self.text.split("\n"), start=1):
            line = line.rstrip("\r")
            if "\t" in line:
                tabs += 1
                if tabs == 1:
                    self.diagnostics.append(Diagnostic(
                        severity=Severity.NOTE, line=number, column=line.index("\t") + 1,
                        message="tab character: read as a blank here and by DATCOM+, but the 1996 "
                                "program does not take a tab for a blank"))
            # Comment lines are not card images; CASEID titles are cut by _caseid_card.
            if line[:1] in ("*", "#") or line.lstrip().startswith("!") or line.startswith("CASEID"):
                continue
            code = line.split("!", 1)[0]
            if len(code.rstrip()) > CARD_COLUMNS:
                self.diagnostics.append(Diagnostic(
                    severity=Severity.WARNING, line=number, column=CARD_COLUMNS + 1,
                    message=f"text beyond column {CARD_COLUMNS}: DATCOM never reads it"))

    # ---- cases and control cards --------------------------------------------------

    def _close_case(self) -> None:
        if not self.current.is_empty():
            self.cases.append(self.current.case())
            self.case_positions.append(self.current.positions)
            self.case_starts.append(self.current.start)
        self.current = _OpenCase()

    def _set(self, name: str, value: Any, keyword: Token) -> None:
        if self.current.start is None:
            self.current.start = (keyword.line, keyword.column)
        self.current.fields[name] = value

    def _ignored_text(self, keyword: Token, rest: Token | None) -> None:
        if rest is not None:
            self._report(Severity.WARNING, f"DATCOM ignores {str(rest).strip()!r} after {keyword}",
                         rest.line, rest.column)

    def _next_case_card(self, tree: Tree) -> None:
        keyword, *rest = tree.children
        self._ignored_text(keyword, rest[0] if rest else None)
        self._close_case()

    def _caseid_card(self, tree: Tree) -> None:
        keyword, *rest = tree.children
        title = str(rest[0]).rstrip() if rest else ""
        last_column = rest[0].column + len(title) - 1 if rest else 0
        if last_column > CARD_COLUMNS:
            keep = CARD_COLUMNS - rest[0].column + 1
            self._report(Severity.WARNING, f"CASEID text beyond column {CARD_COLUMNS} is cut by DATCOM: "
                         f"kept {title[:keep]!r}", keyword.line, CARD_COLUMNS + 1)
            title = title[:keep].rstrip()
        self._set("caseid", title, keyword)

    def _save_card(self, tree: Tree) -> None:
        keyword, *rest = tree.children
        self._ignored_text(keyword, rest[0] if rest else None)
        self._set("save", True, keyword)

    def _dim_card(self, tree: Tree) -> None:
        keyword, code, *rest = tree.children
        self._code_column(keyword, code, 5)
        self._ignored_text(keyword, rest[0] if rest else None)
        self._set("dim", LengthUnit(str(code)), keyword)

    def _deriv_card(self, tree: Tree) -> None:
        keyword, code, *rest = tree.children
        self._code_column(keyword, code, 7)
        self._ignored_text(keyword, rest[0] if rest else None)
        self._set("deriv", AngleUnit(str(code)), keyword)

    def _code_column(self, keyword: Token, code: Token, column: int) -> None:
        if code.column != column:
            self._report(Severity.ERROR, f"DATCOM reads the {keyword} code in column {column}: "
                         f"'{keyword} {code}' with one blank", code.line, code.column)

    def _dump_card(self, tree: Tree) -> None:
        keyword, names = tree.children
        for name in re.split(r"[\s,]+", str(names).strip()):
            if name in ("ALL", "CASE") or name in DUMP_NAMES:
                self.current.dump.append(name)
            else:
                self._report(Severity.WARNING, f"DATCOM has no array {name!r} to dump "
                             "(ILLEGAL VARIABLE NAME TO BE DUMPED); dropped", names.line, names.column)
        if self.current.start is None:
            self.current.start = (keyword.line, keyword.column)

    def _flag_card(self, tree: Tree) -> None:
        keyword, *rest = tree.children
        self._ignored_text(keyword, rest[0] if rest else None)
        self._set(keyword.type.lower(), True, keyword)

    def _naca_card(self, tree: Tree) -> None:
        keyword, surface, family, designation = tree.children
        text = str(designation).rstrip()
        if not _NACA_DESIGNATIONS[family[0]].fullmatch(text):
            raise self._error(f"expected a {family[0]}-series designation such as "
                              f"{_NACA_EXAMPLES[family[0]]}, found {text!r}", designation)
        airfoil = NacaCard(surface=surface[0], family=family[0], designation=text)
        self.current.airfoils.append(airfoil)
        if self.current.start is None:
            self.current.start = (keyword.line, keyword.column)

    # ---- namelist groups ---------------------------------------------------------

    def _group(self, tree: Tree) -> None:
        start, *assignments, end = tree.children
        name = str(start)[1:]
        cls = namelist_class(name)
        if cls is None:
            raise self._error(f"unknown namelist ${name}{_suggest(name, NAMELIST_NAMES, '$')}", start)
        if start.column == 1:
            self._report(Severity.ERROR, f"${name} starts in column 1: DATCOM reads it as an illegal "
                         "control card and does not run the case ('$' belongs in column 2)",
                         start.line, start.column)
        elif start.column != 2:
            self._report(Severity.WARNING, f"DATCOM registers a namelist only with '$' in column 2: "
                         f"${name} starts in column {start.column} and would not be read",
                         start.line, start.column)
        if self.last_end_line == start.line:
            self._report(Severity.WARNING, f"DATCOM reads only the first namelist of a card: ${name} "
                         "shares its line with the previous one (the card writer puts it on its own line)",
                         start.line, start.column)
        self.last_end_line = end.line
        if str(end) == END_MISSING:
            self._report(Severity.WARNING, f"namelist ${name} is not closed (no '$' before the next "
                         "control card or the end of the file): DATCOM reads it up to there",
                         start.line, start.column)
        elif str(end) == END_ADDED_BEFORE_NAMELIST:
            self.last_end_line = None
            self._report(Severity.WARNING, f"namelist ${name} is not closed: DATCOM's input checker "
                         "adds the missing $END before the next namelist (MISSING NAMELIST "
                         "TERMINATION ADDED)", start.line, start.column)
        values: dict[str, Any] = {}
        where: dict[str, Token] = {}
        specs = cls.specs()
        previous: Tree | None = None
        for assignment in assignments:
            if previous is not None and not _ends_with_separator(previous):
                raise self._error(f"expected ',' between assignments, found {_target(assignment)!s}",
                                  _target(assignment))
            self._assign(cls, specs, assignment, values, where)
            previous = assignment
        for variable, spec in specs.items():  # in reader-table order: the first bad count is the one reported
            value = values.get(variable)
            if spec.kind is Kind.INTEGER and value is not None:
                if value < 0:
                    raise self._error(f"${name}: {variable} may not be below 0", where.get(variable, start))
                if spec.limit is not None and value > spec.limit:
                    raise self._error(f"${name}: {variable} may be at most {spec.limit} in DATCOM",
                                      where.get(variable, start))
        if cls.datcom_name == "EXPR":
            values["mach_index"] = int(name[4:])  # two digits, by the name's pattern: 0..99
        # Every value is already of its field's type (floats, whole numbers, bools, tuples) and checked
        # above against its size and limit: the group is built without pydantic's second look (a
        # namelist's validator costs ~2 ms to build on first use; tests revalidate every group read).
        group = cls.trusted(**{field: tuple(value) if isinstance(value := values.get(field), list) else value
                               for field in cls.model_fields})
        self.current.namelists.append(group)
        if self.current.start is None:
            self.current.start = (start.line, start.column)
        self.current.positions.setdefault((name, None), (start.line, start.column))
        for variable, token in where.items():
            self.current.positions[(name, variable)] = (token.line, token.column)

    def _assign(self, cls: type[Namelist], specs: dict[str, VarSpec], assignment: Tree,
                values: dict[str, Any], where: dict[str, Token]) -> None:
        target = assignment.children[0]
        name_token = target.children[0]
        name = str(name_token)
        if name_token.column == 1:
            raise self._error(f"a namelist continuation line must start with a blank: DATCOM reads "
                              f"{name!r} in column 1 as an (illegal) control card", name_token)
        spec = specs.get(name)
        if spec is None:
            raise self._error(f"${cls.datcom_name} has no variable {name}"
                              f"{_suggest(name, list(specs))}", name_token)
        if spec.synonym_of:
            spec = specs[spec.synonym_of]
        items = [child for child in assignment.children[2:] if child.data != "separator"]
        flat: list[tuple[Any, Token]] = []
        for item in items:
            flat += self._values(item, spec)
        if len(target.children) == 2:
            index_token = target.children[1]
            start = int(index_token)
            limit = spec.size or 1
            if not 1 <= start <= limit:
                what = f"{spec.name} has {spec.size} elements" if spec.size else f"{spec.name} is a scalar"
                raise self._error(f"subscript {start} is out of range: {what}", index_token)
        else:
            start = 1
        if spec.size is None:
            if len(flat) > 1:
                raise self._error(f"{spec.name} is a scalar but is given {len(flat)} values", flat[1][1])
            values[spec.name] = flat[0][0]
        else:
            last = start + len(flat) - 1
            if last > spec.size:
                raise self._error(f"too many values: {spec.name} holds {spec.size}, "
                                  f"these fill it up to element {last}", flat[spec.size - start + 1][1])
            array = values.setdefault(spec.name, [])
            array.extend([None] * (last - len(array)))
            for offset, (value, _) in enumerate(flat):
                array[start - 1 + offset] = value
        where[spec.name] = name_token

    def _values(self, item: Tree, spec: VarSpec) -> list[tuple[Any, Token]]:
        tokens = item.children
        count = int(str(tokens[0])[:-1]) if item.data.startswith("repeated") else 1
        token = tokens[-1]
        if token.column == 1:
            raise self._error("a namelist continuation line must start with a blank: DATCOM reads "
                              f"{str(token)!r} in column 1 as an (illegal) control card", token)
        if count < 1:
            raise self._error("a repeat count must be at least 1", tokens[0])
        if item.data.endswith("logical"):
            if spec.kind is not Kind.LOGICAL:
                raise self._error(f"{spec.name} takes a number, found the logical {token}", token)
            value: Any = str(token) in (".TRUE.", ".T.")
        else:
            if spec.kind is Kind.LOGICAL:
                raise self._error(f"{spec.name} takes a logical (.TRUE. or .FALSE.), found {token}", token)
            text = str(token)
            value = read_real(text)
            if not math.isfinite(value):  # 1E999: no number at all to any reader
                raise self._error(f"{spec.name}={text} is beyond DATCOM's REAL range (+-3.4E+38)", token)
            if abs(value) > REAL_MAX:
                self._report(Severity.ERROR, f"{spec.name}={text} is beyond DATCOM's REAL range (+-3.4E+38): "
                             "its read overflows", token.line, token.column)
            if "D" in text:
                self._report(Severity.ERROR, f"D exponent in {text}: DATCOM accepts only E exponents "
                             "(the card writer uses E)", token.line, token.column)
            elif not has_decimal_point(text):
                self._report(Severity.NOTE, f"{spec.name}={text} has no decimal point: DATCOM reads it, "
                             "its input checker flags it (syntax error F)", token.line, token.column)
            if spec.kind is Kind.INTEGER:
                whole = nearest_whole(value)
                if whole != value:
                    self._report(Severity.WARNING, f"{spec.name}={text} is not a whole number: DATCOM "
                                 f"rounds it to {whole}", token.line, token.column)
                value = whole
        return [(value, token)] * count

    def _locate(self, case: int, namelist: str | None, variable: str | None = None) -> Position | None:
        """Where ``namelist.variable`` was last set for case ``case`` (1-based), following SAVE.

        With no namelist: where the case starts.
        """
        if namelist is None:
            return self.case_starts[case - 1]
        for number in range(case, 0, -1):
            position = self.case_positions[number - 1].get((namelist, variable))
            if position is not None:
                return position
            if number > 1 and not self.cases[number - 2].save:
                break
        return None


def _ends_with_separator(assignment: Tree) -> bool:
    last = assignment.children[-1]
    return isinstance(last, Tree) and last.data == "separator"


def _target(assignment: Tree) -> Token:
    return assignment.children[0].children[0]


def _suggest(name: str, known: list[str] | tuple[str, ...], prefix: str = "") -> str:
    close = difflib.get_close_matches(name, known, n=1, cutoff=0.6)
    return f" (did you mean {prefix}{close[0]}?)" if close else ""
