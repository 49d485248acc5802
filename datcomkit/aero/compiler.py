"""A DATCOM output (and an airframe file, if any) compiled into one :class:`AeroModel`.

The rule that picks the DATCOM case of each part (the caller can name each one):

* **basic** - the first case that prints a static table; its last configuration
  (DATCOM prints the full configuration last under BUILD); one page per Mach
  number, the one printed at the altitude nearest the first page's (a LOOP=1
  schedule pairs each Mach number with its own altitude: all are kept);
* **elevator** - the first case with a symmetric-device table (SYMFLP);
* **aileron** - the first case with a plain-flap aileron table (ASYFLP STYPE 4).

A device case must share the basic case's reference area and lengths and one of
its Mach numbers, else :class:`CompileError` says which differ.  Cells DATCOM
did not print (NDM, NA, blank, ...) are not made up silently: a term with no
value at all is left out (``missing``), a column with gaps is filled by linear
interpolation between the printed rows and held beyond them, and the term's
provenance says so (``fitted``).  Without an airframe file the mass comes from
FLTCON WT and the inertias from typical radii of gyration (``defaulted``).

The model also carries the Eq. 13/14 linear models (:mod:`datcomkit.derive`) at
the airframe's trim point, or, without an airframe file, at level flight at
DATCOM's first flight condition (:mod:`datcomkit.aero.trim`, ``defaulted``
"trim"); the completion reads the same cases as the tables.  When they cannot be
had (a derivative DATCOM did not give) ``linearization`` is None and
``linearization_note`` says why.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import DatcomError
from ..output.model import Column, DatcomOutput, OutputCase, Page, Table
from ..units import STANDARD_GRAVITY
from .model import AeroModel, Lookup, MassProperties

DEG = math.pi / 180.0
GRAVITY = STANDARD_GRAVITY  # m/s^2: FLTCON WT is a weight
# Non-dimensional radii of gyration used when no airframe file gives the inertias:
# Ix = m (Rx b/2)^2, Iy = m (Ry L/2)^2, Iz = m (Rz (b+L)/4)^2 (b span, L length).
RADII_OF_GYRATION = {"Rx": 0.25, "Ry": 0.35, "Rz": 0.40}
DEFAULT_WING_LOADING = 50.0  # kg/m^2, when FLTCON gives no WT (a light aircraft's order of magnitude)


def S_for_mass(case: OutputCase) -> float:
    """The reference area [m^2] of the case's first static page."""
    page = case.tables("static")[0][0]
    return page.condition.to_si()["sref"]

BASIC = {"CL": ("static", "CL"), "CD": ("static", "CD"), "Cm": ("static", "CM"),
         "CYb": ("static", "CYB"), "Clb": ("static", "CLB"), "Cnb": ("static", "CNB"),
         "CLq": ("dynamic", "CLQ"), "Cmq": ("dynamic", "CMQ"), "CLad": ("dynamic", "CLAD"),
         "Cmad": ("dynamic", "CMAD"), "CYp": ("dynamic", "CYP"), "Clp": ("dynamic", "CLP"),
         "Cnp": ("dynamic", "CNP"), "Cnr": ("dynamic", "CNR"), "Clr": ("dynamic", "CLR")}


class CompileError(DatcomError):
    """The output cannot be compiled into a model as asked (no static table, mismatched cases, ...)."""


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


def _case(output: DatcomOutput, number: int | None, test, what: str) -> OutputCase | None:
    for case in output.cases:
        if (number is None and test is not None and test(case)) or case.number == number:
            return case
    if number is not None:
        raise CompileError(f"the output has no case {number} (for the {what})")
    return None


def _free_air_configuration(case: OutputCase) -> str:
    """The last configuration the case prints a static table for in free air ("" for pages naming none)."""
    names = [page.configuration or "" for page, _ in case.tables("static") if not page.in_ground_effect]
    return names[-1] if names else ""


