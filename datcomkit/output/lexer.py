"""The lexer of ``grammars/out.lark``: whole lines, found by their landmarks.

Every terminal of the output grammar is a landmark line (a page banner, a table
header, ...) with the run of other lines after it (``LINES``, up to the next
landmark), except ``LINES`` itself, the run before the first landmark.  Lark's
own lexers try the ``LINES`` pattern, a negative lookahead of every landmark,
at each line; this lexer instead finds the landmark lines with one search for
a newline followed by any landmark line (a search that starts on a literal, so
the regex engine skips from newline to newline, and tries the landmarks only on
a line whose first word is one of theirs) and hands out the text from one
landmark line to the next as one token.  The tokens are the ones the grammar
defines: the landmark patterns are read from the grammar, and a token's text is
what its terminal's pattern would match there.
"""

from __future__ import annotations

import re
from collections.abc import Iterator

from lark import Token
from lark.lexer import Lexer

RUN = "LINES"  # the terminal for a run of lines that are not landmarks


# A landmark's pattern: its column-1 character (a digit or a class, maybe optional), blanks
# (maybe repeated or optional), then its first word: literal characters, escapes included.
_CARRIAGE = re.compile(r"(?:\[[01 ]+\]|[01])\??")
_BLANKS = re.compile(r"(?: [*+?]?)*")
_WORD = re.compile(r"(?:\\.|[^\\\[\](){}?*+.|^$ ])+")


def leading_word(name: str, pattern: str) -> str:
    """The word a line matching the landmark ``pattern`` has first after column 1 and the blanks after it.

    ``0 +ALPHA +CLQ`` gives ``ALPHA``, `` -+  FLIGHT`` gives ``-`` (a repeated last
    character counts once, an optional one not at all).  ValueError unless the pattern
    starts so, with column 1 always taken before the word (DATCOM's carriage control).
    """
    carriage = _CARRIAGE.match(pattern)
    start = carriage.end() if carriage else 0
    blanks = _BLANKS.match(pattern, start)
    word = _WORD.match(pattern, blanks.end())
    column_1 = (carriage is not None and not carriage.group().endswith("?")) or re.search(r" (?![*?])", blanks.group())
    if not column_1 or word is None:
        raise ValueError(f"landmark {name} {pattern!r}: no carriage control and blanks before a first word")
    atoms = re.findall(r"\\.|.", word.group())  # one character each, escapes included
    if pattern[word.end():word.end() + 1] in ("*", "?"):  # the last one may be absent
        atoms.pop()
    if not atoms:
        raise ValueError(f"landmark {name} {pattern!r}: its first word may be absent")
    return "".join(atom[-1] for atom in atoms)


def landmark_line(name: str, pattern: str, run: str) -> str:
    """The pattern of a landmark's own line: its terminal's ``pattern`` without the optional ``run`` after it.

    ValueError unless the pattern ends so (``NAME: /line/ LINES?`` in the grammar).
    """
    suffix = f"(?:{run})?"
    if not pattern.endswith(suffix) or len(pattern) == len(suffix):
        raise ValueError(f"landmark {name}: its pattern is not a line followed by an optional {RUN}")
    return pattern[:-len(suffix)]


class LandmarkLexer(Lexer):
    """A line matching a landmark's line starts that token, which runs to the next one; the lines
    before the first landmark are a ``LINES`` token.

    Landmarks are tried in the order of the grammar's terminals; no two of the
    grammar's landmarks match one line (their texts differ in their first words).
    """

    def __init__(self, lexer_conf) -> None:
        terminals = {t.name: t for t in lexer_conf.terminals}
        run = terminals[RUN].pattern.to_regexp()
        landmarks = sorted((t for t in terminals.values() if t.name != RUN), key=lambda t: -t.priority)
        lines = {t.name: landmark_line(t.name, t.pattern.to_regexp(), run) for t in landmarks}
        alternatives = "|".join(f"(?P<{t.name}>{lines[t.name]})" for t in landmarks)
        # Most lines start with no landmark's first word: the column-1 character, the blanks
        # after it (taken once, possessively), then one of those words rules a line out
        # before the landmarks are tried one by one (a third of the time of trying them all).
        words = sorted({re.escape(leading_word(t.name, lines[t.name])) for t in landmarks})
        self._first = re.compile(f"(?:{alternatives})")  # the first line of the text
        self._next = re.compile(f"\n(?=.[ ]*+(?:{'|'.join(words)}))(?=(?:{alternatives}))")  # a landmark line

    def _landmarks(self, text: str) -> Iterator[tuple[int, re.Match]]:
        """(start, match) of every landmark line; the match's group is named after the terminal."""
        first = self._first.match(text)
        if first:
            yield 0, first
        for match in self._next.finditer(text):
            yield match.end(), match

    def lex(self, text: str) -> Iterator[Token]:  # lark's interface 0: the whole text
        line = 1
        kind, begin = RUN, 0  # the pending token: its terminal and where it starts
        for start, match in self._landmarks(text):
            if start > begin:
                yield Token(kind, text[begin:start], begin, line, 1)
                line += text.count("\n", begin, start)
            kind, begin = match.lastgroup, start
        if begin < len(text):
            yield Token(kind, text[begin:], begin, line, 1)
