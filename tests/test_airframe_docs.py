"""Every key the airframe parser reads is documented: in README.md's airframe table (with its section,
unit and default) and in the module docstring of datcomkit.derive.airframe."""

from __future__ import annotations

import math
import re
import typing

import pytest
from pydantic import BaseModel, ValidationError

from datcomkit.derive import airframe
from datcomkit.derive.airframe import Airframe
from tests.conftest import REPO

README = (REPO / "README.md").read_text(encoding="utf-8")
# Not a key of the file: load_airframe sets it to the file's path (a "source" in the file is replaced).
INTERNAL = {"source"}


def _keys() -> list[tuple[str, str]]:
    """(section, key) for every key the parser reads: the fields' TOML names (their aliases), each
    ``<angle>_rad`` also as ``<angle>_deg``; section "" for the top level."""
    keys = []
    for name, field in Airframe.model_fields.items():
        if name in INTERNAL:
            continue
        model = field.annotation
        models = [arg for arg in typing.get_args(model) if isinstance(arg, type) and issubclass(arg, BaseModel)]
        model = models[0] if models else model  # an optional section (Gear | None): its model
        if isinstance(model, type) and issubclass(model, BaseModel):
            for sub_name, sub in model.model_fields.items():
                key = sub.alias or sub_name
                keys.append((name, key))
                if key.endswith("_rad"):
                    keys.append((name, key[:-4] + "_deg"))
        elif name != "coefficients":   # a section of free names (the vocabulary's), not a key
            keys.append(("", field.alias or name))
    return keys


KEYS = _keys()


def _table() -> dict[tuple[str, str], list[str]]:
    """README's airframe table: (section, key) -> the row's cells (unit, default, meaning)."""
    section = README.split("### The airframe file", 1)[1].split("\n## ", 1)[0]
    rows = {}
    for line in section.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if not line.startswith("| ") or len(cells) != 5 or cells[0] in ("section", "---"):
            continue
        where = cells[0].strip("`[]") if cells[0] != "(top)" else ""
        for key in re.findall(r"`([A-Za-z_0-9]+)`", cells[1]):
            rows[(where, key)] = cells[2:]
    return rows


def _with(section: str, key: str, value) -> dict:
    """The smallest airframe with ``key = value`` in ``section`` (the top level for "")."""
    data = {"mass": {"mass_kg": 1.0, "Ix_kg_m2": 1.0, "Iy_kg_m2": 1.0, "Iz_kg_m2": 1.0},
            "flight": {"airspeed_m_s": 10.0}}
    if section:
        data[section] = {**data.get(section, {}), key: value}
    else:
        data[key] = value
    return data


def test_the_keys_listed_are_the_keys_the_parser_reads():
    """A key the parser does not read is an error (extra="forbid"): none of the listed ones is, any other is."""
    assert ("flight", "mach") in KEYS and ("flight", "gamma_deg") in KEYS and ("", "name") in KEYS
    for section, key in KEYS:
        value = "propeller" if key == "law" else "x" if key == "name" else 0.5
        try:
            Airframe.model_validate(_with(section, key, value))
        except ValidationError as error:
            assert all(e["type"] != "extra_forbidden" for e in error.errors()), f"[{section}] {key}: {error}"
    for section in ("", "mass", "reference", "flight", "propulsion"):
        with pytest.raises(ValidationError, match="Extra inputs are not permitted"):
            Airframe.model_validate(_with(section, "speed_m_s", 1.0))


def test_degrees_are_read_for_every_radian_key():
    for section, key in KEYS:
        if key.endswith("_deg"):
            model = getattr(Airframe.model_validate(_with(section, key, 10.0)), section)
            field = next(name for name, f in type(model).model_fields.items() if f.alias == key[:-4] + "_rad")
            assert getattr(model, field) == pytest.approx(math.radians(10.0)), key


@pytest.mark.parametrize(("section", "key"), KEYS, ids=[f"{s or 'top'}.{k}" for s, k in KEYS])
def test_every_key_is_in_the_readme_table_with_unit_and_default(section, key):
    rows = _table()
    assert (section, key) in rows, f"README.md's airframe table has no row for [{section}] {key}"
    unit, default, meaning = rows[(section, key)]
    assert unit and default and meaning, f"[{section}] {key}: unit {unit!r}, default {default!r}"


@pytest.mark.parametrize(("section", "key"), KEYS, ids=[f"{s or 'top'}.{k}" for s, k in KEYS])
def test_every_key_is_in_the_module_docstring(section, key):
    doc = airframe.__doc__
    spelled = key if not key.endswith(("_rad", "_deg")) else key[:-4] + "_rad|_deg"
    assert re.search(rf"(?<![A-Za-z0-9_]){re.escape(spelled)}(?![A-Za-z0-9_])", doc), \
        f"datcomkit.derive.airframe's docstring does not name [{section}] {key}"


def test_the_table_names_no_key_the_parser_does_not_read():
    stale = sorted(set(_table()) - set(KEYS))
    # the coefficients row names examples of the vocabulary, not keys of the parser's fields
    stale = [(s, k) for s, k in stale if s != "coefficients"]
    assert not stale, f"README.md's airframe table documents keys the parser does not read: {stale}"
