"""The angle-of-attack schedule read from echoed $FLTCON groups: the plain reader agrees with the card reader."""

from __future__ import annotations

import pytest

from datcomkit.output import read_out
from datcomkit.output.schedule import (FLTCON_GROUP, _card_schedule, _plain_schedule, fltcon_schedule,
                                       schedule_group)
from tests.conftest import CORPUS, needs_corpus
from tests.test_output_reader import OUTPUTS


def cut(*groups: str) -> str:
    """The groups as the output reader hands them over: each cut to its schedule, joined by newlines."""
    return "\n".join(kept for group in groups if (kept := schedule_group(group))) + "\n"


@pytest.mark.parametrize(("groups", "schedule"), [
    ([" $FLTCON NALPHA=3., ALSCHD(1)=-2.,0.,2.$"], ((-2.0, 0.0, 2.0), 3)),
    ([" $FLTCON NALPHA=4.,ALSCHD=2*0.,1.E1,+.5$"], ((0.0, 0.0, 10.0, 0.5), 4)),  # repeat, no subscript
    ([" $FLTCON NALPHA=3.,\n    ALPHA(1)=1.,2.,\n     3.,$"], ((1.0, 2.0, 3.0), 3)),  # synonym, continuation
    ([" $FLTCON ALSCHD(3)=5.,6.$"], ((None, None, 5.0, 6.0), None)),  # a subscript leaves a gap
    ([" $FLTCON NALPHA=2.4$"], (None, 2)),  # DATCOM rounds a count
    # a later group overlays element by element, and its NALPHA replaces the earlier one
    ([" $FLTCON NALPHA=3.,ALSCHD(1)=1.,2.,3.$", " $FLTCON NALPHA=4.,ALSCHD(2)=9.,10.,11.$"],
     ((1.0, 9.0, 10.0, 11.0), 4)),
])
def test_plain_groups_read_directly(groups, schedule):
    text = cut(*groups)
    assert _plain_schedule(text) == schedule
    assert _card_schedule(text) == schedule


@pytest.mark.parametrize("group", [
    " $FLTCON NALPHA=3.,ALSCHD(1)=1.0D0,2.,3.$",  # D exponent: the card reader reports it
    " $FLTCON NALPHA=3.,ALSCHD(1)=1. 2. 3.$",  # not separated by commas: not a card
    " $FLTCON NALPHA=3.,ALSCHD(1)=1.,\n2.,3.$",  # a continuation in column 1: a control card
    " $FLTCON NALPHA=25.$",  # more angles than ALSCHD holds
    " $FLTCON ALSCHD(19)=1.,2.,3.$",  # past element 20
    " $FLTCON NALPHA=.TRUE.$",  # a logical
    " $FLTCON nalpha=3.,alschd(1)=1.,2.,3.$",  # lower case
    " $FLTCON NALPHA(1)=3.$",  # a subscripted scalar
    " $FLTCON NALPHA=3.,ALSCHD(1)=0*1.,2.$",  # a repeat of none
])
def test_anything_else_goes_to_the_card_reader(group):
    text = cut(group)
    assert _plain_schedule(text) is None
    assert fltcon_schedule(text) == _card_schedule(text)


@needs_corpus
def test_every_corpus_schedule_reads_plainly_and_as_the_card_reader_reads_it():
    seen: set[str] = set()
    for path in OUTPUTS:
        for case in read_out(path).cases:
            text = cut(*FLTCON_GROUP.findall(case.echo))
            if not text.strip() or text in seen:
                continue
            seen.add(text)
            assert _plain_schedule(text) == _card_schedule(text), f"{path.relative_to(CORPUS)} case {case.number}"
    assert len(seen) >= 40  # the corpus holds 50 different schedules
