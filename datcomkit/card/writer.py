"""Typed :class:`~datcomkit.card.model.Card` to DATCOM card text (``templates/card/card.dcm.j2``).

The text follows the writer-safe rules of DATCOM's reader: control cards start
in column 1; a namelist starts with ``$`` in column 2 and its continuation
lines with blanks; every line fits in 80 columns; a line never ends right after
``=``; every REAL has a decimal point and an ``E`` exponent when it needs one;
an array is written as ``NAME(i)=...`` runs of its set elements.  Reading the
text back gives an equal card.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from ..errors import DatcomError
from ..fortran import format_integer, format_logical, format_real
from ..resources import template_environment
from .fields import Kind, VarSpec
from .model import Card, Case
from .namelist import Namelist

CARD_COLUMNS = 80
CONTINUATION_INDENT = "   "
DUMP_KEYWORD = "DUMP"
# The order control cards are written in; DATCOM accepts them in any order before NEXT CASE.
FLAG_CARDS = (("damp", "DAMP"), ("part", "PART"), ("build", "BUILD"), ("trim", "TRIM"),
              ("plot", "PLOT"), ("namelist", "NAMELIST"), ("print_extrap", "PRINT EXTRAP"))


def write_card(card: Card, *, lines: Callable[[Namelist], list[str]] | None = None) -> str:
    """DATCOM card text for every case of ``card``; ``lines`` gives a group's card lines (None:
    :func:`group_lines`; a :class:`SharedGroups` for many cards made of one)."""
    template = template_environment().get_template("card/card.dcm.j2")
    views = [_case_view(case, lines or group_lines) for case in card.cases]
    if views:
        views[-1]["next_case"] = card.final_next_case()
    return template.render(cases=views)


class SharedGroups:
    """:func:`group_lines` with the lines of ``card``'s own groups formatted once: for writing many cards
    made of it with a few values changed (a sweep's points: the groups a point leaves as they were are
    ``card``'s own objects, and are written as they are)."""

    def __init__(self, card: Card) -> None:
        self._known = {id(group): (group, group_lines(group)) for case in card.cases for group in case.namelists}

    def __call__(self, group: Namelist) -> list[str]:
        known = self._known.get(id(group))
        return known[1] if known is not None and known[0] is group else group_lines(group)


def _case_view(case: Case, lines: Callable[[Namelist], list[str]]) -> dict[str, Any]:
    controls: list[str] = []
    if case.dim is not None:
        controls.append(f"DIM {case.dim.value}")
    if case.deriv is not None:
        controls.append(f"DERIV {case.deriv.value}")
    controls += [card for field, card in FLAG_CARDS if getattr(case, field)]
    controls += _dump_cards(case.dump)
    return {
        "controls": controls,
        "caseid": _caseid_card(case.caseid) if case.caseid is not None else None,
        "groups": [lines(group) for group in case.namelists],
        "airfoils": [airfoil.text for airfoil in case.airfoils],
        "save": case.save,
        "next_case": True,
    }


def _caseid_card(title: str) -> str:
    # DATCOM reads the title from columns 7-80.
    if len(title) > CARD_COLUMNS - 6:
        raise DatcomError(f"CASEID title longer than {CARD_COLUMNS - 6} characters: {title!r}")
    return (f"CASEID {title}" if len(title) < CARD_COLUMNS - 6 else f"CASEID{title}").rstrip()


def _dump_cards(names: tuple[str, ...]) -> list[str]:
    cards: list[str] = []
    for name in names:
        if cards and len(cards[-1]) + 1 + len(name) <= CARD_COLUMNS and cards[-1] not in (
                "DUMP ALL", "DUMP CASE") and name not in ("ALL", "CASE"):
            cards[-1] += f" {name}"
        else:
            cards.append(f"{DUMP_KEYWORD} {name}")
    return cards


def group_lines(group: Namelist) -> list[str]:
    """The card lines of one namelist group, wrapped at 80 columns.

    Scalars are packed, each array assignment starts a line of its own, its
    values continue on indented lines; items are separated by commas and the
    last one is closed by ``$``.
    """
    # Each item is (atoms, starts_line): the first atom holds "NAME(i)=" and its first value,
    # so a line never ends right after "=".
    items: list[tuple[list[str], bool]] = []
    for name, value in group.given().items():
        spec = group.specs()[name]
        if spec.is_array:
            for start, run in _runs(value):
                values = [_format(spec, element) for element in run]
                items.append(([f"{name}({start})={values[0]}", *values[1:]], True))
        else:
            items.append(([f"{name}={_format(spec, value)}"], False))
    header = f" ${group.name}"
    if not items:
        return [header + " $"]
    lines = [header]
    for number, (atoms, starts_line) in enumerate(items):
        if starts_line and lines[-1] != header:
            lines.append(CONTINUATION_INDENT[:-1])
        for position, atom in enumerate(atoms):
            last = number == len(items) - 1 and position == len(atoms) - 1
            text = atom + ("$" if last else ",")
            current = lines[-1]
            # A blank before each assignment, none between the values of an array.
            gap = "" if position > 0 and current else " "
            if len(current) + len(gap) + len(text) > CARD_COLUMNS:
                lines.append(CONTINUATION_INDENT + text)
            else:
                lines[-1] = current + gap + text
    return lines


def _runs(values: tuple[Any, ...]) -> list[tuple[int, list[Any]]]:
    """The runs of set elements of a sparse array, as (1-based start, values)."""
    runs: list[tuple[int, list[Any]]] = []
    for index, value in enumerate(values, start=1):
        if value is None:
            continue
        if runs and runs[-1][0] + len(runs[-1][1]) == index:
            runs[-1][1].append(value)
        else:
            runs.append((index, [value]))
    return runs


def _format(spec: VarSpec, value: Any) -> str:
    if spec.kind is Kind.LOGICAL:
        return format_logical(value)
    if spec.kind is Kind.INTEGER:
        return format_integer(value)
    return format_real(value)
