"""One labelled dataset of an output: :func:`to_xarray` (xarray is an optional extra).

Schema (CF-1.8, written as it is by netCDF-3, i.e. xarray's scipy engine: no int64, no bool,
no dict or per-cell attributes):

* dimensions ``config`` (one entry per case and configuration DATCOM printed, in printed
  order; coordinates ``case`` int32, ``configuration`` and ``caseid`` strings), ``mach``,
  ``altitude`` (the case's DIM units; NaN when the case gives a Reynolds number per length
  instead), ``alpha`` and ``delta`` (symmetric deflection) and ``delta_asym`` (δL − δR of
  an aileron pair), in degrees; each the sorted union of the values the cases print.  A
  sweep (:func:`from_records` with ``leading``) puts its swept variables in front.
* one variable per coefficient over ``(config, mach, altitude, <its axes>)``, named by
  :func:`~datcomkit.output.tidy.variable_name` (``(CLA)D`` -> ``CLA_D``), its DATCOM name in
  the attribute ``datcom_name``, its table kind in ``datcom_table``, its unit in ``units``
  (UDUNITS: ``1``, ``degree``, ``degree-1``, ``radian-1``) and ``datcom_unit`` as printed.
  The values are those DATCOM printed, never converted — except a variable whose cases print
  it per degree and per radian (DERIV differs), which is given per radian, said in its
  ``comment``.  Likewise ``altitude`` is in metres when the cases' DIM differ.
* beside each, ``<name>_flag`` (int8, a CF flag variable: ``flag_values`` / ``flag_meanings``,
  linked by the data variable's ``ancillary_variables``) holding why each NaN is NaN: the
  codes of :data:`~datcomkit.output.tidy.FLAGS` — NDM, NA, blank, asterisks, NaN printed,
  Inf, DATCOM's fill value, not computed (no table of the case has the point: the union of
  schedules, LOOP=1's Mach–altitude pairs off the diagonal), first row only.

Which tables are in it is :mod:`datcomkit.output.tidy`'s rule; the dataset's ``not_included``
attribute names the kinds left in the typed output, ``unplaced`` (when present) the rows DATCOM
printed without their angle.
"""

from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Iterable, Sequence
from pathlib import PurePath
from typing import TYPE_CHECKING, Any

import numpy as np

from ..units import printed_to_si, udunits
from ..version import __version__
from .tidy import FLAGS, NOT_INCLUDED, Record, records, unplaced

if TYPE_CHECKING:
    import xarray

    from .model import DatcomOutput

INSTALL_HINT = "the labelled dataset needs xarray: pip install 'datcomkit[xarray]'"
AXES = ("alpha", "delta", "delta_asym")
AXIS_ATTRIBUTES = {
    "mach": {"units": "1", "long_name": "Mach number"},
    "alpha": {"units": "degree", "long_name": "angle of attack"},
    "delta": {"units": "degree", "long_name": "symmetric control deflection (SYMFLP DELTA)"},
    "delta_asym": {"units": "degree", "long_name": "aileron deflection difference DELTAL - DELTAR (ASYFLP)"},
}
LONG_NAMES = {"static": "", "downwash": "downwash: ", "dynamic": "dynamic derivative ",
              "symmetric": "symmetric-device increment ", "roll": "aileron rolling moment ",
              "induced_drag": "induced-drag increment ", "yawing": "aileron yawing moment ",
              "rolling": "aileron rolling moment "}


def to_xarray(output: DatcomOutput, *, broadcast: bool = False) -> xarray.Dataset:
    """The coefficient tables of ``output`` as one :class:`xarray.Dataset` (the module docstring's schema).

    ``broadcast`` fills the rows of derivatives DATCOM prints on the first row only with that
    row's value (flagged ``broadcast_first_row``); by default they are NaN, flagged ``first_row_only``.
    """
    title = PurePath(output.source).name if output.source else "DATCOM output"
    dataset = from_records([((), records(output, broadcast=broadcast))], source=title)
    rows = unplaced(output)
    if rows:
        dataset.attrs["unplaced"] = "; ".join(rows)
    return dataset


