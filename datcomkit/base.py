"""The pydantic base every datcomkit data model derives from."""

from __future__ import annotations

from typing import Any, Self

from pydantic import BaseModel, ConfigDict


_EVERY_FIELD: dict[type, set[str]] = {}  # a model's field names, the fields-set of its trusted instances


class Frozen(BaseModel):
    """An immutable, strict data model: unknown fields are errors, defaults are validated.

    Each model's validator is built when the model is first used, not on import
    (``defer_build``): a command uses a few of the ~60 models, and building them
    all cost ~50 ms of every start.
    """

    model_config = ConfigDict(frozen=True, extra="forbid", validate_default=True, defer_build=True)

    @classmethod
    def trusted(cls, **fields: Any) -> Self:
        """An instance holding ``fields`` as given, not validated: for a reader's innermost loop.

        The caller gives every field, in the model's order, already of the type
        validation would leave (tuples, floats, enum members, models).  Validating a
        table column cost as much as reading its cells; the output reader's tests
        validate every output it reads again and compare the two, type by type.
        """
        every = _EVERY_FIELD.get(cls)
        if every is None:
            every = _EVERY_FIELD[cls] = set(cls.model_fields)
        instance = object.__new__(cls)
        object.__setattr__(instance, "__dict__", fields)
        # Every field was given; the one set per model is shared: pydantic copies it before any
        # change (model_copy, copy, pickling) and a frozen model never changes its own.
        object.__setattr__(instance, "__pydantic_fields_set__", every)
        object.__setattr__(instance, "__pydantic_extra__", None)
        object.__setattr__(instance, "__pydantic_private__", None)
        return instance

    def trusted_copy(self, **changes: Any) -> Self:
        """A copy with ``changes`` (of the fields' validated types), not validated: see :meth:`trusted`."""
        return self.trusted(**(self.__dict__ | changes))
