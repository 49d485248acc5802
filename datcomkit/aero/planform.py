"""The wing's mean aerodynamic chord, from the card's theoretical planform ($WGPLNF, $SYNTHS XW).

The theoretical panel runs from the centreline (chord CHRDR) to the tip (CHRDTP) at the semi-span
SSPN; a cranked wing (SSPNOP > 0) has an inboard panel to the break (chord CHRDBP, at SSPN -
SSPNOP) and an outboard one.  Each panel is a trapezoid whose sweep SAVSI (SAVSO outboard) is
measured at the chord fraction CHSTAT, so its leading edge sweeps by
tan L_le = tan L + CHSTAT (c_in - c_out) / span.  Per panel, with the taper of chords c_in,
c_out over the span s::

    area     A    = s (c_in + c_out) / 2
    MAC      c    = 2/3 (c_in^2 + c_in c_out + c_out^2) / (c_in + c_out)    (= int c^2 dy / A)
    station  y    = s/3 (c_in + 2 c_out) / (c_in + c_out)                   (of the panel's MAC)

and the wing's MAC is int c^2 dy / int c dy = sum A c / sum A; its leading edge and spanwise
station are the panels' area-weighted ones.  x is DATCOM's (aft, from the card's origin), the
wing's apex at XW.  DATCOM prints the same quantities on its PART pages (WING TOTAL
THEORITICAL: MAC, and X(MAC) at the MAC's quarter chord), which the tests compare.
"""

from __future__ import annotations

import math

from ..base import Frozen
from ..units import LengthUnit, Quantity


class MeanChord(Frozen):
    """The wing's mean aerodynamic chord [m], its leading edge x [m] (DATCOM's axes: aft, from the card's
    origin), its spanwise station [m] and the theoretical wing's area [m^2] (both halves)."""

    mac: float
    x_le: float
    y: float
    area: float
    provenance: str


def panels(wing) -> list[tuple[float, float, float, float]] | None:
    """(c_in, c_out, span, sweep at CHSTAT [rad]) of each panel of a planform group ($WGPLNF, $HTPLNF,
    $VTPLNF, $VFPLNF), inboard first, lengths in the card's unit; None when a value is missing."""
    root, tip, semi = wing.CHRDR, wing.CHRDTP, wing.SSPN
    if root is None or tip is None or semi is None or not (root > 0 and tip >= 0 and semi > 0):
        return None
    inner_sweep = math.radians(wing.SAVSI or 0.0)
    outboard = wing.SSPNOP or 0.0
    if outboard > 0.0 and wing.CHRDBP is not None and outboard < semi:
        outer_sweep = math.radians(wing.SAVSO if wing.SAVSO is not None else (wing.SAVSI or 0.0))
        return [(root, wing.CHRDBP, semi - outboard, inner_sweep), (wing.CHRDBP, tip, outboard, outer_sweep)]
    return [(root, tip, semi, inner_sweep)]


def mean_chord(effective) -> MeanChord | None:
    """The MAC of the wing of an effective case (the module docstring), or None without a usable $WGPLNF."""
    wing = effective.get("WGPLNF") if effective is not None else None
    pieces = panels(wing) if wing is not None else None
    if pieces is None:
        return None
    synths = effective.get("SYNTHS")
    apex = synths.XW if synths is not None and synths.XW is not None else 0.0
    station = wing.CHSTAT or 0.0
    x_root, y_root = apex, 0.0
    areas, chords, leading_edges, stations = [], [], [], []
    for c_in, c_out, span, sweep in pieces:
        tan_le = math.tan(sweep) + station * (c_in - c_out) / span
        area = span * (c_in + c_out) / 2.0
        y = span / 3.0 * (c_in + 2.0 * c_out) / (c_in + c_out)
        areas.append(area)
        chords.append(2.0 / 3.0 * (c_in * c_in + c_in * c_out + c_out * c_out) / (c_in + c_out))
        leading_edges.append(x_root + y * tan_le)
        stations.append(y_root + y)
        x_root, y_root = x_root + span * tan_le, y_root + span
    total = sum(areas)
    metres = Quantity.LENGTH.si_factor(LengthUnit(effective.dim.value))
    kind = "cranked" if len(pieces) == 2 else "straight-tapered"
    return MeanChord(mac=sum(a * c for a, c in zip(areas, chords)) / total * metres,
                     x_le=sum(a * x for a, x in zip(areas, leading_edges)) / total * metres,
                     y=sum(a * y for a, y in zip(areas, stations)) / total * metres,
                     area=2.0 * total * metres * metres,
                     provenance=f"the card's $WGPLNF ({kind} theoretical planform) and $SYNTHS XW")
