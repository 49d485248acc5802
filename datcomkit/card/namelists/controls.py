"""The namelist models of the control devices: symmetric flaps, asymmetric flaps and ailerons, control tabs."""

from ...units import Quantity
from ..fields import Integer, Real, RealArray, integer, real, real_array
from ..namelist import Namelist

LENGTH = Quantity.LENGTH
ANGLE = Quantity.ANGLE
CHORD_FRACTION = Quantity.CHORD_FRACTION


class SYMFLP(Namelist):
    """$SYMFLP: symmetric flaps, slats, jet flaps and elevators (reader XNAM16; manual p.57).

    The device goes on the aft-most lifting surface (the horizontal tail if HTPLNF
    is present).  SYMFLP and ASYFLP exclude each other in a case: the later one wins.
    """

    datcom_name = "SYMFLP"

    CHRDFI: Real = real("Flap chord at the inboard end, parallel to the body axis", LENGTH)
    CHRDFO: Real = real("Flap chord at the outboard end, parallel to the body axis", LENGTH)
    SPANFI: Real = real(
        "Span station of the inboard end; reset to SSPN-SSPNE if inside the body", LENGTH)
    SPANFO: Real = real("Span station of the outboard end", LENGTH)
    NDELTA: Integer = integer("Number of flap deflections", limit=9)
    PHETEP: Real = real(
        "Tangent of the trailing-edge angle from the ordinates at x/c 0.95 and 0.99")
    PHETE: Real = real("Tangent of the trailing-edge angle from the ordinates at x/c 0.90 and 0.99")
    FTYPE: Integer = integer("Flap type: 1 plain, 2 single-slotted, 3 Fowler, 4 double-slotted, "
                             "5 split, 6 leading-edge flap, 7 leading-edge slat, 8 Krueger",
                             choices=(1, 2, 3, 4, 5, 6, 7, 8))
    NTYPE: Integer = integer("Flap nose shape: 1 round, 2 elliptic, 3 sharp", choices=(1, 2, 3))
    SCHA: Real = real(
        "Undocumented; shares its storage word with SCHD, so the last one given survives")
    CB: Real = real("Average chord of the balance (plain flaps)", LENGTH)
    TC: Real = real("Average thickness of the control at the hinge line (plain flaps)", LENGTH)
    SCHD: Real = real(
        "Undocumented; shares its storage word with SCHA, so the last one given survives")
    DELTA: RealArray = real_array(9, "Flap deflections, streamwise; NDELTA values", ANGLE)
    CPRMEI: RealArray = real_array(
        9, "Total wing chord at the flap inboard end (translating devices); NDELTA values", LENGTH)
    CPRMEO: RealArray = real_array(
        9, "Total wing chord at the flap outboard end (translating devices); NDELTA values", LENGTH)
    SCLD: RealArray = real_array(9, "Optional section lift increment for each DELTA")
    SCMD: RealArray = real_array(9, "Optional section pitching-moment increment for each DELTA")
    CMU: Real = real("Two-dimensional jet efflux coefficient (jet flaps)")
    DELJET: RealArray = real_array(9, "Jet deflection angles; NDELTA values", ANGLE)
    JETFLP: Integer = integer("Jet flap type: 1 pure jet flap, 2 internally blown, 3 externally "
                              "blown, 4 mechanical plus pure jet", choices=(1, 2, 3, 4))
    EFFJET: RealArray = real_array(9, "Effective jet deflections (externally blown flaps); "
                                      "NDELTA values", ANGLE)
    CAPINB: RealArray = real_array(9, "Double-slotted flap input (undocumented); NDELTA values",
                                   LENGTH)
    CAPOUT: RealArray = real_array(9, "Double-slotted flap input, as CAPINB (undocumented); "
                                      "NDELTA values", LENGTH)
    DOBDEF: RealArray = real_array(9, "Double-slotted flap input (undocumented); NDELTA values",
                                   ANGLE)
    DOBCIN: Real = real("Double-slotted flap input (undocumented)", LENGTH)
    DOBCOT: Real = real("Double-slotted flap input, as DOBCIN (undocumented)", LENGTH)


