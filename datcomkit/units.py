"""DATCOM's unit systems and the one place where its quantities become SI.

A card's ``DIM`` card chooses the unit of every dimensional input (``FT`` by
default); angles are always degrees on a card, and ``DERIV`` only changes how
the printed derivatives are expressed (per degree by default).  Each namelist
variable is tagged with a :class:`Quantity` class, and :meth:`Quantity.unit`
and :meth:`Quantity.to_si` turn the class plus the card's ``DIM`` into a unit
label and an SI value (metre, square metre, m/s, pascal, kelvin, newton,
radian, second).

The factors follow DATCOM's own CONV routine, including its literal quirks:
surface roughness is in inches under ``DIM FT``/``IN`` and in centimetres
under ``DIM M``/``CM``; the Reynolds number per unit length is per foot under
``FT``/``IN`` and per metre under ``M``/``CM``.
"""

from __future__ import annotations

import math
from enum import Enum

FOOT = 0.3048  # m, exact
INCH = 0.0254  # m, exact
POUND_MASS = 0.45359237  # kg, exact
STANDARD_GRAVITY = 9.80665  # m/s^2, exact (defines the pound-force and the slug)
POUND_FORCE = 4.4482216152605  # N, exact (lbf = 0.45359237 kg x 9.80665 m/s^2)
RANKINE = 5.0 / 9.0  # K per degree Rankine
KNOT = 1852.0 / 3600.0  # m/s, exact (the international nautical mile per hour)


class LengthUnit(str, Enum):
    """The unit system a ``DIM`` card selects."""

    FT = "FT"
    IN = "IN"
    M = "M"
    CM = "CM"

    @property
    def metres(self) -> float:
        """Length of one unit in metres."""
        return _METRES[self]

    @property
    def is_metric(self) -> bool:
        """True for ``DIM M`` and ``DIM CM`` (forces in N, temperatures in K)."""
        return self in (LengthUnit.M, LengthUnit.CM)


_METRES = {LengthUnit.FT: FOOT, LengthUnit.IN: INCH, LengthUnit.M: 1.0, LengthUnit.CM: 0.01}
_LENGTH_LABEL = {LengthUnit.FT: "ft", LengthUnit.IN: "in", LengthUnit.M: "m", LengthUnit.CM: "cm"}


class AngleUnit(str, Enum):
    """The angle unit a ``DERIV`` card selects for printed derivatives."""

    DEG = "DEG"
    RAD = "RAD"

    @property
    def radians(self) -> float:
        """Size of one unit in radians."""
        return math.pi / 180.0 if self is AngleUnit.DEG else 1.0


class Quantity(str, Enum):
    """The physical class of a namelist variable, as DATCOM's CONV routine treats it."""

    NONE = "-"
    LENGTH = "L"
    AREA = "L2"
    SPEED = "L/T"
    PRESSURE = "P"
    TEMPERATURE = "Temp"
    FORCE = "F"
    PER_LENGTH = "1/L"
    REYNOLDS_PER_LENGTH = "Re/L"
    ROUGHNESS = "rough"
    ANGLE = "deg"
    PER_ANGLE = "1/deg"
    TIME = "s"
    CHORD_FRACTION = "frac c"
    CHORD_PERCENT = "% c"

    def unit(self, dim: LengthUnit = LengthUnit.FT) -> str:
        """The unit label of this quantity on a card written under ``DIM dim``."""
        length = _LENGTH_LABEL[dim]
        labels = {
            Quantity.NONE: "-",
            Quantity.LENGTH: length,
            Quantity.AREA: f"{length}^2",
            Quantity.SPEED: f"{length}/s",
            Quantity.PRESSURE: "N/m^2" if dim is LengthUnit.M else (
                "N/cm^2" if dim is LengthUnit.CM else f"lb/{length}^2"),
            Quantity.TEMPERATURE: "K" if dim.is_metric else "degR",
            Quantity.FORCE: "N" if dim.is_metric else "lb",
            Quantity.PER_LENGTH: f"1/{length}",
            Quantity.REYNOLDS_PER_LENGTH: "1/m" if dim.is_metric else "1/ft",
            Quantity.ROUGHNESS: "cm" if dim.is_metric else "in",
            Quantity.ANGLE: "deg",
            Quantity.PER_ANGLE: "1/deg",
            Quantity.TIME: "s",
            Quantity.CHORD_FRACTION: "frac. of chord",
            Quantity.CHORD_PERCENT: "% of chord",
        }
        return labels[self]

    def si_unit(self) -> str:
        """The SI unit label :meth:`to_si` converts to."""
        return _SI_LABEL[self]

    def si_factor(self, dim: LengthUnit = LengthUnit.FT) -> float:
        """Multiplier from the card unit under ``DIM dim`` to :meth:`si_unit`."""
        m = dim.metres
        if self is Quantity.LENGTH or self is Quantity.SPEED:
            return m
        if self is Quantity.AREA:
            return m * m
        if self is Quantity.PER_LENGTH:
            return 1.0 / m
        if self is Quantity.PRESSURE:
            force = 1.0 if dim.is_metric else POUND_FORCE
            return force / (m * m)
        if self is Quantity.TEMPERATURE:
            return 1.0 if dim.is_metric else RANKINE
        if self is Quantity.FORCE:
            return 1.0 if dim.is_metric else POUND_FORCE
        if self is Quantity.REYNOLDS_PER_LENGTH:
            return 1.0 if dim.is_metric else 1.0 / FOOT
        if self is Quantity.ROUGHNESS:
            return 0.01 if dim.is_metric else INCH
        if self is Quantity.ANGLE:
            return math.pi / 180.0
        if self is Quantity.PER_ANGLE:
            return 180.0 / math.pi
        return 1.0

    def to_si(self, value: float, dim: LengthUnit = LengthUnit.FT) -> float:
        """Convert ``value`` from the card unit under ``DIM dim`` to SI (and radians)."""
        return value * self.si_factor(dim)


