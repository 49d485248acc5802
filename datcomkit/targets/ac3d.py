"""The card's geometry (:mod:`datcomkit.aero.geometry`) as an AC3D model, the format FlightGear loads.

Objects, one ``OBJECT poly`` each, named so an animation file can address them: ``Fuselage``,
``Wing``, ``HorizontalTail``, ``VerticalTail``, ``VentralFin`` and, cut out of their surface where
the card gives them, ``Flap`` and ``Elevator`` (both sides in one object: a $SYMFLP deflects
symmetrically) and ``LeftAileron``/``RightAileron``.  There is never a ``Rudder``: DATCOM has no
rudder namelist.  A part the geometry lacks gives no object (a card without $BODY: no Fuselage).

Shapes: the body an ellipse of :data:`AROUND` points at every card station, a point where its
section is nil, closed at the ends; each lifting surface a closed thin solid, the symmetric NACA
4-digit thickness distribution at the surface's t/c (closed trailing edge) on :data:`CHORDWISE`
points per side of each section, capped at the root, the tip and the hinge lines.  Every polygon is
wound counter-clockwise seen from outside (the outward normal by the right-hand rule).

Frame and units: metres, DATCOM's axes (x aft from the card's origin, y starboard, z up) written in
AC3D's own axes, which are x aft, y up, z to port (so a file vertex is ``x, z, -y``), the frame the
AC3D editor shows and FlightGear's loader turns into its model frame (x aft, y right, z up).  The
origin stays the card's: the FlightGear model's offsets place it.  AC3D has no comments, so the
geometry's notes are not in the file.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from ..aero.geometry import Control, Geometry, Surface, Vector
from ..errors import EmitError
from .base import comment_text, environment

AROUND = 16  # points around each body station
CHORDWISE = 9  # points along each side of a section (cosine spaced)
CONTROL_CHORDWISE = 4  # the same on a control surface's own part, hinge to trailing edge
DIGITS = "%.6g"

SURFACE_OBJECTS = {"wing": "Wing", "htail": "HorizontalTail", "vtail": "VerticalTail", "vfin": "VentralFin"}
MATERIALS = (
    ("fuselage", (0.75, 0.75, 0.78)),
    ("lifting", (0.92, 0.92, 0.92)),
    ("tail", (0.85, 0.85, 0.88)),
    ("control", (0.85, 0.45, 0.15)),
)
_MATERIAL_OF = {  # object name -> its material's index in MATERIALS
    "Fuselage": 0, "Wing": 1, "HorizontalTail": 2, "VerticalTail": 2, "VentralFin": 2,
                "Flap": 3, "Elevator": 3, "LeftAileron": 3, "RightAileron": 3}
OBJECT_ORDER = ("Fuselage", "Wing", "Flap", "LeftAileron", "RightAileron", "HorizontalTail", "Elevator",
                "VerticalTail", "VentralFin")


class _Mesh:
    """Vertices and polygons (vertex indices) of one object, built a closed block at a time."""

    def __init__(self) -> None:
        self.vertices: list[Vector] = []
        self.faces: list[list[int]] = []

    def loft(self, rings: Sequence[Sequence[Vector]]) -> None:
        """A closed solid through ``rings`` (closed loops of equal size, or single points), capped at both ends
        unless the end is a point; its faces turned outward."""
        start = len(self.faces)
        index = []
        for ring in rings:
            index.append(list(range(len(self.vertices), len(self.vertices) + len(ring))))
            self.vertices.extend(ring)
        for a, b in zip(index, index[1:]):
            if len(a) == 1 and len(b) == 1:
                continue
            n = max(len(a), len(b))
            for k in range(n):
                k1 = (k + 1) % n
                quad = [a[k % len(a)], a[k1 % len(a)], b[k1 % len(b)], b[k % len(b)]]
                face = [v for i, v in enumerate(quad) if v not in quad[:i]]  # a point ring gives a triangle
                if len(face) >= 3:
                    self.faces.append(face)
        if len(index[0]) >= 3:
            self.faces.append(list(reversed(index[0])))
        if len(index[-1]) >= 3:
            self.faces.append(list(index[-1]))
        if _volume(self.vertices, self.faces[start:]) < 0.0:
            self.faces[start:] = [list(reversed(face)) for face in self.faces[start:]]


def _volume(vertices: Sequence[Vector], faces: Sequence[Sequence[int]]) -> float:
    """The signed volume enclosed by ``faces`` (positive when they are wound outward), by the divergence theorem."""
    total = 0.0
    for face in faces:
        x0, y0, z0 = vertices[face[0]]
        for i in range(1, len(face) - 1):
            x1, y1, z1 = vertices[face[i]]
            x2, y2, z2 = vertices[face[i + 1]]
            total += x0 * (y1 * z2 - z1 * y2) - y0 * (x1 * z2 - z1 * x2) + z0 * (x1 * y2 - y1 * x2)
    return total / 6.0


def half_thickness(fraction: float, thickness: float) -> float:
    """The NACA 4-digit symmetric half-thickness [fraction of the chord] at chord ``fraction``, closed trailing
    edge (the last coefficient -0.1036), of a section of thickness ratio ``thickness``."""
    if fraction <= 0.0 or fraction >= 1.0:
        return 0.0
    f = fraction
    return 5.0 * thickness * (0.2969 * math.sqrt(f) - 0.1260 * f - 0.3516 * f ** 2 + 0.2843 * f ** 3 - 0.1036 * f ** 4)


def _fractions(f0: float, f1: float, count: int) -> list[float]:
    """``count`` chord fractions from ``f0`` to ``f1``, cosine spaced (dense at both ends)."""
    return [f0 + (f1 - f0) * (1.0 - math.cos(math.pi * k / (count - 1))) / 2.0 for k in range(count)]


def _ring(surface: Surface, station: float, f0: float, f1: float, count: int, port: bool) -> list[Vector]:
    """The section loop at ``station`` between chord fractions ``f0`` and ``f1``: upper side leading edge to
    trailing edge, then the lower side back, no point twice."""
    section = surface.section_at(station)
    normal = surface.normal_at(station)
    fractions = _fractions(f0, f1, count)
    upper = [surface.point(section, normal, f, half_thickness(f, surface.thickness) * section.chord)
             for f in fractions]
    lower = [surface.point(section, normal, f, -half_thickness(f, surface.thickness) * section.chord)
             for f in reversed(fractions) if 0.0 < f < 1.0]
    ring = upper + lower
    return [(x, -y, z) for x, y, z in ring] if port else ring


def _surface_meshes(surface: Surface, controls: Sequence[Control], meshes: dict[str, _Mesh]) -> None:
    """The surface's blocks (both sides when mirrored) into ``meshes``: its own object, its controls' objects."""
    own = meshes.setdefault(SURFACE_OBJECTS[surface.name], _Mesh())
    sides = ((False, "right"), (True, "left")) if surface.mirrored else ((False, "right"),)
    for port, side in sides:
        mine = [c for c in controls if c.surface == surface.name and c.side in ("both", side)]
        breaks = sorted({*surface.stations(), *(c.span_in for c in mine), *(c.span_out for c in mine)})
        breaks = [b for b in breaks if 0.0 <= b <= surface.span_tip()]
        groups: list[tuple[Control | None, list[float]]] = []
        for a, b in zip(breaks, breaks[1:]):
            middle = (a + b) / 2.0
            control = next((c for c in mine if c.span_in <= middle <= c.span_out), None)
            if groups and groups[-1][0] is control:
                groups[-1][1].append(b)
            else:
                groups.append((control, [a, b]))
        for control, stations in groups:
            if control is None:
                own.loft([_ring(surface, s, 0.0, 1.0, CHORDWISE, port) for s in stations])
                continue
            own.loft([_ring(surface, s, 0.0, control.hinge_at(surface, s), CHORDWISE, port) for s in stations])
            meshes.setdefault(control.name, _Mesh()).loft(
                [_ring(surface, s, control.hinge_at(surface, s), 1.0, CONTROL_CHORDWISE, port)
                 for s in stations])


def _body_mesh(geometry: Geometry) -> _Mesh:
    body = geometry.body
    rings = []
    for x, r, zc, h in zip(body.x, body.radius, body.z_center, body.half_height):
        if r <= 0.0 and h <= 0.0:
            rings.append([(x, 0.0, zc)])
        else:
            rings.append([(x, r * math.cos(2.0 * math.pi * k / AROUND), zc + h * math.sin(2.0 * math.pi * k / AROUND))
                          for k in range(AROUND)])
    mesh = _Mesh()
    mesh.loft(rings)
    return mesh


def meshes(geometry: Geometry) -> dict[str, tuple[list[Vector], list[list[int]]]]:
    """``{object name: (vertices [m, DATCOM's axes], polygons as vertex indices)}`` in :data:`OBJECT_ORDER`."""
    built: dict[str, _Mesh] = {}
    if geometry.body is not None:
        built["Fuselage"] = _body_mesh(geometry)
    for surface in geometry.surfaces:
        _surface_meshes(surface, geometry.controls, built)
    return {name: (built[name].vertices, built[name].faces) for name in OBJECT_ORDER if name in built}


def _number(value: float) -> str:
    # rounded to the nanometre first: sin(pi) and friends print as 0, not 1.2e-16; + 0.0: no "-0"
    return DIGITS % (round(value, 9) + 0.0)


def emit_ac3d(geometry: Geometry, name: str, banner: Sequence[str] = ()) -> str:
    """The AC3D text of ``geometry`` (module docstring); ``name`` names the world object, whose ``data`` block holds
    the ``banner`` lines (AC3D has no comments).  EmitError when the geometry has no part to draw."""
    objects = []
    for object_name, (vertices, faces) in meshes(geometry).items():
        objects.append({
            "name": object_name,
            "material": _MATERIAL_OF[object_name],
            "vertices": [" ".join(_number(v) for v in (x, z, -y)) for x, y, z in vertices],
            "surfaces": faces,
        })
    if not objects:
        raise EmitError(f"{name}: the card describes no body or lifting surface to draw")
    materials = [{"name": m, "rgb": " ".join(_number(c) for c in rgb),
                  "amb": " ".join(_number(0.3 * c) for c in rgb)} for m, rgb in MATERIALS]
    template = environment().get_template("ac3d/model.ac.j2")
    data = "\n".join(comment_text(line) for line in banner)
    return template.render(name=comment_text(name).replace('"', "'"), materials=materials, objects=objects,
                           data=data)
