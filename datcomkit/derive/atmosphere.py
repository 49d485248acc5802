"""The U.S. Standard Atmosphere 1976 from -5 km to 86 km geometric altitude, SI units.

Computed from the standard's defining constants (NOAA/NASA/USAF, *U.S. Standard Atmosphere,
1976*, Part 1): sea level 288.15 K and 101325 Pa; seven layers linear in the molecular-scale
temperature TM over geopotential height H, with bases at H = 0, 11, 20, 32, 47, 51, 71 km' and
lapse rates -6.5, 0, +1, +2.8, 0, -2.8, -2.0 K/km' up to 84.852 km' (86 km geometric);
g0 = 9.80665 m/s^2, R* = 8.31432 J/(mol K), M0 = 28.9644 kg/kmol (so R = R*/M0 =
287.0531 J/(kg K)), and H = r0 z / (r0 + z) with r0 = 6356766 m. The pressure is the
hydrostatic equation integrated over each layer: P = Pb (Tb / TM)^(g0 M0 / (R* L)) where the
lapse rate L is not zero, P = Pb exp(-g0 M0 (H - Hb) / (R* Tb)) where it is; the density
rho = P M0 / (R* TM). Below 0 m the first layer goes on, as the standard's tables do, to -5 km.
``tests/test_atmosphere.py`` checks this against the standard's published Table I.

The altitude is **geometric**, like DATCOM's ``ALT``: DATCOM's subroutine ``ATMOS``
(``atmos.f``, called from ``check.f`` for each ALT of FLTCON) takes the geometric altitude Z in
feet and converts it to the geopotential H = R0 Z / (R0 + Z) itself. Its atmosphere is the U.S.
Standard Atmosphere 1962, which has the same sea level, constants and layers as the 1976 one
below 51 km' (its fifth layer is isothermal to 52 km', the mesosphere's lapse rates differ
above), so below about 51 km the two agree; ATMOS's earth radius (R0 = 20890855 ft =
6367533 m, not the standard's r0) moves H by under 1 m there. The pressures and temperatures
DATCOM printed in the corpus (0 to 27.4 km) agree with this module's to 6e-5 and 4e-6 (its base
heights in whole feet, its own base pressures, its five printed figures; ``tests/test_atmosphere.py``).

Between 80 and 86 km the standard's text lets the mean molecular weight M fall below M0 (its
Table 8: M/M0 = 0.999579 at 86 km), so that the kinetic temperature T = TM M / M0 is up to
0.042 % below TM and meets the isothermal layer above 86 km (186.87 K); its tables print TM
below 86 km (188.893 K at 85 km) and T from 86 km. :func:`isa` returns the molecular-scale
temperature TM, the one that makes ``p / (GAS_CONSTANT * T)`` the density and
``speed_of_sound(T)`` the standard's speed of sound (both are written with TM and M0);
:func:`kinetic_temperature` gives T. The two are equal below 80 km.
"""

from __future__ import annotations

import math

from ..errors import DatcomError
from ..units import STANDARD_GRAVITY

SEA_LEVEL_TEMPERATURE = 288.15  # K
SEA_LEVEL_PRESSURE = 101325.0  # Pa
SEA_LEVEL_DENSITY = 1.225  # kg/m^3, as the standard tabulates it (density(0.0) to 4 digits): where engines are rated
GRAVITY = STANDARD_GRAVITY  # m/s^2, g0
EARTH_RADIUS = 6356766.0  # m, r0 of the geopotential height
UNIVERSAL_GAS_CONSTANT = 8.31432  # J/(mol K), R* as the 1976 standard defines it
MOLAR_MASS = 28.9644e-3  # kg/mol, M0 of sea-level air
GAS_CONSTANT = UNIVERSAL_GAS_CONSTANT / MOLAR_MASS  # J/(kg K), R = R*/M0 = 287.0531..., dry air
HEAT_CAPACITY_RATIO = 1.4  # gamma of air

LOWEST = -5000.0  # m geometric: where the standard's tables begin (and DATCOM's ATMOS)
HIGHEST = 86000.0  # m geometric: the top of the seven layers (84.852 km' geopotential)

# The seven layers: base geopotential height [m'] and lapse rate dTM/dH [K/m'] (Table 4 of the standard).
_BASES = (0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0)
_LAPSE_RATES = (-0.0065, 0.0, 0.001, 0.0028, 0.0, -0.0028, -0.002)
_HYDROSTATIC = GRAVITY * MOLAR_MASS / UNIVERSAL_GAS_CONSTANT  # g0 M0 / R* [K/m']


