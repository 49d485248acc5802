"""The landing gear and the structural contact points of the JSBSim aircraft, placed from the card's geometry.

Places are in DATCOM's axes [m] (the card's origin, x aft, z up, y to starboard), the frame of
:mod:`datcomkit.aero.geometry`; forces in N, springs in N/m, dampers in N s/m.

**Where the wheels go** (a tricycle, unless the airframe file's ``[gear]`` says otherwise; every place the
file gives is kept, the rest follows from it and the geometry):

* the ground line: below the lowest point of the airframe (body, wings, tails) by a clearance of 30 % of
  the body's largest radius (5 % of the span without a body), lowered until the tail clears the ground at
  a rotation of :data:`ROTATION` (12 deg) about the main wheels;
* the main wheels: :data:`TIP_BACK` (15 deg) aft of the CG seen from the contact, x_m = x_cg + h tan 15 deg
  (h the CG's height above the ground), the usual rule that keeps a tricycle from sitting on its tail;
* the nose wheel: 12 % of the body's length aft of its nose (its share of the weight is then
  (x_m - x_cg) / (x_m - x_n), 5-20 % for usual layouts);
* the half-track: the turnover angle (the CG's height over its distance to the line through the nose and a
  main wheel) at most :data:`TURNOVER` (55 deg), and the main wheels outside the body (1.1 of its radius);
* a taildragger: the main wheels 15 deg ahead of the CG, the tail wheel at 95 % of the body's length,
  raised so that the aircraft sits at :data:`THREE_POINT` (11 deg) nose up on its three wheels, the ground line
  lowered until the body aft of the main wheels clears that attitude's ground by the clearance.

**Legs.**  Each wheel carries its static share of the weight (the moment balance about the CG); its spring
is that share over the leg's static compression (given, else 8 % of the CG's height: ~0.1 m for a light
aircraft), its damper ``damping_ratio`` (0.6) of critical for the mass it carries, c = 2 zeta sqrt(k m).
A wheel's place is its uncompressed contact, one static compression below the ground line, so that the
aircraft at rest sits on the line.  Main wheels brake (groups LEFT, RIGHT: ``fcs/left-brake-cmd-norm``,
``fcs/right-brake-cmd-norm``); the nose or tail wheel steers (``fcs/steer-cmd-norm``, +-:data:`STEER`).

**Structure.**  The nose, the tail cone's underside, the wing tips and the fin's top are STRUCTURE contacts,
stiff (1 cm under the whole weight) and damped, so that a crash is a contact and not a fall through the ground.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from ..base import Frozen
from ..derive.airframe import Gear
from .cases import CompileError

TIP_BACK = math.radians(15.0)
ROTATION = math.radians(12.0)
TURNOVER = math.radians(55.0)
THREE_POINT = math.radians(11.0)
STEER = math.radians(30.0)
NOSE_FRACTION = 0.12  # of the body's length, aft of its nose
TAIL_FRACTION = 0.95
COMPRESSION_FRACTION = 0.08  # of the CG's height: the default static compression of a leg
STRUCTURE_DEFLECTION = 0.01  # m under the whole weight


class Contact(Frozen):
    """One contact point: a wheel (``kind`` "BOGEY") or a structural point; place [m], spring [N/m], damper
    [N s/m], ``brake`` JSBSim's brake group, ``steer`` the largest steering angle [rad] (0: none)."""

    name: str
    kind: Literal["BOGEY", "STRUCTURE"]
    x: float
    y: float
    z: float
    spring: float
    damping: float
    static_friction: float
    dynamic_friction: float
    rolling_friction: float
    brake: Literal["LEFT", "RIGHT", "NOSE", "TAIL", "NONE"] = "NONE"
    steer: float = 0.0
    load: float = 0.0  # N: the wheel's static share of the weight (0 for a structural point)


