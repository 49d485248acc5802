"""The compiled aerodynamic model every product is made from, and its reference evaluation.

SI units and radians throughout.  A term is a :class:`Lookup`: values over
breakpoints of one or two axes (``alpha``, ``mach``, ``delta``), evaluated by
linear (bilinear) interpolation and **held at the edge values outside the
breakpoints** (the out-of-range policy every target shares).  Which term
multiplies which state, rate or control is :mod:`datcomkit.aero.buildup`, written
once for every target; the names are :mod:`datcomkit.vocabulary`'s.

**Axes.**  DATCOM gives its lateral-directional derivatives in the stability axes (its
methods take the vertical tail's arms as l cos a + z sin a and z cos a - l sin a, e.g. the
CLR of its routine CLRDER; DATCOM+ says "All tables are in stability axis system"): CY, Cl,
Cn and their derivatives are about the stability axes, the roll and yaw rates in them the
stability-axis rates p_s = p cos a + r sin a, r_s = r cos a - p sin a.  The forces and
moments returned are body axes (x forward, y right, z down): X = -D cos a + L sin a,
Z = -D sin a - L cos a, Y = qbar S CY, M = qbar S c Cm, and the rolling and yawing moments
qbar S b Cl, qbar S b Cn rotated from the stability axes: L_b = L_s cos a - N_s sin a,
N_b = L_s sin a + N_s cos a.  The moments are DATCOM's, about its moment reference (the
card's XCG, ZCG), moved to the airframe's CG when the model has one: with d = (dx, dz) the
moment reference seen from the CG in body axes, L += -dz Y, M += dz X - dx Z, N += dx Y, and
in coefficient form (stability axes) Cl += CY (dx sin a - dz cos a)/b,
Cm += (dz CX - dx CZ)/c, Cn += CY (dx cos a + dz sin a)/b (CX, CZ the body-axis force
coefficients).  The rate derivatives stay DATCOM's (rotation about its moment
reference): the transfer moves the moments, not the velocity field (as JSBSim
does between its AERORP and CG).  A model without a CG skips the transfer.

The arithmetic is written out so that the C and Python targets can repeat it
operation for operation (same results to the last bit): on an axis with
breakpoints x_0..x_n, x is clamped to [x_0, x_n], the segment i is the last
with x_i <= x (i <= n-1), t = (x - x_i) / (x_{i+1} - x_i) and
v = v_i + t * (v_{i+1} - v_i); two axes interpolate along the second axis first;
the build-up sums as :mod:`~datcomkit.aero.buildup` says.
"""

from __future__ import annotations

import math
from typing import Literal

from ..base import Frozen
from ..derive.airframe import Flight, Propulsion
from . import buildup
from .cases import Assembly
from .gear import GearLayout
from .geometry import Geometry
from .planform import MeanChord
from .thrust import ThrustModel
from .buildup import COEFFICIENTS, Term

Axis = Literal["alpha", "mach", "delta"]
Source = Literal["datcom", "broadcast", "filled", "derived", "given"]
NOMINAL_TRAVEL = math.radians(20.0)  # rad: a control's travel when no table of it says

__all__ = ["COEFFICIENTS", "AeroModel", "Controls", "Lookup", "MassProperties", "State"]


def _segment(xs: tuple[float, ...], x: float) -> tuple[int, float]:
    """(segment index, fraction) of ``x`` on breakpoints ``xs``, clamped at both ends."""
    n = len(xs)
    if n == 1:
        return 0, 0.0
    if x <= xs[0]:
        return 0, 0.0
    if x >= xs[n - 1]:
        return n - 2, 1.0
    i = 0
    while i < n - 2 and xs[i + 1] <= x:
        i += 1
    return i, (x - xs[i]) / (xs[i + 1] - xs[i])


def _lerp(a: float, b: float, t: float) -> float:
    return a + t * (b - a)


class Lookup(Frozen):
    """A term over one or two axes (SI, radians); ``values`` is row-major in ``axes`` order.

    ``source`` says where it came from: ``datcom`` (printed), ``broadcast`` (printed on the
    first alpha row only, used at every alpha), ``filled`` (cells DATCOM left empty filled
    between printed rows), ``derived`` (computed from DATCOM's values), ``given`` (the
    airframe file); ``provenance`` says how, ``file``/``line`` where it was printed.
    """

    name: str
    axes: tuple[Axis, ...]
    breakpoints: tuple[tuple[float, ...], ...]
    values: tuple[float, ...]
    unit: str = "-"  # of the value: "-" for a coefficient, "1/rad" for a derivative
    provenance: str = ""
    source: Source = "datcom"
    file: str | None = None
    line: int | None = None

    @classmethod
    def constant(cls, name: str, value: float, unit: str, provenance: str, source: Source = "given") -> Lookup:
        """A term with one value (a one-breakpoint alpha axis: the same value everywhere)."""
        return cls(name=name, axes=("alpha",), breakpoints=((0.0,),), values=(float(value),), unit=unit,
                   provenance=provenance, source=source)

    def __call__(self, first: float, second: float = 0.0) -> float:
        """The value at ``first`` (and ``second``) on ``axes``, interpolated and clamped."""
        if len(self.axes) == 1:
            xs = self.breakpoints[0]
            i, t = _segment(xs, first)
            if len(xs) == 1:
                return self.values[0]
            return _lerp(self.values[i], self.values[i + 1], t)
        xs, ys = self.breakpoints
        i, t = _segment(xs, first)
        j, u = _segment(ys, second)
        m = len(ys)
        jn = j + 1 if m > 1 else j
        row0 = _lerp(self.values[i * m + j], self.values[i * m + jn], u)
        if len(xs) == 1:
            return row0
        row1 = _lerp(self.values[(i + 1) * m + j], self.values[(i + 1) * m + jn], u)
        return _lerp(row0, row1, t)