class ASYFLP(Namelist):
    """$ASYFLP: ailerons, spoilers and differential tail (reader XNAM17; manual p.62).

    SYMFLP and ASYFLP exclude each other in a case: the later one wins.  ASYFLP
    switches the TRIM option off.
    """

    datcom_name = "ASYFLP"

    DELTAL: RealArray = real_array(
        9, "Left-hand deflections (aileron or left all-moving tail panel), in the plane of "
        "symmetry; NDELTA values", ANGLE)
    DELTAR: RealArray = real_array(9, "Right-hand deflections, in the plane of symmetry; "
                                      "NDELTA values", ANGLE)
    DELTAD: RealArray = real_array(9, "Projected deflector height (spoiler-slot-deflector); "
                                      "NDELTA values", CHORD_FRACTION)
    DELTAS: RealArray = real_array(
        9, "Projected spoiler height (flap, plug and spoiler-slot-deflector spoilers); "
        "NDELTA values", CHORD_FRACTION)
    XSOC: RealArray = real_array(9, "Leading edge to spoiler lip, streamwise (flap and plug "
                                    "spoilers); NDELTA values", CHORD_FRACTION)
    HSOC: RealArray = real_array(
        9, "Spoiler height from and normal to the mean line; NDELTA values", CHORD_FRACTION)
    STYPE: Integer = integer(
        "Control type: 1 flap spoiler, 2 plug spoiler, 3 spoiler-slot-deflector, 4 plain-flap "
        "aileron, 5 differentially deflected all-moving tail", choices=(1, 2, 3, 4, 5))
    XSPRME: Real = real("Leading edge to spoiler hinge line, streamwise", CHORD_FRACTION)
    NDELTA: Integer = integer("Number of deflections; required for all controls", limit=9)
    CHRDFI: Real = real("Aileron chord at the inboard end", LENGTH)
    CHRDFO: Real = real("Aileron chord at the outboard end", LENGTH)
    SPANFI: Real = real("Span station of the inboard end; reset to SSPN-SSPNE if inside the body, "
                        "except with STYPE=5", LENGTH)
    SPANFO: Real = real("Span station of the outboard end", LENGTH)
    PHETE: Real = real("Tangent of the trailing-edge angle from the ordinates at x/c 0.90 and 0.99")


class CONTAB(Namelist):
    """$CONTAB: control and trim tabs (reader XNAM22; manual p.69).

    Needs SYMFLP with FTYPE=1 (plain flap) in the same case.  B1 ... DELR are the
    tab-system constants of the manual's Table 11.
    """

    datcom_name = "CONTAB"

    TTYPE: Integer = integer("Tab type: 1 control tab, 2 trim tab, 3 both", choices=(1, 2, 3))
    CFITC: Real = real("Inboard chord of the control tab", LENGTH)
    CFOTC: Real = real("Outboard chord of the control tab", LENGTH)
    CFITT: Real = real("Inboard chord of the trim tab", LENGTH)
    CFOTT: Real = real("Outboard chord of the trim tab", LENGTH)
    BITC: Real = real("Inboard span station of the control tab", LENGTH)
    BOTC: Real = real("Outboard span station of the control tab", LENGTH)
    BITT: Real = real("Inboard span station of the trim tab", LENGTH)
    BOTT: Real = real("Outboard span station of the trim tab", LENGTH)
    B1: Real = real("Tab-system constant (manual Table 11)")
    B2: Real = real("Tab-system constant (manual Table 11)")
    B3: Real = real("Tab-system constant (manual Table 11)")
    B4: Real = real("Tab-system constant (manual Table 11)")
    D1: Real = real("Tab-system constant (manual Table 11)")
    D2: Real = real("Tab-system constant (manual Table 11)")
    D3: Real = real("Tab-system constant (manual Table 11)")
    GCMAX: Real = real("Tab-system constant (manual Table 11), a per-length quantity",
                       Quantity.PER_LENGTH)
    KS: Real = real("Spring constant; needs the free-stream dynamic pressure", Quantity.PER_LENGTH)
    RL: Real = real("Tab-system constant (manual Table 11), a pressure", Quantity.PRESSURE)
    BGR: Real = real("Tab-system constant (manual Table 11)")
    DELR: Real = real("Tab-system constant (manual Table 11)")