class GearLayout(Frozen):
    """The aircraft's contact points, its ground line [m] (z of the ground under the aircraft at rest), how it
    leaves the ground (``launch``: None for a take-off run) and where each choice came from."""

    kind: Literal["tricycle", "taildragger", "none"]
    contacts: tuple[Contact, ...]
    ground_z: float
    launch: Literal["hand", "catapult"] | None = None
    launch_speed: float | None = None  # m/s; None: the trim airspeed
    placed: bool = False  # a wheel's place or the ground line taken from the rule (not all given in [gear])
    notes: tuple[str, ...] = ()

    @property
    def wheels(self) -> tuple[Contact, ...]:
        return tuple(c for c in self.contacts if c.kind == "BOGEY")


def gear_layout(geometry, gear: Gear | None, mass: float, g: float, cg: tuple[float, float]) -> GearLayout:
    """The contact points of an aircraft of ``mass`` [kg] under gravity ``g`` [m/s^2] with its CG at ``cg``
    (x, z) [m], from ``geometry`` (:class:`datcomkit.aero.geometry.Geometry`, or None) and the airframe file's
    ``gear`` (None: a tricycle placed from the geometry).  CompileError when a wheel cannot be placed."""
    gear = gear if gear is not None else Gear()
    outline = _Outline.of(geometry, cg)
    weight = mass * g
    notes: list[str] = []
    if gear.kind == "none":
        ground = gear.ground_z if gear.ground_z is not None else outline.lowest - outline.clearance
        notes.append(f"no landing gear ({gear.launch or 'launched'}): structural contact points only")
        return GearLayout(kind="none", contacts=_structure(outline, weight, g, gear.damping_ratio), ground_z=ground,
                          launch=gear.launch or "hand", launch_speed=gear.launch_speed, notes=tuple(notes))
    if outline.length <= 0.0 and (gear.main_x is None or gear.ground_z is None
                                  or (gear.nose_x if gear.kind == "tricycle" else gear.tail_x) is None):
        raise CompileError("the landing gear cannot be placed: the card has no body; give main_x_m, ground_z_m and "
                           f"{'nose_x_m' if gear.kind == 'tricycle' else 'tail_x_m'} in the airframe file's [gear], "
                           'or type = "none"')
    xcg, zcg = cg
    ground = gear.ground_z
    if ground is None:
        ground = outline.lowest - outline.clearance
        notes.append(f"ground line: {outline.clearance:.3f} m below the airframe's lowest point (z {ground:.3f} m)")
    if not zcg - ground > 0.0:  # before any wheel is placed from the CG's height
        raise CompileError(f"the ground line (z {ground:.3f} m) must be below the CG (z {zcg:.3f} m): give "
                           "ground_z_m in the airframe file's [gear]")
    if gear.kind == "tricycle":
        for _ in range(3):  # the main wheels move aft as the ground goes down, which the tail then needs
            main_x = gear.main_x if gear.main_x is not None else xcg + (zcg - ground) * math.tan(TIP_BACK)
            if gear.ground_z is not None:
                break
            lowered = min([ground] + [z - (x - main_x) * math.tan(ROTATION) for x, z in outline.underside
                                      if x > main_x])
            if lowered >= ground - 1e-9:
                break
            ground = lowered
        if gear.main_x is None:
            notes.append(f"main wheels at x {main_x:.3f} m: {math.degrees(TIP_BACK):g} deg aft of the CG")
        if gear.ground_z is None and ground < outline.lowest - outline.clearance - 1e-9:
            notes.append(f"ground line lowered to z {ground:.3f} m: the tail clears the ground at "
                         f"{math.degrees(ROTATION):g} deg of rotation")
        other_x = gear.nose_x if gear.nose_x is not None else outline.nose + NOSE_FRACTION * outline.length
        if gear.nose_x is None:
            notes.append(f"nose wheel at x {other_x:.3f} m: {NOSE_FRACTION:.0%} of the body's length aft of its nose")
        if not other_x < xcg < main_x:
            raise CompileError(f"the CG (x {xcg:.3f} m) must lie between the nose wheel (x {other_x:.3f} m) and the "
                               f"main wheels (x {main_x:.3f} m): move them in the airframe file's [gear]")
        other_z = ground
    else:
        other_x = gear.tail_x if gear.tail_x is not None else outline.nose + TAIL_FRACTION * outline.length
        for _ in range(3):  # the body aft of the main wheels stays above the three-point line (the mains move
            main_x = gear.main_x if gear.main_x is not None else xcg - (zcg - ground) * math.tan(TIP_BACK)
            if gear.ground_z is not None:  # forward as the ground goes down)
                break
            lowered = min([ground] + [z - (x - main_x) * math.tan(THREE_POINT) - outline.clearance
                                      for x, z in outline.underside if x > main_x])
            if lowered >= ground - 1e-9:
                break
            ground = lowered
        if gear.ground_z is None and ground < outline.lowest - outline.clearance - 1e-9:
            notes.append(f"ground line lowered to z {ground:.3f} m: the tail cone clears the three-point line")
        if gear.main_x is None:
            notes.append(f"main wheels at x {main_x:.3f} m: {math.degrees(TIP_BACK):g} deg ahead of the CG")
        if gear.tail_x is None:
            notes.append(f"tail wheel at x {other_x:.3f} m: {TAIL_FRACTION:.0%} of the body's length aft of its nose")
        if not main_x < xcg < other_x:
            raise CompileError(f"the CG (x {xcg:.3f} m) must lie between the main wheels (x {main_x:.3f} m) and the "
                               f"tail wheel (x {other_x:.3f} m): move them in the airframe file's [gear]")
        other_z = ground + (other_x - main_x) * math.tan(THREE_POINT)  # the tail wheel is higher: three-point attitude
        notes.append(f"taildragger: sits {math.degrees(THREE_POINT):g} deg nose up on its three wheels")
    height = zcg - ground  # positive: checked above, and the ground only goes lower since
    # The share of the weight on the nose or tail wheel: the moment balance about the CG, with the lever arms
    # along the ground at the attitude the aircraft rests at (level, or the three-point attitude).
    rest = 0.0 if gear.kind == "tricycle" else THREE_POINT
    arm_main = (main_x - xcg) * math.cos(rest) + (ground - zcg) * math.sin(rest)
    arm_other = (other_x - xcg) * math.cos(rest) + (other_z - zcg) * math.sin(rest)
    share = abs(arm_main) / abs(arm_main - arm_other)
    half_track = gear.main_y if gear.main_y is not None else _half_track(outline, xcg, other_x, main_x, height)
    if gear.main_y is None:
        notes.append(f"main wheels {half_track:.3f} m either side: a turnover angle of at most "
                     f"{math.degrees(TURNOVER):g} deg, outside the body")
    compression = gear.static_compression if gear.static_compression is not None else COMPRESSION_FRACTION * height
    if gear.static_compression is None:
        notes.append(f"legs compress {compression:.3f} m at rest ({COMPRESSION_FRACTION:.0%} of the CG's height)")
    first = "NOSE" if gear.kind == "tricycle" else "TAIL"
    wheels = [(first, other_x, 0.0, other_z, share * weight, first),
              ("LEFT_MAIN", main_x, -half_track, ground, (1 - share) * weight / 2, "LEFT"),
              ("RIGHT_MAIN", main_x, half_track, ground, (1 - share) * weight / 2, "RIGHT")]
    contacts = []
    for name, x, y, z, load, group in wheels:
        spring = load / compression
        contacts.append(Contact(name=name, kind="BOGEY", x=x, y=y, z=z - compression, spring=spring,
                                damping=2.0 * gear.damping_ratio * math.sqrt(spring * load / g),
                                static_friction=0.8, dynamic_friction=0.5, rolling_friction=0.02,
                                brake="NONE" if group == first else group, steer=STEER if group == first else 0.0,
                                load=load))
    given = (gear.main_x, gear.main_y, gear.ground_z, gear.nose_x if gear.kind == "tricycle" else gear.tail_x)
    return GearLayout(kind=gear.kind, contacts=tuple(contacts) + _structure(outline, weight, g, gear.damping_ratio),
                      ground_z=ground, notes=tuple(notes), placed=any(value is None for value in given))