def from_records(groups: Iterable[tuple[tuple, Iterable[Record]]], *, leading: Sequence[tuple[str, Sequence]] = (),
                 source: str = "DATCOM output") -> xarray.Dataset:
    """The dataset of tidy records, each group at its coordinates on the ``leading`` dimensions.

    ``leading`` is ``[(name, values), ...]`` (the swept variables of a sweep, each with its
    values); each group's key gives its value on each, in that order.  An empty ``leading``
    and one group ``((), records)`` is one output's dataset.
    """
    try:
        import xarray as xr
    except ImportError:
        from ..errors import DatcomError

        raise DatcomError(INSTALL_HINT) from None
    cells = [(key, record) for key, group in groups for record in group]
    lead_index = [{value: i for i, value in enumerate(values)} for _, values in leading]
    configs = _unique((r.case, r.configuration) for _, r in cells)
    caseids = {(r.case, r.configuration): r.caseid for _, r in cells}
    altitude_units = {r.altitude_unit for _, r in cells}
    altitude_factor = altitude_factors(altitude_units)
    coordinates = {
        "mach": _sorted_unique(r.mach for _, r in cells),
        "altitude": _sorted_unique(r.altitude * altitude_factor[r.altitude_unit] for _, r in cells),
        **{axis: _sorted_unique(getattr(r, axis) for _, r in cells if not math.isnan(getattr(r, axis)))
           for axis in AXES},
    }
    positions = {name: _positions(values) for name, values in coordinates.items()}
    by_variable: dict[str, list[tuple[tuple, Record]]] = defaultdict(list)
    for key, record in cells:
        by_variable[record.variable].append((key, record))

    lead_dims = [name for name, _ in leading]
    data_vars: dict[str, Any] = {}
    for variable, items in by_variable.items():
        first = items[0][1]
        axes = [axis for axis in AXES if any(not math.isnan(getattr(r, axis)) for _, r in items)]
        dims = [*lead_dims, "config", "mach", "altitude", *axes]
        shape = [len(values) for _, values in leading] + [len(configs)] + [len(coordinates[d]) for d in dims[
            len(lead_dims) + 1:]]
        values = np.full(shape, np.nan)
        flags = np.full(shape, FLAGS["not_computed"], dtype=np.int8)
        units = {r.unit for _, r in items}
        convert = len(units) > 1
        for key, r in items:
            where = (*(index[k] for index, k in zip(lead_index, key)), configs[(r.case, r.configuration)],
                     positions["mach"][r.mach], positions["altitude"][r.altitude * altitude_factor[r.altitude_unit]],
                     *(positions[axis][getattr(r, axis)] for axis in axes))
            if flags[where] != FLAGS["not_computed"]:
                continue  # the first printed is kept
            values[where] = r.value * (printed_to_si(r.unit)[1] if convert else 1.0)
            flags[where] = r.flag
        unit = printed_to_si(first.unit)[0] if convert else first.unit
        attributes = {"units": udunits(unit), "datcom_unit": unit, "datcom_name": first.datcom_name,
                      "datcom_table": first.kind, "long_name": _long_name(first),
                      "ancillary_variables": f"{variable}_flag"}
        if convert:
            attributes["comment"] = (f"the cases print it in {' and '.join(sorted(units))} (DERIV differs): "
                                     f"all converted to {unit}")
        data_vars[variable] = (dims, values, attributes)
        data_vars[f"{variable}_flag"] = (dims, flags, _flag_attributes(variable))

    config_keys = list(configs)
    coords: dict[str, Any] = {name: (name, np.asarray(values)) for name, values in leading}
    coords.update({
        "case": ("config", np.asarray([c for c, _ in config_keys], dtype=np.int32), {"long_name": "DATCOM case"}),
        "configuration": ("config", np.asarray([c for _, c in config_keys], dtype=str),
                          {"long_name": "configuration as DATCOM printed it"}),
        "caseid": ("config", np.asarray([caseids[k] for k in config_keys], dtype=str),
                   {"long_name": "CASEID text"}),
        "altitude": ("altitude", np.asarray(coordinates["altitude"]), _altitude_attributes(altitude_units)),
    })
    for name in ("mach", *AXES):
        coords[name] = (name, np.asarray(coordinates[name], dtype=float), AXIS_ATTRIBUTES[name])
    flag_notes = ", ".join(f"{code} {name}" for name, code in FLAGS.items())
    attributes = {"Conventions": "CF-1.8", "title": f"DATCOM coefficients of {source}", "source": source,
                  "history": f"datcomkit {__version__}", "not_included": ", ".join(NOT_INCLUDED),
                  "flag_codes": flag_notes}
    return xr.Dataset(data_vars, coords=coords, attrs=attributes)


def _unique(keys: Iterable) -> dict:
    """Each key's position in first-seen order."""
    out: dict = {}
    for key in keys:
        out.setdefault(key, len(out))
    return out


def _sorted_unique(values: Iterable[float]) -> list[float]:
    """The distinct values, ascending, one NaN last if any."""
    distinct = set()
    has_nan = False
    for value in values:
        if math.isnan(value):
            has_nan = True
        else:
            distinct.add(value)
    return sorted(distinct) + ([math.nan] if has_nan else [])


class _Positions(dict):
    """value -> index, NaN included (NaN is not equal to itself as a dict key)."""

    def __missing__(self, key: float) -> int:
        if isinstance(key, float) and math.isnan(key):
            return self["nan"]
        raise KeyError(key)


def _positions(values: list[float]) -> _Positions:
    out = _Positions()
    for i, value in enumerate(values):
        out["nan" if math.isnan(value) else value] = i
    return out


def altitude_factors(units: set[str]) -> dict[str, float]:
    """Per printed altitude unit the factor to the dataset's: 1 when the cases agree, else to metres."""
    if len(units) <= 1:
        return {unit: 1.0 for unit in units}
    return {unit: printed_to_si(unit)[1] for unit in units}


def _altitude_attributes(units: set[str]) -> dict[str, str]:
    unit = next(iter(units)) if len(units) == 1 else "M"
    attributes = {"units": udunits(unit), "long_name": "geometric altitude",
                  "positive": "up"}
    if len(units) > 1:
        attributes["comment"] = f"the cases print altitude in {' and '.join(sorted(units))}: converted to m"
    return attributes


def _flag_attributes(variable: str) -> dict[str, Any]:
    return {"long_name": f"why {variable} is missing", "flag_values": np.asarray(list(FLAGS.values()), dtype=np.int8),
            "flag_meanings": " ".join(FLAGS)}


def _long_name(record: Record) -> str:
    from ..vocabulary import VOCABULARY

    entry = next((e for e in VOCABULARY if e.datcom == f"{record.kind} {record.datcom_name}"), None)
    return entry.meaning if entry else f"{LONG_NAMES.get(record.kind, '')}{record.datcom_name}"
