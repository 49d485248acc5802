"""The dataset of a sweep: its points' tidy records placed on leading swept dimensions, the derived figures,
and the files (netCDF, tidy CSV).

Schema: that of :func:`datcomkit.output.dataset.to_xarray` (built by its
:func:`~datcomkit.output.dataset.from_records`) with the swept variables as leading dimensions (each
coordinate with its ``long_name``, ``units``, ``sweep_spec`` as given, ``datcom_variable`` and the
``cases`` it sets), plus, per point:

* ``status`` (int8, a CF flag variable: :data:`STATUSES`, the runner's classification: ok, rejected
  by DATCOM, crashed, timed out, unfinished output), ``message`` (DATCOM's or the runner's words,
  "" when ok) and ``seconds`` (DATCOM's wall time for the point, as first run);
* per configuration, Mach and altitude: ``CLa`` and ``Cma``, DATCOM's static CLA and CMA columns at
  ``alpha_ref`` (default 0 deg: the neutral point is a linear-range figure, and DATCOM's schedules
  nearly always hold 0; between two printed angles linear interpolation, outside the schedule NaN),
  in the unit printed (per degree or per radian, by the case's DERIV); ``static_margin`` = −Cma/CLa
  (a fraction of the reference chord: stable when positive) and ``x_np`` = x_cg + static_margin ·
  cbar, the neutral point in the card's length unit (DATCOM's x: aft from the card's origin; metres
  when the cases' DIM differ);
* per configuration: ``x_cg`` and ``cbar``, the moment reference and the reference chord those use:
  the case's SYNTHS XCG and OPTINS CBARR as the card gives them (exact), else the moment reference
  and the longitudinal reference length DATCOM printed (3 decimals), and the printed ones always
  when SYNTHS SCALE is given (DATCOM scales the card's lengths).

Note that DATCOM's CMA column is its own derivative, not the slope of its CM column: where Cm(alpha)
bends they differ (Freya at 3.7 deg: the neutral point of the CMA column is 2.3 mm, 0.6 % of the
chord, aft of that of the CM column's 2-4 deg slope, which :func:`datcomkit.stability` uses).

The writers return the files' bytes and text; the command line writes them.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import PurePath
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

from .errors import DatcomError
from .output.model import Matrix
from .output.tidy import FLAGS, REASONS, Block, Record, included, printed_blocks, table_cells, variable_name
from .sweep_spec import Vary, note, unit

if TYPE_CHECKING:
    import xarray

    from .card import Card
    from .output import DatcomOutput, OutputCase, Page, PageMemo, Table
    from .sweep_run import PointResult, References

STATUSES = ("ok", "rejected", "crashed", "timed_out", "unfinished")  # the flag codes of ``status``, in order
ALPHA_REF = 0.0  # deg: where Cma, CLa and the neutral point are taken (module docstring)
NOT_COMPUTED = FLAGS["not_computed"]
DERIVED = ("CLa", "Cma", "static_margin", "x_np")
POINT_VARIABLES = ("status", "message", "seconds")


class CellKind(NamedTuple):
    """What the cells of one table column (or one matrix) share: the fields of a tidy :class:`Record` but its
    place and numbers."""

    case: int
    caseid: str
    configuration: str
    altitude_unit: str
    variable: str
    datcom_name: str
    kind: str
    unit: str


@dataclass(frozen=True)
class Cells:
    """A point's tidy records (:func:`datcomkit.output.tidy.records`) column by column, cheap to pickle.

    ``kinds`` holds each distinct :class:`CellKind` of the point's cells, ``kind`` each cell's index into it,
    ``places`` each cell's Mach, altitude, alpha, delta and delta_asym (NaN: no such axis), and ``value`` and
    ``flag`` its value and flag.
    """

    kinds: tuple[CellKind, ...]
    kind: np.ndarray
    places: np.ndarray  # (n, 5): mach, altitude, alpha, delta, delta_asym
    value: np.ndarray
    flag: np.ndarray

    @classmethod
    def of(cls, output: DatcomOutput, memo: PageMemo | None = None) -> Cells:
        """The cells of ``output``; with ``memo`` (the one it was read with), those of each table or matrix the
        reader handed back as it was at an earlier point are taken from there (the memo keeps them)."""
        made = memo.cache("sweep_cells") if memo is not None else None
        index: dict[CellKind, int] = {}
        kinds: list[CellKind] = []
        kind: list[np.ndarray] = []
        places: list[np.ndarray] = []
        values: list[np.ndarray] = []
        flags: list[np.ndarray] = []
        for case, page, printed in included(output):
            part = _Part.of_printed(case, page, printed) if made is None else _known(made, case, page, printed)
            if part is None:
                continue
            kind.append(np.asarray(_indices(part.kinds, index, kinds), dtype=np.int32)[part.block])
            places.append(part.places)
            values.append(part.value)
            flags.append(part.flag)
        if not kinds:
            return cls((), np.zeros(0, dtype=np.int32), np.zeros((0, 5)), np.zeros(0), np.zeros(0, dtype=np.int8))
        if memo is not None:  # the points' equal kinds one object: a job's points pickle each kind once
            shared = memo.cache("sweep_kinds")
            kinds = [shared.setdefault(k, k) for k in kinds]
        return cls(tuple(kinds), np.concatenate(kind), np.concatenate(places), np.concatenate(values),
                   np.concatenate(flags))

    def sharing(self, other: Cells | None) -> Cells:
        """These cells, with ``other``'s kinds, kind and places (the same objects) when the two are laid out alike
        (:class:`_Layout`): a job's points, mostly alike, pickle their places once, not once a point."""
        if other is None or not _alike(self, other):
            return self
        return Cells(other.kinds, other.kind, other.places, self.value, self.flag)


