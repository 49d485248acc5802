"""The namelist models of the planforms of the wing, the horizontal and vertical tails and the ventral fin."""

from ...units import Quantity
from ..fields import Integer, Real, RealArray, integer, real, real_array
from ..namelist import Namelist

LENGTH = Quantity.LENGTH
AREA = Quantity.AREA
ANGLE = Quantity.ANGLE
CHORD_FRACTION = Quantity.CHORD_FRACTION


class Planform(Namelist):
    """The 15 planform variables common to $WGPLNF, $HTPLNF, $VTPLNF and $VFPLNF.

    Order of the WGPLNF reader table (XNAM4); the tail and fin planforms add
    their per-Mach body-interference areas after these.
    """

    CHRDBP: Real = real("Chord at the break point (non-straight-tapered planforms)", LENGTH)
    CHRDR: Real = real("Theoretical root chord", LENGTH)
    CHRDTP: Real = real("Tip chord", LENGTH)
    CHSTAT: Real = real("Chord station at which SAVSI and SAVSO are measured "
                        "(0 leading edge, 0.25 quarter chord)", CHORD_FRACTION)
    SSPN: Real = real("Semi-span of the theoretical panel, from the theoretical root chord", LENGTH)
    SSPNE: Real = real("Semi-span of the exposed panel", LENGTH)
    SSPNOP: Real = real(
        "Semi-span of the outboard panel (cranked and double-delta planforms)", LENGTH)
    SAVSI: Real = real("Inboard-panel sweep angle", ANGLE)
    SAVSO: Real = real("Outboard-panel sweep angle", ANGLE)
    SWAFP: Real = real("Dummy variable: accepted by the reader but never kept")
    TWISTA: Real = real("Twist angle, negative with the leading edge rotated down", ANGLE)
    TYPE: Integer = integer("Planform type: 1 straight tapered, 2 double delta (A < 3), "
                            "3 cranked (A > 3), 4 curved (undocumented)", choices=(1, 2, 3, 4))
    SSPNDD: Real = real("Semi-span of the outboard panel with dihedral", LENGTH)
    DHDADI: Real = real("Inboard-panel dihedral (give DHDADI only if DHDADO is the same)", ANGLE)
    DHDADO: Real = real("Outboard-panel dihedral", ANGLE)


class WGPLNF(Planform):
    """$WGPLNF: wing planform (reader XNAM4; manual p.37).

    Needs WGSCHR (or a NACA W card) and vice versa; only the 15 common planform
    variables are accepted.
    """

    datcom_name = "WGPLNF"


class HTPLNF(Planform):
    """$HTPLNF: horizontal-tail planform (reader XNAM7; manual p.37).

    Needs HTSCHR (or a NACA H card) and vice versa.  RLPH, SHB and SEXT hold one
    value per Mach number (supersonic and hypersonic).
    """

    datcom_name = "HTPLNF"

    RLPH: RealArray = real_array(20, "Distance from the CG to the centroid of SHB, positive aft, "
                                     "one per Mach number; computed if absent", LENGTH)
    SHB: RealArray = real_array(
        20, "Body side area between the Mach lines from the exposed root-chord leading and "
        "trailing edges, one per Mach number", AREA)
    SEXT: RealArray = real_array(
        20, "As SHB for the extended body side area, one per Mach number", AREA)


class VTPLNF(Planform):
    """$VTPLNF: vertical-tail planform (reader XNAM9; manual p.37).

    Required when VTSCHR is given.  SVWB, SVB and SVHB hold one value per Mach number.
    """

    datcom_name = "VTPLNF"

    SVWB: RealArray = real_array(20, "Exposed vertical-panel area between the Mach lines from the "
                                     "wing exposed-root-chord edges, one per Mach number", AREA)
    SVB: RealArray = real_array(20, "Exposed vertical-panel area influenced by neither wing nor "
                                    "horizontal tail, one per Mach number", AREA)
    SVHB: RealArray = real_array(
        20, "Exposed vertical-panel area between the Mach lines from the horizontal-tail "
        "exposed-root-chord edges, one per Mach number", AREA)


class VFPLNF(Planform):
    """$VFPLNF: ventral-fin planform (reader XNAM20; manual p.37).

    Same variables as VTPLNF; SVWB, SVB and SVHB hold one value per Mach number.
    """

    datcom_name = "VFPLNF"

    SVWB: RealArray = real_array(20, "Exposed fin area between the Mach lines from the wing "
                                     "exposed-root-chord edges, one per Mach number", AREA)
    SVB: RealArray = real_array(20, "Exposed fin area influenced by neither wing nor horizontal "
                                    "tail, one per Mach number", AREA)
    SVHB: RealArray = real_array(
        20, "Exposed fin area between the Mach lines from the horizontal-tail "
        "exposed-root-chord edges, one per Mach number", AREA)
