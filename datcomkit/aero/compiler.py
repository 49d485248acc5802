"""A DATCOM output and an airframe file (either may be absent) compiled into one :class:`AeroModel`.

Every product - the Python, C and JSBSim models, the linear models, the banners - is made from
the model this module returns; nothing downstream reads the output again.

**DATCOM's terms.**  The cases and pages are chosen by :mod:`datcomkit.aero.selection`.  Each
vocabulary coefficient DATCOM prints in a static or dynamic table (``datcom`` column of
:mod:`datcomkit.vocabulary`) becomes a term over alpha (and Mach, with several); the elevator
increments come from the symmetric-device table (D(CL), D(CM); D(CD MIN) + D(CDI) over alpha x
delta), the aileron's from the roll table ((CL)ROLL and CN over delta_a = (DELTAL - DELTAR)/2).
Cells DATCOM did not print (NDM, NA, blank, ...) are not made up silently: a term with no value
at all is left out (``missing``), a column with gaps is filled by linear interpolation between
the printed rows and held beyond them (``fitted``, source ``filled``).

**Given terms.**  The airframe file's ``[coefficients]`` (any spelling of the vocabulary) are
terms of the model, source ``given``, constant over alpha and Mach, in every target.  A given
term replaces DATCOM's of the same name; a given term of a contribution's linear form replaces
DATCOM's table of that contribution (a given CLa: CL = CL0 + CLa alpha instead of the CL table,
with CL0 derived from the table at alpha = 0 unless given too; a given Cmde: Cmde delta_e
instead of the D(CM) table).  ``overridden`` says each replacement.  A given CL0 (CD0, Cm0)
without its slope beside DATCOM's table is refused: the line it would start needs its slope.

**Reference, mass, CG, trim.**  S, cbar and b are the airframe file's where it gives them, else
DATCOM's.  Without an airframe file the mass comes from FLTCON WT and the inertias from typical
radii of gyration (``defaulted``), and the trim point is level flight at DATCOM's first flight
condition (:mod:`datcomkit.aero.default_flight`).  The moments are DATCOM's, about its moment reference
(printed XCG, ZCG); the airframe's ``xcg_m``/``zcg_m`` move them to the CG in the model and every
target, and are refused when the moment reference is not known.
"""

from __future__ import annotations

import math

import numpy as np

from .. import vocabulary
from ..derive.airframe import Propulsion
from ..errors import DatcomError
from ..output.model import Column, DatcomOutput, OutputCase, Page, Table
from ..units import STANDARD_GRAVITY
from . import buildup, selection
from .assembly import assemble
from .cases import CompileError, Device
from .inventory import inventory
from .model import AeroModel, Lookup, MassProperties
from .gear import gear_layout
from .geometry import Geometry, card_geometry
from .planform import MeanChord, mean_chord
from .thrust import ThrustModel

DEG = math.pi / 180.0
GRAVITY = STANDARD_GRAVITY  # m/s^2: FLTCON WT is a weight
# Non-dimensional radii of gyration used when no airframe file gives the inertias:
# Ix = m (Rx b/2)^2, Iy = m (Ry L/2)^2, Iz = m (Rz (b+L)/4)^2 (b span, L length).
RADII_OF_GYRATION = {"Rx": 0.25, "Ry": 0.35, "Rz": 0.40}
DEFAULT_WING_LOADING = 50.0  # kg/m^2, when FLTCON gives no WT (a light aircraft's order of magnitude)

# vocabulary name -> (table kind, DATCOM column) of the terms read from the static and dynamic tables
BASIC = {entry.name: tuple(entry.datcom.split(" ", 1)) for entry in vocabulary.VOCABULARY
         if entry.datcom.split(" ", 1)[0] in ("static", "dynamic")}
STATIC_SLOPES = {"CL": "CLa", "CD": "CDa", "Cm": "Cma"}  # the slope of each static line X0 + Xa alpha

__all__ = ["BASIC", "CompileError", "compile_model"]


def _per_radian(column: Column) -> float:
    return 180.0 / math.pi if column.unit == "1/deg" else 1.0


def _filled(x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray | None, int]:
    """``y`` with its NaN cells filled linearly between printed rows and held beyond them.

    None when ``y`` has no value at all.
    """
    ok = ~np.isnan(y) & ~np.isnan(x)
    if ok.all():
        return y, 0
    if not ok.any():
        return None, len(y)
    return np.interp(x, x[ok], y[ok]), int((~ok).sum())


def _filled_grid(grid: np.ndarray, delta: np.ndarray) -> tuple[np.ndarray | None, int]:
    """A (alpha x delta) grid with NaN cells filled along delta, then along alpha (None if empty)."""
    grid = np.array(grid, dtype=float)
    holes = int(np.isnan(grid).sum())
    if holes == 0:
        return grid, 0
    if holes == grid.size:
        return None, holes
    for i in range(grid.shape[0]):
        row, _ = _filled(delta, grid[i])
        if row is not None:
            grid[i] = row
    for j in range(grid.shape[1]):
        column, _ = _filled(np.arange(grid.shape[0], dtype=float), grid[:, j])
        grid[:, j] = column
    return grid, holes