@dataclass(frozen=True)
class _Part:
    """The cells of one printed table or matrix: per block (a column) its kind, per cell its block's index among
    them, its place (as :attr:`Cells.places`), value and flag."""

    kinds: tuple[CellKind, ...]
    block: np.ndarray
    places: np.ndarray
    value: np.ndarray
    flag: np.ndarray

    @classmethod
    def of_printed(cls, case: OutputCase, page: Page, printed: Table | Matrix) -> _Part | None:
        """The part of one table or matrix of :func:`~datcomkit.output.tidy.included` (None: no cell): a table
        over alpha or delta from its columns at once, a matrix or the aileron table from its blocks."""
        if isinstance(printed, Matrix) or printed.kind == "roll":
            return cls.of(printed_blocks(case, page, printed))
        cells = table_cells(printed)
        columns, rows = cells.value.shape
        if not columns or not rows:
            return None
        condition = page.condition
        places = np.full((columns * rows, 5), math.nan)
        places[:, :2] = np.asarray([condition.mach, condition.altitude], dtype=float)
        places[:, _COLUMN[cells.axis]] = np.tile(cells.index, columns)
        shared = (case.number, case.caseid or "", page.configuration or "", condition.units.get("altitude", ""))
        kinds = tuple(CellKind(*shared, variable_name(name), name, printed.kind, unit)
                      for name, unit in zip(cells.names, cells.units))
        return cls(kinds, np.repeat(np.arange(columns, dtype=np.int32), rows), places, cells.value.ravel(),
                   cells.flag.ravel())

    @classmethod
    def of(cls, printed: list[Block]) -> _Part | None:
        """The part of the blocks of one table or matrix (None: no cell)."""
        printed = [block for block in printed if len(block.value)]
        if not printed:
            return None
        kinds = tuple(CellKind(b.case, b.caseid, b.configuration, b.altitude_unit, b.variable, b.datcom_name, b.kind,
                               b.unit) for b in printed)
        sizes = [len(block.value) for block in printed]
        places = np.empty((sum(sizes), 5))  # each column joined once, not written block by block
        places[:, :2] = np.repeat(np.asarray([(b.mach, b.altitude) for b in printed], dtype=float), sizes, axis=0)
        for j, name in enumerate(("alpha", "delta", "delta_asym"), start=2):
            places[:, j] = np.concatenate([getattr(block, name) for block in printed])
        return cls(kinds, np.repeat(np.arange(len(printed), dtype=np.int32), sizes), places,
                   np.concatenate([block.value for block in printed]),
                   np.concatenate([block.flag for block in printed]))