_SI_LABEL = {
    Quantity.NONE: "-",
    Quantity.LENGTH: "m",
    Quantity.AREA: "m^2",
    Quantity.SPEED: "m/s",
    Quantity.PRESSURE: "Pa",
    Quantity.TEMPERATURE: "K",
    Quantity.FORCE: "N",
    Quantity.PER_LENGTH: "1/m",
    Quantity.REYNOLDS_PER_LENGTH: "1/m",
    Quantity.ROUGHNESS: "m",
    Quantity.ANGLE: "rad",
    Quantity.PER_ANGLE: "1/rad",
    Quantity.TIME: "s",
    Quantity.CHORD_FRACTION: "frac. of chord",
    Quantity.CHORD_PERCENT: "% of chord",
}


# ---- units as DATCOM prints them in its output ---------------------------------------

_DEGREE = math.pi / 180.0

# Printed unit text (as in the flight-condition block and the table headers) -> (SI unit, factor).
PRINTED_UNITS: dict[str, tuple[str, float]] = {
    "": ("-", 1.0),
    "-": ("-", 1.0),
    "FT": ("m", FOOT), "IN": ("m", INCH), "M": ("m", 1.0), "CM": ("m", 0.01),
    "FT/SEC": ("m/s", FOOT), "IN/SEC": ("m/s", INCH), "M/SEC": ("m/s", 1.0), "CM/SEC": ("m/s", 0.01),
    "FT**2": ("m^2", FOOT ** 2), "IN**2": ("m^2", INCH ** 2), "M**2": ("m^2", 1.0),
    "CM**2": ("m^2", 1e-4),
    "LB/FT**2": ("Pa", POUND_FORCE / FOOT ** 2), "LB/IN**2": ("Pa", POUND_FORCE / INCH ** 2),
    "N/ M**2": ("Pa", 1.0),
    # Under DIM CM DATCOM labels the pressure N/CM**2 but prints N/m^2 (ux6: 1.0132E+05 at 67 cm).
    "N/CM**2": ("Pa", 1.0),
    "DEG R": ("K", RANKINE), "DEG K": ("K", 1.0),
    "1/FT": ("1/m", 1.0 / FOOT), "1/ M": ("1/m", 1.0),
    "deg": ("rad", _DEGREE), "rad": ("rad", 1.0),
    "1/deg": ("1/rad", 1.0 / _DEGREE), "1/rad": ("1/rad", 1.0),
}


def printed_to_si(unit: str) -> tuple[str, float]:
    """(SI unit, factor) for a unit as DATCOM prints it in its output (``"LB/FT**2"``, ``"1/deg"``).

    Raises KeyError for a unit DATCOM does not print.
    """
    return PRINTED_UNITS[" ".join(unit.split())]


# UDUNITS spellings (the units attribute of netCDF/CF files) of the labels DATCOM prints and the card's
# quantities use; a label not listed is written as it is.
_UDUNITS = {"-": "1", "deg": "degree", "1/deg": "degree-1", "1/rad": "radian-1", "FT": "ft", "M": "m",
            "CM": "cm", "IN": "in", "ft": "ft", "m": "m", "cm": "cm", "in": "in"}


def udunits(label: str) -> str:
    """``label`` (a printed unit, ``"1/deg"``, or a card quantity's, ``"ft"``) as UDUNITS spells it."""
    return _UDUNITS.get(label, label)
