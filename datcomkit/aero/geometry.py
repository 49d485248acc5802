"""The aircraft's geometry as its DATCOM card describes it: body, lifting surfaces, control surfaces, CG.

:func:`geometry_of` reads one effective case (:meth:`datcomkit.card.model.Card.effective`) and
:func:`card_geometry` a whole card (its fullest case, with the control surfaces of the others).
Nothing here reads an output or computes aerodynamics; the result is what the card says, drawn
(:mod:`datcomkit.geometry_plot`) or meshed (:mod:`datcomkit.targets.ac3d`) so card mistakes show.

Units and frame: metres and radians, DATCOM's axes: x aft from the card's origin (the card's own
x-positions, unshifted: DATCOM's shift of BODY X(1) to 0 moves every component alike), y to
starboard (right), z up.  The card's lengths are converted with its DIM (and SYNTHS SCALE).

* Lifting surfaces (the theoretical planforms of :mod:`datcomkit.aero.planform`): a section at each
  panel end, root to tip of one side, its leading edge at the apex (XW, ZW; XH, ZH; XV, ZV; XVF,
  ZVF) plus the sweep, its chord along x.  The distance along the panel from the root chord is
  the planform's spanwise station (SSPN, SPANFI, ...); dihedral (DHDADI inboard, DHDADO outboard of
  SSPN - SSPNDD, else of the planform's break) turns the panel about the root chord, so a panel
  keeps its length and DATCOM's area.  The wing and the horizontal tail are mirrored to port; the
  vertical tail stands in the plane of symmetry, up from ZV (down when VERTUP is .FALSE.), the
  ventral fin down from ZVF.  Twist: TWISTA at the tip, linear along the panel from 0 at the root,
  about each section's quarter chord, positive leading edge up (DATCOM's sign).  Incidence (ALIW,
  ALIH): the whole surface turned about the y-parallel axis through its root quarter chord,
  positive leading edge up.
* Body: the card's stations X(i), half-width R(i) (else the radius sqrt(S(i)/pi) of the area), the
  centre height (ZU + ZL)/2 and half-height (ZU - ZL)/2 where ZU and ZL are given (else 0 and the
  half-width).
* Control surfaces: $SYMFLP on the horizontal tail when the case has one (DATCOM puts the device
  on the aft-most lifting surface), named Elevator, else on the wing, named Flap; $ASYFLP plain-flap
  ailerons (STYPE 4) on the wing, named LeftAileron and RightAileron.  The chords CHRDFI/CHRDFO at
  the span stations SPANFI/SPANFO, ending at the trailing edge.  DATCOM has no rudder namelist.

What the card leaves out is never made up in silence: each default, and each part left out, is a
sentence of :attr:`Geometry.notes`.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from typing import Literal

from ..base import Frozen
from ..units import Quantity
from .planform import panels

SurfaceName = Literal["wing", "htail", "vtail", "vfin"]
ControlName = Literal["Flap", "Elevator", "LeftAileron", "RightAileron"]
DEFAULT_THICKNESS = 0.10  # t/c drawn when the card says nothing of a surface's section

# (surface, planform group, NACA surface letter, section group, apex x, apex z, incidence) per surface
_SURFACES = (
    ("wing", "WGPLNF", "W", "WGSCHR", "XW", "ZW", "ALIW"),
    ("htail", "HTPLNF", "H", "HTSCHR", "XH", "ZH", "ALIH"),
    ("vtail", "VTPLNF", "V", "VTSCHR", "XV", "ZV", None),
    ("vfin", "VFPLNF", "F", "VFSCHR", "XVF", "ZVF", None),
)
SURFACE_WORDS = {"wing": "wing", "htail": "horizontal tail", "vtail": "vertical tail", "vfin": "ventral fin"}
_COMPONENTS = ("BODY", "WGPLNF", "HTPLNF", "VTPLNF", "VFPLNF")
_SPOILERS = {1: "flap spoiler", 2: "plug spoiler", 3: "spoiler-slot-deflector"}

Vector = tuple[float, float, float]


class Section(Frozen):
    """One chord line of a lifting surface before its incidence: the leading edge (x_le, y, z) [m, DATCOM's
    axes: x aft from the card's origin, y starboard, z up], the chord [m] along +x, and the local twist [rad,
    leading edge up positive] about the section's quarter chord."""

    x_le: float
    y: float
    z: float
    chord: float
    twist: float


