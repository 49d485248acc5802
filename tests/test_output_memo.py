"""A page memo (datcomkit.output.memo) hands back pages read before: it never changes what is read."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from datcomkit import read_card, write_card
from datcomkit.errors import OutputError, Severity
from datcomkit.output import PageMemo, reads_out
from tests.conftest import CORPUS, SAMPLES, needs_corpus

FREYA = (SAMPLES / "freya.out").read_text(encoding="latin-1")


def corpus_outputs():
    if not CORPUS.is_dir():
        return []
    return sorted(p for p in CORPUS.rglob("*") if p.is_file() and (p.suffix == ".out" or p.name == "for006.dat"))


def dump(text: str, source: str, memo: PageMemo | None = None) -> str:
    return reads_out(text, source, memo=memo).model_dump_json()


def test_a_file_read_again_through_the_memo_is_read_the_same():
    memo = PageMemo()
    alone = dump(FREYA, "freya.out")
    assert dump(FREYA, "freya.out", memo) == alone
    misses = memo.misses
    assert dump(FREYA, "freya.out", memo) == alone
    assert memo.hits == misses and memo.misses == misses  # the second time, every page from the memo


@needs_corpus
def test_every_corpus_output_read_through_one_memo_is_read_as_alone():
    """Every output of the corpus, each twice, through one memo kept across them all."""
    memo = PageMemo(size=100_000)
    files = [SAMPLES / "freya.out", SAMPLES / "ux6.out", *corpus_outputs()]
    texts = {path: path.read_bytes().decode("latin-1") for path in files}
    alone = {}
    for path, text in texts.items():
        try:
            alone[path] = dump(text, path.name)
        except OutputError as error:
            alone[path] = str(error)
    for _ in range(2):
        for path, text in texts.items():
            try:
                got = dump(text, path.name, memo)
            except OutputError as error:
                got = str(error)
            assert got == alone[path], path
    assert memo.hits > 1000


def test_the_alpha_schedule_echoed_before_a_page_is_part_of_what_decides_it():
    """The same pages under another echoed ALSCHD no longer match the schedule: the memo must not hand back
    the pages read under the first one."""
    echoed = "ALSCHD(1)=-0.2,0.0,1.0"
    assert FREYA.count(echoed) == 2  # the deck's echo and case 1's
    other = FREYA.replace(echoed, "ALSCHD(1)=-0.4,0.0,1.0")
    with pytest.raises(OutputError) as alone:
        reads_out(other, "other.out")
    memo = PageMemo()
    reads_out(FREYA, "freya.out", memo=memo)
    with pytest.raises(OutputError) as through:
        reads_out(other, "other.out", memo=memo)
    assert "ALPHA=-0.2" in str(alone.value) and str(through.value) == str(alone.value)


def test_a_pages_diagnostics_come_back_named_after_the_file_read():
    banner = "1                             AUTOMATED STABILITY AND CONTROL METHODS"
    at = FREYA.index(banner, FREYA.index(banner) + 1)  # into the second result page, after its banner line
    at = FREYA.index("\n", at) + 1
    warned = FREYA[:at] + "0 WARNING: A TEST WARNING ON THIS PAGE\n" + FREYA[at:]
    memo = PageMemo()
    first = reads_out(warned, "a.out", memo=memo)
    second = reads_out(warned, "b.out", memo=memo)
    assert memo.hits > 0
    said = [d for d in second.diagnostics if "A TEST WARNING" in d.message]
    assert [d.file for d in said] == ["b.out"] and said[0].severity is Severity.WARNING
    assert [d.file for d in first.diagnostics if "A TEST WARNING" in d.message] == ["a.out"]
    assert second.model_dump_json() == reads_out(warned, "b.out").model_dump_json()


def test_the_memo_keeps_its_size():
    memo = PageMemo(size=3)
    reads_out(FREYA, "freya.out", memo=memo)
    assert len(memo._pages) == 3


def test_a_sweeps_outputs_read_through_one_memo_are_read_as_alone(datcom_executable):
    """DATCOM's own outputs of Freya at 3 x 3 points of XCG x twist: most pages repeat, none is read otherwise."""
    from datcomkit.runner import execute, find_executable
    from datcomkit.sweep_data import Cells
    from datcomkit.sweep_spec import card_at, from_api, resolve

    card = read_card(SAMPLES / "freya.dcm")
    varies = resolve([from_api("SYNTHS.XCG", [0.15, 0.18, 0.21]), from_api("WGPLNF.TWISTA", [-4.0, -2.0, 0.0])], card)
    executable = find_executable(datcom_executable)
    texts = [execute(write_card(card_at(card, varies, values)), executable).result.output_text
             for values in itertools.product(*(v.values for v in varies))]
    memo = PageMemo()
    for i, text in enumerate(texts):
        through, alone = reads_out(text, f"point {i}", memo=memo), reads_out(text, f"point {i}")
        assert through.model_dump_json() == alone.model_dump_json()
        cells, cells_alone = Cells.of(through, memo), Cells.of(alone)  # the cells of tables handed back, kept
        assert repr(cells.kinds) == repr(cells_alone.kinds)  # repr: NaN fields compare unequal
        for name in ("kind", "places", "value", "flag"):
            got, want = getattr(cells, name), getattr(cells_alone, name)
            assert got.dtype == want.dtype and np.array_equal(got, want, equal_nan=True), name
    assert memo.hits >= 4 * (len(texts) - 1)  # the pages neither variable changes, at every point after the first
    assert len(memo.cache("sweep_cells")) > 0


def test_the_readers_caches_kept_in_the_memo_start_again_when_full(monkeypatch):
    from datcomkit.output import memo as memo_module
    from datcomkit.output.reader import OutputBuilder

    monkeypatch.setattr(memo_module, "CACHE_ENTRIES", 3)
    memo = PageMemo()
    reads_out(FREYA, "freya.out", memo=memo)
    full = [name for name in OutputBuilder.CACHES if len(memo._caches[name]) > 3]
    assert full  # Freya's file alone fills some past 3
    for name in full:
        assert memo.cache(name) == {} and memo.cache(name) is memo._caches[name]
    assert dump(FREYA, "freya.out", memo) == dump(FREYA, "freya.out")


def test_a_text_of_known_landmarks_gets_the_tree_of_its_parse_unparsed(monkeypatch):
    from lark import Token

    from datcomkit.output import reader
    from datcomkit.output.reader import normalized, parse_output_text
    from datcomkit.resources import lalr_parser

    class Counted:  # the parser, its parses counted
        def __init__(self, real):
            self.real, self.lexer_conf, self.parses = real, real.lexer_conf, 0

        def parse(self, text):
            self.parses += 1
            return self.real.parse(text)

    parsed = parse_output_text(other := normalized(FREYA).replace("ALSCHD(1)=-0.2,0.0,1.0", "ALSCHD(1)=-0.4,0.0,1.0"))
    counted = Counted(lalr_parser("out.lark", lexer=reader.LandmarkLexer))
    monkeypatch.setattr(reader, "lalr_parser", lambda *args, **kwargs: counted)
    memo = PageMemo()
    parse_output_text(normalized(FREYA), memo)
    grown = parse_output_text(other, memo)  # other tokens (an echoed angle), the same types
    assert counted.parses == 1 and len(memo.cache("tree_shapes")) == 1
    assert grown == parsed
    tokens = [(t, t.type, t.start_pos, t.line) for t in grown.scan_values(lambda v: isinstance(v, Token))]
    assert tokens == [(t, t.type, t.start_pos, t.line) for t in parsed.scan_values(lambda v: isinstance(v, Token))]
