"""The base class of the typed namelist models (one subclass per DATCOM namelist)."""

from __future__ import annotations

from typing import Any, ClassVar

from pydantic import SerializerFunctionWrapHandler, model_serializer

from ..base import Frozen
from .fields import VarSpec, spec_from_field


class Namelist(Frozen):
    """One namelist group as a typed value: each variable given, ``None`` for the rest.

    Subclasses set ``datcom_name`` (the name after ``$`` on the card) and declare
    their variables with the helpers of :mod:`datcomkit.card.fields`, in the order
    of DATCOM's reader table.  Units are those of the card's DIM (see each
    field's description and :class:`datcomkit.units.Quantity`).
    """

    datcom_name: ClassVar[str] = ""
    _specs: ClassVar[dict[str, VarSpec]] = {}

    @classmethod
    def __pydantic_init_subclass__(cls, **kwargs: Any) -> None:
        super().__pydantic_init_subclass__(**kwargs)
        cls._specs = {
            name: spec_from_field(name, field.json_schema_extra, field.description or "")
            for name, field in cls.model_fields.items()
            if isinstance(field.json_schema_extra, dict) and "datcom_kind" in field.json_schema_extra
        }

    @classmethod
    def specs(cls) -> dict[str, VarSpec]:
        """The DATCOM variables of this namelist, by name, in reader-table order."""
        return cls._specs

    @property
    def name(self) -> str:
        """The group name as written on the card (``FLTCON``, ``EXPR01``, ...)."""
        return self.datcom_name

    @model_serializer(mode="wrap")
    def _serialize(self, handler: SerializerFunctionWrapHandler) -> dict[str, Any]:
        # JSON and dumps name the group and leave out what the card does not give.
        data = handler(self)
        return {"namelist": self.name, **{k: v for k, v in data.items() if v is not None}}

    def given(self) -> dict[str, Any]:
        """The variables this group sets, in reader-table order."""
        return {name: value for name in self._specs if (value := getattr(self, name)) is not None}

    def merged(self, later: Namelist) -> Namelist:
        """This group overlaid by a later group of the same namelist, as DATCOM reads them.

        Scalars given in ``later`` replace these; arrays are replaced element by
        element, so ``ALT(2)=...`` in a later group keeps ALT(1) from this one.
        """
        if type(later) is not type(self) or later.name != self.name:
            raise TypeError(f"cannot merge ${later.name} into ${self.name}")
        values = {name: value for name in type(self).model_fields
                  if (value := getattr(self, name)) is not None}
        for name, value in later.given().items():
            if self._specs[name].is_array and name in values:
                values[name] = overlay(values[name], value)
            else:
                values[name] = value
        # Both groups hold validated values and an overlay keeps their types: no second validation.
        return self.trusted(**{name: values.get(name) for name in type(self).model_fields})


def overlay(base: tuple[Any, ...], top: tuple[Any, ...]) -> tuple[Any, ...]:
    """Element-wise overlay of two sparse arrays: ``top``'s set elements win."""
    length = max(len(base), len(top))
    out = list(base) + [None] * (length - len(base))
    for i, value in enumerate(top):
        if value is not None:
            out[i] = value
    return tuple(out)