class Surface(Frozen):
    """A lifting surface: its sections root to tip of one side (the starboard one when ``mirrored``: the wing
    and horizontal tail have a port copy, y -> -y), ``vertical`` for a panel in the plane of symmetry, the
    incidence [rad, leading edge up] about the root quarter chord, and the section's thickness ratio t/c
    with where it comes from."""

    name: SurfaceName
    sections: tuple[Section, ...]
    mirrored: bool
    vertical: bool
    incidence: float
    thickness: float
    thickness_source: str

    def stations(self) -> tuple[float, ...]:
        """The distance [m] of each section from the root chord along the panel (the planform's span station)."""
        out = [0.0]
        for a, b in zip(self.sections, self.sections[1:]):
            out.append(out[-1] + math.hypot(b.y - a.y, b.z - a.z))
        return tuple(out)

    def span_tip(self) -> float:
        """The panel's length root to tip [m]: SSPN in metres."""
        return self.stations()[-1]

    def section_at(self, station: float) -> Section:
        """The section at ``station`` [m along the panel], linear between the card's sections (clamped to the panel)."""
        etas = self.stations()
        station = min(max(station, 0.0), etas[-1])
        for j in range(len(etas) - 1):
            if station <= etas[j + 1] or j == len(etas) - 2:
                a, b = self.sections[j], self.sections[j + 1]
                t = (station - etas[j]) / (etas[j + 1] - etas[j]) if etas[j + 1] > etas[j] else 0.0
                return Section(**{k: getattr(a, k) + t * (getattr(b, k) - getattr(a, k))
                                  for k in ("x_le", "y", "z", "chord", "twist")})
        return self.sections[0]

    def area(self) -> float:
        """The theoretical area [m^2] as DATCOM prints it: both halves of a mirrored surface, one panel else."""
        etas = self.stations()
        one = sum((etas[j + 1] - etas[j]) * (a.chord + b.chord) / 2.0
                  for j, (a, b) in enumerate(zip(self.sections, self.sections[1:])))
        return 2.0 * one if self.mirrored else one

    def mean_chord(self) -> tuple[float, float, float]:
        """(MAC, x of its leading edge, its station along the panel) [m]: int c^2 / int c, int c x_le / int c and
        int c eta / int c over one side, exact for chords and edges linear between sections."""
        etas = self.stations()
        area = c2 = cx = ce = 0.0
        for j, (a, b) in enumerate(zip(self.sections, self.sections[1:])):
            s = etas[j + 1] - etas[j]
            area += s * (a.chord + b.chord) / 2.0
            c2 += s * (a.chord ** 2 + a.chord * b.chord + b.chord ** 2) / 3.0
            cx += s * (a.chord * a.x_le / 3.0 + (a.chord * b.x_le + b.chord * a.x_le) / 6.0 + b.chord * b.x_le / 3.0)
            ce += s * (a.chord * etas[j] / 3.0 + (a.chord * etas[j + 1] + b.chord * etas[j]) / 6.0
                       + b.chord * etas[j + 1] / 3.0)
        return c2 / area, cx / area, ce / area

    def normal_at(self, station: float) -> Vector:
        """The unit normal of the panel's plane at ``station`` (before twist and incidence): x cross the span
        direction, (0, 0, 1) on a flat starboard panel, (0, -1, 0) on an upright fin; at a dihedral break the
        bisector of the two panels' normals."""
        etas = self.stations()
        normals = []
        for j, (a, b) in enumerate(zip(self.sections, self.sections[1:])):
            length = etas[j + 1] - etas[j]
            if length > 0.0 and etas[j] - 1e-9 <= station <= etas[j + 1] + 1e-9:
                normals.append((0.0, -(b.z - a.z) / length, (b.y - a.y) / length))
        if not normals:
            return (0.0, 1.0, 0.0) if self.vertical else (0.0, 0.0, 1.0)
        ny, nz = sum(n[1] for n in normals), sum(n[2] for n in normals)
        size = math.hypot(ny, nz)
        return (0.0, ny / size, nz / size)

    def point(self, section: Section, normal: Vector, fraction: float, offset: float = 0.0) -> Vector:
        """The point [m] at chord ``fraction`` of ``section`` (on this surface's starboard side), ``offset`` [m]
        along the twisted section's normal (upper surface positive), after twist and incidence."""
        theta = section.twist
        c, s = math.cos(theta), math.sin(theta)
        d = (c, -s * normal[1], -s * normal[2])  # the twisted chord direction, leading edge to trailing edge
        n = (s, c * normal[1], c * normal[2])
        along = (fraction - 0.25) * section.chord
        x = section.x_le + 0.25 * section.chord + along * d[0] + offset * n[0]
        y = section.y + along * d[1] + offset * n[1]
        z = section.z + along * d[2] + offset * n[2]
        if self.incidence:
            root = self.sections[0]
            xr, zr = root.x_le + 0.25 * root.chord, root.z
            ci, si = math.cos(self.incidence), math.sin(self.incidence)
            x, z = xr + (x - xr) * ci + (z - zr) * si, zr - (x - xr) * si + (z - zr) * ci
        return (x, y, z)

    def outline(self) -> tuple[Vector, ...]:
        """The chord-line outline of one side [m]: leading edges root to tip, then trailing edges tip to root."""
        etas = self.stations()
        edges = [(self.point(sec, self.normal_at(eta), 0.0), self.point(sec, self.normal_at(eta), 1.0))
                 for sec, eta in zip(self.sections, etas)]
        return tuple(le for le, _ in edges) + tuple(te for _, te in reversed(edges))