def _lookup(**fields) -> Lookup:
    """A :class:`Lookup` whose breakpoints increase strictly on every axis, else :class:`CompileError`.

    Every target interpolates by bisection over increasing breakpoints; a value
    printed twice or out of order (a damaged file the reader let through) would
    make them pick a wrong segment or divide by zero.
    """
    for axis, points in zip(fields["axes"], fields["breakpoints"]):
        if any(not b > a for a, b in zip(points, points[1:])):
            shown = [round(p / DEG, 6) if axis in ("alpha", "delta") else p for p in points]
            raise CompileError(f"{fields['name']}: the {axis} values {shown} do not increase strictly "
                               f"({fields['provenance']}): a row printed twice or out of order")
    return Lookup(**fields)


def _alpha_mach_lookup(name: str, pages: list[tuple[Page, Table]], column: str, case: int, source: str | None,
                       fitted: list[str]) -> Lookup | None:
    """A term over alpha x Mach from one table per Mach (None when DATCOM printed no value)."""
    machs, rows, notes = [], [], []
    alpha = None
    first_row_only = False
    for page, table in pages:
        col = table.columns.get(column)
        if col is None:
            continue
        if col.first_row_only:
            col, first_row_only = col.broadcast(), True
        x = table.index.array()
        y = col.array() * _per_radian(col)
        keep = ~np.isnan(x)
        x, y = x[keep], y[keep]
        if np.isnan(y).all():
            continue
        if alpha is None:
            alpha = x
        y_on_grid = np.interp(alpha, x[~np.isnan(y)], y[~np.isnan(y)]) if len(x) != len(alpha) or (
            x != alpha).any() else y
        y_on_grid, filled = _filled(alpha, y_on_grid)
        if filled or len(x) != len(alpha):
            notes.append(f"M {selection.mach_of(page):g}: {filled} cells filled between printed rows")
        machs.append(selection.mach_of(page))
        rows.append(y_on_grid)
    if not machs:
        return None
    if notes:
        fitted.append(name)
    alpha_rad = tuple(float(a) * DEG for a in alpha)
    if len(machs) == 1:  # one Mach number: a table over alpha alone
        axes, breakpoints = ("alpha",), (alpha_rad,)
    else:
        axes, breakpoints = ("alpha", "mach"), (alpha_rad, tuple(float(m) for m in machs))
    values = tuple(float(v) for a in range(len(alpha)) for v in [row[a] for row in rows])
    line = pages[0][1].line
    return _lookup(name=name, axes=axes, breakpoints=breakpoints, values=values,
                   unit=vocabulary.BY_NAME[name].unit,
                   provenance=f"case {case} {column} ({source}:{line})" + (f"; {'; '.join(notes)}" if notes else "")
                   + ("; printed on the first alpha row only, used at every alpha" if first_row_only else ""),
                   source="filled" if notes else "broadcast" if first_row_only else "datcom", file=source, line=line)


def _alpha_delta_lookup(name: str, alpha_deg: np.ndarray, delta_deg: np.ndarray, grid: np.ndarray,
                        provenance: str, *, filled: bool, file: str | None, line: int) -> Lookup:
    order = np.argsort(delta_deg)
    grid = grid[:, order]
    return _lookup(name=name, axes=("alpha", "delta"),
                   breakpoints=(tuple(float(a) * DEG for a in alpha_deg),
                                tuple(float(d) * DEG for d in delta_deg[order])),
                   values=tuple(float(v) for v in grid.ravel()), provenance=provenance,
                   source="filled" if filled else "datcom", file=file, line=line)


def _zero_referenced(delta: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray, float | None, bool]:
    """``(delta, y)`` sorted by delta and made 0 at delta = 0: (delta, y, the value removed, 0 added).

    With 0 inside the schedule the increment there (interpolated) is taken off every value;
    with 0 outside it a point (0, 0) is added: the clean aircraft has no increment.
    """
    order = np.argsort(delta)
    delta, y = delta[order], y[order]
    if delta[0] <= 0.0 <= delta[-1]:
        at_zero = float(np.interp(0.0, delta, y))
        return delta, y - at_zero, at_zero, False
    if delta[0] > 0.0:
        return np.concatenate(([0.0], delta)), np.concatenate(([0.0], y)), None, True
    return np.concatenate((delta, [0.0])), np.concatenate((y, [0.0])), None, True