class State(Frozen):
    """The flight state: angles in rad, rates in rad/s, true airspeed V >= 0 in m/s."""

    alpha: float = 0.0
    beta: float = 0.0
    p: float = 0.0
    q: float = 0.0
    r: float = 0.0
    V: float
    mach: float = 0.0
    alpha_dot: float = 0.0


class Controls(Frozen):
    """Control deflections in rad: elevator delta_e, aileron delta_a = (dL - dR)/2, rudder delta_r, flap delta_f.

    See :data:`datcomkit.aero.buildup.CONTROL_NAMES`; 0 is the clean aircraft.
    """

    delta_e: float = 0.0
    delta_a: float = 0.0
    delta_r: float = 0.0
    delta_f: float = 0.0


class MassProperties(Frozen):
    """Mass [kg], inertia about the CG in body axes [kg m^2] and, for each value, where it came from."""

    mass: float
    Ix: float
    Iy: float
    Iz: float
    Ixz: float = 0.0
    provenance: dict[str, str] = {}


class AeroModel(Frozen):
    """The compiled aircraft: its terms, reference geometry, mass, CG and trim condition.

    ``terms`` holds every term by its vocabulary name: those of the build-up and the ones
    only the linear models read (DATCOM's printed CLa and Cma beside its CL and Cm tables,
    given body-axis CX*, CZ*).  ``build_up`` is what :meth:`coefficients` sums.
    """

    name: str
    source: str | None  # the DATCOM output
    airframe_source: str | None = None  # the airframe file
    cases: dict[str, int]  # which DATCOM case gave which part ("basic", "dynamic", "elevator", "flap", "aileron")
    case_ids: dict[str, str] = {}  # the CASEID of each of those cases, as the card spells it
    S: float  # m^2
    cbar: float  # m
    b: float  # m
    mass: MassProperties
    terms: dict[str, Lookup]  # by vocabulary name; absent terms are left out
    missing: tuple[str, ...] = ()  # build-up terms no source supplied
    fitted: tuple[str, ...] = ()  # terms with cells filled between printed rows (provenance says how)
    defaulted: tuple[str, ...] = ()  # values taken from a documented default
    given: tuple[str, ...] = ()  # terms the airframe file gave
    overridden: tuple[str, ...] = ()  # what the given terms replaced, one sentence each
    reference_provenance: dict[str, str] = {}  # where S, cbar and b came from
    # DATCOM's moment reference and the CG, in DATCOM's axes (x aft, z up, from the card's
    # origin) [m]; cg None: the moments stay about the moment reference
    moment_reference: tuple[float, float] | None = None
    cg: tuple[float, float] | None = None
    cg_provenance: str = ""
    assembly: Assembly | None = None  # every choice of case and page, with its reason (None: no DATCOM output)
    flight: Flight | None = None  # the trim point the linear models are taken at
    flight_note: str = ""  # how the trim point was made, or why there is none
    propulsion: Propulsion = Propulsion()
    thrust: ThrustModel | None = None  # None: no thrust (a model built without the compiler)
    wing: MeanChord | None = None  # the wing's mean aerodynamic chord, from the card's planform (None: no card)
    geometry: Geometry | None = None  # the basic case's card geometry [m], DATCOM's axes (None: no card)
    gear: GearLayout | None = None  # the JSBSim aircraft's contact points (None: no geometry to place them on)
    warnings: tuple[str, ...] = ()  # what the user must know of the output the model came from (a cut file, ...)
    machs: tuple[float, ...] = ()  # the Mach numbers DATCOM computed the basic tables at (() without an output)

    @property
    def build_up(self) -> tuple[Term, ...]:
        """The build-up terms this model sums (see :func:`datcomkit.aero.buildup.active`)."""
        return buildup.active(self.terms)

    @property
    def cg_offset(self) -> tuple[float, float]:
        """(dx, dz) [m]: the moment reference seen from the CG in body axes (x forward, z down)."""
        if self.cg is None or self.moment_reference is None:
            return 0.0, 0.0
        (x_ref, z_ref), (x_cg, z_cg) = self.moment_reference, self.cg
        return x_cg - x_ref, z_cg - z_ref

    def travel(self, control: str) -> tuple[float, float]:
        """The deflections [rad] of ``control`` (delta_e, delta_a, delta_r, delta_f) the model holds tables
        over: the span of its tables' breakpoints, else +-20 deg (a nominal travel for a slope or no term)."""
        spans = [x for name, lookup in self.terms.items() if buildup.delta_control(name) == control
                 for axis, xs in zip(lookup.axes, lookup.breakpoints) if axis == "delta" for x in xs]
        if not spans or min(spans) == max(spans):
            return (0.0 if control == "delta_f" else -NOMINAL_TRAVEL, NOMINAL_TRAVEL)
        return min(spans), max(spans)

    def limit(self, control: str) -> float:
        """The surface's travel [rad]: the largest |deflection| of :meth:`travel`."""
        low, high = self.travel(control)
        return max(abs(low), abs(high))

    def term(self, name: str, alpha: float, mach: float, delta: float = 0.0) -> float:
        """A term at a point (0 when the model does not have it)."""
        lookup = self.terms.get(name)
        if lookup is None:
            return 0.0
        coordinates = {"alpha": alpha, "mach": mach, "delta": delta}
        return lookup(*(coordinates[axis] for axis in lookup.axes))

    def parts(self, state: State, controls: Controls = Controls()) -> tuple[dict[str, float], dict[str, float]]:
        """Per coefficient the static part and the rate part ``rt`` [m rad/s] (module docstring of buildup)."""
        values = {"alpha": state.alpha, "beta": state.beta, "delta_e": controls.delta_e,
                  "delta_a": controls.delta_a, "delta_r": controls.delta_r, "delta_f": controls.delta_f}
        ca, sa = math.cos(state.alpha), math.sin(state.alpha)
        ps = state.p * ca + state.r * sa  # the roll and yaw rates about the stability axes
        rs = state.r * ca - state.p * sa
        rates = {"q": state.q * self.cbar, "alpha_dot": state.alpha_dot * self.cbar, "p": ps * self.b,
                 "r": rs * self.b}
        static: dict[str, float] = {}
        rate: dict[str, float] = {}
        for t in self.build_up:
            value = self.term(t.name, state.alpha, state.mach, values[t.delta] if t.delta else 0.0)
            if t.rate:
                sums, value = rate, value * rates[t.rate]
            else:
                sums = static
                if t.factor:
                    value = value * values[t.factor]
            sums[t.coefficient] = value if t.coefficient not in sums else sums[t.coefficient] + value
        return ({c: static.get(c, 0.0) for c in COEFFICIENTS}, {c: rate.get(c, 0.0) for c in COEFFICIENTS})

    def coefficients(self, state: State, controls: Controls = Controls()) -> dict[str, float]:
        """CL, CD, Cm and CY, Cl, Cn at ``state`` with ``controls``, all in the stability axes.

        The rates enter as q c/2V etc., taken as 0 at V = 0; the moment coefficients are about
        the CG when the model has one (module docstring), else about DATCOM's moment reference.
        """
        static, rate = self.parts(state, controls)
        two_v = 2.0 * state.V
        c = {k: static[k] + (rate[k] / two_v if state.V > 0.0 else 0.0) for k in COEFFICIENTS}
        dx, dz = self.cg_offset
        if dx != 0.0 or dz != 0.0:
            ca, sa = math.cos(state.alpha), math.sin(state.alpha)
            cx = -c["CD"] * ca + c["CL"] * sa
            cz = -c["CD"] * sa - c["CL"] * ca
            c["Cl"] = c["Cl"] + c["CY"] * (dx * sa - dz * ca) / self.b
            c["Cm"] = c["Cm"] + (dz * cx - dx * cz) / self.cbar
            c["Cn"] = c["Cn"] + c["CY"] * (dx * ca + dz * sa) / self.b
        return c

    def forces_moments(self, state: State, controls: Controls = Controls(), rho: float = 1.225) -> dict[str, float]:
        """Body-axis forces X, Y, Z [N] and moments L, M, N about the CG [N m]; also lift and drag [N].

        Finite at every airspeed, V = 0 included (no division by V: module docstring of buildup).
        """
        static, rate = self.parts(state, controls)
        qs = 0.5 * rho * state.V * state.V * self.S
        qr = 0.25 * rho * state.V * self.S
        lift = qs * static["CL"] + qr * rate["CL"]
        drag = qs * static["CD"] + qr * rate["CD"]
        ca, sa = math.cos(state.alpha), math.sin(state.alpha)
        X = -drag * ca + lift * sa
        Y = qs * static["CY"] + qr * rate["CY"]
        Z = -drag * sa - lift * ca
        Ls = qs * self.b * static["Cl"] + qr * self.b * rate["Cl"]  # stability axes, as DATCOM's
        M = qs * self.cbar * static["Cm"] + qr * self.cbar * rate["Cm"]
        Ns = qs * self.b * static["Cn"] + qr * self.b * rate["Cn"]
        L = Ls * ca - Ns * sa
        N = Ls * sa + Ns * ca
        dx, dz = self.cg_offset
        if dx != 0.0 or dz != 0.0:
            L, M, N = L - dz * Y, M + dz * X - dx * Z, N + dx * Y
        return {"lift": lift, "drag": drag, "X": X, "Y": Y, "Z": Z, "L": L, "M": M, "N": N}