class Control(Frozen):
    """A control surface on ``surface``: between the span stations ``span_in`` and ``span_out`` [m along the
    panel], of chords ``chord_in``/``chord_out`` [m, streamwise] ending at the trailing edge, on the starboard,
    port or both sides; ``source`` names the case and namelist it comes from."""

    name: ControlName
    surface: SurfaceName
    side: Literal["both", "left", "right"]
    span_in: float
    span_out: float
    chord_in: float
    chord_out: float
    source: str

    def chord_at(self, station: float) -> float:
        """The control's chord [m] at ``station`` [m along the panel], linear between its ends."""
        if self.span_out == self.span_in:  # a control of no span: its one chord
            return self.chord_in
        t = (station - self.span_in) / (self.span_out - self.span_in)
        return self.chord_in + t * (self.chord_out - self.chord_in)

    def hinge_at(self, surface: Surface, station: float) -> float:
        """The chord fraction of the control's hinge line on ``surface`` at ``station`` [m along the panel]."""
        chord = surface.section_at(station).chord
        # A pointed tip (chord 0) or a control wider than its section: the hinge at the leading edge.
        return max(0.0, 1.0 - self.chord_at(station) / chord) if chord > 0.0 else 0.0


class Body(Frozen):
    """The body at its card stations: ``x`` [m, aft], the half-width ``radius`` [m], the cross-section's centre
    height ``z_center`` [m, up] and its ``half_height`` [m]; an ellipse at each station."""

    x: tuple[float, ...]
    radius: tuple[float, ...]
    z_center: tuple[float, ...]
    half_height: tuple[float, ...]


class Geometry(Frozen):
    """The geometry of the module docstring: the body (None when the card gives none), the lifting surfaces,
    the control surfaces, the CG (XCG, ZCG) [m] (None without XCG) and the notes on what was defaulted or
    left out."""

    body: Body | None
    surfaces: tuple[Surface, ...]
    controls: tuple[Control, ...] = ()
    cg: tuple[float, float] | None
    notes: tuple[str, ...] = ()

    def surface(self, name: str) -> Surface | None:
        return next((s for s in self.surfaces if s.name == name), None)

    def points(self) -> list[Vector]:
        """The body's extreme points and the surfaces' chord-line outlines, both sides [m]."""
        out: list[Vector] = []
        if self.body is not None:
            b = self.body
            for x, r, zc, h in zip(b.x, b.radius, b.z_center, b.half_height):
                out += [(x, r, zc), (x, -r, zc), (x, 0.0, zc + h), (x, 0.0, zc - h)]
        for surface in self.surfaces:
            for x, y, z in surface.outline():
                out.append((x, y, z))
                if surface.mirrored:
                    out.append((x, -y, z))
        return out

    def bounds(self) -> tuple[tuple[float, float], tuple[float, float], tuple[float, float]]:
        """((xmin, xmax), (ymin, ymax), (zmin, zmax)) [m] of :meth:`points` (zero thickness); zeros when empty."""
        points = self.points() or [(0.0, 0.0, 0.0)]
        return tuple((min(p[k] for p in points), max(p[k] for p in points)) for k in range(3))  # type: ignore[return-value]

    @property
    def length(self) -> float:
        """The overall length [m] along x."""
        (x0, x1), _, _ = self.bounds()
        return x1 - x0

    @property
    def span(self) -> float:
        """The overall span [m] along y."""
        _, (y0, y1), _ = self.bounds()
        return y1 - y0