def _referenced_grid(delta: np.ndarray, grid: np.ndarray) -> tuple[np.ndarray, np.ndarray, float, bool]:
    """An alpha x delta grid made 0 at delta = 0 on every alpha row (as :func:`_zero_referenced`):
    (delta, grid, the largest value removed, 0 added)."""
    rows, removed, added = [], 0.0, False
    out_delta = delta
    for row in grid:
        out_delta, values, at_zero, added = _zero_referenced(delta, row)
        rows.append(values)
        removed = max(removed, abs(at_zero or 0.0))
    return out_delta, np.array(rows), removed, added


def _span(values) -> str:
    values = sorted(values)
    return f"{values[0]:g}" if len(values) == 1 else f"{values[0]:g}..{values[-1]:g}"


class _Datcom:
    """What the output gives: its terms from the cases :mod:`.assembly` chose, and the reference page."""

    def __init__(self, output: DatcomOutput, named: dict[str, int | None]):
        self.source = output.source
        self.terms: dict[str, Lookup] = {}
        self.fitted: list[str] = []
        self.notes: list[str] = []
        self.effective = output.effective()  # each case's echo parsed once, for the inventory and the MAC
        assembly = assemble(inventory(output, self.effective), named)
        case_of = {case.number: case for case in output.cases}
        self.basic = case_of[assembly.case("basic")]
        static_pages = selection.pages_per_mach(self.basic, "static", selection.configuration(self.basic))
        if not static_pages:
            raise CompileError(f"case {self.basic.number} prints its static tables only at a ground height: "
                               "nothing to compile in free air")
        self.reference: Page = static_pages[0][0]
        self.machs = [selection.mach_of(page) for page, _ in static_pages]
        dynamic = assembly.case("dynamic")
        dynamic_pages = []
        if dynamic is not None:
            case = case_of[dynamic]
            dynamic_pages = selection.pages_per_mach(case, "dynamic", selection.configuration(case))
            self._mach_note("dynamic derivatives", dynamic, [selection.mach_of(p) for p, _ in dynamic_pages])
        for term, (kind, column) in BASIC.items():
            pages, number = (static_pages, self.basic.number) if kind == "static" else (dynamic_pages, dynamic)
            lookup = _alpha_mach_lookup(term, pages, column, number, self.source, self.fitted) if pages else None
            if lookup is not None:
                self.terms[term] = lookup
        self.cases = {c.part: c.case for c in assembly.choices if c.case is not None}
        self.case_ids = {part: case_of[number].caseid or "" for part, number in self.cases.items()}
        for part, suffix in (("elevator", "de"), ("flap", "df")):
            choice = assembly.choice(part)
            if choice.case is not None:
                self._symmetric(case_of[choice.case], choice.device, suffix, part)
        choice = assembly.choice("aileron")
        if choice.case is not None:
            self._aileron(case_of[choice.case], choice.device)
        self.assembly = assembly.with_notes(*self.notes)

    def _mach_note(self, what: str, case: int, machs: list[float]) -> None:
        """Say how a part printed at other Mach numbers than the basic tables is used."""
        finite = [m for m in machs if math.isfinite(m)]
        basic = [m for m in self.machs if math.isfinite(m)]
        if not finite or not basic or sorted(set(finite)) == sorted(set(basic)):
            return
        if len(finite) == 1:
            how = f"used at every Mach number (the basic tables: Mach {_span(basic)})"
        elif min(finite) <= min(basic) and max(basic) <= max(finite):
            how = f"interpolated to the basic tables' Mach {_span(basic)}"
        else:
            how = (f"interpolated within Mach {_span(finite)} and held at its nearest Mach outside it (the basic "
                   f"tables: Mach {_span(basic)})")
        self.notes.append(f"the {what} of case {case} are at Mach {', '.join(f'{m:g}' for m in finite)}: {how}")

    def _one_page(self, pages: list[Page]) -> Page:
        """Of pages at several Mach numbers, the one nearest the basic tables' first Mach."""
        target = self.machs[0] if math.isfinite(self.machs[0]) else 0.0
        return min(pages, key=lambda p: abs(selection.mach_of(p) - target) if math.isfinite(selection.mach_of(p))
                   else math.inf)

    def _increment(self, name: str, rows: list[tuple[float, np.ndarray, np.ndarray]], what: str, line: int,
                   reference: bool = True) -> None:
        """A term over delta (and Mach, with several) from one (Mach, delta, values) row per Mach.

        Cells DATCOM did not print are filled between the printed deflections; with ``reference`` the
        increment is made 0 at delta = 0 (:func:`_zero_referenced`), said in the assembly's notes.
        """
        kept, filled_cells, removed, added = [], 0, 0.0, False
        for mach, delta, y in rows:
            y, filled = _filled(delta, y)
            if y is None:
                continue
            filled_cells += filled
            if reference:
                delta_out, y, at_zero, added = _zero_referenced(delta, y)
                removed = max(removed, abs(at_zero or 0.0))
            else:
                order = np.argsort(delta)
                delta_out, y = delta[order], y[order]
            kept.append((mach, delta_out, y))
        if not kept:
            return
        if any(len(d) != len(kept[0][1]) or (d != kept[0][1]).any() for _, d, _ in kept):
            kept = kept[:1]  # different schedules at different Mach numbers: the first alone
        machs = [m for m, _, _ in kept]
        delta = kept[0][1]
        provenance = what + (f"; {filled_cells} cells filled" if filled_cells else "")
        unit = vocabulary.BY_NAME[name].unit
        if len(kept) > 1 and all(math.isfinite(m) for m in machs):
            values = tuple(float(row[k]) for k in range(len(delta)) for _, _, row in kept)
            lookup = _lookup(name=name, axes=("delta", "mach"),
                             breakpoints=(tuple(float(d) * DEG for d in delta), tuple(float(m) for m in machs)),
                             values=values, unit=unit, provenance=provenance,
                             source="filled" if filled_cells else "datcom", file=self.source, line=line)
        else:
            lookup = _lookup(name=name, axes=("delta",), breakpoints=(tuple(float(d) * DEG for d in delta),),
                             values=tuple(float(v) for v in kept[0][2]), unit=unit, provenance=provenance,
                             source="filled" if filled_cells else "datcom", file=self.source, line=line)
        self.terms[name] = lookup
        if filled_cells:
            self.fitted.append(name)
        self._reference_note(name, removed, added, delta)

    def _reference_note(self, name: str, removed: float, added: bool, delta: np.ndarray) -> None:
        if added:
            self.notes.append(f"{name}: delta = 0 is not in the schedule ({_span(d for d in delta if d != 0.0)} deg): "
                              "the increment is taken as 0 there (the clean aircraft), linear to the nearest "
                              "printed deflection")
        elif removed > 0.0:
            self.notes.append(f"{name}: printed {removed:.3g} at delta = 0: referenced to delta = 0, so that the "
                              "clean aircraft has no increment")

    def _grid(self, name: str, alpha: np.ndarray, delta: np.ndarray, grid: np.ndarray, what: str, line: int,
              extra: np.ndarray | None = None) -> None:
        """A term over alpha x delta (one Mach), filled, zero-referenced (``extra`` over delta added first)."""
        grid, holes = _filled_grid(grid, delta)
        if grid is None:
            return
        if extra is not None:
            grid = grid + extra[None, :]
        delta, grid, removed, added = _referenced_grid(delta, grid)
        self.terms[name] = _alpha_delta_lookup(name, alpha, delta, grid, what + (f"; {holes} cells filled" if holes
                                                                                 else ""),
                                               filled=bool(holes), file=self.source, line=line)
        if holes:
            self.fitted.append(name)
        self._reference_note(name, removed, added, delta)

    def _symmetric(self, case: OutputCase, device: Device, suffix: str, part: str) -> None:
        """The increments of a $SYMFLP device: D(CL), D(CM) over delta (x Mach); D(CD MIN) + D(CDI) over
        alpha x delta at one Mach; for the flap D(CL MAX) and (CLA)D as printed."""
        pages = selection.pages_per_mach(case, "symmetric", device.title)
        if not pages:
            self.notes.append(f"case {case.number} prints no free-air table of its {device}: the {part} is missing")
            return
        where = f"case {case.number} {device.kind} ({self.source}:{pages[0][1].line})"
        self._mach_note(f"{part} increments", case.number, [selection.mach_of(p) for p, _ in pages])
        columns = [(f"dCL_{suffix}", "D(CL)", True), (f"dCm_{suffix}", "D(CM)", True)]
        if suffix == "df":
            columns += [("dCLmax_df", "D(CL MAX)", False), ("CLa_df", "(CLA)D", False)]
        for name, column, reference in columns:
            rows = [(selection.mach_of(page), table.index.array(), table[column].array() * _per_radian(table[column]))
                    for page, table in pages if column in table]
            if rows:
                self._increment(name, rows, f"{where} {column}", pages[0][1].line, reference)
        chosen = self._one_page([page for page, _ in pages])
        page, flap = next((page, table) for page, table in pages if page is chosen)
        delta, cdi = flap.index.array(), page.matrix("induced_drag")
        if len(pages) > 1:
            self.notes.append(f"dCD_{suffix}: over alpha and delta at Mach {selection.mach_of(page):g} only (the "
                              "induced-drag matrix holds one Mach number): used at every Mach number")
        minimum = _filled(delta, flap["D(CD MIN)"].array())[0] if "D(CD MIN)" in flap else None
        if cdi is not None:
            on_delta = cdi.array()
            cdi_delta = cdi.columns.array()
            grid = np.array([np.interp(delta, cdi_delta[~np.isnan(row)], row[~np.isnan(row)])
                             if (~np.isnan(row)).sum() >= 1 else np.full(len(delta), np.nan) for row in on_delta])
            what = "D(CD MIN) + D(CDI)" if minimum is not None else "D(CDI) alone (the file holds no D(CD MIN))"
            self._grid(f"dCD_{suffix}", cdi.rows.array(), delta, grid, f"{where} {what} ({self.source}:{cdi.line})",
                       flap.line, extra=minimum)
        elif minimum is not None:
            self._increment(f"dCD_{suffix}", [(selection.mach_of(page), delta, minimum)], f"{where} D(CD MIN)",
                            flap.line)

    def _aileron(self, case: OutputCase, device: Device) -> None:
        """(CL)ROLL over delta_a = (DELTAL - DELTAR)/2 (x Mach) and CN over alpha x delta_a (one Mach); for a
        differential tail its rolling-moment matrix."""
        if device.code == 5:
            self._differential_tail(case, device)
            return
        pages = selection.pages_per_mach(case, "roll", device.title)
        if not pages:
            self.notes.append(f"case {case.number} prints no free-air table of its {device}: the aileron is missing")
            return
        where = f"case {case.number} {device.kind}"
        self._mach_note("aileron increments", case.number, [selection.mach_of(p) for p, _ in pages])
        rows = []
        for page, roll in pages:
            if "(CL)ROLL" in roll:
                delta_a = ((roll.index.array() - roll["DELTAR"].array()) / 2.0 if "DELTAR" in roll
                           else roll.index.array() / 2.0)
                rows.append((selection.mach_of(page), delta_a, roll["(CL)ROLL"].array()))
        if rows:
            line = pages[0][1].line
            self._increment("dCl_da", rows, f"{where} (CL)ROLL over (DELTAL-DELTAR)/2 ({self.source}:{line})", line)
        page = self._one_page([p for p, _ in pages])
        yawing = page.matrix("yawing")
        if yawing is not None:
            if len(pages) > 1:
                self.notes.append(f"dCn_da: over alpha and delta_a at Mach {selection.mach_of(page):g} only: used at "
                                  "every Mach number")
            self._grid("dCn_da", yawing.rows.array(), yawing.columns.array() / 2.0, yawing.array(),
                       f"{where} CN over (DELTAL-DELTAR)/2 ({self.source}:{yawing.line})", yawing.line)

    def _differential_tail(self, case: OutputCase, device: Device) -> None:
        pages = selection.pages_with_matrix(case, "rolling", device.title)
        if not pages:
            self.notes.append(f"case {case.number} prints no free-air table of its {device}: the aileron is missing")
            return
        where = f"case {case.number} {device.kind} (CL)ROLL over (DELTAL-DELTAR)/2"
        matrices = [(selection.mach_of(p), p.matrix("rolling")) for p in pages]
        same_rows = all(np.allclose(m.array(), m.array()[:1], rtol=0, atol=0, equal_nan=True) for _, m in matrices)
        if same_rows:  # the same at every alpha (DATCOM's method has no alpha term): over delta (x Mach)
            self._mach_note("aileron increments", case.number, [m for m, _ in matrices])
            self._increment("dCl_da", [(mach, m.columns.array() / 2.0, m.array()[0]) for mach, m in matrices],
                            f"{where} ({self.source}:{matrices[0][1].line})", matrices[0][1].line)
            return
        page = self._one_page(pages)
        rolling = page.matrix("rolling")
        if len(pages) > 1:
            self.notes.append(f"dCl_da: over alpha and delta_a at Mach {selection.mach_of(page):g} only: used at every "
                              "Mach number")
        self._grid("dCl_da", rolling.rows.array(), rolling.columns.array() / 2.0, rolling.array(),
                   f"{where} ({self.source}:{rolling.line})", rolling.line)