def _known(made: dict, case: OutputCase, page: Page, printed: Table | Matrix) -> _Part | None:
    """The part of a table or matrix from ``made`` (a memo's), made there first when it is not there yet: by the
    printed object (the reader hands back the same one for the same text at the same line) and its place."""
    condition = page.condition
    key = (id(printed), case.number, case.caseid, page.configuration, condition.mach, condition.altitude,
           condition.units.get("altitude"))
    known = made.get(key)
    if known is None or known[0] is not printed:  # the object itself kept with it: its id is not reused
        known = made[key] = (printed, _Part.of_printed(case, page, printed))
    return known[1]


def assemble(card: Card, varies: Sequence[Vary], results: Sequence[PointResult], references: Sequence[References],
             *, alpha_ref: float = ALPHA_REF, digest: str = "") -> xarray.Dataset:
    """The sweep's dataset (module docstring) from its points' results and cards' references, in point order.

    :func:`~datcomkit.output.dataset.from_records` builds it from the few records that give it all its
    coordinates, configurations, variables and attributes (:meth:`_Cells.representatives`); every cell is
    then placed in it at once (:meth:`_Cells.fill`), as from_records would place it: the first printed of
    a place kept, the units of a variable printed in two converted.  (from_records over every record
    gives the same dataset, in ~3.6 ms more per point.)
    """
    from .output.dataset import from_records

    shape = tuple(len(v.values) for v in varies)
    keys = list(itertools.product(*(v.values for v in varies)))
    cells = _Cells.join(results)
    groups = [(keys[point], records) for point, records in cells.representatives()]
    title = PurePath(card.source).name if card.source else "a card"
    dataset = from_records(groups, leading=[(v.name, list(v.values)) for v in varies], source=f"sweep of {title}")
    cells.fill(dataset, shape)
    for vary in varies:
        dataset[vary.name].attrs.update({"long_name": vary.spec().meaning, "units": unit(vary, card),
                                         "sweep_spec": vary.text, "datcom_variable": vary.target,
                                         "cases": np.asarray(vary.cases, dtype=np.int32)})
    dims = [v.name for v in varies]
    codes = np.asarray([STATUSES.index(r.result.status) for r in results], dtype=np.int8).reshape(shape)
    added = {  # added in one update: each dataset[name] = ... aligns and merges the whole dataset again
        "status": (dims, codes, {"long_name": "what DATCOM did with the point's card",
                                 "flag_values": np.arange(len(STATUSES), dtype=np.int8),
                                 "flag_meanings": " ".join(STATUSES)}),
        "message": (dims, np.asarray([r.result.message for r in results], dtype=str).reshape(shape),
                    {"long_name": "why the status is not ok, in DATCOM's words where it gave any"}),
        "seconds": (dims, np.asarray([r.result.seconds for r in results], dtype=float).reshape(shape),
                    {"long_name": "wall time of DATCOM's run of the point (its first run, when cached)", "units": "s"}),
    }
    dataset.update(added | _derived(dataset, results, references, shape, alpha_ref))
    dataset.attrs["datcom_sha256"] = digest
    notes = [n for n in (note(v) for v in varies) if n]
    if notes:
        dataset.attrs["sweep_notes"] = "; ".join(notes)
    return dataset


_COLUMN = {"mach": 0, "alpha": 2, "delta": 3, "delta_asym": 4}  # of the places; 1 altitude


@dataclass(frozen=True)
class _Layout:
    """The points whose cells are laid out alike: the same kinds, in the same order, at the same places (Mach,
    altitude, alpha, delta, delta_asym); only their values and flags differ.  Its cells are
    ``_Cells``' template cells ``start`` to ``stop``; ``points`` its points, ascending, and ``value`` and ``flag``
    (a row per point, a column per cell) theirs."""

    start: int
    stop: int
    points: np.ndarray
    value: np.ndarray
    flag: np.ndarray