def _basic_pages(case: OutputCase, kind: str, configuration: str, altitude: float | None):
    pages = [(page, table) for page, table in case.tables(kind)
             if (page.configuration or "") == configuration and not page.in_ground_effect]
    if any(math.isfinite(page.condition.mach) for page, _ in pages):
        # a page without a Mach number cannot sit on the Mach axis
        pages = [(page, table) for page, table in pages if math.isfinite(page.condition.mach)]
    else:  # no page prints a Mach number: one table, no Mach axis
        pages = pages[:1]
    if not pages:
        return []
    target = pages[0][0].condition.altitude if altitude is None else altitude

    def distance(page: Page) -> float:
        a = page.condition.altitude
        return 0.0 if a == target or (math.isnan(a) and math.isnan(target)) else (
            abs(a - target) if math.isfinite(a - target) else math.inf)

    # one page per Mach number: the one nearest the altitude (a LOOP=1 schedule pairs each
    # Mach number with its own altitude; every Mach number is kept)
    by_mach: dict[float, tuple[Page, Table]] = {}
    for page, table in pages:
        mach = page.condition.mach
        if mach not in by_mach or distance(page) < distance(by_mach[mach][0]):
            by_mach[mach] = (page, table)
    return [by_mach[mach] for mach in sorted(by_mach)]


def _alpha_mach_lookup(name: str, pages, column: str, case: int, source: str | None,
                       fitted: list[str]) -> Lookup | None:
    """A term over alpha x Mach from one table per Mach (None when DATCOM printed no value)."""
    machs, rows, notes = [], [], []
    alpha = None
    for page, table in pages:
        col = table.columns.get(column)
        if col is None:
            continue
        if col.first_row_only:
            col = col.broadcast()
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
            notes.append(f"M {page.condition.mach:g}: {filled} cells filled between printed rows")
        machs.append(page.condition.mach)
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
    derivative = name not in ("CL", "CD", "Cm")
    return _lookup(name=name, axes=axes, breakpoints=breakpoints, values=values,
                   unit="1/rad" if derivative else "-",
                   provenance=f"case {case} {column} ({source}:{pages[0][1].line})"
                  + (f"; {'; '.join(notes)}" if notes else ""))


def _delta_lookup(name: str, delta_deg: np.ndarray, values: np.ndarray, provenance: str) -> Lookup:
    order = np.argsort(delta_deg)
    return _lookup(name=name, axes=("delta",), breakpoints=(tuple(float(d) * DEG for d in delta_deg[order]),),
                   values=tuple(float(v) for v in values[order]), provenance=provenance)


def _alpha_delta_lookup(name: str, alpha_deg: np.ndarray, delta_deg: np.ndarray, grid: np.ndarray,
                        provenance: str) -> Lookup:
    order = np.argsort(delta_deg)
    grid = grid[:, order]
    return _lookup(name=name, axes=("alpha", "delta"),
                   breakpoints=(tuple(float(a) * DEG for a in alpha_deg),
                                tuple(float(d) * DEG for d in delta_deg[order])),
                   values=tuple(float(v) for v in grid.ravel()), provenance=provenance)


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


def _device_case(output: DatcomOutput, number: int | None, kind: str, reference: Page,
                 machs: list[float], what: str) -> OutputCase | None:
    """The named case (which must match the basic geometry), else the first that matches."""
    if number is not None:
        case = _case(output, number, None, what)
        if not case.tables(kind):
            raise CompileError(f"case {number} prints no {kind} device table (for the {what})")
        _same_geometry(reference, machs, case.tables(kind)[0][0], what, number)
        return case
    for case in output.cases:
        if case.tables(kind):
            try:
                _same_geometry(reference, machs, case.tables(kind)[0][0], what, case.number)
            except CompileError:
                continue
            return case
    return None


def _same_geometry(basic: Page, machs: list[float], other: Page, what: str, case: int) -> None:
    """Raise CompileError unless ``other`` has the reference geometry of ``basic`` and one of ``machs``."""
    a, b = basic.condition, other.condition
    for field in ("sref", "cbar", "blref"):
        x, y = getattr(a, field), getattr(b, field)
        if not (math.isnan(x) and math.isnan(y)) and abs(x - y) > 1e-6 * max(abs(x), abs(y), 1e-30):
            raise CompileError(f"the {what} case {case} has {field} {y:g}, the basic case {x:g}: "
                               "they are not the same aircraft; name the cases to use")
    if not any(abs(b.mach - m) <= 1e-6 for m in machs):
        raise CompileError(f"the {what} case {case} is at Mach {b.mach:g}, the basic tables at Mach "
                           f"{', '.join(f'{m:g}' for m in machs)}: name the cases to use")


