"""The namelist models of propeller and jet power effects."""

from ...units import Quantity
from ..fields import Integer, Logical, Real, integer, logical, real
from ..namelist import Namelist

LENGTH = Quantity.LENGTH
AREA = Quantity.AREA
ANGLE = Quantity.ANGLE


class PROPWR(Namelist):
    """$PROPWR: propeller power effects (reader XNAM11; manual p.49).

    PROPWR and JETPWR exclude each other: the later one read wins.  Power effects
    are subsonic and longitudinal only.
    """

    datcom_name = "PROPWR"

    AIETLP: Real = real("Incidence of the engine thrust axis", ANGLE)
    NENGSP: Integer = integer("Number of engines, 1 or 2", choices=(1, 2))
    THSTCP: Real = real("Thrust coefficient")
    PHALOC: Real = real("Axial position of the propeller hub", LENGTH)
    PHVLOC: Real = real("Vertical position of the propeller hub", LENGTH)
    PRPRAD: Real = real("Propeller radius", LENGTH)
    ENGFCT: Real = real("Empirical normal-force factor")
    BWAPR3: Real = real("Blade width at 0.3 propeller radius", LENGTH)
    BWAPR6: Real = real("Blade width at 0.6 propeller radius", LENGTH)
    BWAPR9: Real = real("Blade width at 0.9 propeller radius", LENGTH)
    NOPBPE: Integer = integer("Number of blades per propeller")
    BAPR75: Real = real("Blade angle at 0.75 propeller radius", ANGLE)
    CROT: Logical = logical("Counter-rotating propellers")
    YP: Real = real("Lateral position of the engine", LENGTH)


class JETPWR(Namelist):
    """$JETPWR: jet power effects (reader XNAM12; manual p.51).

    PROPWR and JETPWR exclude each other: the later one read wins.  Power effects
    are subsonic and longitudinal only.
    """

    datcom_name = "JETPWR"

    AIETLJ: Real = real("Incidence of the engine thrust line", ANGLE)
    NENGSJ: Integer = integer("Number of engines, 1 or 2", choices=(1, 2))
    THSTCJ: Real = real("Thrust coefficient")
    JIALOC: Real = real("Axial position of the jet inlet", LENGTH)
    JEVLOC: Real = real("Vertical position of the jet exit", LENGTH)
    JEALOC: Real = real("Axial position of the jet exit", LENGTH)
    JINLTA: Real = real("Jet inlet area", AREA)
    JEANGL: Real = real("Jet exit angle", ANGLE)
    JEVELO: Real = real("Jet exit velocity (not scaled by SCALE)", Quantity.SPEED)
    AMBTMP: Real = real("Ambient temperature", Quantity.TEMPERATURE)
    JESTMP: Real = real("Jet exit static temperature", Quantity.TEMPERATURE)
    JELLOC: Real = real("Lateral position of the jet engine", LENGTH)
    JETOTP: Real = real("Jet exit total pressure", Quantity.PRESSURE)
    AMBSTP: Real = real("Ambient static pressure", Quantity.PRESSURE)
    JERAD: Real = real("Jet exit radius", LENGTH)