class _Cells:
    """Every point's cells, each layout's once: a sweep's points mostly print the same tables at the same places
    (a point that sets the alpha schedule does not), so each layout's places are found once and its points'
    values placed together.

    ``kinds`` one table of the kinds of every point (first seen first); per template cell (each layout's cells
    end to end, the layouts in the order of their first points) its ``kind`` (an index into ``kinds``) and
    ``places`` (Mach, altitude, alpha, delta, delta_asym); ``layouts`` which cells and points each layout holds.
    """

    def __init__(self, kinds: list[CellKind], kind: np.ndarray, places: np.ndarray, layouts: list[_Layout]):
        self.kinds, self.kind, self.places, self.layouts = kinds, kind, places, layouts

    @classmethod
    def join(cls, results: Sequence[PointResult]) -> _Cells:
        index: dict[CellKind, int] = {}
        kinds: list[CellKind] = []
        found: list[tuple[Cells, list[int]]] = []  # each layout's first point's cells, and its points
        alike: dict[tuple, list[tuple[Cells, list[int]]]] = {}  # the layouts by a signature of theirs
        for point in results:
            cells = point.cells
            if cells is None or not len(cells.kind):
                continue
            # Looked up by signature, not compared with every layout (a sweep of the schedule is a layout a point):
            # the places' bits summed as integers, as _alike compares them
            signature = (len(cells.kind), cells.kinds, cells.places.view(np.int64).sum(axis=0).tobytes())
            candidates = alike.setdefault(signature, [])
            same = next((points for first, points in candidates if _alike(first, cells)), None)
            if same is None:
                candidates.append((cells, [point.index]))
                found.append(candidates[-1])
            else:
                same.append(point.index)
        by_index = {point.index: point.cells for point in results}
        kind, places, layouts, start = [], [], [], 0
        for first, points in found:
            kind.append(np.asarray(_indices(first.kinds, index, kinds), dtype=np.int64)[first.kind])
            places.append(first.places)
            stop = start + len(first.kind)
            layouts.append(_Layout(start, stop, np.asarray(points, dtype=np.int64),
                                   np.stack([by_index[p].value for p in points]),
                                   np.stack([by_index[p].flag for p in points])))
            start = stop
        if not layouts:
            return cls([], np.zeros(0, np.int64), np.zeros((0, 5)), [])
        return cls(kinds, np.concatenate(kind), np.concatenate(places), layouts)

    def _layout_of(self) -> np.ndarray:
        """Each template cell's layout (an index into ``layouts``)."""
        return np.repeat(np.arange(len(self.layouts)), [layout.stop - layout.start for layout in self.layouts])

    def _record(self, i: int, layout: _Layout, row: int) -> Record:
        """Template cell ``i`` at its layout's point ``row`` as a tidy record."""
        mach, altitude, alpha, delta, asym = (float(x) for x in self.places[i])
        k = self.kinds[self.kind[i]]
        return Record(k.case, k.caseid, k.configuration, mach, altitude, k.altitude_unit, alpha, delta, asym,
                      k.variable, k.datcom_name, k.kind, k.unit, float(layout.value[row, i - layout.start]),
                      int(layout.flag[row, i - layout.start]))

    def _per_cell(self, key: Callable[[CellKind], Any]) -> np.ndarray:
        """A code per template cell: equal ``key`` of their kinds, equal codes."""
        return _codes([key(r) for r in self.kinds])[self.kind]

    def representatives(self) -> list[tuple[int, list[Record]]]:
        """The records, by point in point order, from which from_records builds the coordinates, the
        configurations (in order, with the last CASEID), the variables (their first record, units and axes) and
        their attributes of all cells: the first cell of each configuration, variable, variable and unit, Mach
        number, altitude and unit, alpha, delta and delta_asym, the first of each variable on each axis (each at
        its layout's first point: where it is first seen), the last of each configuration (at its layout's last
        point: where it is last seen)."""
        if not len(self.kind):
            return []
        config = self._per_cell(lambda r: (r.case, r.configuration))
        variable = self._per_cell(lambda r: r.variable)
        firsts = [_first(config), _first(variable), _first(self._per_cell(lambda r: (r.variable, r.unit))),
                  _first(np.column_stack([self.places[:, :2], self._per_cell(lambda r: r.altitude_unit)]))]
        for column in (2, 3, 4):  # alpha, delta, delta_asym
            present = np.flatnonzero(~np.isnan(self.places[:, column]))
            firsts += [present[_first(self.places[present, column])], present[_first(variable[present])]]
        by_last = sorted(range(len(self.layouts)), key=lambda g: self.layouts[g].points[-1])
        order = np.concatenate([np.arange(self.layouts[g].start, self.layouts[g].stop) for g in by_last])
        lasts = order[len(order) - 1 - _first(config[order][::-1])]
        layout_of = self._layout_of()
        picked: dict[int, dict[int, Record]] = {}  # point -> template cell -> its record there
        for cells, row in ((np.concatenate(firsts), 0), (lasts, -1)):
            for i in np.unique(cells).tolist():
                layout = self.layouts[layout_of[i]]
                point = int(layout.points[row])
                picked.setdefault(point, {})[i] = self._record(i, layout, row % len(layout.points))
        return [(point, [records[i] for i in sorted(records)]) for point, records in sorted(picked.items())]

    def fill(self, dataset: xarray.Dataset, shape: tuple[int, ...]) -> None:
        """Every cell's value and flag into ``dataset`` (built by from_records from the representatives): per
        variable and layout, the places of the layout's cells found once, its points' values put there at once
        (a point's index is its row-major place on the leading dimensions)."""
        from .output.dataset import altitude_factors
        from .units import printed_to_si

        if not len(self.kind):
            return
        factor = altitude_factors({r.altitude_unit for r in self.kinds})  # the cases' DIM differ: all in metres
        altitude = self.places[:, 1] * np.asarray([factor[r.altitude_unit] for r in self.kinds])[self.kind]
        variables = dataset.variables  # Variables, not DataArrays: a DataArray is built at every dataset[name]
        configs = {(int(c), str(n)): i for i, (c, n) in enumerate(zip(variables["case"].values,
                                                                     variables["configuration"].values))}
        config = np.asarray([configs[(r.case, r.configuration)] for r in self.kinds], dtype=np.int64)[self.kind]
        layout_of = self._layout_of()
        count = math.prod(shape)
        variable = self._per_cell(lambda r: r.variable)
        order = np.argsort(variable, kind="stable")  # by variable, in printed order
        starts = [0, *(np.flatnonzero(np.diff(variable[order])) + 1).tolist(), len(order)]
        for begin, end in zip(starts, starts[1:]):
            rows = order[begin:end]
            name = self.kinds[self.kind[rows[0]]].variable
            array, flags = variables[name], variables[f"{name}_flag"]
            units = {self.kinds[k].unit for k in np.unique(self.kind[rows])}
            scale = (np.asarray([printed_to_si(r.unit)[1] for r in self.kinds])[self.kind[rows]]
                     if len(units) > 1 else np.ones(len(rows)))
            inner_shape = array.shape[len(shape):]
            index = [config[rows]]
            for dim in array.dims[len(shape) + 1:]:
                values = altitude[rows] if dim == "altitude" else self.places[rows, _COLUMN[dim]]
                index.append(_positions(variables[dim].values, values))
            inner = np.ravel_multi_index(index, inner_shape)
            value = np.full((count, math.prod(inner_shape)), np.nan)
            flag = np.full(value.shape, NOT_COMPUTED, dtype=np.int8)
            for g in np.unique(layout_of[rows]).tolist():
                layout, mine = self.layouts[g], layout_of[rows] == g
                places, columns, factor = inner[mine], rows[mine] - layout.start, scale[mine]
                if len(places) > 1 and np.bincount(places).max() > 1:  # a place printed twice: the first printed kept
                    places, first = np.unique(places, return_index=True)
                    columns, factor = columns[first], factor[first]
                at = np.ix_(layout.points, places)
                value[at] = layout.value[:, columns] * factor
                flag[at] = layout.flag[:, columns]
            array.values[...] = value.reshape(array.shape)
            flags.values[...] = flag.reshape(array.shape)