def _at_zero_alpha(name: str, table: Lookup) -> Lookup:
    """``table`` (over alpha, or alpha x Mach) at alpha = 0: the X0 of a line X0 + Xa alpha."""
    provenance = f"DATCOM's {table.name} at alpha 0 ({table.provenance})"
    if table.axes == ("alpha", "mach"):
        machs = table.breakpoints[1]
        return Lookup(name=name, axes=("alpha", "mach"), breakpoints=((0.0,), machs),
                      values=tuple(table(0.0, m) for m in machs), unit="-", provenance=provenance,
                      source="derived", file=table.file, line=table.line)
    return Lookup.constant(name, table(0.0), "-", provenance, source="derived")


def _given(terms: dict[str, Lookup], given: dict[str, float], source: str | None) -> list[str]:
    """Put the airframe's terms into ``terms`` (module docstring); the replacements, one sentence each."""
    where = f"given in the airframe file{f' ({source})' if source else ''}"
    overridden: list[str] = []
    for slot in buildup.SLOTS:
        members = [t for t in buildup.BUILD_UP if t.slot == slot]
        linear = [t.name for t in members if t.form == 1]
        if not any(name in given for name in linear):
            continue
        tables = [t.name for t in members if t.form == 0 and t.name in terms]
        if not tables:
            continue
        coefficient = members[0].coefficient
        slope = STATIC_SLOPES.get(coefficient) if slot == f"{coefficient}(alpha)" else None
        if slope is not None and slope not in given:
            raise CompileError(f"{coefficient}0 is given but {slope} is not: a given {coefficient}0 replaces "
                               f"DATCOM's {coefficient} table by the line {coefficient}0 + {slope} alpha, which "
                               f"needs {slope} too (give {slope}, or leave {coefficient}0 out to keep DATCOM's "
                               "table)")
        if slope is not None and f"{coefficient}0" not in given:
            terms[f"{coefficient}0"] = _at_zero_alpha(f"{coefficient}0", terms[coefficient])
        form = " + ".join(f"{t.name} {t.factor}" if t.factor else t.name for t in members if t.form == 1)
        for name in tables:
            overridden.append(f"{name}: DATCOM's table ({terms[name].provenance}) replaced by {form}")
            del terms[name]
    for name, value in given.items():
        previous = terms.get(name)
        if previous is not None and previous.source != "derived":
            overridden.append(f"{name}: DATCOM's ({previous.provenance}) replaced by the given {value:g}")
        terms[name] = Lookup.constant(name, value, vocabulary.unit(name), where)
    return overridden


