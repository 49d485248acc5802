"""The landmark lexer of grammars/out.lark gives the tokens the grammar's own terminals define."""

from __future__ import annotations

import lark
import pytest

from datcomkit.output.lexer import LandmarkLexer, landmark_line, leading_word
from datcomkit.resources import grammar_text, lalr_parser
from tests.conftest import CORPUS, SAMPLES
from tests.test_output_reader import OUTPUTS


@pytest.fixture(scope="module")
def lark_lexer():
    """Lark's standard lexer over the same terminals: the LINES pattern tried at every line."""
    return lark.Lark(grammar_text("out.lark"), parser="lalr", lexer="basic")


def tokens(stream):
    return [(token.type, str(token), token.line, token.column, token.start_pos) for token in stream]


def landmark_tokens(text: str):
    return tokens(lalr_parser("out.lark", lexer=LandmarkLexer).parser.lexer.lexer.lex(text))


def normalised(path) -> str:
    text = path.read_bytes().decode("latin-1").replace("\r\n", "\n")
    return text if text.endswith("\n") else text + "\n"


SOURCES = [SAMPLES / "freya.out", SAMPLES / "ux6.out"] + OUTPUTS


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: p.name if p.parent == SAMPLES else str(p.relative_to(CORPUS)))
def test_the_tokens_equal_lark_s_own_lexer(lark_lexer, path):
    text = normalised(path)
    assert landmark_tokens(text) == tokens(lark_lexer.lex(text))


@pytest.mark.parametrize("text", [
    "1 END OF JOB.\n",  # a landmark on the first line
    "\n\n1 END OF JOB.\n",  # after blank lines
    "0 ALPHA    CD    CL    CM    CN    CA    XCP\n0 ALPHA    CD    CL    CM    CN    CA    XCP\n",  # two in a row
    " some text\n more\n",  # no landmark at all
    "x 0 ALPHA    CD    CL    CM    CN    CA    XCP\n",  # a landmark's words not at the line start
])
def test_edge_cases_equal_lark_s_own_lexer(lark_lexer, text):
    assert landmark_tokens(text) == tokens(lark_lexer.lex(text))


@pytest.mark.parametrize(("pattern", "word"), [
    (r"0 +ALPHA +CLQ +CMQ[^\n]*\n", "ALPHA"),
    (r"[1 ] *AUTOMATED STABILITY", "AUTOMATED"),
    (r" -+  FLIGHT CONDITIONS", "-"),  # a repeated character counts once
    (r"0\(DELTAL-DELTAR\)=[^\n]*\n", "(DELTAL-DELTAR)="),  # escapes, no blanks
    (r"0? +XS\/C +HS\/C", "XS/C"),
    (r"[0 ] +DELTA ?=", "DELTA"),
    (r"0 +D\(CL\)*", "D(CL"),  # an optional last character does not count
])
def test_the_first_word_of_each_landmark_is_read_from_its_pattern(pattern, word):
    assert leading_word("T", pattern) == word


@pytest.mark.parametrize("pattern", ["ALPHA +CD", "0? *ALPHA", "0 +A?"])
def test_a_landmark_without_carriage_control_before_its_word_is_refused(pattern):
    with pytest.raises(ValueError, match="landmark T"):
        leading_word("T", pattern)


def test_a_landmark_terminal_is_its_line_then_an_optional_run():
    assert landmark_line("BANNER", "1 BANNER[^\\n]*\\n(?:RUN)?", "RUN") == "1 BANNER[^\\n]*\\n"
    for pattern in ("1 BANNER[^\\n]*\\n", "1 BANNER[^\\n]*\\n(?:RUN)", "(?:RUN)?"):
        with pytest.raises(ValueError, match="not a line followed by an optional LINES"):
            landmark_line("BANNER", pattern, "RUN")
