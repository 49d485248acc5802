"""The namelist models of the special configurations.

Ground effect ($GRNDEF), twin vertical panels ($TVTPAN), the low-aspect-ratio wing-body
($LARWB), hypersonic flap effects ($HYPEFF) and transverse-jet control ($TRNJET).
"""

from ...units import Quantity
from ..fields import Integer, Logical, LogicalArray, Real, RealArray, integer, logical, logical_array, real, real_array
from ..namelist import Namelist

LENGTH = Quantity.LENGTH
AREA = Quantity.AREA
ANGLE = Quantity.ANGLE


class GRNDEF(Namelist):
    """$GRNDEF: ground effect (reader XNAM14; manual p.53).

    Ground heights are converted by the DIM factor only, not by SCALE.
    """

    datcom_name = "GRNDEF"

    NGH: Integer = integer("Number of ground heights", limit=10)
    GRDHT: RealArray = real_array(
        10, "Ground heights: height of the reference plane above ground", LENGTH)


class TVTPAN(Namelist):
    """$TVTPAN: twin vertical panels (reader XNAM15; manual p.55)."""

    datcom_name = "TVTPAN"

    BVP: Real = real("Vertical-panel span above the lifting surface", LENGTH)
    BV: Real = real("Vertical-panel span", LENGTH)
    BDV: Real = real(
        "Fuselage depth at the quarter chord of the panel mean aerodynamic chord", LENGTH)
    BH: Real = real("Distance between the two vertical panels", LENGTH)
    SV: Real = real("Planform area of one panel", AREA)
    VPHITE: Real = real("Total trailing-edge angle of the panel section", ANGLE)
    VLP: Real = real(
        "Distance along x from the CG to the panel MAC quarter chord, positive aft", LENGTH)
    ZP: Real = real("Distance along z from the CG to the panel MAC, positive with the panel above "
                    "the CG", LENGTH)


class LARWB(Namelist):
    """$LARWB: low-aspect-ratio wing or wing-body, lifting bodies (reader XNAM13; manual p.64).

    Lengths and areas follow DIM but are not scaled by SCALE.  With LARWB the
    required-group checks are skipped; FLTCON must still give the speed reference.
    """

    datcom_name = "LARWB"

    ZB: Real = real(
        "Vertical distance between the base-area centroid and the body reference plane", LENGTH)
    SREF: Real = real("Planform area used as reference area", AREA)
    DELTEP: Real = real("Sharp-leading-edge parameter (not converted)")
    SFRONT: Real = real(
        "Projected frontal area normal to the zero-normal-force reference plane", AREA)
    AR: Real = real("Aspect ratio of the surface")
    R3LEOB: Real = real("Round-leading-edge parameter")
    DELTAL: Real = real("Round-leading-edge parameter")
    L: Real = real("Body length, used as longitudinal reference length", LENGTH)
    SWET: Real = real("Wetted area excluding the base", AREA)
    PERBAS: Real = real("Base perimeter", LENGTH)
    SBASE: Real = real("Base area", AREA)
    HB: Real = real("Maximum base height", LENGTH)
    BB: Real = real("Maximum base span (lateral reference length)", LENGTH)
    BLF: Logical = logical("Parts of the base lie aft of a non-lifting surface")
    XCG: Real = real("Distance of the CG from the nose", LENGTH)
    THETAD: Real = real("Wing semi-apex angle", ANGLE)
    ROUNDN: Logical = logical("Rounded nose (.FALSE. = pointed nose)")
    SBS: Real = real("Projected side area of the configuration", AREA)
    SBSLB: Real = real("Projected side area ahead of 0.2 body length", AREA)
    XCENSB: Real = real("Distance from the nose to the centroid of the projected side area",
                        LENGTH)
    XCENW: Real = real("Distance from the nose to the centroid of the planform area", LENGTH)


class HYPEFF(Namelist):
    """$HYPEFF: hypersonic flap effectiveness (reader XNAM18; manual p.67).

    Lengths follow DIM but are not scaled by SCALE.  With HYPEFF the required-group
    checks are skipped; FLTCON must still give the speed reference.
    """

    datcom_name = "HYPEFF"

    ALITD: Real = real("Altitude (not scaled by SCALE)", LENGTH)
    XHL: Real = real("Distance from the leading edge to the control hinge line", LENGTH)
    TWOTI: Real = real("Ratio of wall temperature to free-stream static temperature")
    CF: Real = real("Control chord", LENGTH)
    LAMNR: Logical = logical("Laminar boundary layer at the hinge line")
    HNDLTA: Integer = integer("Number of flap deflections", limit=10)
    HDELTA: RealArray = real_array(10, "Flap deflections, positive trailing edge down", ANGLE)


class TRNJET(Namelist):
    """$TRNJET: transverse-jet control (reader XNAM19; manual p.65).

    Lengths follow DIM but are not scaled by SCALE.  With TRNJET the required-group
    checks are skipped; FLTCON must still give the speed reference.
    """

    datcom_name = "TRNJET"

    TIME: RealArray = real_array(10, "Time-history times", Quantity.TIME)
    FC: RealArray = real_array(10, "Control force needed to trim, time history", Quantity.FORCE)
    ALPHA: RealArray = real_array(10, "Attitude time history (not the FLTCON ALPHA)", ANGLE)
    LAMNRJ: LogicalArray = logical_array(10, "Laminar boundary layer at the jet, time history")
    NT: Integer = integer("Number of time-history points", limit=10)
    ME: Real = real("Nozzle exit Mach number")
    ISP: Real = real("Jet vacuum specific impulse", Quantity.TIME)
    SPAN: Real = real("Nozzle span normal to the flow", LENGTH)
    PHE: Real = real("Inclination of the nozzle centre line from the surface normal", ANGLE)
    GP: Real = real("Specific-heat ratio of the propellant")
    CC: Real = real("Nozzle discharge coefficient")
    LFP: Real = real("Distance of the nozzle from the plate leading edge", LENGTH)