def compile_model(output: DatcomOutput | None, airframe=None, *, name: str | None = None,
                  basic_case: int | None = None, dynamic_case: int | None = None, elevator_case: int | None = None,
                  flap_case: int | None = None, aileron_case: int | None = None) -> AeroModel:
    """Compile ``output`` (None: the airframe's coefficients alone) with ``airframe`` (an
    :class:`~datcomkit.derive.airframe.Airframe`, or None) into one :class:`AeroModel`.

    ``<part>_case`` names the DATCOM case of a part (0: none) where :mod:`.assembly`'s rule would
    choose otherwise; a named case is checked to have what the part needs.
    """
    if output is None and airframe is None:
        raise CompileError("nothing to compile: give a DATCOM output, an airframe file with [coefficients], or both")
    named = {part: number for part, number in (("basic", basic_case), ("dynamic", dynamic_case),
                                               ("elevator", elevator_case), ("flap", flap_case),
                                               ("aileron", aileron_case)) if number is not None}
    if output is None and named:
        raise CompileError("a DATCOM case was named, but there is no DATCOM output")
    datcom = _Datcom(output, named) if output is not None else None
    terms = dict(datcom.terms) if datcom else {}
    source = output.source if output is not None else None
    given = dict(airframe.coefficients) if airframe is not None else {}
    overridden = _given(terms, given, airframe.source if airframe is not None else None)
    condition = datcom.reference.condition if datcom else None
    S, cbar, b, reference = _reference(condition, airframe, datcom)
    defaulted: list[str] = []
    if not math.isfinite(b):  # a body alone: DATCOM prints no lateral reference length
        b = cbar
        reference["b"] = "defaulted: DATCOM printed no BLREF (no wing); the longitudinal length cbar is used"
        defaulted.append("b")
    mass, mass_defaults = _mass(airframe, datcom.basic if datcom else None, b, cbar, S)
    defaulted += mass_defaults
    moment_reference, cg, cg_why = _cg(condition, airframe, output)
    model_name = name or (airframe.name if airframe is not None else _name(source))
    model = AeroModel(name=model_name, source=source, airframe_source=airframe.source if airframe else None,
                      cases=datcom.cases if datcom else {}, assembly=datcom.assembly if datcom else None,
                      case_ids=datcom.case_ids if datcom else {}, S=S, cbar=cbar, b=b, mass=mass, terms=terms,
                      missing=_missing(terms, datcom), fitted=tuple(datcom.fitted) if datcom else (),
                      defaulted=tuple(defaulted), given=tuple(given), overridden=tuple(overridden),
                      reference_provenance=reference, moment_reference=moment_reference, cg=cg, cg_provenance=cg_why,
                      propulsion=airframe.propulsion if airframe is not None else Propulsion(),
                      thrust=_thrust(airframe, mass), wing=_wing(output, datcom), warnings=_warnings(output),
                      machs=tuple(m for m in datcom.machs if math.isfinite(m)) if datcom else ())
    if model.thrust.provenance.startswith("defaulted"):
        model = model.model_copy(update={"defaulted": model.defaulted + ("thrust",)})
    if airframe is not None:
        model = model.model_copy(update={"flight": airframe.flight, "flight_note": "the airframe file's [flight]"})
    else:
        from .default_flight import default_flight

        flight, note = default_flight(model, condition)
        model = model.model_copy(update={"flight": flight, "flight_note": note,
                                         "defaulted": model.defaulted + (("trim",) if flight is not None else ())})
    return _with_gear(model, _geometry(datcom), airframe)