# ---- reading a case ---------------------------------------------------------------------------------------------

def _given(group, name: str, what: str, notes: list[str], default: float = 0.0) -> float:
    """``group.name``, or ``default`` with a note when the card does not give it (or has no ``group``)."""
    value = getattr(group, name, None) if group is not None else None
    if value is None:
        notes.append(f"{what} ({name}) not given: {default:g} taken")
        return default
    return value


def _body(body, metres: float, notes: list[str]) -> Body | None:
    if body is None:
        notes.append("no body: the case has no $BODY")
        return None
    xs = list(body.X or ())
    count = body.NX if body.NX is not None else len(xs)
    if body.NX is None and xs:
        notes.append(f"$BODY NX not given: the {len(xs)} stations of X taken")
    radii, areas = list(body.R or ()), list(body.S or ())
    upper, lower = list(body.ZU or ()), list(body.ZL or ())
    use_contours = bool(upper) and bool(lower)
    if bool(upper) != bool(lower):
        notes.append("$BODY gives only one of ZU and ZL: the body drawn about its centre line")
    if body.ELLIP is not None and body.ELLIP != 1.0 and not use_contours:
        notes.append(f"$BODY ELLIP {body.ELLIP:g} not drawn: circular sections")
    source = "R" if radii else "S" if areas else None
    if not xs or source is None:
        notes.append("no body: $BODY gives no X with R or S")
        return None
    x, radius, centre, half = [], [], [], []
    for i in range(count):
        xi = xs[i] if i < len(xs) else None
        ri = (radii[i] if i < len(radii) else None) if source == "R" else (
            math.sqrt(max(areas[i], 0.0) / math.pi) if i < len(areas) and areas[i] is not None else None)
        if xi is None or ri is None:
            notes.append(f"$BODY station {i + 1}: no X or {source} given: left out")
            continue
        zu = upper[i] if use_contours and i < len(upper) else None
        zl = lower[i] if use_contours and i < len(lower) else None
        if use_contours and (zu is None or zl is None):
            notes.append(f"$BODY station {i + 1}: no ZU/ZL given: centred on the centre line")
        x.append(xi * metres)
        radius.append(ri * metres)
        centre.append((zu + zl) / 2.0 * metres if zu is not None and zl is not None else 0.0)
        half.append(abs(zu - zl) / 2.0 * metres if zu is not None and zl is not None else ri * metres)
    if len(x) < 2:
        notes.append("no body: fewer than two usable $BODY stations")
        return None
    return Body(x=tuple(x), radius=tuple(radius), z_center=tuple(centre), half_height=tuple(half))


def naca_thickness(family: str, designation: str) -> float | None:
    """t/c of a NACA designation: the last two digits of its first group ("0012" 0.12, "23014" 0.14,
    "65A010" 0.10, "652-415" 0.15, "16-212" 0.12); None for a supersonic (S) or unrecognised one."""
    if family == "S":
        return None
    match = re.fullmatch(r"[0-9A-Z-]*?(\d{2})", designation.split()[0].upper()) if designation.split() else None
    return int(match.group(1)) / 100.0 if match else None