def _half_track(outline: _Outline, xcg: float, other_x: float, main_x: float, height: float) -> float:
    """The half-track that makes the turnover angle :data:`TURNOVER`, the main wheels outside the body."""
    a, span = abs(xcg - other_x), abs(main_x - other_x)  # the CG and the main wheels from the nose (tail) wheel
    d = height / math.tan(TURNOVER)  # the CG's least distance to the line through the nose and a main wheel
    needed = d * span / math.sqrt(a * a - d * d) if a > d else 0.5 * span
    return max(needed, 1.1 * outline.radius_at(main_x))


def _structure(outline: _Outline, weight: float, g: float, damping_ratio: float) -> tuple[Contact, ...]:
    spring = weight / STRUCTURE_DEFLECTION
    damping = 2.0 * damping_ratio * math.sqrt(spring * weight / g)
    return tuple(Contact(name=name, kind="STRUCTURE", x=x, y=y, z=z, spring=spring, damping=damping,
                         static_friction=1.0, dynamic_friction=0.8, rolling_friction=0.8)
                 for name, (x, y, z) in outline.hard_points.items())


@dataclass(frozen=True)
class _Outline:
    """What the placement needs of the geometry: the body's nose, length, underside and radius, the lowest point,
    the hard points (nose, tail, wing tips, fin top) and the clearance kept under the lowest point."""

    nose: float
    length: float
    underside: list[tuple[float, float]]
    radii: list[tuple[float, float]]
    lowest: float
    hard_points: dict[str, tuple[float, float, float]]
    clearance: float

    def radius_at(self, x: float) -> float:
        """The body's half-width [m] at ``x``, linear between its stations, 0 off the body."""
        if not self.radii:
            return 0.0
        xs, rs = zip(*self.radii)
        return float(np.interp(x, xs, rs, left=0.0, right=0.0))

    @classmethod
    def of(cls, geometry, cg: tuple[float, float]) -> _Outline:
        body = getattr(geometry, "body", None)
        underside: list[tuple[float, float]] = []
        radii: list[tuple[float, float]] = []
        hard: dict[str, tuple[float, float, float]] = {}
        nose = length = 0.0
        lowest = cg[1]
        if body is not None and len(body.x) >= 2:
            nose, length = body.x[0], body.x[-1] - body.x[0]
            underside = [(x, zc - r) for x, r, zc in zip(body.x, body.radius, body.z_center)]
            radii = list(zip(body.x, body.radius))
            lowest = min(z for _, z in underside)
            hard["NOSE_CONTACT"] = (body.x[0], 0.0, body.z_center[0])
            hard["TAIL_CONTACT"] = (body.x[-1], 0.0, body.z_center[-1] - body.radius[-1])
        span = 0.0
        for surface in getattr(geometry, "surfaces", ()):
            points = [(s.x_le + part * s.chord, s.y, s.z) for s in surface.sections for part in (0.0, 1.0)]
            lowest = min([lowest] + [z for _, _, z in points])
            tip = surface.sections[-1]
            middle = (tip.x_le + 0.5 * tip.chord, tip.y, tip.z)
            if surface.name == "wing":
                span = max(span, 2.0 * abs(tip.y))
                hard["LEFT_WING_TIP"] = (middle[0], -abs(middle[1]), middle[2])
                hard["RIGHT_WING_TIP"] = (middle[0], abs(middle[1]), middle[2])
            elif surface.name == "vtail":
                hard["FIN_TOP"] = middle
        largest = max((r for _, r in radii), default=0.0)
        clearance = 0.3 * largest if largest > 0.0 else 0.05 * span
        return cls(nose, length, underside, radii, lowest, hard, clearance)
