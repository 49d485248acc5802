"""The typed models of DATCOM's namelists: one frozen class per namelist group.

Each class lists the variables of one DATCOM reader table (routines XNAM1-XNAM23
of the 1996 program) with their names, order, kinds, array sizes, count limits,
documented codes and synonyms.  Class docstrings cite the reader routine and the
page of AFFDL-TR-79-3032 Vol. I (the Digital DATCOM users manual) describing the
namelist.  Dimensional values are in the units the card's ``DIM`` card selects
(feet by default; see :mod:`datcomkit.units`); angles are always degrees.  A
field that is ``None`` was not given on the card.

:data:`NAMELISTS` maps the 22 fixed group names to their classes; the numbered
experimental-data groups ``$EXPR00`` ... ``$EXPR99`` share the class :class:`EXPR`
(see :func:`namelist_class`).

The classes live in one module per family (``flight``, ``planforms``, ...) and a
family is imported when one of its classes is first asked for: pydantic takes
~90 us to create a field, and the 25 classes hold ~540 fields (~45 ms), of which a
card such as Freya's uses a quarter.  ``from datcomkit.card.namelists import FLTCON``
and ``NAMELISTS["BODY"]`` work as for plain module attributes.
"""

from __future__ import annotations

import importlib
import re
from collections.abc import Iterator, Mapping
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from ..namelist import Namelist
    from .configuration import BODY, SYNTHS
    from .controls import ASYFLP, CONTAB, SYMFLP
    from .experimental import EXPR
    from .flight import FLTCON, OPTINS
    from .planforms import HTPLNF, VFPLNF, VTPLNF, WGPLNF, Planform
    from .power import JETPWR, PROPWR
    from .sections import HTSCHR, VFSCHR, VTSCHR, WGSCHR, SectionCharacteristics
    from .special import GRNDEF, HYPEFF, LARWB, TRNJET, TVTPAN

__all__ = [
    "ASYFLP", "BODY", "CONTAB", "EXPR", "FLTCON", "GRNDEF", "HTPLNF", "HTSCHR", "HYPEFF",
    "JETPWR", "LARWB", "NAMELISTS", "NAMELIST_NAMES", "OPTINS", "PROPWR", "Planform",
    "SYMFLP", "SYNTHS", "SectionCharacteristics", "TRNJET", "TVTPAN", "VFPLNF", "VFSCHR",
    "VTPLNF", "VTSCHR", "WGPLNF", "WGSCHR", "namelist_class",
]

_FAMILY = {  # each class by the module that defines it; the 22 fixed names in DATCOM's reader order
    "FLTCON": "flight", "OPTINS": "flight", "SYNTHS": "configuration", "BODY": "configuration",
    "WGPLNF": "planforms", "HTPLNF": "planforms", "VTPLNF": "planforms", "VFPLNF": "planforms",
    "WGSCHR": "sections", "HTSCHR": "sections", "VTSCHR": "sections", "VFSCHR": "sections",
    "SYMFLP": "controls", "ASYFLP": "controls", "CONTAB": "controls", "PROPWR": "power", "JETPWR": "power",
    "GRNDEF": "special", "TVTPAN": "special", "LARWB": "special", "HYPEFF": "special", "TRNJET": "special",
}
_OTHER_CLASSES = {"EXPR": "experimental", "Planform": "planforms", "SectionCharacteristics": "sections"}


def _class(name: str) -> type[Namelist]:
    family = _FAMILY.get(name) or _OTHER_CLASSES[name]
    return getattr(importlib.import_module(f"{__name__}.{family}"), name)


class _Namelists(Mapping):
    """The 22 fixed names to their classes, each family imported on first look-up."""

    def __getitem__(self, name: str) -> type[Namelist]:
        if name not in _FAMILY:
            raise KeyError(name)
        return _class(name)

    def __iter__(self) -> Iterator[str]:
        return iter(_FAMILY)

    def __len__(self) -> int:
        return len(_FAMILY)

    def __repr__(self) -> str:
        return f"NAMELISTS({', '.join(_FAMILY)})"


NAMELISTS: Mapping[str, type[Namelist]] = _Namelists()
"""The 22 namelists with a fixed name, by the name after ``$`` on the card."""

NAMELIST_NAMES: tuple[str, ...] = (*_FAMILY, "EXPR")
"""Every namelist name DATCOM accepts, with ``EXPR`` standing for ``EXPRnn``."""

_EXPR_NAME = re.compile(r"EXPR[0-9]{2}")


def namelist_class(name: str) -> type[Namelist] | None:
    """The model class of the group named ``name`` (``FLTCON``, ``EXPR07``, ...), or None."""
    if name in _FAMILY:
        return _class(name)
    if _EXPR_NAME.fullmatch(name):
        return _class("EXPR")
    return None


def __getattr__(name: str) -> type[Namelist]:
    if name in _FAMILY or name in _OTHER_CLASSES:
        return _class(name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted({*globals(), *__all__})
