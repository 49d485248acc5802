"""The namelist models of experimental data substitution ($EXPRnn)."""

from pydantic import Field

from ...units import Quantity
from ..fields import Real, RealArray, real, real_array
from ..namelist import Namelist

ANGLE = Quantity.ANGLE
PER_ANGLE = Quantity.PER_ANGLE


class EXPR(Namelist):
    """$EXPRnn: experimental data substitution (reader XNAM23; manual p.45).

    nn (two digits, 00-99) is the index of the Mach number in MACH the group
    applies to.  The arrays hold one value per angle of the ALSCHD schedule; given
    values replace the computed ones.  At most 100 EXPR groups are kept per case.
    """

    datcom_name = "EXPR"

    mach_index: int = Field(ge=0, le=99,
                            description="nn of $EXPRnn: the index of the Mach number in MACH "
                                        "this group applies to")
    CDB: RealArray = real_array(20, "Test drag coefficient of the body, per ALSCHD angle")
    CLB: RealArray = real_array(20, "Test lift coefficient of the body, per ALSCHD angle")
    CMB: RealArray = real_array(
        20, "Test pitching-moment coefficient of the body, per ALSCHD angle")
    CLAB: RealArray = real_array(
        20, "Test lift-curve slope of the body, per ALSCHD angle", PER_ANGLE)
    CMAB: RealArray = real_array(20, "Test pitching-moment slope of the body, per ALSCHD angle",
                                 PER_ANGLE)
    CDW: RealArray = real_array(20, "Test drag coefficient of the wing, per ALSCHD angle")
    CLW: RealArray = real_array(20, "Test lift coefficient of the wing, per ALSCHD angle")
    CMW: RealArray = real_array(
        20, "Test pitching-moment coefficient of the wing, per ALSCHD angle")
    CLAW: RealArray = real_array(
        20, "Test lift-curve slope of the wing, per ALSCHD angle", PER_ANGLE)
    CMAW: RealArray = real_array(20, "Test pitching-moment slope of the wing, per ALSCHD angle",
                                 PER_ANGLE)
    CDH: RealArray = real_array(
        20, "Test drag coefficient of the horizontal tail, per ALSCHD angle")
    CLH: RealArray = real_array(
        20, "Test lift coefficient of the horizontal tail, per ALSCHD angle")
    CMH: RealArray = real_array(20, "Test pitching-moment coefficient of the horizontal tail, "
                                    "per ALSCHD angle")
    CLAH: RealArray = real_array(
        20, "Test lift-curve slope of the horizontal tail, per ALSCHD angle", PER_ANGLE)
    CMAH: RealArray = real_array(20, "Test pitching-moment slope of the horizontal tail, "
                                     "per ALSCHD angle", PER_ANGLE)
    CDWB: RealArray = real_array(20, "Test drag coefficient of the wing-body, per ALSCHD angle")
    CLWB: RealArray = real_array(20, "Test lift coefficient of the wing-body, per ALSCHD angle")
    CMWB: RealArray = real_array(20, "Test pitching-moment coefficient of the wing-body, "
                                     "per ALSCHD angle")
    CLAWB: RealArray = real_array(20, "Test lift-curve slope of the wing-body, per ALSCHD angle",
                                  PER_ANGLE)
    CMAWB: RealArray = real_array(
        20, "Test pitching-moment slope of the wing-body, per ALSCHD angle", PER_ANGLE)
    QOQINF: RealArray = real_array(20, "Dynamic-pressure ratio at the horizontal tail, "
                                       "per ALSCHD angle")
    EPSLON: RealArray = real_array(
        20, "Downwash angle at the horizontal tail, per ALSCHD angle", ANGLE)
    DEODA: RealArray = real_array(20, "Downwash gradient d(epsilon)/d(alpha), per ALSCHD angle")
    CDV: Real = real("Vertical-tail drag coefficient")
    ALPOW: Real = real("Wing zero-lift angle", ANGLE)
    ALPLW: Real = real("Wing angle at the end of the linear lift range", ANGLE)
    ALPOH: Real = real("Horizontal-tail zero-lift angle", ANGLE)
    ALPLH: Real = real("Horizontal-tail angle at the end of the linear lift range", ANGLE)
    ACLMW: Real = real("Wing angle of attack at maximum lift", ANGLE)
    CLMW: Real = real("Wing maximum lift coefficient")
    ACLMH: Real = real("Horizontal-tail angle of attack at maximum lift", ANGLE)
    CLMH: Real = real("Horizontal-tail maximum lift coefficient")

    @property
    def name(self) -> str:
        """The group name as written on the card: ``EXPR`` and the two-digit Mach index."""
        return f"EXPR{self.mach_index:02d}"