def _thickness(case, letter: str, section_group: str, word: str, notes: list[str]) -> tuple[float, str]:
    airfoil = case.airfoils.get(letter)
    if airfoil is not None:
        t = naca_thickness(airfoil.family, airfoil.designation)
        if t is not None and t > 0.0:
            return t, f"NACA {airfoil.designation}"
    group = case.get(section_group)
    if group is not None and group.TOVC is not None and group.TOVC > 0.0:
        return group.TOVC, f"${section_group} TOVC"
    if group is not None and group.YUPPER and group.YLOWER:
        pairs = [u - lo for u, lo in zip(group.YUPPER, group.YLOWER) if u is not None and lo is not None]
        if pairs and max(pairs) > 0.0:
            return max(pairs), f"${section_group} YUPPER - YLOWER"
    if group is not None and group.THICK:
        values = [t for t in group.THICK if t is not None]
        if values and max(values) > 0.0:
            return max(values), f"${section_group} THICK"
    notes.append(f"{word}: no thickness on the card (NACA card, TOVC or coordinates): t/c {DEFAULT_THICKNESS:g} drawn")
    return DEFAULT_THICKNESS, "default"


def _surface(case, spec, synths, metres: float, notes: list[str]) -> Surface | None:
    name, group_name, letter, section_group, x_name, z_name, incidence_name = spec
    word = SURFACE_WORDS[name]
    planform = case.get(group_name)
    if planform is None:
        notes.append(f"no {word}: the case has no ${group_name}")
        return None
    pieces = panels(planform)
    if pieces is None:
        notes.append(f"no {word}: ${group_name} lacks a positive CHRDR, CHRDTP >= 0 or SSPN")
        return None
    x_apex = _given(synths, x_name, f"{word} apex x", notes) * metres
    z_apex = _given(synths, z_name, f"{word} apex z", notes) * metres
    incidence = math.radians(_given(synths, incidence_name, f"{word} incidence", notes)) if incidence_name else 0.0
    if planform.SAVSI is None:
        notes.append(f"{word}: no sweep (SAVSI) given: 0 taken")
    chstat = _given(planform, "CHSTAT", f"{word} sweep chord station", notes)
    vertical = name in ("vtail", "vfin")
    if vertical:  # a fin's twist is rarely given (DATCOM computes nothing with it): 0 needs no note
        twist = math.radians(planform.TWISTA or 0.0)
    else:
        twist = math.radians(_given(planform, "TWISTA", f"{word} twist", notes))
    semi = planform.SSPN
    # spanwise stations (card units, along the panel): the planform's panel ends and the dihedral break
    etas, chords, edges = [0.0], [pieces[0][0]], [0.0]
    for c_in, c_out, span, sweep in pieces:
        tan_le = math.tan(sweep) + chstat * (c_in - c_out) / span
        etas.append(etas[-1] + span)
        chords.append(c_out)
        edges.append(edges[-1] + span * tan_le)
    if vertical:
        if planform.DHDADI or planform.DHDADO:
            notes.append(f"{word}: the dihedral of ${group_name} is not drawn (the panel stands in the plane of "
                         "symmetry)")
        up = -1.0 if name == "vfin" else 1.0
        if name == "vtail" and synths is not None and synths.VERTUP is False:
            up = -1.0
            notes.append("vertical tail below the reference plane (VERTUP .FALSE.)")
        positions = [(0.0, up * eta) for eta in etas]
    else:
        inner = math.radians(_given(planform, "DHDADI", f"{word} dihedral", notes))
        outer = math.radians(planform.DHDADO) if planform.DHDADO is not None else inner
        if planform.SSPNDD is not None and 0.0 < planform.SSPNDD < semi:
            dihedral_break = semi - planform.SSPNDD
        elif len(pieces) == 2:
            dihedral_break = etas[1]
        else:
            dihedral_break = semi
            if planform.DHDADO is not None and planform.DHDADO != (planform.DHDADI or 0.0):
                notes.append(f"{word}: DHDADO without a break (SSPNDD, SSPNOP) is not drawn")
        if 0.0 < dihedral_break < semi and all(abs(e - dihedral_break) > 1e-9 for e in etas):
            j = next(k for k in range(len(etas)) if etas[k] > dihedral_break)
            t = (dihedral_break - etas[j - 1]) / (etas[j] - etas[j - 1])
            etas.insert(j, dihedral_break)
            chords.insert(j, chords[j - 1] + t * (chords[j] - chords[j - 1]))
            edges.insert(j, edges[j - 1] + t * (edges[j] - edges[j - 1]))
        positions = []
        for eta in etas:
            a = min(eta, dihedral_break)
            b = max(eta - dihedral_break, 0.0)
            positions.append((a * math.cos(inner) + b * math.cos(outer), a * math.sin(inner) + b * math.sin(outer)))
    sections = tuple(Section(x_le=x_apex + edge * metres, y=y * metres, z=z_apex + z * metres, chord=chord * metres,
                             twist=twist * eta / semi)
                     for eta, chord, edge, (y, z) in zip(etas, chords, edges, positions))
    thickness, source = _thickness(case, letter, section_group, word, notes)
    return Surface(name=name, sections=sections, mirrored=not vertical, vertical=vertical, incidence=incidence,
                   thickness=thickness, thickness_source=source)


