"""Interpolation in DATCOM tables: linear between printed rows, never across a missing cell."""

from __future__ import annotations

import math

import numpy as np

from ..errors import DatcomError


class QueryError(DatcomError):
    """A query outside a table's grid, or of a coefficient the table does not hold."""


def interpolate_1d(x: np.ndarray, y: np.ndarray, x0: float, *, clamp: bool = False,
                   what: str = "table", axis: str = "x") -> float:
    """``y`` at ``x0``, linear between the two printed rows around it.

    ``x`` must be ascending.  Outside ``[x[0], x[-1]]`` raises :class:`QueryError`
    unless ``clamp`` (then the end value).  Between a printed value and a missing
    one the result is NaN: a gap is not bridged.
    """
    if len(x) == 0:
        raise QueryError(f"{what} has no rows")
    if not math.isfinite(x0):
        raise QueryError(f"{axis}={x0} is not a finite number")
    if x0 < x[0] or x0 > x[-1]:
        if not clamp:
            raise QueryError(f"{axis}={x0:g} is outside the rows of {what} ({x[0]:g} to {x[-1]:g}); "
                             "pass clamp=True to hold the end values")
        return float(y[0] if x0 < x[0] else y[-1])
    i = int(np.searchsorted(x, x0))
    if x[i] == x0:
        return float(y[i])
    x1, x2, y1, y2 = x[i - 1], x[i], y[i - 1], y[i]
    if math.isnan(y1) or math.isnan(y2):
        return math.nan
    return float(y1 + (y2 - y1) * (x0 - x1) / (x2 - x1))