def _alike(a: Cells, b: Cells) -> bool:
    """Whether two points' cells are laid out alike (:class:`_Layout`)."""
    # The places compared bit for bit (as integers): a NaN place (no such axis) is equal to itself
    if a.places is b.places:  # shared by Cells.sharing
        return a.kind is b.kind and a.kinds is b.kinds
    return (len(a.kind) == len(b.kind) and a.kinds == b.kinds and np.array_equal(a.kind, b.kind)
            and np.array_equal(a.places.view(np.int64), b.places.view(np.int64)))


def _indices(these: Sequence[CellKind], index: dict[CellKind, int], kinds: list[CellKind]) -> list[int]:
    """Each of ``these`` kinds' index into ``kinds`` (``index``: kind -> its index there), a kind not there yet
    added."""
    out = []
    for kind in these:
        i = index.get(kind)
        if i is None:
            i = index[kind] = len(kinds)
            kinds.append(kind)
        out.append(i)
    return out


def _codes(values: list) -> np.ndarray:
    """Each value's code: equal values, equal codes."""
    codes: dict = {}
    return np.asarray([codes.setdefault(v, len(codes)) for v in values], dtype=np.int64)


def _first(values: np.ndarray) -> np.ndarray:
    """The index of the first occurrence of each distinct value (of each distinct row of a 2-D array; NaN equal
    to NaN)."""
    if not len(values):
        return np.zeros(0, dtype=np.int64)
    # A value is first seen where a run of equal values starts: only those are sorted (a table column's cells share
    # their kind, a page's their Mach number and altitude)
    if values.ndim == 2:
        values = np.where(np.isnan(values), np.inf, values)  # one NaN altitude, equal to itself
        starts = np.flatnonzero(np.r_[True, np.any(values[1:] != values[:-1], axis=1)])
        return starts[np.unique(values[starts], axis=0, return_index=True)[1]]
    starts = np.flatnonzero(np.r_[True, values[1:] != values[:-1]])
    return starts[np.unique(values[starts], return_index=True)[1]]


