"""The coefficient cells of an output as tidy records: one per printed (or missing) cell.

This is the one flattening every tabular export shares (the labelled dataset of
:mod:`datcomkit.output.dataset`, the tidy CSV of :mod:`datcomkit.export`), so that
they hold the same numbers with the same reasons.  A record is a cell's place —
case, configuration, Mach, altitude, α, δ (or δL − δR) — its coefficient, the
value as printed (units as DATCOM printed them: α and δ in degrees, derivatives
per degree or per radian by the case's DERIV, altitude in the case's DIM) and its
flag: 0 for a printed number, else why it is missing (:data:`FLAGS`).

Which tables: the aerodynamic data a model is built from — ``static``,
``downwash`` and ``dynamic`` over α; the symmetric-device increments over δ and
their D(CDI) matrix over α × δ; the aileron tables ((CL)ROLL per pair over
δL − δR, CN and the STYPE 5 (CL)ROLL over α × (δL − δR)).  Pages in ground
effect are left out (DATCOM prints ``******`` for their Mach number), as are the
tables of other kinds (trim, auxiliary and PART pages, sections, spoilers,
hypersonic flaps, transverse jets): :data:`NOT_INCLUDED` names them, and they stay
in the typed output.  Of several free-air pages of one kind for one case,
configuration and flight condition, the first printed is kept (the reader has
already refused repeats that print other numbers).  A row DATCOM printed without its
angle (ex1's body-alone tables end with a row whose ALPHA is ``NDM``) has no place on
an axis: :func:`unplaced` lists such rows, and the dataset names them in its attributes.
"""

from __future__ import annotations

import functools
import math
import re
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from .cells import Missing
from .model import DatcomOutput, Matrix, OutputCase, Page, Table

# The flag of a cell: 0 a printed number, else why it holds none.  The codes are stable (files
# written by one version are read by the next): new reasons are appended, never renumbered.
FLAGS: dict[str, int] = {
    "printed": 0,
    "NDM": 1,  # DATCOM printed NDM: it has no method for this value
    "NA": 2,  # DATCOM printed NA: the method does not apply
    "blank": 3,  # nothing printed in the field
    "asterisks": 4,  # a field of asterisks: the value did not fit
    "NaN_printed": 5,  # DATCOM printed NaN (a failed computation)
    "Inf_printed": 6,  # DATCOM printed Inf
    "fill_3_40E38": 7,  # DATCOM's fill value 3.40E+38 for a result it could not form
    "not_computed": 8,  # no table of this case and configuration has this point
    "first_row_only": 9,  # DATCOM prints this derivative on the first α row only
    "broadcast_first_row": 10,  # a value: the first row's, filled in because DATCOM prints it once
}
MISSING_FLAGS = {Missing.NDM: 1, Missing.NA: 2, Missing.BLANK: 3, Missing.OVERFLOW: 4, Missing.NAN: 5,
                 Missing.INFINITE: 6, Missing.UNDEFINED: 7}
REASONS = {code: name for name, code in FLAGS.items()}

ALPHA_KINDS = ("static", "downwash", "dynamic")
NOT_INCLUDED = ("trim", "auxiliary", "fairing", "section", "section_slope", "spoiler", "transverse_jet",
                "normal_force", "axial_force", "pitching_normal", "pitching_axial", "pressure_centre_normal",
                "pressure_centre_axial", "ground-effect pages")

# Variable names of the matrices and the aileron table, whose DATCOM names repeat those of other tables.
MATRIX_NAMES = {"induced_drag": "D_CDI", "yawing": "CN_ASYM", "rolling": "CL_ROLL_ALPHA"}
ROLL_NAME = "CL_ROLL"


@functools.lru_cache(maxsize=1024)  # a few dozen headers, asked for at every column of every page
def variable_name(datcom_name: str) -> str:
    """A name valid in netCDF, MATLAB and Python for a DATCOM column header.

    Runs of other characters become one underscore: ``(CLA)D`` -> ``CLA_D``,
    ``D(CL MAX)`` -> ``D_CL_MAX``, ``D(EPSLON)/D(ALPHA)`` -> ``D_EPSLON_D_ALPHA``; a
    name that would start with a digit is prefixed ``v_``.
    """
    name = re.sub(r"[^A-Za-z0-9]+", "_", datcom_name).strip("_")
    return f"v_{name}" if not name or name[0].isdigit() else name