def _layer_bases() -> tuple[tuple[float, ...], tuple[float, ...]]:
    """The molecular-scale temperature [K] and pressure [Pa] at each layer's base, layer by layer from sea level."""
    temperatures, pressures = [SEA_LEVEL_TEMPERATURE], [SEA_LEVEL_PRESSURE]
    for i in range(len(_BASES) - 1):
        temperature, pressure = _in_layer(i, temperatures[i], pressures[i], _BASES[i + 1])
        temperatures.append(temperature)
        pressures.append(pressure)
    return tuple(temperatures), tuple(pressures)


def _in_layer(i: int, base_temperature: float, base_pressure: float, height: float) -> tuple[float, float]:
    """(TM K, P Pa) at geopotential ``height`` [m'] in layer ``i`` from its base values."""
    lapse = _LAPSE_RATES[i]
    temperature = base_temperature + lapse * (height - _BASES[i])
    if lapse == 0.0:
        pressure = base_pressure * math.exp(-_HYDROSTATIC * (height - _BASES[i]) / base_temperature)
    else:
        pressure = base_pressure * (base_temperature / temperature) ** (_HYDROSTATIC / lapse)
    return temperature, pressure


_BASE_TEMPERATURES, _BASE_PRESSURES = _layer_bases()

# M/M0 from 80 to 86 km geometric in 500 m steps (Table 8 of the standard; 1 below 80 km), linear between.
_RATIO_START, _RATIO_STEP = 80000.0, 500.0
_MOLECULAR_WEIGHT_RATIO = (1.0, 0.999996, 0.999989, 0.999971, 0.999941, 0.999909, 0.999870, 0.999829,
                           0.999786, 0.999741, 0.999694, 0.999641, 0.999579)


def geopotential_height(altitude: float) -> float:
    """The geopotential height H [m'] of the geometric ``altitude`` z [m]: r0 z / (r0 + z)."""
    return EARTH_RADIUS * altitude / (EARTH_RADIUS + altitude)


def _checked(altitude: float) -> float:
    if not LOWEST <= altitude <= HIGHEST:  # NaN too
        raise DatcomError(f"altitude {altitude:g} m is outside the standard atmosphere (U.S. 1976, -5 km to 86 km "
                          "geometric): give density_kg_m3 (and mach) in the airframe file's [flight]")
    return altitude


def isa(altitude: float) -> tuple[float, float, float]:
    """(temperature K, pressure Pa, density kg/m^3) at geometric ``altitude`` in metres (-5 km to 86 km).

    The temperature is the molecular-scale one, TM: the kinetic temperature below 80 km, up to
    0.042 % above it between 80 and 86 km (:func:`kinetic_temperature`); pressure / (GAS_CONSTANT
    * temperature) is the density. Outside -5 km to 86 km a :class:`~datcomkit.errors.DatcomError`.
    """
    height = geopotential_height(_checked(altitude))
    i = max(j for j, base in enumerate(_BASES) if base <= height) if height >= 0.0 else 0
    temperature, pressure = _in_layer(i, _BASE_TEMPERATURES[i], _BASE_PRESSURES[i], height)
    return temperature, pressure, pressure / (GAS_CONSTANT * temperature)


def molecular_weight_ratio(altitude: float) -> float:
    """M/M0 at geometric ``altitude`` in metres: 1 below 80 km, the standard's Table 8 (interpolated) above."""
    position = (_checked(altitude) - _RATIO_START) / _RATIO_STEP
    if position <= 0.0:
        return 1.0
    i = min(int(position), len(_MOLECULAR_WEIGHT_RATIO) - 2)
    fraction = position - i
    return _MOLECULAR_WEIGHT_RATIO[i] + fraction * (_MOLECULAR_WEIGHT_RATIO[i + 1] - _MOLECULAR_WEIGHT_RATIO[i])


def kinetic_temperature(altitude: float) -> float:
    """The kinetic temperature T = TM M/M0 [K] at geometric ``altitude`` in metres (TM below 80 km)."""
    return isa(altitude)[0] * molecular_weight_ratio(altitude)


def density(altitude: float) -> float:
    """Standard-atmosphere air density in kg/m^3 at geometric ``altitude`` in metres (-5 km to 86 km)."""
    return isa(altitude)[2]


def speed_of_sound(temperature: float) -> float:
    """m/s in dry air at (molecular-scale) ``temperature`` K: sqrt(gamma R T)."""
    return math.sqrt(HEAT_CAPACITY_RATIO * GAS_CONSTANT * temperature)
