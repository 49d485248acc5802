"""The inputs a generated file names, by their file names: never the folders of the machine that made it.

A compiled model says where it came from (the DATCOM output, the airframe file) in its
source, its terms' provenance and its notes, as paths the way the user gave them;
:func:`named_by_file` writes each of those paths as its file name alone, for the files
:func:`datcomkit.targets.emit` generates (the model the caller holds is not changed).
"""

from __future__ import annotations

from pathlib import Path


_NO_TEXT = frozenset((float, int, bool, type(None)))


def named_by_file(model, paths: list[str | None]):
    """``model`` with each of ``paths`` (the output's, the airframe file's) written as its file name wherever its text
    says it (source, provenance, notes); ``model`` itself when no path has a folder."""
    names = {path: Path(path).name for path in paths if path and Path(path).name != path}
    if not names:
        return model
    return _renamed(model, sorted(names.items(), key=lambda item: -len(item[0])))


def _renamed(value, names: list[tuple[str, str]]):
    """``value`` with every ``old`` of ``names`` replaced by its ``new`` in its strings, models and containers."""
    from pydantic import BaseModel

    if isinstance(value, str):
        new = value
        for old, name in names:
            new = new.replace(old, name)
        return value if new == value else new
    if isinstance(value, BaseModel):
        update = {}
        for key in type(value).model_fields:
            item = getattr(value, key)
            renamed = _renamed(item, names)
            if renamed is not item:
                update[key] = renamed
        return value.model_copy(update=update) if update else value
    if isinstance(value, (tuple, list)):
        if all(type(item) in _NO_TEXT for item in value):  # a table's numbers: most of a model, nothing to rename
            return value
        items = [_renamed(item, names) for item in value]
        return value if all(a is b for a, b in zip(items, value)) else type(value)(items)
    if isinstance(value, dict):
        items = {key: _renamed(item, names) for key, item in value.items()}
        return value if all(items[key] is item for key, item in value.items()) else items
    return value
