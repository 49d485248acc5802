"""The pydantic base every datcomkit data model derives from."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict


class Frozen(BaseModel):
    """An immutable, strict data model: unknown fields are errors, defaults are validated.

    Each model's validator is built when the model is first used, not on import
    (``defer_build``): a command uses a few of the ~60 models, and building them
    all cost ~50 ms of every start.
    """

    model_config = ConfigDict(frozen=True, extra="forbid", validate_default=True, defer_build=True)