def _positions(axis: np.ndarray, values: np.ndarray) -> np.ndarray:
    """The index of each value on ``axis`` (ascending, one NaN last when any)."""
    finite = axis[~np.isnan(axis)]
    out = np.searchsorted(finite, values)
    nan = np.isnan(values)
    out[nan] = len(axis) - 1
    off = ~nan & ((out >= len(finite)) | (finite[np.minimum(out, max(len(finite) - 1, 0))] != values))
    if np.any(off) or (np.any(nan) and not np.isnan(axis[-1])):
        raise DatcomError("a sweep cell is off its dataset axis: a bug of datcomkit's, please report it")
    return out


def _derived(dataset: xarray.Dataset, results: Sequence[PointResult], references: Sequence[References],
             shape: tuple[int, ...], alpha_ref: float) -> dict[str, tuple]:
    """``x_cg``, ``cbar``, ``CLa``, ``Cma``, ``static_margin`` and ``x_np`` (module docstring) of ``dataset``, as
    (dims, values, attributes) by name; none without DATCOM's CLA and CMA over alpha."""
    if "CMA" not in dataset or "CLA" not in dataset or dataset["CMA"].dims[-1] != "alpha":
        return {}
    configs = list(zip(dataset["case"].values.tolist(), dataset["configuration"].values.tolist()))
    x_cg = np.full((len(results), len(configs)), np.nan)
    cbar = np.full_like(x_cg, np.nan)
    dims = set()
    for point, (result, cases) in enumerate(zip(results, references)):
        for j, (case, configuration) in enumerate(configs):
            xcg, chord, dim = cases[case - 1]  # the output's case N is the card's N-th
            printed = result.printed.get((case, configuration), (math.nan, math.nan))
            x_cg[point, j] = xcg if xcg is not None else printed[0]
            cbar[point, j] = chord if chord is not None else printed[1]
            dims.add(dim)
    if len(dims) > 1:  # the cases' DIM differ: all in metres
        metres = np.asarray([[cases[case - 1][2].metres for case, _ in configs] for cases in references])
        x_cg, cbar, length = x_cg * metres, cbar * metres, "m"
    else:
        length = next(iter(dims)).value.lower() if dims else "1"
    x_cg, cbar = x_cg.reshape(*shape, len(configs)), cbar.reshape(*shape, len(configs))
    cla, cma = _at_alpha(dataset, "CLA", alpha_ref), _at_alpha(dataset, "CMA", alpha_ref)
    with np.errstate(divide="ignore", invalid="ignore"):
        margin = -cma / cla
    x_np = x_cg[..., None, None] + margin * cbar[..., None, None]
    lead_config = list(dataset["CMA"].dims[:len(shape) + 1])
    per_condition = list(dataset["CMA"].dims[:len(shape) + 3])
    how = ("the case's SYNTHS XCG and OPTINS CBARR as the card gives them, else (or with SYNTHS SCALE) the moment "
           "reference and longitudinal reference length DATCOM printed")
    at = f" at alpha {alpha_ref:g} deg: DATCOM's static {{}} column, linear between the printed angles"
    ref = {"alpha_ref": float(alpha_ref)}
    return {
        "x_cg": (lead_config, x_cg, {"long_name": "moment reference centre x (the CG)", "units": length,
                                     "comment": how}),
        "cbar": (lead_config, cbar, {"long_name": "longitudinal reference length", "units": length, "comment": how}),
        "CLa": (per_condition, cla, {**ref, "long_name": "lift-curve slope" + at.format("CLA"),
                                     "units": dataset["CLA"].attrs["units"]}),
        "Cma": (per_condition, cma, {**ref, "long_name": "pitching-moment slope" + at.format("CMA"),
                                     "units": dataset["CMA"].attrs["units"]}),
        "static_margin": (per_condition, margin, {
            **ref, "units": "1", "long_name": "static margin -Cma/CLa, of the reference chord (stable when positive)"}),
        "x_np": (per_condition, x_np, {
            **ref, "units": length, "long_name": "neutral point x_cg + static_margin * cbar (DATCOM's x, aft)"}),
    }