def _geometry(datcom: _Datcom | None) -> Geometry | None:
    """The aircraft's geometry from the card's effective cases (:func:`.geometry.card_geometry`: the most complete
    case, with the control surfaces of the others), or None without a card or with nothing drawn in it."""
    if datcom is None:
        return None
    geometry = card_geometry(datcom.effective)
    return geometry if geometry.body is not None or geometry.surfaces else None


def _with_gear(model: AeroModel, geometry: Geometry | None, airframe) -> AeroModel:
    """``model`` with the card's geometry and the contact points of :mod:`.gear` (the airframe file's [gear], else
    a tricycle placed from the geometry: when that cannot be placed, a warning and no gear)."""
    given = airframe.gear if airframe is not None else None
    place = model.cg if model.cg is not None else model.moment_reference
    if place is None or (geometry is None and given is None):
        return model.model_copy(update={"geometry": geometry})
    g = model.flight.g if model.flight is not None else GRAVITY
    try:
        gear = gear_layout(geometry, given, model.mass.mass, g, place)
    except CompileError as error:
        if given is not None:
            raise CompileError(error.message, file=airframe.source) from None
        return model.model_copy(update={"geometry": geometry, "warnings": model.warnings + (
            f"no landing gear for JSBSim: {error.message}",)})
    return model.model_copy(update={"geometry": geometry, "gear": gear})


