"""The lexer of ``grammars/out.lark``: whole lines, found by their landmarks.

Every terminal of the output grammar is one whole line (a landmark: a page
banner, a table header, ...) except ``LINES``, a run of other lines.  Lark's
own lexers try the ``LINES`` pattern, a negative lookahead of every landmark,
at each line; this lexer instead finds the landmark lines with one search for
a newline followed by any landmark (a search that starts on a literal, so the
regex engine skips from newline to newline, and tries the landmarks only on a
line whose first word is one of theirs) and hands out the text between two
landmarks as one ``LINES`` token.  The tokens are the ones the grammar
defines: the landmark patterns are read from the grammar, and the text of a
``LINES`` token is what that terminal's pattern would match there.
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


class LandmarkLexer(Lexer):
    """Lines matching a landmark terminal become that token; the runs between them ``LINES`` tokens.

    Landmarks are tried in the order of the grammar's terminals; no two of the
    grammar's landmarks match one line (their texts differ in their first words).
    """

    def __init__(self, lexer_conf) -> None:
        landmarks = sorted((t for t in lexer_conf.terminals if t.name != RUN), key=lambda t: -t.priority)
        alternatives = "|".join(f"(?P<{t.name}>{t.pattern.to_regexp()})" for t in landmarks)
        # Most lines start with no landmark's first word: the column-1 character, the blanks
        # after it (taken once, possessively), then one of those words rules a line out
        # before the landmarks are tried one by one (a third of the time of trying them all).
        words = sorted({re.escape(leading_word(t.name, t.pattern.to_regexp())) for t in landmarks})
        self._first = re.compile(f"(?:{alternatives})")  # the first line of the text
        self._next = re.compile(f"\n(?=.[ ]*+(?:{'|'.join(words)}))(?=(?:{alternatives}))")  # a landmark line

    def _landmarks(self, text: str) -> Iterator[tuple[int, re.Match]]:
        """(start, match) of every landmark line; the match's group named after the terminal ends it."""
        first = self._first.match(text)
        if first:
            yield 0, first
        for match in self._next.finditer(text):
            yield match.end(), match

    def lex(self, text: str) -> Iterator[Token]:  # lark's interface 0: the whole text
        line = 1
        run_start = 0  # where the pending run of ordinary lines starts
        for start, match in self._landmarks(text):
            if start > run_start:
                yield Token(RUN, text[run_start:start], run_start, line, 1)
                line += text.count("\n", run_start, start)
            end = match.end(match.lastgroup)
            yield Token(match.lastgroup, text[start:end], start, line, 1)
            line += 1
            run_start = end
        if run_start < len(text):
            yield Token(RUN, text[run_start:], run_start, line, 1)