def _control_span(device, planform, name: str, label: str, metres: float, surface: Surface,
                  notes: list[str]) -> tuple[float, float, float, float] | None:
    """(span_in, span_out, chord_in, chord_out) [m] of a device's namelist, checked against its surface."""
    values = [device.SPANFI, device.SPANFO, device.CHRDFI, device.CHRDFO]
    if any(v is None for v in values):
        notes.append(f"{label}: no {name}: SPANFI, SPANFO, CHRDFI and CHRDFO are not all given")
        return None
    span_in, span_out, chord_in, chord_out = values
    exposed_root = planform.SSPN - planform.SSPNE if planform.SSPNE is not None else None
    if exposed_root is not None and span_in < exposed_root:
        notes.append(f"{label}: SPANFI {span_in:g} inside the body: reset to SSPN - SSPNE {exposed_root:g}, as DATCOM")
        span_in = exposed_root
    tip = surface.span_tip()
    span_in, span_out = span_in * metres, span_out * metres
    if span_out > tip * (1.0 + 1e-9):
        notes.append(f"{label}: SPANFO beyond the tip: the {name} ends at the tip")
        span_out = tip
    if not span_out > span_in >= 0.0:
        notes.append(f"{label}: no {name}: its span SPANFI..SPANFO is empty")
        return None
    chords = []
    for station, chord in ((span_in, chord_in * metres), (span_out, chord_out * metres)):
        local = surface.section_at(station).chord
        if chord <= 0.0:
            notes.append(f"{label}: no {name}: a chord CHRDFI/CHRDFO <= 0")
            return None
        if chord > local:
            notes.append(f"{label}: the {name} chord {chord:.4g} m exceeds the local chord {local:.4g} m: "
                         "drawn as the whole chord")
            chord = local
        chords.append(chord)
    return span_in, span_out, chords[0], chords[1]


def _controls(case, surfaces: dict[str, Surface], metres: float, notes: list[str]) -> list[Control]:
    label = f"case {case.number}"
    symmetric, asymmetric = case.get("SYMFLP"), case.get("ASYFLP")
    out: list[Control] = []
    if symmetric is not None:
        on = "htail" if "htail" in surfaces else "wing"
        name = "Elevator" if on == "htail" else "Flap"
        if symmetric.FTYPE is not None and symmetric.FTYPE >= 6:
            notes.append(f"{label}: the leading-edge device of $SYMFLP (FTYPE {symmetric.FTYPE}) is not drawn")
        elif on not in surfaces:
            notes.append(f"{label}: $SYMFLP not drawn: no wing or horizontal tail")
        else:
            span = _control_span(symmetric, case.get("HTPLNF" if on == "htail" else "WGPLNF"), name,
                                 f"{label} $SYMFLP", metres, surfaces[on], notes)
            if span is not None:
                out.append(Control(name=name, surface=on, side="both", span_in=span[0], span_out=span[1],
                                   chord_in=span[2], chord_out=span[3],
                                   source=f"{label} $SYMFLP FTYPE {symmetric.FTYPE}"))
    if asymmetric is not None:
        stype = asymmetric.STYPE
        if stype in _SPOILERS:
            notes.append(f"{label}: the {_SPOILERS[stype]} of $ASYFLP is not drawn")
        elif stype == 5:
            notes.append(f"{label}: $ASYFLP STYPE 5 deflects the whole horizontal tail: no separate object")
        elif "wing" not in surfaces:
            notes.append(f"{label}: $ASYFLP not drawn: no wing")
        else:
            if stype is None:
                notes.append(f"{label}: $ASYFLP STYPE not given: drawn as plain-flap ailerons")
            span = _control_span(asymmetric, case.get("WGPLNF"), "aileron", f"{label} $ASYFLP", metres,
                                 surfaces["wing"], notes)
            if span is not None:
                for name, side in (("LeftAileron", "left"), ("RightAileron", "right")):
                    out.append(Control(name=name, surface="wing", side=side, span_in=span[0], span_out=span[1],
                                       chord_in=span[2], chord_out=span[3],
                                       source=f"{label} $ASYFLP STYPE {stype}"))
    return out