UNFINISHED = "the output ends without DATCOM's '1 END OF JOB.': the run did not finish or the file is cut"


def _warnings(output: DatcomOutput | None) -> tuple[str, ...]:
    """What the model's user must be told of its output: a run that did not finish."""
    if output is None or output.finished:
        return ()
    return (f"{UNFINISHED}; the model is made of the pages it printed",)


def _wing(output: DatcomOutput | None, datcom: _Datcom | None) -> MeanChord | None:
    """The MAC of the basic case's wing (its effective card: what SAVE carried in), or None."""
    if datcom is None:
        return None
    try:
        effective = datcom.effective[output.cases.index(datcom.basic)]
    except ValueError:  # a case not in the output
        return None
    return mean_chord(effective)


def _missing(terms: dict[str, Lookup], datcom: _Datcom | None) -> tuple[str, ...]:
    """The build-up terms no source gave; the flap's only when the aircraft has a flap (a flap is equipment,
    and the assembly says when there is none)."""
    has_flap = datcom is not None and datcom.assembly.case("flap") is not None
    return tuple(name for name in buildup.missing(terms)
                 if has_flap or buildup.BY_NAME[name].slot not in FLAP_SLOTS)


FLAP_SLOTS = tuple(slot for slot in buildup.SLOTS if slot.endswith("(delta_f)"))


def _thrust(airframe, mass: MassProperties) -> ThrustModel:
    """The thrust model of :mod:`.thrust` from the airframe file's [propulsion], else its default."""
    propulsion = airframe.propulsion if airframe is not None else Propulsion()
    if propulsion.law == "propeller":
        if propulsion.k is None or not propulsion.area_coefficient:
            raise CompileError("the propeller thrust law needs S_prop_C_prop_m2 (or S_prop_m2 and C_prop) and "
                               "k_m_s in the airframe file's [propulsion]", file=airframe.source)
        return ThrustModel(law="propeller", area=propulsion.area_coefficient, k=propulsion.k, z=propulsion.thrust_z,
                           provenance="the airframe file's propeller law")
    if propulsion.thrust_max is not None:
        return ThrustModel(T_max=propulsion.thrust_max, z=propulsion.thrust_z, provenance="airframe file thrust_max_N")
    weight = mass.mass * GRAVITY
    return ThrustModel(T_max=weight, z=propulsion.thrust_z,
                       provenance="defaulted: T_max is the weight (thrust-to-weight 1); give thrust_max_N")


def _reference(condition, airframe, datcom: _Datcom | None) -> tuple[float, float, float, dict[str, str]]:
    """S, cbar, b [m^2, m, m] and where each came from: the airframe file's, else DATCOM's printed ones."""
    si = condition.to_si() if condition is not None else {"sref": math.nan, "cbar": math.nan, "blref": math.nan}
    values = {"S": si["sref"], "cbar": si["cbar"], "b": si["blref"]}
    reference = {"S": "DATCOM SREF", "cbar": "DATCOM CBARR", "b": "DATCOM BLREF"}
    if airframe is not None:
        for key in values:
            if getattr(airframe.reference, key) is not None:
                values[key], reference[key] = getattr(airframe.reference, key), "airframe file"
    S, cbar, b = values["S"], values["cbar"], values["b"]
    lacking = [k for k, v in (("S", S), ("cbar", cbar)) if not math.isfinite(v)]
    if (datcom is None or condition is None) and not math.isfinite(b):  # else: a body alone, b defaulted
        lacking.append("b")
    if lacking:
        keys = {"S": "S_m2", "cbar": "cbar_m", "b": "b_m"}
        why = ("there is no DATCOM output to take them from" if datcom is None else
               "a DATCOM+ .csv holds no reference geometry" if condition is None else
               f"case {datcom.basic.number} prints none")
        raise CompileError(f"no reference {' or '.join(lacking)} ({why}): give "
                           f"{', '.join(keys[k] for k in lacking)} in the airframe file's [reference]")
    not_positive = [f"{k} {v:g}" for k, v in (("S", S), ("cbar", cbar), ("b", b)) if v <= 0.0]
    if not_positive:
        raise CompileError(f"case {datcom.basic.number} prints a reference {', '.join(not_positive)} (line "
                           f"{condition.line}): a reference area or length must be positive; "
                           "give them in the airframe file")
    return S, cbar, b, reference