def compile_model(output: DatcomOutput, airframe=None, *, name: str | None = None,
                  basic_case: int | None = None, elevator_case: int | None = None,
                  aileron_case: int | None = None) -> AeroModel:
    """Compile ``output`` (with ``airframe``, an :class:`~datcomkit.derive.airframe.Airframe`, if any)."""
    source = output.source
    basic = _case(output, basic_case, lambda c: bool(c.tables("static")), "basic tables")
    if basic is None:
        raise CompileError("the output has no static table: nothing to compile")
    configuration = _free_air_configuration(basic)
    altitude = None
    static_pages = _basic_pages(basic, "static", configuration, altitude)
    if not static_pages:
        raise CompileError(f"case {basic.number} prints its static tables only at a ground height: "
                           "nothing to compile in free air")
    dynamic_pages = _basic_pages(basic, "dynamic", configuration, altitude)
    reference_page = static_pages[0][0]
    machs = [page.condition.mach for page, _ in static_pages]
    terms: dict[str, Lookup] = {}
    missing: list[str] = []
    fitted: list[str] = []
    for term, (kind, column) in BASIC.items():
        pages = static_pages if kind == "static" else dynamic_pages
        lookup = _alpha_mach_lookup(term, pages, column, basic.number, source, fitted) if pages else None
        if lookup is None:
            missing.append(term)
        else:
            terms[term] = lookup
    missing.append("CYr")  # DATCOM computes no side force due to yaw rate
    cases = {"basic": basic.number}
    case_ids = {"basic": basic.caseid or ""}
    elevator = _device_case(output, elevator_case, "symmetric", reference_page, machs, "elevator")
    if elevator is not None:
        page, flap = elevator.tables("symmetric")[0]
        delta = flap.index.array()
        where = f"case {elevator.number} ({source}:{flap.line})"
        for term, column in (("dCL_de", "D(CL)"), ("dCm_de", "D(CM)")):
            y, filled = _filled(delta, flap[column].array())
            if y is None:
                missing.append(term)
                continue
            terms[term] = _delta_lookup(term, delta, y, f"{where} {column}"
                                        + (f"; {filled} cells filled" if filled else ""))
            if filled:
                fitted.append(term)
        drag, _ = _filled(delta, flap["D(CD MIN)"].array())
        cdi = page.matrix("induced_drag")
        if drag is None:
            missing.append("dCD_de")
        elif cdi is not None and (filled_cdi := _filled_grid(cdi.array(), cdi.columns.array()))[0] is not None:
            grid, holes = filled_cdi
            on_delta = np.array([np.interp(delta, cdi.columns.array(), row) for row in grid])
            terms["dCD_de"] = _alpha_delta_lookup("dCD_de", cdi.rows.array(), delta, on_delta + drag[None, :],
                                                  f"{where} D(CD MIN) + D(CDI) ({source}:{cdi.line})"
                                                  + (f"; {holes} cells filled" if holes else ""))
            if holes:
                fitted.append("dCD_de")
        else:
            terms["dCD_de"] = _delta_lookup("dCD_de", delta, drag, f"{where} D(CD MIN)")
        cases["elevator"] = elevator.number
        case_ids["elevator"] = elevator.caseid or ""
    else:
        missing += ["dCL_de", "dCm_de", "dCD_de"]
    aileron = _device_case(output, aileron_case, "roll", reference_page, machs, "aileron")
    if aileron is not None:
        page, roll = aileron.tables("roll")[0]
        delta_a = (roll.index.array() - roll["DELTAR"].array()) / 2.0
        y, _ = _filled(delta_a, roll["(CL)ROLL"].array())
        if y is None:
            missing.append("dCl_da")
        else:
            terms["dCl_da"] = _delta_lookup("dCl_da", delta_a, y, f"case {aileron.number} (CL)ROLL over "
                                            f"(DELTAL-DELTAR)/2 ({source}:{roll.line})")
        yawing = page.matrix("yawing")
        grid, holes = (_filled_grid(yawing.array(), yawing.columns.array()) if yawing is not None
                       else (None, 0))
        if grid is not None:
            terms["dCn_da"] = _alpha_delta_lookup("dCn_da", yawing.rows.array(), yawing.columns.array() / 2.0,
                                                  grid, f"case {aileron.number} CN over (DELTAL-DELTAR)/2 "
                                                  f"({source}:{yawing.line})" + (f"; {holes} cells filled"
                                                                                 if holes else ""))
            if holes:
                fitted.append("dCn_da")
        else:
            missing.append("dCn_da")
        cases["aileron"] = aileron.number
        case_ids["aileron"] = aileron.caseid or ""
    else:
        missing += ["dCl_da", "dCn_da"]
    missing.append("CYda")
    si = reference_page.condition.to_si()
    S, cbar, b = si["sref"], si["cbar"], si["blref"]
    if airframe is not None:
        ref = airframe.reference
        S, cbar, b = ref.S or S, ref.cbar or cbar, ref.b or b
    reference = {"S": "DATCOM SREF", "cbar": "DATCOM CBARR", "b": "DATCOM BLREF"}
    if airframe is not None:
        reference.update({k: "airframe file" for k in ("S", "cbar", "b") if getattr(airframe.reference, k)})
    missing_reference = [k for k, v in (("S", S), ("cbar", cbar)) if not math.isfinite(v)]
    if missing_reference:
        raise CompileError(f"case {basic.number} prints no {' or '.join(missing_reference)} (reference area and "
                           "length): give them in the airframe file")
    not_positive = [f"{k} {v:g}" for k, v in (("S", S), ("cbar", cbar), ("b", b)) if v <= 0.0]
    if not_positive:
        raise CompileError(f"case {basic.number} prints a reference {', '.join(not_positive)} (line "
                           f"{reference_page.condition.line}): a reference area or length must be positive; "
                           "give them in the airframe file")
    mass, defaulted = _mass(airframe, basic, b if math.isfinite(b) else cbar, cbar)
    if not math.isfinite(b):  # a body alone: DATCOM prints no lateral reference length
        b = cbar
        reference["b"] = "defaulted: DATCOM printed no BLREF (no wing); the longitudinal length cbar is used"
        defaulted.insert(0, "b")
    from ..derive.linearize import linearize

    model_name = name or (airframe.name if airframe is not None else _name(source))
    trim_airframe, note = airframe, ""
    if airframe is None:
        from .trim import default_airframe

        trim_airframe, note = default_airframe(model_name, reference_page, S, cbar, b, mass, terms.get("CL"))
    linearization = None
    if trim_airframe is not None:
        try:
            # the completion reads the same cases as the tables above
            linearization = linearize(output, trim_airframe, static_case=basic.number,
                                      elevator_case=cases.get("elevator", 0), aileron_case=cases.get("aileron", 0))
        except DatcomError as error:
            note = f"the linear models could not be derived: {error}"
        except ArithmeticError as error:  # absurd printed values (a reference of 1e300) overflow the formulas
            note = f"the linear models could not be derived: {type(error).__name__} ({error}) at this trim point"
        else:
            if airframe is None:
                defaulted.append("trim")
    return AeroModel(name=model_name, source=source,
                     cases=cases, case_ids=case_ids, S=S, cbar=cbar, b=b, mass=mass, terms=terms,
                     missing=tuple(missing), fitted=tuple(fitted), defaulted=tuple(defaulted),
                     reference_provenance=reference, linearization=linearization, linearization_note=note)


def _name(source: str | None) -> str:
    from pathlib import Path

    return Path(source).stem if source else "aircraft"


def _mass(airframe, case: OutputCase, b: float, cbar: float) -> tuple[MassProperties, list[str]]:
    if airframe is not None:
        m = airframe.mass
        return MassProperties(mass=m.mass, Ix=m.Ix, Iy=m.Iy, Iz=m.Iz, Ixz=m.Ixz,
                              provenance={k: "airframe file" for k in ("mass", "Ix", "Iy", "Iz", "Ixz")}), []
    weight, dim, length = None, "FT", None
    try:
        card = case.card()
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
        mass = DEFAULT_WING_LOADING * S_for_mass(case)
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