def _at_alpha(dataset: xarray.Dataset, name: str, alpha: float) -> np.ndarray:
    """``name`` at ``alpha`` [deg] over the other dimensions: linear between the two angles of each table's own
    schedule around it (printed cells: a missing one, NaN, gives NaN), NaN outside the schedule."""
    array = dataset[name]
    values = array.values.reshape(-1, array.shape[-1])
    present = dataset[f"{name}_flag"].values.reshape(values.shape) != NOT_COMPUTED
    axis = dataset["alpha"].values
    out = np.full(len(values), np.nan)
    for row in np.flatnonzero(present.any(axis=1)):
        angles, column = axis[present[row]], values[row][present[row]]
        if not angles[0] <= alpha <= angles[-1]:
            continue
        upper = int(np.searchsorted(angles, alpha))
        if angles[upper] == alpha:
            out[row] = column[upper]
        else:
            fraction = (alpha - angles[upper - 1]) / (angles[upper] - angles[upper - 1])
            out[row] = column[upper - 1] + (column[upper] - column[upper - 1]) * fraction
    return out.reshape(array.shape[:-1])


# ---- the files ------------------------------------------------------------------------------------------------

def to_netcdf(dataset: xarray.Dataset) -> bytes:
    """The sweep's dataset as netCDF-3 bytes (xarray's scipy engine: no compiled dependency beyond scipy)."""
    return dataset.to_netcdf(engine="scipy")