def geometry_of(case) -> Geometry:
    """The geometry of one effective case (:class:`~datcomkit.card.model.EffectiveCase`): module docstring."""
    notes: list[str] = []
    synths = case.get("SYNTHS")
    if synths is None:
        notes.append("no $SYNTHS: every component placed at the origin")
    scale = 1.0
    if synths is not None and synths.SCALE is not None and synths.SCALE != 1.0:
        scale = synths.SCALE
        notes.append(f"SYNTHS SCALE {scale:g} applied to every length")
    metres = Quantity.LENGTH.si_factor(case.dim) * scale
    body = _body(case.get("BODY"), metres, notes)
    surfaces = {}
    for spec in _SURFACES:
        surface = _surface(case, spec, synths, metres, notes)
        if surface is not None:
            surfaces[surface.name] = surface
    controls = _controls(case, surfaces, metres, notes)
    if "vtail" in surfaces:
        notes.append("no rudder: DATCOM has no rudder namelist")
    cg = None
    if synths is not None and synths.XCG is not None:
        cg = (synths.XCG * metres, _given(synths, "ZCG", "CG height", notes) * metres)
    else:
        notes.append("no CG: the case gives no SYNTHS XCG")
    return Geometry(body=body, surfaces=tuple(surfaces.values()), controls=tuple(controls), cg=cg,
                    notes=tuple(notes))


def _overlaps(control: Control, others: Sequence[Control]) -> bool:
    sides = {"both": {"left", "right"}, "left": {"left"}, "right": {"right"}}
    return any(o.surface == control.surface and sides[o.side] & sides[control.side]
               and o.span_in < control.span_out and control.span_in < o.span_out for o in others)


def card_geometry(cases: Sequence) -> Geometry:
    """The geometry of a card's effective cases: that of the case with the most components (body, wing,
    tails, fin; the first of equals), with the control surfaces of every case whose surface has the same
    planform; the notes say which case each part comes from and what was left out."""
    if not cases:
        return Geometry(body=None, surfaces=(), cg=None, notes=("the card has no case",))
    base = max(cases, key=lambda c: (sum(name in c for name in _COMPONENTS), -c.number))
    geometry = geometry_of(base)
    notes = [f"body and surfaces of case {base.number}" + (f" ({base.caseid})" if base.caseid else ""),
             *geometry.notes]
    controls = list(geometry.controls)
    planform_of = {"wing": "WGPLNF", "htail": "HTPLNF"}
    for case in cases:
        if case is base or not ({"SYMFLP", "ASYFLP"} & set(case.namelists)):
            continue
        other = geometry_of(case)
        for control in other.controls:
            group = planform_of[control.surface]
            if case.get(group) != base.get(group) or geometry.surface(control.surface) is None:
                notes.append(f"{control.source}: {control.name} not drawn: its {SURFACE_WORDS[control.surface]} is "
                             f"not that of case {base.number}")
            elif any(c.name == control.name for c in controls) or _overlaps(control, controls):
                notes.append(f"{control.source}: {control.name} not drawn: it overlaps a control already drawn")
            else:
                controls.append(control)
                notes.append(f"{control.name} from {control.source}")
    return geometry.model_copy(update={"controls": tuple(controls), "notes": tuple(notes)})