@dataclass(frozen=True)
class Record:
    """One cell: where it is, what it is, its value as printed (NaN when missing) and its flag.

    ``alpha``, ``delta`` and ``delta_asym`` (δL − δR) are degrees, NaN where the cell's table
    has no such axis; ``altitude`` is in ``altitude_unit`` (the case's DIM), NaN when the case
    gives none (a Reynolds number per length instead).
    """

    case: int
    caseid: str
    configuration: str
    mach: float
    altitude: float
    altitude_unit: str
    alpha: float
    delta: float
    delta_asym: float
    variable: str
    datcom_name: str
    kind: str
    unit: str
    value: float
    flag: int

    @property
    def reason(self) -> str | None:
        """Why the value is missing (a :data:`FLAGS` name), None for a number."""
        return None if self.flag in (0, FLAGS["broadcast_first_row"]) else REASONS[self.flag]


@dataclass(frozen=True)
class Block:
    """The cells of one column of a page's table (or of one matrix): the fields they share and, per
    cell, its α, δ, δL − δR (degrees, NaN off the table's axes), value (NaN when missing) and flag."""

    case: int
    caseid: str
    configuration: str
    mach: float
    altitude: float
    altitude_unit: str
    variable: str
    datcom_name: str
    kind: str
    unit: str
    alpha: np.ndarray
    delta: np.ndarray
    delta_asym: np.ndarray
    value: np.ndarray
    flag: np.ndarray  # int8, the codes of FLAGS

    def records(self) -> Iterator[Record]:
        """The block's cells one by one."""
        for alpha, delta, asym, value, flag in zip(self.alpha.tolist(), self.delta.tolist(),
                                                   self.delta_asym.tolist(), self.value.tolist(), self.flag.tolist()):
            yield Record(self.case, self.caseid, self.configuration, self.mach, self.altitude, self.altitude_unit,
                         alpha, delta, asym, self.variable, self.datcom_name, self.kind, self.unit, value, flag)


def records(output: DatcomOutput, *, broadcast: bool = False) -> Iterator[Record]:
    """Every cell of the included tables of ``output`` (see the module docstring), in printed order.

    ``broadcast`` fills the rows of a first-row-only derivative with the first row's value
    (flag ``broadcast_first_row``); otherwise they stay NaN, flagged ``first_row_only``.
    """
    for block in blocks(output, broadcast=broadcast):
        yield from block.records()


def blocks(output: DatcomOutput, *, broadcast: bool = False) -> Iterator[Block]:
    """The cells of :func:`records`, a table column (or a matrix) at a time, as arrays."""
    for case, page, printed in included(output):
        yield from printed_blocks(case, page, printed, broadcast)


def included(output: DatcomOutput) -> Iterator[tuple[OutputCase, Page, Table | Matrix]]:
    """The tables and matrices :func:`records` holds, with their case and page, in printed order: at each
    place (case, configuration, Mach, altitude) the first of each kind printed."""
    seen: set[tuple] = set()
    for case, page in _free_air_pages(output):
        place = (case.number, page.configuration or "", page.condition.mach, page.condition.altitude)
        for table in page.tables:
            if _included(table) and (*place, table.kind) not in seen:
                seen.add((*place, table.kind))
                yield case, page, table
        for matrix in page.matrices:
            if matrix.kind in MATRIX_NAMES and (*place, matrix.kind) not in seen:
                seen.add((*place, matrix.kind))
                yield case, page, matrix


def printed_blocks(case: OutputCase, page: Page, printed: Table | Matrix, broadcast: bool = False) -> list[Block]:
    """The blocks of one table (a column each) or matrix of :func:`included`."""
    if isinstance(printed, Matrix):
        return [_matrix_block(case, page, printed)]
    return list(_table_blocks(case, page, printed, broadcast))


def unplaced(output: DatcomOutput) -> list[str]:
    """The included rows whose index DATCOM printed without a number (so not in :func:`records`), described."""
    out = []
    for case, page in _free_air_pages(output):
        for table in filter(_included, page.tables):
            right = table.columns["DELTAR"].values if table.kind == "roll" else (0.0,) * len(table.index)
            out += [f"case {case.number}, {table.kind} table at line {table.line}: row {row + 1}, "
                    f"{table.index.name} printed as {missing.value if missing else 'no number'}"
                    for row, (x, missing, other) in enumerate(zip(table.index.values, table.index.missing, right))
                    if math.isnan(x - other)]
    return out


def _free_air_pages(output: DatcomOutput) -> Iterator[tuple[OutputCase, Page]]:
    """Each case's pages with a flight condition in free air (ground-effect pages print ``******`` for Mach)."""
    for case in output.cases:
        for page in case.pages:
            if page.condition is not None and not page.in_ground_effect and math.isfinite(page.condition.mach):
                yield case, page


def _included(table: Table) -> bool:
    """Whether a table's kind is one the records hold (the module docstring)."""
    return table.kind in ALPHA_KINDS or table.kind in ("symmetric", "roll")


