"""The namelist models of the section (airfoil) characteristics of the same four surfaces."""

from ...units import Quantity
from ..fields import Integer, Logical, Real, RealArray, integer, logical, real, real_array
from ..namelist import Namelist

ANGLE = Quantity.ANGLE
PER_ANGLE = Quantity.PER_ANGLE
CHORD_FRACTION = Quantity.CHORD_FRACTION


class SectionCharacteristics(Namelist):
    """The 34 section variables common to $WGSCHR, $HTSCHR, $VTSCHR and $VFSCHR.

    Order of the reader tables (XNAM5, XNAM8, XNAM10, XNAM21) without the
    WGSCHR-only SLOPE and DWASH.  A section group is not needed when a NACA card
    describes the surface; values given here are kept and the airfoil module
    fills only the words still unset.
    """

    TOVC: Real = real("Maximum thickness ratio", CHORD_FRACTION)
    DELTAY: Real = real("Difference of the airfoil ordinates at 6 % and 15 % chord",
                        Quantity.CHORD_PERCENT)
    XOVC: Real = real("Chordwise position of maximum thickness", CHORD_FRACTION)
    CLI: Real = real("Section design lift coefficient")
    ALPHAI: Real = real("Angle of attack at the design lift coefficient", ANGLE)
    CLALPA: RealArray = real_array(20, "Section lift-curve slope, one per Mach number", PER_ANGLE)
    CLMAX: RealArray = real_array(20, "Section maximum lift coefficient, one per Mach number")
    CAMBER: Logical = logical("Cambered-section flag; reset to .FALSE. every case and set by the "
                              "airfoil module")
    CM0: Real = real("Section zero-lift pitching-moment coefficient: synonym of CMO (same storage)",
                     synonym_of="CMO")
    XOVCO: Real = real("Chordwise position of maximum thickness, outboard panel", CHORD_FRACTION)
    CM0T: Real = real("Zero-lift pitching-moment coefficient, outboard panel: synonym of CMOT "
                      "(same storage)", synonym_of="CMOT")
    LERI: Real = real("Leading-edge radius, inboard panel", CHORD_FRACTION)
    LERO: Real = real("Leading-edge radius, outboard panel", CHORD_FRACTION)
    TOVCO: Real = real("Maximum thickness ratio, outboard panel", CHORD_FRACTION)
    CMO: Real = real("Section zero-lift pitching-moment coefficient")
    CMOT: Real = real("Section zero-lift pitching-moment coefficient, outboard panel")
    TCEFF: Real = real("Planform effective thickness ratio (transonic)", CHORD_FRACTION)
    KSHARP: Real = real(
        "Wave-drag factor for sharp-nosed sections (transonic; omit for round noses)")
    CLMAXL: Real = real("Section maximum lift coefficient at Mach 0")
    CLAMO: Real = real("Section lift-curve slope at Mach 0", PER_ANGLE)
    CLAM0: Real = real("Section lift-curve slope at Mach 0: synonym of CLAMO (same storage)",
                       PER_ANGLE, synonym_of="CLAMO")
    ARCL: Real = real("Aspect-ratio classification. Default 3.5, clamped to 3.0-4.0")
    XAC: RealArray = real_array(
        20, "Section aerodynamic centre, one per Mach number", CHORD_FRACTION)
    YCM: Real = real("Maximum camber", CHORD_FRACTION)
    CLD: Real = real("Conical-camber design lift coefficient for M = 1 design")
    TYPEIN: Integer = integer(
        "Section-coordinate input: 1 upper and lower surfaces (XCORD, YUPPER, YLOWER), "
        "2 mean line and thickness (XCORD, MEAN, THICK)", choices=(1, 2))
    NPTS: Integer = integer("Number of section points", limit=50)
    XCORD: RealArray = real_array(
        50, "Section abscissas; XCORD(1) = 0 and XCORD(NPTS) = 1", CHORD_FRACTION)
    YUPPER: RealArray = real_array(
        50, "Upper-surface ordinates (TYPEIN=1); first and last 0", CHORD_FRACTION)
    YLOWER: RealArray = real_array(
        50, "Lower-surface ordinates (TYPEIN=1); first and last 0", CHORD_FRACTION)
    MEAN: RealArray = real_array(
        50, "Mean-line ordinates (TYPEIN=2); same storage as YUPPER", CHORD_FRACTION)
    THICK: RealArray = real_array(50, "Thickness distribution (TYPEIN=2); same storage as YLOWER",
                                  CHORD_FRACTION)
    ALPHAO: Real = real("Section zero-lift angle; filled by the airfoil module if absent", ANGLE)
    ALPHA0: Real = real("Section zero-lift angle: synonym of ALPHAO (same storage)", ANGLE,
                        synonym_of="ALPHAO")


class WGSCHR(SectionCharacteristics):
    """$WGSCHR: wing section characteristics (reader XNAM5; manual p.39).

    Needs WGPLNF and vice versa; a NACA W card can replace it.  SLOPE and DWASH
    exist only here (the reader table has SLOPE after CLMAXL and DWASH after XAC).
    """

    datcom_name = "WGSCHR"

    SLOPE: RealArray = real_array(6, "Surface slope at 0, 20, 40, 60, 80 and 100 % chord "
                                     "(transonic); computed by the airfoil module", ANGLE)
    DWASH: Integer = integer("Subsonic downwash method 1, 2 or 3; adjusted from the wing/tail "
                             "span ratio", choices=(1, 2, 3))


class HTSCHR(SectionCharacteristics):
    """$HTSCHR: horizontal-tail section characteristics (reader XNAM8; manual p.39).

    Needs HTPLNF and vice versa; a NACA H card can replace it.
    """

    datcom_name = "HTSCHR"


class VTSCHR(SectionCharacteristics):
    """$VTSCHR: vertical-tail section characteristics (reader XNAM10; manual p.39).

    Needs VTPLNF.  YCM and CLD share one storage word here, so only the last one given survives.
    """

    datcom_name = "VTSCHR"


class VFSCHR(SectionCharacteristics):
    """$VFSCHR: ventral-fin section characteristics (reader XNAM21; manual p.39).

    YCM and CLD are accepted but not kept (reader storage LOC 0).
    """

    datcom_name = "VFSCHR"