def _cg(condition, airframe, output) -> tuple[tuple[float, float] | None, tuple[float, float] | None, str]:
    """DATCOM's moment reference, the CG [m, DATCOM's axes] and a sentence on the CG."""
    moment_reference = None
    if condition is not None:
        si = condition.to_si()
        if math.isfinite(si["xmrc"]) and math.isfinite(si["zmrc"]):
            moment_reference = (si["xmrc"], si["zmrc"])
    ref = airframe.reference if airframe is not None else None
    if ref is None or (ref.xcg is None and ref.zcg is None):
        return moment_reference, None, "the moments are about DATCOM's moment reference (no xcg_m, zcg_m given)"
    if moment_reference is None:
        why = ("there is no DATCOM output" if output is None else
               "a DATCOM+ .csv does not print it" if condition is None else
               f"line {condition.line} prints no MOMENT REF. CENTER")
        raise CompileError(f"the airframe file gives the CG (xcg_m, zcg_m), but DATCOM's moment reference is not "
                           f"known ({why}), so the moments cannot be moved to the CG: remove xcg_m and zcg_m "
                           "(the moments then stay about the coefficients' own reference)", file=airframe.source)
    x = ref.xcg if ref.xcg is not None else moment_reference[0]
    z = ref.zcg if ref.zcg is not None else moment_reference[1]
    said = [f"xcg {x:g} m" + ("" if ref.xcg is not None else " (DATCOM's, not given)"),
            f"zcg {z:g} m" + ("" if ref.zcg is not None else " (DATCOM's, not given)")]
    return moment_reference, (x, z), (f"moments moved from DATCOM's moment reference (x {moment_reference[0]:g} m, "
                                      f"z {moment_reference[1]:g} m) to the airframe's CG ({', '.join(said)}); "
                                      "x aft, z up, the card's origin")


def _name(source: str | None) -> str:
    from pathlib import Path

    return Path(source).stem if source else "aircraft"


def _mass(airframe, case: OutputCase | None, b: float, cbar: float, S: float) -> tuple[MassProperties, list[str]]:
    if airframe is not None:
        m = airframe.mass
        return MassProperties(mass=m.mass, Ix=m.Ix, Iy=m.Iy, Iz=m.Iz, Ixz=m.Ixz,
                              provenance={k: "airframe file" for k in ("mass", "Ix", "Iy", "Iz", "Ixz")}), []
    weight, dim, length = None, "FT", None
    try:
        card = case.card() if case is not None else None
    except DatcomError:
        card = None
    if card is not None:
        from ..card.model import Card

        effective = Card(cases=(card,)).effective()[0]
        fltcon, body = effective.get("FLTCON"), effective.get("BODY")
        weight = fltcon.WT if fltcon is not None else None
        dim = effective.dim.value
        if body is not None and body.X:
            xs = [x for x in body.X if x is not None]
            length = (max(xs) - min(xs)) if xs else None
    from ..units import LengthUnit, Quantity

    unit = LengthUnit(dim)
    if weight is not None:
        mass, mass_why = Quantity.FORCE.to_si(weight, unit) / GRAVITY, f"FLTCON WT {weight:g} / g"
    else:
        mass = DEFAULT_WING_LOADING * S
        mass_why = (f"defaulted: no FLTCON WT; {DEFAULT_WING_LOADING:g} kg/m^2 times the reference area")
    length_m = Quantity.LENGTH.to_si(length, unit) if length else 3.0 * cbar
    r = RADII_OF_GYRATION
    why = (f"defaulted: radii of gyration Rx {r['Rx']}, Ry {r['Ry']}, Rz {r['Rz']} with span {b:.4g} m "
           f"and length {length_m:.4g} m")
    rx, ry, rz = r["Rx"] * b / 2, r["Ry"] * length_m / 2, r["Rz"] * (b + length_m) / 4
    return MassProperties(
        mass=mass, Ix=mass * (rx * rx), Iy=mass * (ry * ry), Iz=mass * (rz * rz),  # not **: inf, not OverflowError
        provenance={"mass": mass_why, "Ix": why, "Iy": why, "Iz": why, "Ixz": "defaulted: 0"},
    ), ["mass", "Ix", "Iy", "Iz", "Ixz"]