def _block(case: OutputCase, page: Page, keep: np.ndarray | None, *, alpha=None, delta=None, delta_asym=None,
           variable: str, datcom_name: str, kind: str, unit: str, value: np.ndarray, flag: np.ndarray) -> Block:
    """A block of the cells where ``keep`` (None: all; the others have no place on an axis: see
    :func:`unplaced`).  The axes the table does not have are one array of NaN, shared."""
    if keep is not None:
        alpha, delta, delta_asym, value, flag = (None if a is None else a[keep]
                                                 for a in (alpha, delta, delta_asym, value, flag))
    nothing = np.full(len(value), math.nan)
    condition = page.condition
    return Block(case.number, case.caseid or "", page.configuration or "", condition.mach, condition.altitude,
                 condition.units.get("altitude", ""), variable, datcom_name, kind, unit,
                 nothing if alpha is None else alpha, nothing if delta is None else delta,
                 nothing if delta_asym is None else delta_asym, value, flag)


def _kept(axis: np.ndarray) -> np.ndarray | None:
    """Where ``axis`` has a number, or None when it has one everywhere (nothing to leave out)."""
    keep = ~np.isnan(axis)
    return None if keep.all() else keep


def _flags(missing) -> np.ndarray:
    """The flag of each cell of a sequence of reasons (None: a number)."""
    if missing.count(None) == len(missing):  # the common case: every cell a number
        return np.zeros(len(missing), dtype=np.int8)
    return np.array([0 if m is None else MISSING_FLAGS[m] for m in missing], dtype=np.int8)


def _table_blocks(case: OutputCase, page: Page, table: Table, broadcast: bool) -> Iterator[Block]:
    if table.kind == "roll":  # (CL)ROLL per aileron pair: the index is DELTAL, a column DELTAR
        index = np.asarray(table.index.values, dtype=float)
        asym = index - np.asarray(table.columns["DELTAR"].values, dtype=float)
        column = table.columns["(CL)ROLL"]
        yield _block(case, page, _kept(asym), delta_asym=asym, variable=ROLL_NAME, datcom_name="(CL)ROLL",
                     kind=table.kind, unit=column.unit, value=np.asarray(column.values, dtype=float),
                     flag=_flags(column.missing))
        return
    cells = table_cells(table, broadcast)
    for name, unit, value, flag in zip(cells.names, cells.units, cells.value, cells.flag):
        yield _block(case, page, None, **{cells.axis: cells.index}, variable=variable_name(name), datcom_name=name,
                     kind=table.kind, unit=unit, value=value, flag=flag)


@dataclass(frozen=True)
class TableCells:
    """The cells of a table over α or δ (every included kind but the aileron table), its columns at once.

    ``axis`` is ``alpha`` or ``delta`` and ``index`` its values (degrees) at the rows that have one (see
    :func:`unplaced`); per column, in printed order, its DATCOM name and unit, and in ``value`` and ``flag``
    (columns x those rows) its cells' values (NaN when missing) and flags.
    """

    axis: str
    index: np.ndarray
    names: tuple[str, ...]
    units: tuple[str, ...]
    value: np.ndarray
    flag: np.ndarray  # int8, the codes of FLAGS


def table_cells(table: Table, broadcast: bool = False) -> TableCells:
    """The cells of ``table`` (``broadcast`` as :func:`records` takes it), all columns in one array."""
    index = np.asarray(table.index.values, dtype=float)
    columns = table.columns.values()
    value = np.array([column.values for column in columns], dtype=float).reshape(len(columns), len(index))
    flag = np.zeros(value.shape, dtype=np.int8)
    for row, column in enumerate(columns):
        if column.missing.count(None) != len(index):
            flag[row] = _flags(column.missing)
        if column.first_row_only:
            value[row, 1:], flag[row, 1:] = ((value[row, 0], FLAGS["broadcast_first_row"]) if broadcast
                                             else (math.nan, FLAGS["first_row_only"]))
    keep = _kept(index)
    if keep is not None:
        index, value, flag = index[keep], value[:, keep], flag[:, keep]
    return TableCells("alpha" if table.kind in ALPHA_KINDS else "delta", index, tuple(table.columns),
                      tuple(column.unit for column in columns), value, flag)


def _matrix_block(case: OutputCase, page: Page, matrix: Matrix) -> Block:
    rows, columns = np.asarray(matrix.rows.values, dtype=float), np.asarray(matrix.columns.values, dtype=float)
    alpha, x = np.repeat(rows, len(columns)), np.tile(columns, len(rows))  # row by row, as printed
    flag = _flags([m for row in matrix.missing for m in row])
    axis = "delta" if matrix.kind == "induced_drag" else "delta_asym"
    # the matrix readers refuse a header or row without its angle: kept out of the axes all the same
    return _block(case, page, _kept(alpha + x), alpha=alpha, **{axis: x},
                  variable=MATRIX_NAMES[matrix.kind], datcom_name=matrix.name, kind=matrix.kind, unit=matrix.unit,
                  value=matrix.array().ravel(), flag=flag)