def to_csv(dataset: xarray.Dataset) -> str:
    """The sweep as one tidy CSV text.

    A row per point and place of its tables: the swept variables, the point's ``status`` and ``message``,
    then ``case``, ``caseid``, ``configuration``, ``mach``, ``altitude`` (``altitude_unit``), ``alpha``,
    ``delta`` and ``delta_asym`` (the axes of the row's table, the others empty: the derived figures of a
    configuration and flight condition are rows without angles), a column per coefficient (empty where
    missing or not that table's) and ``missing``, the reasons of the row's missing cells (``CNB=NDM``).  A
    point without tables is one row of its status and message.  Values as in the dataset.
    """
    import csv
    import io

    variables = dataset.variables
    lead, shape = variables["status"].dims, variables["status"].shape
    names = [n for n in dataset.data_vars if n not in POINT_VARIABLES and not n.endswith("_flag")]
    groups: dict[tuple, list[str]] = {}
    for name in names:
        dims = variables[name].dims
        groups.setdefault(variables["x_np"].dims if dims == (*lead, "config") else dims, []).append(name)
    header = [*lead, "status", "message", "case", "caseid", "configuration", "mach", "altitude", "altitude_unit",
              "alpha", "delta", "delta_asym", *names, "missing"]
    column = {name: i for i, name in enumerate(header)}
    rows: dict[int, list[list]] = {}
    for dims, members in groups.items():
        sizes = [dataset.sizes[d] for d in dims]
        values = {n: np.broadcast_to(variables[n].values.reshape(
            variables[n].shape + (1,) * (len(dims) - variables[n].ndim)), sizes) for n in members}
        flags = {n: variables[f"{n}_flag"].values for n in members if f"{n}_flag" in variables}
        present = np.zeros(sizes, dtype=bool)
        for n in members:  # a cell of a table printed, or a derived figure (x_cg and cbar alone are none)
            present |= flags[n] != NOT_COMPUTED if n in flags else np.isfinite(values[n]) & (n in DERIVED)
        where = np.nonzero(present)
        cells = np.full((len(where[0]), len(header)), "", dtype=object)
        for d, name in enumerate(dims[len(lead):], start=len(lead)):
            if name == "config":
                for coordinate in ("case", "caseid", "configuration"):
                    cells[:, column[coordinate]] = variables[coordinate].values[where[d]].astype(str)
            else:
                cells[:, column[name]] = _text(variables[name].values[where[d]])
        if "altitude" in dims:
            cells[:, column["altitude_unit"]] = variables["altitude"].attrs.get("units", "")
        reasons = np.full(len(where[0]), "", dtype=object)
        for n in members:
            cells[:, column[n]] = _text(values[n][where])
            if n in flags:
                flag = flags[n][where]
                said = np.flatnonzero((flag != 0) & (flag != FLAGS["broadcast_first_row"]))
                reasons[said] += [f"{n}={REASONS[int(f)]};" for f in flag[said]]
        cells[:, column["missing"]] = [r.rstrip(";") for r in reasons]
        points = np.ravel_multi_index(where[:len(lead)], shape)
        for point, row in zip(points.tolist(), cells.tolist()):
            rows.setdefault(point, []).append(row)
    swept = [_text(variables[d].values) for d in lead]
    status = np.asarray(STATUSES)[variables["status"].values.reshape(-1).astype(int)]
    message = variables["message"].values.reshape(-1)
    text = io.StringIO()
    writer = csv.writer(text, lineterminator="\n")
    writer.writerow(header)
    for point in range(int(np.prod(shape))):
        front = [swept[k][i] for k, i in enumerate(np.unravel_index(point, shape))] + [status[point], message[point]]
        for row in rows.get(point, [[""] * len(header)]):
            row[:len(front)] = front
            writer.writerow(row)
    return text.getvalue()


def _text(values: np.ndarray) -> np.ndarray:
    """Numbers as Python prints them (shortest round trip), NaN as an empty cell."""
    values = np.asarray(values, dtype=float)
    return np.where(np.isnan(values), "", values.astype(str)).astype(object)
