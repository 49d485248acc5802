"""The namelist models of flight conditions and reference dimensions."""

from ...units import Quantity
from ..fields import Integer, Logical, Real, RealArray, integer, logical, real, real_array
from ..namelist import Namelist

LENGTH = Quantity.LENGTH
AREA = Quantity.AREA
ANGLE = Quantity.ANGLE


class FLTCON(Namelist):
    """$FLTCON: flight conditions (reader XNAM1; manual p.27).

    A speed reference (MACH or VINF) is required; the atmosphere is ALT, or PINF
    and TINF together.  LOOP selects how Mach numbers and altitudes are paired.
    """

    datcom_name = "FLTCON"

    NMACH: Integer = integer("Number of Mach numbers (or speeds) to run", limit=20)
    MACH: RealArray = real_array(20, "Free-stream Mach numbers; MACH or VINF is required")
    NALPHA: Integer = integer("Number of angles of attack", limit=20)
    ALSCHD: RealArray = real_array(20, "Angle-of-attack schedule, in ascending order", ANGLE)
    RNNUB: RealArray = real_array(
        20, "Reynolds number per unit length, one per Mach number; computed from the "
        "atmosphere if absent, else 5.0E6", Quantity.REYNOLDS_PER_LENGTH)
    HYPERS: Logical = logical("Hypersonic methods at Mach >= TSMACH")
    STMACH: Real = real("Upper Mach limit of the subsonic regime. Default 0.6, clamped to 0.6-0.99")
    TSMACH: Real = real(
        "Lower Mach limit of the supersonic regime. Default 1.4, clamped to 1.01-1.4")
    TR: Integer = integer(
        "Drag-due-to-lift transition flag: 0 none (default), 1 transition strips or "
        "full-scale flight; any positive value becomes 1", choices=(0, 1))
    ALT: RealArray = real_array(
        20, "Geometric altitudes; a standard atmosphere gives P and T unless PINF and TINF "
        "are both given", LENGTH)
    PINF: RealArray = real_array(20, "Free-stream static pressures (with TINF, instead of ALT)",
                                 Quantity.PRESSURE)
    TINF: RealArray = real_array(20, "Free-stream static temperatures (with PINF, instead of ALT)",
                                 Quantity.TEMPERATURE)
    VINF: RealArray = real_array(
        20, "Free-stream speeds (instead of MACH); with no atmosphere Mach = VINF/1000 ft/s",
        Quantity.SPEED)
    WT: Real = real("Vehicle weight, for the trim level-flight lift coefficient", Quantity.FORCE)
    GAMMA: Real = real("Flight-path angle, for the trim calculation", ANGLE)
    NALT: Integer = integer(
        "Number of atmospheric conditions (altitudes or P/T pairs); with LOOP=1 defaults to "
        "NMACH, and both are cut to the smaller if they differ", limit=20)
    LOOP: Integer = integer(
        "Mach/altitude looping: 1 pairs MACH(i) with ALT(i) (default), 2 runs all Machs for "
        "each altitude, 3 all altitudes for each Mach; 2 and 3 need an atmosphere",
        choices=(1, 2, 3))
    ALPHA: RealArray = real_array(20, "Angle-of-attack schedule: synonym of ALSCHD (same storage)",
                                  ANGLE, synonym_of="ALSCHD")


class OPTINS(Namelist):
    """$OPTINS: reference area, reference lengths and roughness (reader XNAM2; manual p.29).

    Defaults come from the wing; SCALE applies to SREF, CBARR and BLREF but not ROUGFC.
    """

    datcom_name = "OPTINS"

    SREF: Real = real("Reference area. Default: theoretical wing area", AREA)
    CBARR: Real = real(
        "Longitudinal reference length. Default: wing mean aerodynamic chord", LENGTH)
    ROUGFC: Real = real("Surface roughness (equivalent sand roughness). Default 1.6E-4 in",
                        Quantity.ROUGHNESS)
    BLREF: Real = real("Lateral reference length. Default: wing span, 2*SSPN", LENGTH)
