"""The namelist models of the configuration's synthesis (positions, centre of gravity) and its body."""

from ...units import Quantity
from ..fields import Integer, Logical, Real, RealArray, integer, logical, real, real_array
from ..namelist import Namelist

LENGTH = Quantity.LENGTH
AREA = Quantity.AREA
ANGLE = Quantity.ANGLE


class SYNTHS(Namelist):
    """$SYNTHS: component positions, centre of gravity and scale (reader XNAM6; manual p.33).

    Required unless LARWB, HYPEFF or TRNJET is present.  x-positions are shifted so
    that the body nose BODY X(1) is the origin.
    """

    datcom_name = "SYNTHS"

    XCG: Real = real("Longitudinal position of the CG (moment reference centre)", LENGTH)
    XW: Real = real("Longitudinal position of the theoretical wing apex", LENGTH)
    ZW: Real = real(
        "Vertical position of the theoretical wing apex relative to the reference plane", LENGTH)
    ALIW: Real = real("Wing root-chord incidence relative to the reference plane", ANGLE)
    ZCG: Real = real("Vertical position of the CG relative to the reference plane", LENGTH)
    XH: Real = real("Longitudinal position of the theoretical horizontal-tail apex "
                    "(at zero incidence when HINAX is given)", LENGTH)
    ZH: Real = real("Vertical position of the theoretical horizontal-tail apex", LENGTH)
    ALIH: Real = real("Horizontal-tail root-chord incidence relative to the reference plane", ANGLE)
    XV: Real = real("Longitudinal position of the theoretical vertical-tail apex", LENGTH)
    VERTUP: Logical = logical("Vertical panel above the reference plane (.FALSE. = below). "
                              "Default .TRUE.")
    HINAX: Real = real("Longitudinal position of the horizontal-tail hinge axis "
                       "(all-moving-tail trim option only)", LENGTH)
    XVF: Real = real("Longitudinal position of the theoretical ventral-fin apex", LENGTH)
    SCALE: Real = real("Scale factor on the input dimensions (lengths x SCALE, areas x SCALE^2). "
                       "Default 1.0")
    ZV: Real = real("Vertical position of the theoretical vertical-tail apex", LENGTH)
    ZVF: Real = real("Vertical position of the theoretical ventral-fin apex", LENGTH)
    YV: Real = real("Lateral position of the vertical-tail apex (undocumented)", LENGTH)
    YF: Real = real("Lateral position of the ventral-fin apex (undocumented)", LENGTH)
    PHIV: Real = real("Vertical-tail cant/roll angle (undocumented)", ANGLE)
    PHIF: Real = real("Ventral-fin cant/roll angle (undocumented)", ANGLE)


class BODY(Namelist):
    """$BODY: body geometry (reader XNAM3; manual p.36).

    Give X with R only, X with S only (circular, or elliptic with ELLIP), or X with
    R, S and P together; any other mix leaves the body undefined and the case is not run.
    """

    datcom_name = "BODY"

    NX: Integer = integer("Number of body stations", limit=20)
    X: RealArray = real_array(20, "Longitudinal station positions; all x-positions are shifted "
                                  "so that X(1) = 0", LENGTH)
    S: RealArray = real_array(20, "Cross-section area at X(i)", AREA)
    P: RealArray = real_array(20, "Cross-section periphery at X(i)", LENGTH)
    R: RealArray = real_array(20, "Planform half-width at X(i)", LENGTH)
    ZU: RealArray = real_array(
        20, "z of the upper surface at X(i), positive above the centre line", LENGTH)
    ZL: RealArray = real_array(
        20, "z of the lower surface at X(i), positive above the centre line", LENGTH)
    BNOSE: Integer = integer("Nose shape: 1 conical, 2 ogive (not needed subsonic)", choices=(1, 2))
    BTAIL: Integer = integer("Tail-cone shape: 1 conical, 2 ogive (not needed subsonic)",
                             choices=(1, 2))
    BLN: Real = real("Nose length (not needed subsonic)", LENGTH)
    BLA: Real = real("Length of the cylindrical after-body (not needed subsonic)", LENGTH)
    DS: Real = real("Nose-bluntness diameter, 0 for a sharp nose (hypersonic)", LENGTH)
    ITYPE: Integer = integer("1 straight wing, no area rule; 2 swept wing, no area rule (default); "
                             "3 swept wing, area rule", choices=(1, 2, 3))
    METHOD: Integer = integer("1 existing DATCOM methods (default), 2 Jorgensen method",
                              choices=(1, 2))
    ELLIP: Real = real("Cross-section ellipticity, height/width. Default 1.0 (circular)")
